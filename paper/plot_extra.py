#!/usr/bin/env python3
"""Extra figures of the reproduction report, and a generic PNG+PDF wrapper for the plot scripts.
Reads only files in the output directory (CSV / JSON certificates). Use /usr/bin/python3.

  plot_extra.py wrap [--dpi 110] -- SCRIPT ARGS...   run a plot script; every PNG it saves is
                                                      saved at --dpi and also as PDF
  plot_extra.py batch [--dpi 110] FILE               run many plot scripts in one process (FILE:
                                                      name<TAB>script<TAB>args..., one per line)
  plot_extra.py lyapunov  --dir OUT                   Lyapunov exponent over phi (Fig. 9 CSV)
  plot_extra.py entropy   --dir OUT                   proven entropy lower bound over phi
  plot_extra.py certified --dir OUT                   certified step / freeze regions in w
  plot_extra.py sensitivity --dir OUT                 sensitivity to m and the readings

Figures go to OUT/figures/<name>.png and .pdf.
"""
import argparse
import glob
import json
import math
import os
import runpy
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DPI = 110


def save(fig, out_dir, name):
    os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
    base = os.path.join(out_dir, "figures", name)
    fig.savefig(base + ".png", dpi=DPI)
    fig.savefig(base + ".pdf")
    plt.close(fig)
    print("wrote", base + ".png", "and .pdf")


def read_csv(path):
    """'# key = value' header -> dict; then one column line and rows -> list of dicts."""
    import csv
    params, lines = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                body = line[1:].strip()
                if " = " in body:
                    k, v = body.split(" = ", 1)
                    params[k.strip()] = v.strip()
            elif line.strip():
                lines.append(line)
    return params, list(csv.DictReader(lines))


def hexf(s):
    s = str(s)
    return float.fromhex(s) if "0x" in s else float(s)


# ---------------------------------------------------------------- wrap
def cmd_wrap(argv):
    dpi = DPI
    if argv and argv[0] == "--dpi":
        dpi = int(argv[1])
        argv = argv[2:]
    if argv and argv[0] == "--":
        argv = argv[1:]
    if not argv:
        sys.exit("plot_extra.py wrap: missing SCRIPT")
    from matplotlib.figure import Figure
    orig = Figure.savefig

    def savefig(self, fname, *a, **kw):
        kw["dpi"] = dpi
        orig(self, fname, *a, **kw)
        if isinstance(fname, str) and fname.endswith(".png"):
            kw.pop("dpi", None)
            orig(self, fname[:-4] + ".pdf", *a, **kw)

    Figure.savefig = savefig
    script = argv[0]
    sys.argv = argv
    sys.path.insert(0, os.path.dirname(os.path.abspath(script)))
    runpy.run_path(script, run_name="__main__")


def cmd_batch(argv):
    """batch [--dpi N] FILE: each line 'name<TAB>script<TAB>arg<TAB>arg...' is one plot script run in this
    process (matplotlib imported once); PNGs also saved as PDF. Stops at the first failing script."""
    import time
    import traceback
    dpi = DPI
    if argv and argv[0] == "--dpi":
        dpi = int(argv[1])
        argv = argv[2:]
    from matplotlib.figure import Figure
    orig = Figure.savefig

    def savefig(self, fname, *a, **kw):
        kw["dpi"] = dpi
        orig(self, fname, *a, **kw)
        if isinstance(fname, str) and fname.endswith(".png"):
            kw.pop("dpi", None)
            orig(self, fname[:-4] + ".pdf", *a, **kw)

    Figure.savefig = savefig
    saved_argv, saved_path = list(sys.argv), list(sys.path)
    for line in open(argv[0]):
        parts = line.rstrip("\n").split("\t")
        if len(parts) < 2:
            continue
        name, script, args = parts[0], parts[1], parts[2:]
        t0 = time.time()
        sys.argv = [script] + args
        sys.path = [os.path.dirname(os.path.abspath(script))] + saved_path
        try:
            import contextlib
            with contextlib.redirect_stdout(sys.stderr):
                runpy.run_path(script, run_name="__main__")
            rc = 0
        except SystemExit as e:
            rc = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        except Exception:
            traceback.print_exc()
            rc = 1
        plt.close("all")
        print("[make_all] plot     %-34s %s (%.1f s)" % (name, "ok" if rc == 0 else "FAILED (exit %s)" % rc, time.time() - t0), flush=True)
        if rc != 0:
            sys.exit("plot_extra.py batch: plot '%s' (%s %s) failed" % (name, script, " ".join(args)))
    sys.argv, sys.path = saved_argv, saved_path


