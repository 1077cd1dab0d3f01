#!/usr/bin/env python3
"""Fig. 5: biped walking with changing step length, then freezing. Reads the CSVs of build/bin/fig05_biped.

usage: plot_fig05.py [--dir out] [--png out/fig05_biped.png]
(A) theta1, omega1 (and the swing angle theta2, thin) over the whole run, heel strikes (dotted,
    labelled with the step length |theta1|) and the freeze (red) marked, the last three steps
    shaded; (B) phase plane (theta1, omega1).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_header(path):
    params = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            if "=" in line:
                k, v = line[1:].split("=", 1)
                params[k.strip()] = v.strip()
    return params


def read_table(path):
    """CSV with '#' comment lines and one header line -> dict of float arrays."""
    rows, names = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            parts = line.strip().split(",")
            if names is None:
                names = parts
            else:
                rows.append([float(x) for x in parts])
    arr = np.array(rows)
    return {n: arr[:, i] for i, n in enumerate(names)}


def read_events(path):
    ev = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or line.startswith("t,"):
                continue
            parts = line.strip().split(",")
            if len(parts) < 10:
                continue
            ev.append((float(parts[0]), parts[1], [float(x) for x in parts[2:6]], [float(x) for x in parts[6:10]]))
    return ev


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--dir", default="out")
    ap.add_argument("--png", default=None)
    ap.add_argument("--window", default=None, help="time-series window 'a,b', s (default: whole run)")
    ap.add_argument("--phase-window", default=None, help="phase-plane window 'a,b', s (default: whole run)")
    a = ap.parse_args()
    ts_path = os.path.join(a.dir, "fig05_biped.csv")
    ev_path = os.path.join(a.dir, "fig05_biped_events.csv")
    png = a.png or os.path.join(a.dir, "fig05_biped.png")
    prm = read_header(ts_path)
    d = read_table(ts_path)
    t, th, om, th2 = d["t"], d["theta1"], d["omega1"], d["theta2"]
    ev = read_events(ev_path)
    strikes = [e[0] for e in ev if e[1] == "heel_strike"]
    freezes = [e for e in ev if e[1] == "freeze"]
    whole = "0,%r" % float(t[-1])
    w0, w1 = (float(x) for x in (a.window or whole).split(","))
    p0, p1 = (float(x) for x in (a.phase_window or whole).split(","))

    fig, (axA, axB) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [1.6, 1]})
    m = (t >= w0) & (t <= w1)
    axA.plot(t[m], th[m], color="tab:blue", lw=1.2, label=r"$\theta_1$ (rad)")
    axA.plot(t[m], om[m], color="tab:orange", lw=1.2, label=r"$\omega_1$ (rad/s)")
    axA.plot(t[m], th2[m], color="tab:green", lw=0.7, alpha=0.6, label=r"$\theta_2$ (rad)")
    for i, e in enumerate(e for e in ev if e[1] == "heel_strike" and w0 <= e[0] <= w1):
        axA.axvline(e[0], color="gray", ls=":", lw=0.8, label="heel strike" if i == 0 else None)
        axA.annotate("%.3f" % abs(e[2][0]), (e[0], e[2][0]), textcoords="offset points", xytext=(2, -10), fontsize=7)
    if freezes:
        tf = freezes[0][0]
        axA.axvline(tf, color="red", lw=1.5, label=f"freeze (t = {tf:.2f} s)")
        before = [s for s in strikes if s < tf]
        start = before[-3] if len(before) >= 3 else w0
        axA.axvspan(start, tf, color="red", alpha=0.08, label="last 3 steps and freeze")
    axA.axhline(0, color="k", lw=0.5)
    axA.set_xlim(w0, w1)
    axA.set_xlabel("time t (s)")
    axA.set_ylabel(r"angle (rad), angular velocity (rad/s)")
    axA.set_title("(A) biped states (numbers: step length $|\\theta_1|$ at heel strike, rad)")
    axA.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=5, fontsize=8)

    m = (t >= p0) & (t <= p1)
    tt, x, y = t[m], th[m], om[m]
    # break the line at the resets (jumps in theta at equal times)
    jumps = np.where(np.diff(tt) == 0)[0]
    segs = np.split(np.arange(len(tt)), jumps + 1)
    for s in segs:
        axB.plot(x[s], y[s], color="tab:blue", lw=1.2)
    hs = [e for e in ev if e[1] == "heel_strike" and p0 <= e[0] <= p1]
    if hs:
        axB.plot([e[2][0] for e in hs], [e[2][2] for e in hs], "kv", ms=5, label="before heel strike")
        axB.plot([e[3][0] for e in hs], [e[3][2] for e in hs], "k^", ms=5, label="after reset")
    if freezes:
        axB.plot(freezes[0][2][0], freezes[0][2][2], "rx", ms=9, mew=2, label=r"freeze ($\omega_1 = 0$)")
    axB.set_xlabel(r"$\theta_1$ (rad)")
    axB.set_ylabel(r"$\omega_1$ (rad/s)")
    axB.set_title("(B) phase plane, %.1f-%.1f s" % (p0, p1))
    axB.legend(fontsize=8)
    axB.tick_params(axis="x", labelrotation=30)
    fig.suptitle(r"Fig. 5: biped, $\tau_l$=%s N m, $\tau_r$=%s N, $\phi$=%s, $\omega_2^0$=%s rad/s; swing=%s, hip=%s, clock=%s, reset=%s" % (
        prm.get("tau_l"), prm.get("tau_r"), prm.get("phi"), prm.get("omega2_0"), prm.get("swing_angle"),
        prm.get("hip_rule"), prm.get("clock"), prm.get("reset_factor")), fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote", png)


if __name__ == "__main__":
    main()
