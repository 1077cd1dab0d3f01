#!/usr/bin/env python3
"""Fig. 8: IP landscapes over (tau_l, tau_r). Reads the CSVs written by build/bin/fig08_ip_landscapes.

usage: plot_fig08.py [--dir out] [--png out/fig08_ip_landscapes.png]
(A) walking time before freezing in a 10 s window (one panel per forcing clock found in --dir),
    grid points whose walk froze inside the window hatched, the freezing boundary drawn in white;
(B) contours of the BVP speed difference |omega(0)| - |omega(0.5)| (theta(0) = 0, theta(0.5) = -0.1),
    zero contour bold (speed loss to its right: higher tau_l, lower tau_r), points where the BVP solution
    moves backwards at some time (omega >= 0, "not monotone") dotted.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _landscape_plot import landscape_main  # noqa: E402


def main():
    landscape_main(__doc__, "fig08", "fig08_ip_landscapes", "IP", "monotone", lambda v: v == "0",
                   "solution not monotone (omega >= 0 somewhere)",
                   "(B) IP BVP speed difference\n" r"$\theta(0)=0,\ \theta(0.5)=-0.1,\ \phi=-\pi/2$")


if __name__ == "__main__":
    main()
