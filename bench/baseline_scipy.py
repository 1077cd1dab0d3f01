#!/usr/bin/env python3
"""Baseline for bench_dynamics: the Fig. 9 orbit diagram written the way a typical user would,
with scipy.integrate.solve_ivp and terminal events (Debian python3-scipy; run with /usr/bin/python3).

Same model and parameters as the C++ code (docs/MODEL.md): theta' = omega,
omega' = (g/l) theta + A (sin(2 pi t + phi) + 1) - B (sin(2 pi t) + 1), clock restarting at each
heel strike; a step from theta = 0.1 with omega = w ends at theta = -0.1 (heel strike:
w <- omega cos(theta_h)) or at omega = 0 (freeze). 500 iterations from w0 = -0.433, last 50 kept.
Computes the slice of the 2000-value phi grid used by BM_Fig9Slice (indices 125, 375, ..., 1875)
and prints JSON: seconds, values, steps, and the last w of each value (for a sanity comparison).

Usage: baseline_scipy.py [--slice-step 250] [--rtol 1e-10]
"""
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

g, l, m = 9.8, 0.6, 70.0
theta_reset = -0.1
theta_h = 0.2
tau_l, tau_r = 5.0, 35.0
A = tau_l / (m * l * l)
B = tau_r * math.sin(theta_h) / (m * l)
k2 = g / l


def rhs(t, y, phi):
    return [y[1], k2 * y[0] + A * (math.sin(2 * math.pi * t + phi) + 1) - B * (math.sin(2 * math.pi * t) + 1)]


def heel(t, y, phi):
    return y[0] - theta_reset


heel.terminal = True
heel.direction = -1


def stop(t, y, phi):
    return y[1]


stop.terminal = True
stop.direction = 1


def orbit(phi, w0=-0.433, n=500, keep=50, rtol=1e-10):
    w, out, steps = w0, [], 0
    for i in range(n):
        sol = solve_ivp(rhs, (0.0, 30.0), [-theta_reset, w], args=(phi,), events=(heel, stop), rtol=rtol,
                        atol=1e-12, method='RK45')
        if len(sol.t_events[0]) > 0:
            w = sol.y_events[0][0][1] * math.cos(theta_h)
            steps += 1
            if i >= n - keep:
                out.append(w)
        else:
            return out, steps, True
    return out, steps, False


def main():
    slice_step = 250
    rtol = 1e-10
    args = sys.argv[1:]
    if '--slice-step' in args:
        slice_step = int(args[args.index('--slice-step') + 1])
    if '--rtol' in args:
        rtol = float(args[args.index('--rtol') + 1])
    N, lo, hi = 2000, -2 * math.pi, 0.0
    idx = list(range(slice_step // 2, N, slice_step))
    t0 = time.process_time()
    res, steps = [], 0
    for i in idx:
        phi = lo + (hi - lo) * i / (N - 1)
        ws, s, froze = orbit(phi, rtol=rtol)
        steps += s
        res.append({'index': i, 'phi': phi, 'froze': froze, 'steps': s, 'last_w': ws[-1] if ws else None})
    dt = time.process_time() - t0
    print(json.dumps({'cpu_seconds': dt, 'values': len(idx), 'steps': steps, 'rtol': rtol, 'results': res}))


if __name__ == '__main__':
    main()
