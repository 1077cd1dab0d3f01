#!/usr/bin/env python3
"""Fig. 5: biped walking with changing step length, then freezing. Reads the CSVs of build/bin/fig05_biped.

usage: plot_fig05.py [--dir out] [--png out/fig05_biped.png]
(A) theta1, omega1 (and the swing angle theta2, thin) over the whole run, heel strikes (dotted,
    labelled with the step length |theta1|) and the freeze (red) marked, the last three steps
    shaded; (B) phase plane (theta1, omega1).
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
    ap.add_argument("--window", default=None, help="time-series window 'a,b', s (default: whole run)")
    ap.add_argument("--phase-window", default=None, help="phase-plane window 'a,b', s (default: whole run)")
    a = ap.parse_args()
    ts_path = os.path.join(a.dir, "fig05_biped.csv")
    ev_path = os.path.join(a.dir, "fig05_biped_events.csv")
    png = a.png or os.path.join(a.dir, "fig05_biped.png")
    prm = read_header(ts_path)
    d = read_table(ts_path)
    t, th, om, th2 = d["t"], d["theta1"], d["omega1"], d["theta2"]
    ev = read_events(ev_path, 4)
    whole = "0,%r" % float(t[-1])
    w0, w1 = (float(x) for x in (a.window or whole).split(","))
    p0, p1 = (float(x) for x in (a.phase_window or whole).split(","))

    fig, (axA, axB) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [1.6, 1]})
    time_series_panel(axA, t, [(th, dict(color="tab:blue", lw=1.2, label=r"$\theta_1$ (rad)")),
                               (om, dict(color="tab:orange", lw=1.2, label=r"$\omega_1$ (rad/s)")),
                               (th2, dict(color="tab:green", lw=0.7, alpha=0.6, label=r"$\theta_2$ (rad)"))],
                      ev, w0, w1, "last 3 steps and freeze", annotate_steps=True)
    axA.set_ylabel(r"angle (rad), angular velocity (rad/s)")
    axA.set_title("(A) biped states (numbers: step length $|\\theta_1|$ at heel strike, rad)")
    axA.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=5, fontsize=8)

    phase_panel(axB, t, th, om, ev, p0, p1, 2, r"freeze ($\omega_1 = 0$)")
    axB.set_xlabel(r"$\theta_1$ (rad)")
    axB.set_ylabel(r"$\omega_1$ (rad/s)")
    fig.suptitle(r"Fig. 5: biped, $\tau_l$=%s N m, $\tau_r$=%s N, $\phi$=%s, $\omega_2^0$=%s rad/s; swing=%s, hip=%s, clock=%s, reset=%s" % (
        prm.get("tau_l"), prm.get("tau_r"), prm.get("phi"), prm.get("omega2_0"), prm.get("swing_angle"),
        prm.get("hip_rule"), prm.get("clock"), prm.get("reset_factor")), fontsize=10)
    save(fig, png)


if __name__ == "__main__":
    main()