# ---------------------------------------------------------------- Fig. 9 data
def fig09_per_phi(out_dir):
    P, rows = read_csv(os.path.join(out_dir, "fig09_bifurcation.csv"))
    per = {}
    for r in rows:
        q = float(r["phi"])
        lyap = float(r["lyapunov"]) if r["lyapunov"] not in ("", "nan") else float("nan")
        per[q] = (r["regime"], int(r["period"]), lyap)
    return P, per


def cascade_cert(out_dir):
    p = os.path.join(out_dir, "certificates", "cascade.json")
    if os.path.exists(p):
        with open(p) as f:
            return json.load(f)
    return None


def runs(xs, flags):
    out, start, prev = [], None, None
    for x, f in zip(xs, flags):
        if f and start is None:
            start = x
        if not f and start is not None:
            out.append((start, prev))
            start = None
        prev = x
    if start is not None:
        out.append((start, prev))
    return out


def shade_regimes(ax, qs, per, step):
    for name, col, lab in (("freezing", "red", "freezing (orbit from w0 freezes)"), ("chaotic", "orange", "chaotic (numerical)")):
        first = True
        for a, b in runs(qs, [per[q][0] == name for q in qs]):
            ax.axvspan(a - step / 2, b + step / 2, color=col, alpha=0.25, lw=0, label=lab if first else None)
            first = False


def cmd_lyapunov(out_dir):
    P, per = fig09_per_phi(out_dir)
    qs = sorted(per)
    step = (qs[-1] - qs[0]) / max(1, len(qs) - 1)
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [2, 1]})
    for k, ax in enumerate(axs):
        shade_regimes(ax, qs, per, step)
        lq = [q for q in qs if per[q][2] == per[q][2]]
        ax.plot(lq, [per[q][2] for q in lq], "b.", ms=2, label="Lyapunov exponent (mean log|f'|, %s steps)" % P.get("lyap_steps", "?"))
        ax.axhline(0, color="k", lw=0.7)
        ax.set_xlabel(r"$\phi$ (rad)")
        ax.set_ylabel(r"Lyapunov exponent $\lambda$ (1/step)")
    cert = cascade_cert(out_dir)
    lo, hi = -1.7, -0.6
    axs[1].set_xlim(lo, hi)
    if cert:
        for i, lv in enumerate(cert.get("levels", [])):
            if lv.get("proven"):
                ph = 0.5 * (hexf(lv["phi"][0]) + hexf(lv["phi"][1]))
                axs[1].axvline(ph, color="g", lw=0.8, ls="--", label="proven period doublings $\\phi_k$" if i == 0 else None)
        from _cascade_est import phi_inf_estimate
        lp = os.path.join(out_dir, "certificates", "cascade_levels.json")
        e = phi_inf_estimate(json.load(open(lp)) if os.path.exists(lp) else cert)
        if e:
            axs[1].axvline(e[0], color="m", lw=1, label=r"$\phi_\infty$ estimate (%.6f, not proven)" % e[0])
    axs[1].axvline(-1.37, color="k", lw=1, ls=":", label=r"paper: $\phi = -1.37$")
    axs[1].legend(fontsize=7, loc="lower left")
    axs[0].legend(fontsize=7, loc="lower left")
    axs[0].set_title("Lyapunov exponent of the step map over phi", fontsize=10)
    axs[1].set_title("zoom on the period-doubling cascade", fontsize=10)
    fig.suptitle("w0 = %s rad/s, tau_l = %s N m, tau_r = %s N, theta_reset = %s rad, m = %s kg, %s iterations"
                 % (P.get("w0"), P.get("tau_l"), P.get("tau_r"), P.get("theta_reset"), P.get("m"), P.get("iterations")), fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "lyapunov_phi")


