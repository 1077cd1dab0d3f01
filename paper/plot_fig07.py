#!/usr/bin/env python3
"""Fig. 7: IP walking, slowing and freezing. Reads the CSVs written by build/bin/fig07_ip.

usage: plot_fig07.py [--dir out] [--png out/fig07_ip.png]
(A) theta and omega over 10-20 s, heel strikes (dotted) and the freeze (red) marked, the slowing
    and freezing region (last three steps to the freeze) shaded; (B) phase plane over 16-20 s.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _walk_plot import phase_panel, plt, read_events, read_header, read_table, save, time_series_panel  # noqa: E402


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
    ev = read_events(ev_path, 2)
    w0, w1 = (float(x) for x in a.window.split(","))
    p0, p1 = (float(x) for x in a.phase_window.split(","))

    fig, (axA, axB) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [1.6, 1]})
    time_series_panel(axA, t, [(th, dict(color="tab:blue", lw=1.2, label=r"$\theta$ (rad)")),
                               (om, dict(color="tab:orange", lw=1.2, label=r"$\omega$ (rad/s)"))],
                      ev, w0, w1, "slowing down and freezing")
    axA.set_ylabel(r"$\theta$ (rad), $\omega$ (rad/s)")
    axA.set_title("(A) IP states, %g-%g s" % (w0, w1))
    axA.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=5, fontsize=8)

    theta_reset = float(prm.get("theta_reset", "-0.1"))
    phase_panel(axB, t, th, om, ev, p0, p1, 1, r"freeze ($\omega = 0$)",
                extra=lambda ax: ax.axvline(theta_reset, color="gray", ls="--", lw=0.8, label=r"$\theta_{reset}$"))
    axB.set_xlabel(r"$\theta$ (rad)")
    axB.set_ylabel(r"$\omega$ (rad/s)")
    fig.suptitle(r"Fig. 7: IP, $\tau_l$=%s N m, $\tau_r$=%s N, $\phi$=%s, m=%s kg, clock=%s, reset=%s" % (
        prm.get("tau_l"), prm.get("tau_r"), prm.get("phi"), prm.get("m"), prm.get("clock"), prm.get("reset_factor")),
        fontsize=10)
    save(fig, png)


if __name__ == "__main__":
    main()
