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
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _landscape_plot import landscape_main  # noqa: E402


def main():
    landscape_main(__doc__, "fig06", "fig06_biped_landscapes", "biped", "strikes", lambda v: v not in ("0", ""),
                   "heel strike inside (0, 0.5]; or BVP failed",
                   "(B) biped BVP speed difference\n" r"$\theta_1(0)=0,\ \theta_1(0.5)=-0.1,\ \theta_2(0)=-0.1,\ \omega_2(0)=1$")


if __name__ == "__main__":
    main()