def entropy_points(out_dir):
    """(phi, lower bound, source) of every proven entropy bound found in OUT/certificates."""
    pts = []
    for p in sorted(glob.glob(os.path.join(out_dir, "certificates", "horseshoe_phi", "*.json"))):
        with open(p) as f:
            j = json.load(f)
        phi = j.get("inputs", {}).get("params", {}).get("phi")
        if j.get("verdict") == "proven" and phi is not None:
            pts.append((float(phi), hexf(j["claims"]["log_entropy_lower"]), "prove-horseshoe"))
    cert = cascade_cert(out_dir)
    if cert:
        for c in cert.get("chaos", []):
            if c.get("proven"):
                pts.append((float(c["phi"]), hexf(c["entropy_lower_bound"]), "prove-cascade"))
    return pts


def cmd_entropy(out_dir):
    """Upper panel: the Fig. 9 orbit diagram (numerical); lower panel, same phi axis: the proven
    entropy lower bounds, with the proven period-doubling points phi_k marked on both."""
    P, per = fig09_per_phi(out_dir)
    _, rows = read_csv(os.path.join(out_dir, "fig09_bifurcation.csv"))
    qs = sorted(per)
    step = (qs[-1] - qs[0]) / max(1, len(qs) - 1)
    scanned = []
    for p in sorted(glob.glob(os.path.join(out_dir, "certificates", "horseshoe_phi", "*.json"))):
        with open(p) as f:
            j = json.load(f)
        scanned.append((float(j.get("inputs", {}).get("params", {}).get("phi", "nan")), j.get("verdict")))
    pts = entropy_points(out_dir)
    lo = min([-2.3] + [p[0] for p in pts])
    hi = -0.6
    fig, (axb, ax) = plt.subplots(2, 1, figsize=(11.5, 7.0), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    for a in (axb, ax):
        shade_regimes(a, qs, per, step)
    walk = [r for r in rows if r["regime"] != "freezing" and lo - 0.05 <= float(r["phi"]) <= hi + 0.05]
    axb.plot([float(r["phi"]) for r in walk], [float(r["w"]) for r in walk], ",", color="k", alpha=0.8)
    axb.plot([], [], "k.", ms=3, label="attractor from w0 (last %s of %s iterates; numerical)" % (P.get("keep", "?"), P.get("iterations", "?")))
    cert = cascade_cert(out_dir)
    if cert:
        first = True
        for lv in cert.get("levels", []):
            if lv.get("proven"):
                ph = 0.5 * (hexf(lv["phi"][0]) + hexf(lv["phi"][1]))
                for a in (axb, ax):
                    a.axvline(ph, color="g", lw=0.7, ls="--", label="proven period doublings $\\phi_k$ (prove-cascade)" if first and a is axb else None)
                first = False
    low = [float(r["w"]) for r in walk if float(r["w"]) > -0.7]
    if low:  # zoom on the low-speed attractor of the cascade; the high-speed branch is noted, not drawn
        axb.set_ylim(min(low) - 0.01, max(low) + 0.01)
        high = [float(r["phi"]) for r in walk if float(r["w"]) <= -0.7]
        if high:
            axb.text(0.01, 0.03, "below the frame: high-speed period-1 branch (w < -0.7 rad/s) for phi in [%.2f, %.2f]" % (min(high), max(high)),
                     transform=axb.transAxes, fontsize=7)
    axb.set_ylabel(r"$\omega_n$ after heel strike (rad s$^{-1}$)")
    axb.set_title("Proven topological entropy over the Fig. 9 orbit diagram (w0 = %s rad/s, tau_l = %s N m, tau_r = %s N, theta_reset = %s rad, m = %s kg)"
                  % (P.get("w0"), P.get("tau_l"), P.get("tau_r"), P.get("theta_reset"), P.get("m")), fontsize=9)
    axb.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    lq = [q for q in qs if per[q][2] == per[q][2] and per[q][2] > 0]
    ax.plot(lq, [per[q][2] for q in lq], ".", color="0.5", ms=2, label="positive Lyapunov exponent (numerical, not proven)")
    for src, mk, col in (("prove-horseshoe", "o", "b"), ("prove-cascade", "s", "g")):
        xs = [p[0] for p in pts if p[2] == src]
        ys = [p[1] for p in pts if p[2] == src]
        ax.plot(xs, ys, mk, color=col, ms=5, label="proven $h_{top} \\geq$ bound (%s)" % src)
    nx = [s[0] for s in scanned if s[1] != "proven"]
    ax.plot(nx, [0] * len(nx), "x", color="k", ms=4, label="no bound proven at this phi")
    for a in (axb, ax):
        a.axvline(-1.37, color="k", lw=1, ls=":", label=r"paper: chaos from $\phi = -1.37$" if a is ax else None)
    ax.set_xlim(lo, hi)
    ax.set_xlabel(r"$\phi$ (rad)")
    ax.set_ylabel("topological entropy\nlower bound (nats/step)")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    save(fig, out_dir, "entropy_phi")


def certified_boxes(out_dir):
    """[(phi, w_lo, w_hi, verdict)] from OUT/certificates/steps/*.json (prove-step)."""
    out = []
    for p in sorted(glob.glob(os.path.join(out_dir, "certificates", "steps", "*.json"))):
        with open(p) as f:
            j = json.load(f)
        inp = j.get("inputs", {})
        pr = inp.get("params", {})
        row = "phi = %s" % pr.get("phi")
        if "m_hi" in pr:
            row += ", m in [%s, %s] kg" % (pr.get("m"), pr["m_hi"])
        out.append((row, float(inp["w"]), float(inp.get("w_hi", inp["w"])), j.get("verdict", "?")))
    return out


def cmd_certified(out_dir):
    boxes = certified_boxes(out_dir)
    if not boxes:
        print("certified: no prove-step certificates in", out_dir)
        return
    phis = sorted({b[0] for b in boxes}, key=lambda s: (", m in" in s, eval_phi(s.split(",")[0].split("= ")[1])))
    col = {"verified": "tab:green", "freezes": "tab:red"}
    fig, ax = plt.subplots(figsize=(10, 2.2 + 0.6 * len(phis)))
    for i, ph in enumerate(phis):
        for b in boxes:
            if b[0] == ph:
                ax.barh(i, b[2] - b[1], left=b[1], height=0.7, color=col.get(b[3], "0.75"), edgecolor="k", lw=0.3)
    for v, lab in (("verified", "proven step (unique first heel strike, f continuous)"), ("freezes", "proven freeze (omega reaches 0 first)"), ("x", "not proven (contains the boundary)")):
        ax.barh([0], [0], color=col.get(v, "0.75"), label=lab)
    ax.set_yticks(range(len(phis)))
    ax.set_yticklabels(phis)
    ax.set_xlabel(r"initial angular velocity $w$ of a step (rad s$^{-1}$)")
    ax.set_title("Certified regions of the step map (prove-step, outward-rounded intervals)\ntau_l = 5 N m, tau_r = 35 N, theta_reset = -0.1 rad, m = 70 kg unless a mass box is given", fontsize=9)
    ax.set_xlim(min(b[1] for b in boxes), max(b[2] for b in boxes))
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.45 if len(phis) < 3 else -0.2), ncol=3)
    fig.tight_layout()
    save(fig, out_dir, "certified_regions")


