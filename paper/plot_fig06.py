#!/usr/bin/env python3
"""Fig. 6: biped landscapes over (tau_l, tau_r). Reads the CSVs written by build/bin/fig06_biped_landscapes.

usage: plot_fig06.py [--dir out] [--png out/fig06_biped_landscapes.png]
(A) walking time before freezing in a 10 s window from theta1 = 0.1, theta2 = -0.1, omega1 = -0.6,
    omega2 = 1 (one panel per forcing clock found in --dir); grid points whose walk froze inside the
    window hatched (//), walks that fell over (diverged) cross-hatched, the freezing boundary in white;
(B) contours of the hybrid-shooting BVP speed difference |omega1(0)| - |omega1(0.5)| (theta1(0) = 0,
    theta1(0.5) = -0.1, theta2(0) = -0.1, omega2(0) = 1), zero contour bold; points whose solution has a
    heel strike inside the window (or where the BVP failed) dotted.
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
    png = a.png or os.path.join(a.dir, "fig06_biped_landscapes.png")
    clocks = [c for c in ("per_step", "global") if os.path.exists(os.path.join(a.dir, f"fig06A_walking_time_{c}.csv"))]
    n = len(clocks) + 1
    fig, axes = plt.subplots(1, n, figsize=(5.2 * n, 4.4))
    for ax, c in zip(axes, clocks):
        walking_panel(ax, os.path.join(a.dir, f"fig06A_walking_time_{c}.csv"),
                      f"(A) biped walking time in 10 s, {c} clock\n(//: froze in the window, xx: fell over)", fig)
    speed_panel(axes[-1], os.path.join(a.dir, "fig06B_speed_diff.csv"), fig, "strikes", lambda v: v not in ("0", ""),
                "heel strike inside (0, 0.5]; or BVP failed")
    axes[-1].set_title("(B) biped BVP speed difference\n" r"$\theta_1(0)=0,\ \theta_1(0.5)=-0.1,\ \theta_2(0)=-0.1,\ \omega_2(0)=1$")
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    print(png)


if __name__ == "__main__":
    main()
