#!/usr/bin/env python3
"""Fig. 8: IP landscapes over (tau_l, tau_r). Reads the CSVs written by build/bin/fig08_ip_landscapes.

usage: plot_fig08.py [--dir out] [--png out/fig08_ip_landscapes.png]
(A) walking time before freezing in a 10 s window (one panel per forcing clock found in --dir),
    grid points whose walk froze inside the window hatched, the freezing boundary drawn in white;
(B) contours of the BVP speed difference |omega(0)| - |omega(0.5)| (theta(0) = 0, theta(0.5) = -0.1),
    zero contour bold (speed loss to its right: higher tau_l, lower tau_r), points where the BVP solution
    moves backwards at some time (omega >= 0, "not monotone") dotted.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _landscape_plot import plt, speed_panel, walking_panel  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", default="out")
    ap.add_argument("--png", default=None)
    a = ap.parse_args()
    png = a.png or os.path.join(a.dir, "fig08_ip_landscapes.png")
    clocks = [c for c in ("per_step", "global") if os.path.exists(os.path.join(a.dir, f"fig08A_walking_time_{c}.csv"))]
    n = len(clocks) + 1
    fig, axes = plt.subplots(1, n, figsize=(5.2 * n, 4.4))
    for ax, c in zip(axes, clocks):
        walking_panel(ax, os.path.join(a.dir, f"fig08A_walking_time_{c}.csv"),
                      f"(A) IP walking time in 10 s, {c} clock\n(//: froze in the window, xx: fell over)", fig)
    speed_panel(axes[-1], os.path.join(a.dir, "fig08B_speed_diff.csv"), fig, "monotone", lambda v: v == "0",
                "solution not monotone (omega >= 0 somewhere)")
    axes[-1].set_title("(B) IP BVP speed difference\n" r"$\theta(0)=0,\ \theta(0.5)=-0.1,\ \phi=-\pi/2$")
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    print(png)


if __name__ == "__main__":
    main()