def eval_phi(s):
    s = str(s).replace("pi", "*%r" % math.pi).replace("-*", "-").lstrip("*")
    try:
        return float(eval(s, {"__builtins__": {}}))
    except Exception:
        return float("nan")


def cmd_sensitivity(out_dir):
    sys.path.insert(0, HERE)
    import make_report as mr  # the report's own extraction code
    sens = mr.sensitivity(out_dir)
    ms = [v for v in sens if v["reading"] == "default"]
    ms.sort(key=lambda v: v["m"])
    alt = [v for v in sens if v["reading"] == "eq38"]
    l07 = [v for v in sens if v["reading"] == "l07"]
    fig, axs = plt.subplots(2, 2, figsize=(10, 7))
    panels = [
        (axs[0][0], "phi_chaos", r"first chaotic $\phi$ from the right (rad)", -1.37, "paper: -1.37"),
        (axs[0][1], "p3_mid", r"period-3 window on $\phi$ (rad)", -math.pi / 2, r"paper: period 3 at $\phi = -\pi/2$"),
        (axs[1][0], "freeze_speed", r"freezing boundary $|w|$ (rad s$^{-1}$)", None, None),
        (axs[1][1], "fold_tau_l", r"Fig. 10 threshold $\tau_l$ (N m)", 3.0, r"paper: $\tau_l \approx 3$"),
    ]
    for ax, key, lab, paper, plab in panels:
        xs = [v["m"] for v in ms if v.get(key) is not None]
        ys = [v[key] for v in ms if v.get(key) is not None]
        ax.plot(xs, ys, "o-", color="b", label="docs/MODEL.md readings (cos 0.2 reset)")
        if key == "p3_mid":
            for v in ms:
                if v.get("p3_from") is not None:
                    ax.plot([v["m"], v["m"]], [v["p3_from"], v["p3_to"]], "b-", lw=4, alpha=0.4)
        for v in alt:
            if v.get(key) is not None:
                ax.plot([v["m"]], [v[key]], "s", color="r", label="reset factor cos(theta_n) = cos 0.1 (Eq. 38)")
        for v in l07:
            if v.get(key) is not None:
                ax.plot([v["m"]], [v[key]], "^", color="g", label="l = 0.7 m")
        if paper is not None:
            ax.axhline(paper, color="k", ls=":", label=plab)
        ax.set_xlabel("body mass m (kg) [unstated in the paper]")
        ax.set_ylabel(lab)
        ax.legend(fontsize=7)
    fig.suptitle("Sensitivity of the map results (tau_l = 5 N m, tau_r = 35 N, theta_reset = -0.1 rad; Fig. 10: tau_r = 35 N, phi = -1.57 rad)", fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "sensitivity_map")
    f7 = mr.fig07_sensitivity(out_dir)
    fig, ax = plt.subplots(figsize=(10, 4.2))
    ynf = 25.5
    for (clock, reset), col in ((("global", "strike_angle"), "g"), (("global", "hip_angle"), "b"), (("per_step", "hip_angle"), "k"), (("per_step", "strike_angle"), "0.5")):
        pts = sorted((m, r["t_final"]) for m, rr in f7.items() for r in rr if r["clock"] == clock and r["reset_factor"] == reset and r["end"] == "freeze")
        nofr = sorted(m for m, rr in f7.items() for r in rr if r["clock"] == clock and r["reset_factor"] == reset and r["end"] != "freeze")
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=col, label="clock %s, reset %s" % (clock, reset))
        if nofr:
            ax.plot(nofr, [ynf] * len(nofr), "^", color=col, mfc="none", label="clock %s, reset %s: no freeze in the 25 s window" % (clock, reset))
            ynf -= 0.6
    ax.axhspan(18, 20, color="red", alpha=0.15, label="paper: freezing after 18 s (Fig. 7)")
    ax.set_xlabel("body mass m (kg) [unstated in the paper]")
    ax.set_ylabel("freeze time of Fig. 7 (s)")
    ax.set_title("Fig. 7 freeze time vs m and readings (phi = -pi/2, omega0 = -1 rad/s, tau_l = 2 N m, tau_r = 11 N)\n"
                 "reset hip_angle = cos(theta_h) = cos 0.2; strike_angle = cos(theta_n) = cos 0.1 (Eq. 38)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    save(fig, out_dir, "sensitivity_fig07")


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "wrap":
        cmd_wrap(sys.argv[2:])
        return
    if len(sys.argv) > 1 and sys.argv[1] == "batch":
        cmd_batch(sys.argv[2:])
        return
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["lyapunov", "entropy", "certified", "sensitivity"])
    ap.add_argument("--dir", default="out")
    a = ap.parse_args()
    {"lyapunov": cmd_lyapunov, "entropy": cmd_entropy, "certified": cmd_certified, "sensitivity": cmd_sensitivity}[a.what](a.dir)


if __name__ == "__main__":
    main()
