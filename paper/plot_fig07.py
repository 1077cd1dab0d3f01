#!/usr/bin/env python3
"""Fig. 7: IP walking, slowing and freezing. Reads the CSVs written by build/bin/fig07_ip.

usage: plot_fig07.py [--dir out] [--png out/fig07_ip.png]
(A) theta and omega over 10-20 s, heel strikes (dotted) and the freeze (red) marked, the slowing
    and freezing region (last three steps to the freeze) shaded; (B) phase plane over 16-20 s.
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
            if len(parts) < 6:
                continue
            ev.append((float(parts[0]), parts[1], [float(x) for x in parts[2:4]], [float(x) for x in parts[4:6]]))
    return ev


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--dir", default="out")
    ap.add_argument("--png", default=None)
    ap.add_argument("--window", default="10,20", help="time-series window, s")
    ap.add_argument("--phase-window", default="16,20", help="phase-plane window, s")
    a = ap.parse_args()
    ts_path = os.path.join(a.dir, "fig07_ip.csv")
    ev_path = os.path.join(a.dir, "fig07_ip_events.csv")
    png = a.png or os.path.join(a.dir, "fig07_ip.png")
    prm = read_header(ts_path)
    d = read_table(ts_path)
    t, th, om = d["t"], d["theta"], d["omega"]
    ev = read_events(ev_path)
    strikes = [e[0] for e in ev if e[1] == "heel_strike"]
    freezes = [e for e in ev if e[1] == "freeze"]
    w0, w1 = (float(x) for x in a.window.split(","))
    p0, p1 = (float(x) for x in a.phase_window.split(","))

    fig, (axA, axB) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [1.6, 1]})
    m = (t >= w0) & (t <= w1)
    axA.plot(t[m], th[m], color="tab:blue", lw=1.2, label=r"$\theta$ (rad)")
    axA.plot(t[m], om[m], color="tab:orange", lw=1.2, label=r"$\omega$ (rad/s)")
    for i, ts in enumerate(s for s in strikes if w0 <= s <= w1):
        axA.axvline(ts, color="gray", ls=":", lw=0.8, label="heel strike" if i == 0 else None)
    if freezes:
        tf = freezes[0][0]
        axA.axvline(tf, color="red", lw=1.5, label=f"freeze (t = {tf:.2f} s)")
        before = [s for s in strikes if s < tf]
        start = before[-3] if len(before) >= 3 else w0
        axA.axvspan(start, tf, color="red", alpha=0.08, label="slowing down and freezing")
    axA.axhline(0, color="k", lw=0.5)
    axA.set_xlim(w0, w1)
    axA.set_xlabel("time t (s)")
    axA.set_ylabel(r"$\theta$ (rad), $\omega$ (rad/s)")
    axA.set_title("(A) IP states, %g-%g s" % (w0, w1))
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
        axB.plot([e[2][0] for e in hs], [e[2][1] for e in hs], "kv", ms=5, label="before heel strike")
        axB.plot([e[3][0] for e in hs], [e[3][1] for e in hs], "k^", ms=5, label="after reset")
    if freezes:
        axB.plot(freezes[0][2][0], freezes[0][2][1], "rx", ms=9, mew=2, label=r"freeze ($\omega = 0$)")
    axB.axvline(float(prm.get("theta_reset", "-0.1")), color="gray", ls="--", lw=0.8, label=r"$\theta_{reset}$")
    axB.set_xlabel(r"$\theta$ (rad)")
    axB.set_ylabel(r"$\omega$ (rad/s)")
    axB.set_title("(B) phase plane, %.1f-%.1f s" % (p0, p1))
    axB.legend(fontsize=8)
    axB.tick_params(axis="x", labelrotation=30)
    fig.suptitle(r"Fig. 7: IP, $\tau_l$=%s N m, $\tau_r$=%s N, $\phi$=%s, m=%s kg, clock=%s, reset=%s" % (
        prm.get("tau_l"), prm.get("tau_r"), prm.get("phi"), prm.get("m"), prm.get("clock"), prm.get("reset_factor")),
        fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote", png)


if __name__ == "__main__":
    main()
