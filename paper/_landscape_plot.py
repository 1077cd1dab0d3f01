"""Shared drawing code of the (tau_l, tau_r) landscape figures (Figs. 6 and 8): the walking-time
panel and the BVP speed-difference contour panel. Used by plot_fig06.py and plot_fig08.py."""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """'#' comment lines -> dict, then a header line and rows -> dict of columns (strings)."""
    meta, names, rows = {}, None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                if "=" in line:
                    k, v = line[1:].split("=", 1)
                    meta[k.strip()] = v.strip()
                continue
            if not line.strip():
                continue
            parts = line.rstrip("\n").split(",")
            if names is None:
                names = parts
            else:
                rows.append(parts)
    cols = {n: [r[i] for r in rows] for i, n in enumerate(names)}
    return meta, cols


def grid(cols, name, fill=np.nan):
    tl = np.array(cols["tau_l"], float)
    tr = np.array(cols["tau_r"], float)
    ul, ur = np.unique(tl), np.unique(tr)
    z = np.full((len(ur), len(ul)), fill)
    il = np.searchsorted(ul, tl)
    ir = np.searchsorted(ur, tr)
    vals = np.array([float(v) if v not in ("", None) else np.nan for v in cols[name]])
    z[ir, il] = vals
    return ul, ur, z, il, ir


def walking_panel(ax, path, title, fig):
    meta, cols = read_csv(path)
    ul, ur, wt, il, ir = grid(cols, "walking_time")
    frz = np.zeros_like(wt)
    frz[ir, il] = [1.0 if e == "freeze" else 0.0 for e in cols["end"]]
    other = np.zeros_like(wt)
    other[ir, il] = [1.0 if e not in ("freeze", "time_limit") else 0.0 for e in cols["end"]]
    m = ax.pcolormesh(ul, ur, wt, shading="auto", cmap="viridis", vmin=0, vmax=float(meta.get("window", "10 s").split()[0]))
    fig.colorbar(m, ax=ax, label="walking time before freezing (s)")
    if frz.any() and not frz.all():
        ax.contour(ul, ur, frz, levels=[0.5], colors="white", linewidths=1.2)
    ax.contourf(ul, ur, frz, levels=[0.5, 1.5], colors="none", hatches=["//"])
    if other.any():
        ax.contourf(ul, ur, other, levels=[0.5, 1.5], colors="none", hatches=["xx"])
    ax.set_xlabel(r"$\tau_l$ (N m)")
    ax.set_ylabel(r"$\tau_r$ (N)")
    ax.set_title(title)
    return meta


def speed_panel(ax, path, fig, flag_col, flag_pred, flag_label):
    meta, cols = read_csv(path)
    ul, ur, sd, il, ir = grid(cols, "speed_diff")
    lim = np.nanmax(np.abs(sd))
    cf = ax.contourf(ul, ur, sd, levels=21, cmap="RdBu_r", vmin=-lim, vmax=lim)
    fig.colorbar(cf, ax=ax, label=r"$|\omega(0)| - |\omega(0.5)|$ (rad/s)")
    cs = ax.contour(ul, ur, sd, levels=10, colors="k", linewidths=0.5)
    ax.clabel(cs, fontsize=7, fmt="%.2f")
    if np.nanmin(sd) < 0 < np.nanmax(sd):
        cz = ax.contour(ul, ur, sd, levels=[0.0], colors="k", linewidths=2.0)
        ax.clabel(cz, fmt={0.0: "0 (no gain)"}, fontsize=8)
    bad = np.array([s != "converged" for s in cols["status"]])
    if flag_col in cols:
        bad |= np.array([flag_pred(v) for v in cols[flag_col]])
    if bad.any():
        tl = np.array(cols["tau_l"], float)[bad]
        tr = np.array(cols["tau_r"], float)[bad]
        ax.plot(tl, tr, ".", color="gold", markersize=2.5, label=flag_label)
        ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    ax.set_xlabel(r"$\tau_l$ (N m)")
    ax.set_ylabel(r"$\tau_r$ (N)")
    return meta


def landscape_main(doc, fig, stem, model, flag_col, flag_pred, flag_label, b_title):
    """The whole figure script: --dir/--png flags, one walking-time panel per clock whose CSV
    <dir>/<fig>A_walking_time_<clock>.csv exists, then the speed-difference panel of <dir>/<fig>B_speed_diff.csv."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", default="out")
    ap.add_argument("--png", default=None)
    a = ap.parse_args()
    png = a.png or os.path.join(a.dir, f"{stem}.png")
    clocks = [c for c in ("per_step", "global") if os.path.exists(os.path.join(a.dir, f"{fig}A_walking_time_{c}.csv"))]
    n = len(clocks) + 1
    f, axes = plt.subplots(1, n, figsize=(5.2 * n, 4.4))
    for ax, c in zip(axes, clocks):
        walking_panel(ax, os.path.join(a.dir, f"{fig}A_walking_time_{c}.csv"),
                      f"(A) {model} walking time in 10 s, {c} clock\n(//: froze in the window, xx: fell over)", f)
    speed_panel(axes[-1], os.path.join(a.dir, f"{fig}B_speed_diff.csv"), f, flag_col, flag_pred, flag_label)
    axes[-1].set_title(b_title)
    f.tight_layout()
    f.savefig(png, dpi=130)
    print(png)
