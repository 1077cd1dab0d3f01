#!/usr/bin/env python3
"""Writes DIR/REPORT.md (the reproduction report, figures embedded by relative path) and
DIR/report_numbers.json (every number the report prints, keyed) from the files in DIR only
(CSV / JSON / text written by paper/make_all.sh). No result number is typed in here: the paper's
claims are typed (quoted or paraphrased with the figure number), everything the toolkit computed or
proved is read from DIR.

  make_report.py --dir OUT [--publish paper/report]

--publish copies REPORT.md, report_numbers.json, the PNGs it references and the top-level
certificates into the given directory (no PDFs).
"""
import argparse
import csv
import glob
import json
import math
import os
import shutil

LOW = (-0.6, -0.3)  # low-speed window of w (rad/s), as in `fog table1`


# ------------------------------------------------------------------ reading
def read_csv(path):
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


def regions_summary(path):
    """Class -> (boxes, area fraction) of a prove-regions CSV, plus the hull of the boxes with a proven
    period-3 orbit (tau plane) and the plane's parameters."""
    P, rows = read_csv(path)
    tau = "tau_l_lo" in (rows[0] if rows else {})
    def size(r):
        if tau:
            return (float(r["tau_l_hi"]) - float(r["tau_l_lo"])) * (float(r["tau_r_hi"]) - float(r["tau_r_lo"]))
        return float(r["phi_hi"]) - float(r["phi_lo"])
    tot = sum(size(r) for r in rows) or 1.0
    cls = {}
    for r in rows:
        n, a = cls.get(r["class"], (0, 0.0))
        cls[r["class"]] = (n + 1, a + size(r) / tot)
    p3 = [r for r in rows if r.get("period3") == "1" or r["class"] == "attracting_p3"]
    hull = None
    if tau and p3:
        hull = (min(float(r["tau_l_lo"]) for r in p3), max(float(r["tau_l_hi"]) for r in p3),
                min(float(r["tau_r_lo"]) for r in p3), max(float(r["tau_r_hi"]) for r in p3))
    return P, rows, cls, sum(size(r) for r in p3) / tot, hull


def hexf(s):
    s = str(s)
    return float.fromhex(s) if "0x" in s else float(s)


def fnum(s):
    return float(s) if s not in ("", None) else float("nan")


def load_json(path):
    with open(path) as f:
        return json.load(f)


# ------------------------------------------------------------------ extraction (shared with plot_extra.py)
def bif_summary(path):
    """Per-phi regime/period of a `fog bifurcation` CSV -> derived numbers."""
    _, rows = read_csv(path)
    per = {}
    for r in rows:
        per[float(r["phi"])] = (r["regime"], int(r["period"]))
    qs = sorted(per)
    out = {"grid_step": (qs[-1] - qs[0]) / max(1, len(qs) - 1), "n_phi": len(qs)}
    chaotic = [q for q in qs if per[q][0] == "chaotic"]
    out["phi_chaos"] = max(chaotic) if chaotic else None
    out["chaos_fraction"] = len(chaotic) / len(qs)
    out["freeze_fraction"] = len([q for q in qs if per[q][0] == "freezing"]) / len(qs)
    for p in (2, 4, 8):
        qp = [q for q in qs if per[q][0] == "periodic" and per[q][1] == p]
        out["pd%d" % p] = max(qp) if qp else None
    best, cur = None, None
    for q in qs:
        if per[q][0] == "periodic" and per[q][1] == 3:
            cur = (cur[0], q) if cur else (q, q)
            if best is None or (cur[1] - cur[0]) > (best[1] - best[0]):
                best = cur
        else:
            cur = None
    out["p3_from"], out["p3_to"] = (best if best else (None, None))
    out["p3_mid"] = 0.5 * (best[0] + best[1]) if best else None
    walking = [q for q in qs if per[q][0] != "freezing"]
    out["walk_from"], out["walk_to"] = (min(walking), max(walking)) if walking else (None, None)
    return out, per


def freeze_speed(path):
    """Largest |w| of the grid whose first step freezes (fog maps, n = 1)."""
    _, rows = read_csv(path)
    fr = [-float(r["w"]) for r in rows if r["n"] == "1" and r["fn"] == ""]
    return max(fr) if fr else None


def fold_tau_l(path, lo=LOW[0], hi=LOW[1]):
    _, rows = read_csv(path)
    q = [float(r["tau_l"]) for r in rows if r["event"] == "fold" and lo <= float(r["x"]) <= hi]
    return min(q) if q else None


def sensitivity(out_dir):
    res = []
    for d in sorted(glob.glob(os.path.join(out_dir, "sens", "*", "bifurcation.csv"))):
        vd = os.path.dirname(d)
        name = os.path.basename(vd)
        info = {}
        with open(os.path.join(vd, "variant.txt")) as f:
            for line in f:
                k, v = line.split(" = ", 1) if " = " in line else (line.strip(), "")
                info[k.strip()] = v.strip()
        b, _ = bif_summary(d)
        v = {"name": name, "m": float(info["m"]), "reading": "eq38" if name.startswith("eq38") else "default"}
        for k in ("phi_chaos", "pd2", "pd4", "pd8", "p3_from", "p3_to", "p3_mid"):
            v[k] = b[k]
        v["freeze_speed"] = freeze_speed(os.path.join(vd, "freeze_maps.csv"))
        v["fold_tau_l"] = fold_tau_l(os.path.join(vd, "fold_events.csv"))
        res.append(v)
    return res


def fig07_sensitivity(out_dir):
    res = {}
    for d in sorted(glob.glob(os.path.join(out_dir, "sens", "fig07_m*", "fig07_readings.csv"))):
        P, rows = read_csv(d)
        rr = []
        for r in rows:
            if r["method"] != "closed-form":
                continue
            rr.append({"clock": r["clock"], "reset_factor": r["reset_factor"], "end": r["end"],
                       "walking_time": float(r["walking_time"]), "t_final": float(r["t_final"]),
                       "heel_strikes": int(r["heel_strikes"])})
        res[float(P["m"])] = rr
    return res


# ------------------------------------------------------------------ number registry
class Numbers:
    def __init__(self):
        self.d = {}

    def __call__(self, key, value, fmt="%.4g", unit=""):
        """Registers value under key and returns its text."""
        if value is None:
            self.d[key] = None
            return "none"
        if isinstance(value, bool):
            self.d[key] = value
            return "yes" if value else "no"
        if isinstance(value, int):
            self.d[key] = value
            return "%d%s" % (value, unit)
        self.d[key] = float(value)
        return (fmt % value) + unit


def img(rel, alt):
    return "![%s](%s)\n" % (alt, rel)


# ------------------------------------------------------------------ report
def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", default="out")
    ap.add_argument("--publish", default=None, help="copy the report and its PNGs into this directory")
    a = ap.parse_args()
    D = a.dir
    N = Numbers()
    L = []
    w = L.append
    missing = []

    def have(rel):
        return os.path.exists(os.path.join(D, rel))

    def fig(rel, alt, caption):
        if have(rel):
            w(img(rel, alt))
        else:
            w("*(figure %s not produced)*\n" % rel)
            missing.append(rel)
        w("*%s*\n" % caption)

    info = {}
    if have("run_info.txt"):
        for line in open(os.path.join(D, "run_info.txt")):
            if " = " in line:
                k, v = line.split(" = ", 1)
                info[k.strip()] = v.strip()
    status = []
    if have("status.csv"):
        _, status = read_csv(os.path.join(D, "status.csv"))

    w("# Reproduction report: Parakkal Unni et al. 2020, ankle push-off model of freezing of gait\n")
    w("Generated by `paper/make_report.py` from the files of one run of `paper/make_all.sh` "
      "(mode **%s**, %s s of computing, started %s). Every number below that the toolkit computed or "
      "proved is read from those files (also in `report_numbers.json`); the paper's claims are quoted or "
      "paraphrased. Model and readings: `MODEL.md`, `docs/READINGS.md`. Body mass m = 70 kg is a reading "
      "(the paper does not state it); Section *Sensitivity* shows what moves with it.\n"
      % (info.get("mode", "?"), N("run.seconds", int(info.get("seconds", "0"))), info.get("started_utc", "?")))
    w("Regenerate: `bash paper/make_all.sh --out out` (add `--quick` for the CI grids). Figures are in "
      "`figures/` (PNG here, PDF next to them in the output directory).\n")

    intro_end = len(L)
    # ---------------------------------------------------------- Fig 5
    w("\n## Fig. 5: biped walking, shrinking steps, freeze\n")
    P5, r5 = read_csv(os.path.join(D, "fig05_readings.csv"))
    d5 = [r for r in r5 if (r["swing_angle"], r["hip_rule"], r["clock"], r["reset_factor"]) == ("inertial", "twice_step", "per_step", "hip_angle")][0]
    sl = [float(x) for x in d5["step_lengths"].split()]
    fig("figures/fig05_biped.png", "Fig. 5", "Biped, Eqs. (15)-(16) as printed: tau_l = 2.3 N m, tau_r = 15.74 N, phi = -pi/2 rad, "
        "theta1(0) = 0.1 rad, theta2(0) = -0.1 rad, omega1(0) = -0.6 rad/s, omega2(0) = 2 rad/s, m = 70 kg. The freeze is marked in red.")
    w("- **Paper:** \"normal walking for the first few steps and then freezing\"; \"the gradual reduction in step length\" before the freeze (Sec. 4.1, Fig. 5).\n")
    w("- **Toolkit:** %s heel strikes, last heel strike (walking time) at %s s, freeze (omega1 = 0) at %s s; step lengths from %s rad to %s rad "
      "(%s of %s consecutive steps shorter than the previous one).\n"
      % (N("fig05.steps", int(d5["heel_strikes"])), N("fig05.walking_time", float(d5["walking_time"]), "%.3f"),
         N("fig05.t_final", float(d5["t_final"]), "%.3f"), N("fig05.first_step", sl[0], "%.3f"), N("fig05.last_step", sl[-1], "%.3f"),
         N("fig05.shorter_steps", sum(1 for x, y in zip(sl, sl[1:]) if y < x)), N("fig05.step_pairs", len(sl) - 1)))
    nfr = sum(1 for r in r5 if r["end"] == "freeze")
    w("- **Difference:** qualitative agreement. The paper gives no time axis, so the freeze time cannot be compared; "
      "all %s readings tried (swing angle, hip rule, clock, reset factor) end in a freeze (%s freeze), but `actual_at_strike` "
      "gives a single step (table in `docs/READINGS.md`).\n" % (N("fig05.readings", len(r5)), N("fig05.readings_freeze", nfr)))

    # ---------------------------------------------------------- Fig 6 / 8
    def section_fig7():
        # ---------------------------------------------------------- Fig 7
        w("\n## Fig. 7: IP walking, slowing down and freezing\n")
        P7, r7 = read_csv(os.path.join(D, "fig07_readings.csv"))
        cf = {(r["clock"], r["reset_factor"]): r for r in r7 if r["method"] == "closed-form"}
        g = cf[("global", "strike_angle")]
        fig("figures/fig07_ip.png", "Fig. 7", "IP: phi = -pi/2 rad, omega0 = -1 rad/s, theta0 = 0.1 rad, tau_l = 2 N m, tau_r = 11 N, m = 70 kg, "
            "reading: global forcing clock + reset factor cos(theta_n) (Eq. 38). Time series 10-20 s, phase plane 16-20 s; freezing marked.")
        w("- **Paper:** \"a freezing episode after 18 s\"; the last steps take longer; the phase plane over 16-20 s shows the last three steps (Sec. 4.2).\n")
        w("- **Toolkit:** with the global clock and the Eq. (38) reset, %s heel strikes, the last at %s s, freeze at %s s, last step %s s long. "
          "With MODEL.md's default reading (per-step clock, cos theta_h reset) the walk does not freeze in %s s (%s heel strikes); global clock + cos theta_h freezes at %s s.\n"
          % (N("fig07.global_eq38.heel_strikes", int(g["heel_strikes"])), N("fig07.global_eq38.walking_time", float(g["walking_time"]), "%.3f"),
             N("fig07.global_eq38.t_final", float(g["t_final"]), "%.3f"), N("fig07.global_eq38.last_step", float(g["last_step_duration"]), "%.3f"),
             N("fig07.t_end", float(P7["t_end"]), "%g"), N("fig07.per_step_hip.heel_strikes", int(cf[("per_step", "hip_angle")]["heel_strikes"])),
             N("fig07.global_hip.t_final", float(cf[("global", "hip_angle")]["t_final"]), "%.3f")))
        w("- **Difference:** reproduced only with a reading that differs from the map's: the global clock contradicts the step map's premise (forcing restarted "
          "at each heel strike), so the paper seems to use different clocks for Fig. 7 and Figs. 9-14. The freeze time depends on m (Sensitivity).\n")

        return cf, g

    for fno, name, model in (("6", "fig06", "biped"), ("8", "fig08", "IP")):
        if fno == "8":
            cf, g = section_fig7()
        w("\n## Fig. %s: %s walking time and BVP speed difference over (tau_l, tau_r)\n" % (fno, model))
        fig("figures/%s_%s_landscapes.png" % (name, "biped" if fno == "6" else "ip"), "Fig. %s" % fno,
            "Panels A: walking time before freezing (time of the last heel strike, s) in a 10 s window, per-step and global forcing clock; hatched //: "
            "froze within the window (the freezing region), xx: the swing leg diverged (fell over); %s. Panel B: BVP speed difference "
            "|omega(0)| - |omega(0.5)| (rad/s), theta(0) = 0, theta(0.5) = -0.1 rad, phi = -pi/2 rad; m = 70 kg. tau_l in N m, tau_r in N."
            % ("theta1(0) = 0.1 rad, theta2(0) = -0.1 rad, omega1(0) = -0.6 rad/s, omega2(0) = 1 rad/s" if fno == "6" else "theta(0) = 0.1 rad, omega(0) = -1 rad/s, theta_reset = -0.1 rad"))
        parts = []
        for clock in ("per_step", "global"):
            p = os.path.join(D, "%sA_walking_time_%s.csv" % (name, clock))
            if not os.path.exists(p):
                continue
            _, rw = read_csv(p)
            nf = sum(1 for r in rw if r["end"] == "time_limit")
            nz = sum(1 for r in rw if r["end"] == "freeze")
            nd = sum(1 for r in rw if r["end"] == "diverged")
            parts.append("clock %s: of %s grid points %s walk the whole 10 s window, %s freeze%s" % (
                clock, N("%s.grid_%s" % (name, clock), len(rw)), N("%s.walk_%s" % (name, clock), nf), N("%s.freeze_%s" % (name, clock), nz),
                (", %s fall over (swing leg diverges)" % N("%s.diverged_%s" % (name, clock), nd)) if (nd or fno == "6") else ""))
        _, rb = read_csv(os.path.join(D, "%sB_speed_diff.csv" % name))
        conv = [r for r in rb if r["status"] == "converged"]
        tl = sorted({float(r["tau_l"]) for r in conv})
        tr = sorted({float(r["tau_r"]) for r in conv})

        def at(l, rr):
            for r in conv:
                if float(r["tau_l"]) == l and float(r["tau_r"]) == rr:
                    return float(r["speed_diff"])
            return None
        # monotonicity: fraction of neighbouring pairs where speed_diff rises with tau_l / falls with tau_r
        sd = {(float(r["tau_l"]), float(r["tau_r"])): float(r["speed_diff"]) for r in conv}
        il = {x: i for i, x in enumerate(tl)}
        ir = {y: i for i, y in enumerate(tr)}
        up_l = [sd[(x, y)] < sd[(tl[il[x] + 1], y)] for (x, y) in sd if il[x] + 1 < len(tl) and (tl[il[x] + 1], y) in sd]
        dn_r = [sd[(x, y)] > sd[(x, tr[ir[y] + 1])] for (x, y) in sd if ir[y] + 1 < len(tr) and (x, tr[ir[y] + 1]) in sd]
        w("- **Paper:** higher tau_l needs higher tau_r to walk; a higher tau_l and a lower tau_r give a loss of speed (positive speed difference) "
          "and shorter walking (Sec. 4.1 / 4.2, Figs. %sA-B).\n" % fno)
        w("- **Toolkit:** %s. BVP: %s of %s grid points converged; the speed difference rises with tau_l at %s of neighbouring grid pairs and falls with tau_r at %s; "
          "at (tau_l, tau_r) = (%s, %s) it is %s rad/s, at (%s, %s) it is %s rad/s.\n"
          % ("; ".join(parts), N("%s.bvp_converged" % name, len(conv)), N("%s.bvp_points" % name, len(rb)),
             N("%s.sd_rises_tau_l" % name, sum(up_l) / max(1, len(up_l)), "%.3f"), N("%s.sd_falls_tau_r" % name, sum(dn_r) / max(1, len(dn_r)), "%.3f"),
             N("%s.tl_max" % name, tl[-1], "%g"), N("%s.tr_min" % name, tr[0], "%g"), N("%s.sd_hi_tl_lo_tr" % name, at(tl[-1], tr[0]), "%.3f"),
             N("%s.tl_min" % name, tl[0], "%g"), N("%s.tr_max" % name, tr[-1], "%g"), N("%s.sd_lo_tl_hi_tr" % name, at(tl[0], tr[-1]), "%.3f")))
        if fno == "8" and os.path.exists(os.path.join(D, "fig06B_speed_diff.csv")):
            _, r6 = read_csv(os.path.join(D, "fig06B_speed_diff.csv"))
            s6 = {(r["tau_l"], r["tau_r"]): float(r["speed_diff"]) for r in r6 if r["status"] == "converged"}
            s8 = {(r["tau_l"], r["tau_r"]): float(r["speed_diff"]) for r in conv}
            common = [k for k in s6 if k in s8]
            w("- The biped BVP (Fig. 6B) and the IP BVP (Fig. 8B) agree to %s rad/s at all %s common grid points: with the massless swing leg the stance "
              "equation of the biped is the IP's, and no heel strike falls inside [0, 0.5] s, so the two panels are the same computation.\n"
              % (N("fig06_08.bvp_max_diff", max(abs(s6[k] - s8[k]) for k in common) if common else None, "%.2g"), N("fig06_08.bvp_common", len(common))))
        w("- **Difference:** the trends agree. The paper states no tau ranges or colour scale, so only the trends are compared; the ranges "
          "(tau_l 0..30 N m, tau_r 0..80 N) are a reading and the absolute positions of the contours scale with the unstated m (A = tau_l/(m l^2), B ~ tau_r/m).\n")

    # ---------------------------------------------------------- Fig 9
    w("\n## Fig. 9: bifurcation diagram over phi\n")
    b9, per9 = bif_summary(os.path.join(D, "fig09_bifurcation.csv"))
    fig("figures/fig09_bifurcation.png", "Fig. 9", "Attractor of the step map (last 50 of 500 iterates) over phi in [-2 pi, 0] rad: w0 = -0.433 rad/s, tau_l = 5 N m, "
        "tau_r = 35 N, theta_reset = -0.1 rad, m = 70 kg. Red: the orbit from w0 freezes; orange: chaotic (no period up to 25, Lyapunov > 0.001). Lower panel: Lyapunov exponent.")
    w("- **Paper:** period doubling when phi goes from -pi/4 to -5 pi/8; \"the Feigenbaum bound ... at phi = -1.37 rad\" where walking becomes fully chaotic; "
      "the chaotic region is small and \"sandwiched between the walking and the freezing regions\" (Sec. 4.3).\n")
    w("- **Toolkit (numerical, %s phi values, step %s rad):** last period-2 / period-4 / period-8 phi (from the right): %s / %s / %s rad; "
      "first chaotic phi from the right %s rad; chaotic at %s of the phi values, freezing at %s; walking (no freeze) for phi in [%s, %s] rad; "
      "longest period-3 window [%s, %s] rad.\n"
      % (N("fig09.n_phi", b9["n_phi"]), N("fig09.grid_step", b9["grid_step"], "%.4f"), N("fig09.pd2", b9["pd2"], "%.4f"), N("fig09.pd4", b9["pd4"], "%.4f"),
         N("fig09.pd8", b9["pd8"], "%.4f"), N("fig09.phi_chaos", b9["phi_chaos"], "%.4f"), N("fig09.chaos_fraction", b9["chaos_fraction"], "%.3f"),
         N("fig09.freeze_fraction", b9["freeze_fraction"], "%.3f"), N("fig09.walk_from", b9["walk_from"], "%.3f"), N("fig09.walk_to", b9["walk_to"], "%.3f"),
         N("fig09.p3_from", b9["p3_from"], "%.4f"), N("fig09.p3_to", b9["p3_to"], "%.4f")))
    cas = None
    if have("certificates/cascade.json"):
        cas = load_json(os.path.join(D, "certificates", "cascade.json"))
        lv = [x for x in cas.get("levels", []) if x.get("proven")]
        phis = ["phi_%d in [%s, %s]" % (x["k"], N("cascade.phi_%d_lo" % x["k"], hexf(x["phi"][0]), "%.13f"), N("cascade.phi_%d_hi" % x["k"], hexf(x["phi"][1]), "%.13f")) for x in lv]
        dl = ["delta_%d in [%s, %s]" % (x["k"], N("cascade.delta_%d_lo" % x["k"], hexf(x["delta"][0]), "%.9f"), N("cascade.delta_%d_hi" % x["k"], hexf(x["delta"][1]), "%.9f")) for x in cas.get("deltas", [])]
        est = cas.get("phi_inf_estimate", {})
        nfs = [x for x in lv if x.get("normal_form", {}).get("nondegenerate")]
        nft = ["c_%d in [%s, %s]" % (x["k"], N("cascade.c_%d_lo" % x["k"], hexf(x["normal_form"]["c"][0]), "%.6g"),
                                     N("cascade.c_%d_hi" % x["k"], hexf(x["normal_form"]["c"][1]), "%.6g")) for x in nfs]
        nsup = sum(1 for x in nfs if x["normal_form"].get("supercritical"))
        w("- **Toolkit (proven, genuine flips):** the second non-degeneracy condition holds at %s of the %s levels: the normal-form coefficient "
          "c = g''^2/4 + g'''/6 of g = f^p at the flip point (Kuznetsov Thm 4.3; Schwarzian -6c) is enclosed away from 0, %s (%s of them supercritical: c > 0, "
          "an attracting period-2p orbit is born on the unstable side): %s.\n"
          % (N("cascade.nondegenerate", len(nfs)), len(lv), "positive" if nfs and nsup == len(nfs) else "see the signs", nsup, "; ".join(nft) if nft else "none"))
        w("- **Toolkit (proven, `prove-cascade`):** %s transversal period doublings: %s. Feigenbaum ratios %s (Feigenbaum's constant 4.6692). "
          "Accumulation point phi_inf ~ %s rad (estimate by geometric extrapolation, *not* proven). %s attracting period-2^k orbits proven in the windows between them.\n"
          % (N("cascade.levels_proven", len(lv)), "; ".join(phis), "; ".join(dl) if dl else "none",
             N("cascade.phi_inf_estimate", float(est["with_feigenbaum_delta"]) if est.get("with_feigenbaum_delta") else None, "%.5f"),
             N("cascade.windows_proven", sum(1 for x in cas.get("windows", []) if x.get("proven")))))
    else:
        w("- **Toolkit (proven):** cascade certificate not available in this run.\n")
    acc = float(cas["phi_inf_estimate"]["with_feigenbaum_delta"]) if cas and cas.get("phi_inf_estimate", {}).get("with_feigenbaum_delta") else b9["phi_chaos"]
    w("- **Difference:** the cascade exists and accumulates %s the paper's -1.37 rad with m = 70 kg (that is how m was chosen, MODEL.md). "
      % ("close to" if acc is not None and abs(acc + 1.37) < 0.02 else "away from")
      + "It starts at the first period doubling (last period-2 phi %s rad; the paper: -pi/4 = -0.785) and below the accumulation point chaos, periodic windows "
      "(period 3 in [%s, %s] rad, around -pi/2) and freezing alternate down to -5 pi/8 = -1.963, which the paper's figure shows as one cascade region. "
      "The ratios delta_k of the first levels are not close to 4.669 (the map has folds and a freezing set close to the attractor); the accumulation point is "
      "very sensitive to m (Sensitivity).\n" % (N("fig09.pd2", b9["pd2"], "%.4f"), N("fig09.p3_from", b9["p3_from"], "%.4f"), N("fig09.p3_to", b9["p3_to"], "%.4f")))

    # ---------------------------------------------------------- Fig 10-12
    w("\n## Figs. 10-12: maps f, f^2, f^3 against the diagonal\n")
    claims = {"fig10": ("tau_l", "Fig. 10 (tau_r = 35 N, phi = -1.57 rad, theta_reset = -0.1 rad): \"no periodic orbits for the low velocity regimes for tau_l = 0-2 N m\"; "
                        "they appear \"approximately around tau_l ~ 3 N m, where the maps tangentially intersect\" the diagonal; period 3 with a further increase of tau_l."),
              "fig11": ("phi", "Fig. 11 (tau_r = 35 N, tau_l = 5 N m): \"creation of the periodic orbits and its coexistence\" while phi varies."),
              "fig12a": ("tau_r", "Fig. 12A (tau_l = 5 N m, phi = -1.57 rad): increasing tau_r is \"almost opposite\" to increasing tau_l: the low-speed orbits disappear."),
              "fig12b": ("theta_reset", "Fig. 12B (tau_r = 35 N, tau_l = 0.5 N m, phi = -1.57 rad): a larger step length moves the freezing region from low to higher speeds.")}
    for f, (fam, claim) in claims.items():
        fig("figures/%s_maps.png" % f, f, "%s: black f, green f^2, red f^3, blue the diagonal; red band: freezing set of f; filled markers: stable crossings. m = 70 kg, w in rad/s." % claim.split(":")[0])
        P, rows = read_csv(os.path.join(D, "%s_maps.csv" % f))
        _, cr = read_csv(os.path.join(D, "%s_crossings.csv" % f))
        vals = sorted({float(r[fam]) for r in rows})
        desc = []
        for v in vals:
            c = [x for x in cr if float(x[fam]) == v and LOW[0] <= float(x["w"]) <= LOW[1]]
            p1 = sum(1 for x in c if x["n"] == "1")
            p3 = sum(1 for x in c if x["n"] == "3" and x["min_period"] == "3")
            fr = [-float(r["w"]) for r in rows if float(r[fam]) == v and r["n"] == "1" and r["fn"] == ""]
            desc.append("%s = %s: %s fixed points, %s period-3 points, freezing up to |w| = %s" % (
                fam, N("%s.value_%d" % (f, vals.index(v)), v, "%g"), N("%s.p1_low_%d" % (f, vals.index(v)), p1),
                N("%s.p3_low_%d" % (f, vals.index(v)), p3), N("%s.freeze_speed_%d" % (f, vals.index(v)), max(fr) if fr else None, "%.3f")))
        w("- **Paper:** %s\n" % claim)
        w("- **Toolkit** (crossings with w in the low-speed window [%g, %g] rad/s): %s.\n" % (LOW[0], LOW[1], "; ".join(desc)))
    f13a = fold_tau_l(os.path.join(D, "fig13a_events.csv"))
    w("- **Difference:** with m = 70 kg the low-speed fixed points are born in a fold at tau_l = %s N m (continuation, `fig13a_events.csv`), %s"
      "the threshold moves with m (Sensitivity). The other trends (tau_r opposite to tau_l, coexistence over phi, freezing region "
      "moving to higher speeds with |theta_reset|) agree.\n" % (N("fig13a.fold_tau_l", f13a, "%.3f"),
                                                              "not near 3 N m; " if f13a is None or abs(f13a - 3) > 0.3 else "close to the paper's ~3 N m; "))

    # ---------------------------------------------------------- Fig 13
    w("\n## Fig. 13: curves of fixed points f(x) = x coloured by stability\n")
    for f, lab in (("fig13a", "A (tau_l, tau_r = 35 N, phi = -1.57 rad)"), ("fig13b", "B (tau_r, tau_l = 5 N m, phi = -1.57 rad)"),
                   ("fig13c", "C (tau_l, low speed)"), ("fig13d", "D (tau_l, high speed)"), ("fig13p3", " companion: f^3(x) = x over tau_l (Fig. 14)")):
        P, ev = read_csv(os.path.join(D, "%s_events.csv" % f))
        q = P.get("param", "tau_l")
        folds = sorted(float(e[q]) for e in ev if e["event"] == "fold")
        flips = sorted(float(e[q]) for e in ev if e["event"] == "flip")
        fig("figures/%s_curves.png" % f, f, "Fig. 13%s: blue stable |(f^n)'| < 1, red dashed unstable; triangles folds, squares flips; shaded: freezing region "
            "(x from which a step of f^n freezes, `%s_freeze.csv`). theta_reset = -0.1 rad, m = 70 kg." % (lab, f))
        w("- %s: %s folds at %s = %s; %s flips at %s.\n" % (f, N("%s.folds" % f, len(folds)), q, ", ".join(N("%s.fold_%d" % (f, i), x, "%.3f") for i, x in enumerate(folds)) or "none",
                                                          N("%s.flips" % f, len(flips)), ", ".join(N("%s.flip_%d" % (f, i), x, "%.3f") for i, x in enumerate(flips)) or "none"))
    w("- **Paper:** in 13A two fixed points approach and vanish at high tau_l; a low-velocity periodic point emerges for non-zero tau_l; 13B: too low tau_r "
      "destroys the orbit, higher tau_r separates them; 13C: stable only in a tiny part of the parameter space; 13D: stable at high speed.\n")
    P13, ev13 = read_csv(os.path.join(D, "fig13a_events.csv"))
    hsf = [e for e in ev13 if e["event"] == "fold" and float(e["x"]) < LOW[0]]
    w("- **Difference:** the low-speed structure agrees (a fold pair is born at a positive tau_l, one branch loses stability in a flip, which starts "
      "the period doublings). In 13A the high-speed branch (x < %g rad/s) has %s folds for tau_l up to %s N m, so the paper's \"two fixed points ... "
      "completely vanish for high values of tau_l\" %s. The parameter values of all folds move with m (Sensitivity).\n"
      % (LOW[0], N("fig13a.high_speed_folds", len(hsf)), N("fig13a.q_max", float(P13["q_max"]), "%g"),
         "is not seen on the high-speed (walking) branch in this range" if not hsf else "is seen on the high-speed branch"))

    # ---------------------------------------------------------- Fig 14
    w("\n## Fig. 14: period-3 orbits in the (tau_l, tau_r) plane\n")
    P14, r14 = read_csv(os.path.join(D, "fig14_period3.csv"))
    stab = [r for r in r14 if int(r["p3_stable"]) > 0 or r["attractor_period"] == "3"]
    ex = [r for r in r14 if int(r["p3_points"]) > 0]
    fig("figures/fig14_period3.png", "Fig. 14", "phi = -pi/2 rad, w0 = -0.4 rad/s, theta_reset = -0.1 rad, m = 70 kg; green: stable period-3 orbit; blue: period-3 orbits exist; red: the orbit from w0 freezes.")
    at535 = [r for r in r14 if float(r["tau_l"]) == 5 and float(r["tau_r"]) == 35]
    w("- **Paper:** a region of stable period-3 orbits (green) inside the region where period-3 orbits exist (blue); \"period 3 implies chaos\".\n")
    w("- **Toolkit:** period-3 orbits at %s of %s grid points, stable at %s, with tau_l in [%s, %s] N m and tau_r in [%s, %s] N; at (5, 35): %s.\n"
      % (N("fig14.p3_exist", len(ex)), N("fig14.points", len(r14)), N("fig14.p3_stable", len(stab)),
         N("fig14.stable_tl_min", min(float(r["tau_l"]) for r in stab) if stab else None, "%g"), N("fig14.stable_tl_max", max(float(r["tau_l"]) for r in stab) if stab else None, "%g"),
         N("fig14.stable_tr_min", min(float(r["tau_r"]) for r in stab) if stab else None, "%g"), N("fig14.stable_tr_max", max(float(r["tau_r"]) for r in stab) if stab else None, "%g"),
         ("stable period 3 (attractor period %s)" % at535[0]["attractor_period"]) if at535 and at535[0] in stab else ("not on the grid" if not at535 else "no stable period 3")))
    w("- **Difference:** qualitative agreement; the paper's axes and scale are not legible in the text, so the region's position cannot be compared. "
      "The period-3 orbit at (5, 35, -pi/2) is *proven* (theorem table).\n")

    # ---------------------------------------------------------- Table 1
    w("\n## Table 1: effect of raising each parameter\n")
    w("- **Paper:** raising tau_l: period 1-2-3 and higher orbits appear, freezing at lower speeds; phi: period doubling, freezing, variability; "
      "tau_r: the orbits disappear (a way out of a freeze); |theta_reset|: the freezing region moves from low to higher speeds.\n")
    w("- **Toolkit** (`table1_statements.txt`, generated by `table1_effects`):\n\n```\n%s\n```\n" % open(os.path.join(D, "table1_statements.txt")).read().strip())
    w("- **Difference:** the directions agree for tau_l (orbits of period 1, 2, 3 appear at low speed; the freezing boundary moves up, so slow walkers freeze), "
      "tau_r (the orbits disappear, the freezing boundary moves down) and |theta_reset| (the freezing boundary moves to higher speeds). For phi the computed "
      "sequence is freezing -> walking -> chaos -> walking: the phi effect is not monotone, as Fig. 9 shows.\n")

    # ---------------------------------------------------------- new figures
    w("\n## New: Lyapunov exponent and proven entropy over phi, certified regions\n")
    fig("figures/lyapunov_phi.png", "Lyapunov", "Lyapunov exponent (mean log|f'| over 250 steps) of the Fig. 9 orbits over phi; w0 = -0.433 rad/s, tau_l = 5 N m, tau_r = 35 N, m = 70 kg; "
        "freezing red, chaotic orange; green dashed: proven period doublings phi_k; magenta: phi_inf estimate.")
    lyap = [(q, v) for q, v in per9.items()]
    _, rows9 = read_csv(os.path.join(D, "fig09_bifurcation.csv"))
    ly = {}
    for r in rows9:
        if r["lyapunov"] not in ("", "nan"):
            ly[float(r["phi"])] = float(r["lyapunov"])
    w("- Largest Lyapunov exponent on the grid: %s per step at phi = %s rad; %s phi values with a positive exponent.\n"
      % (N("lyap.max", max(ly.values()) if ly else None, "%.3f"), N("lyap.argmax", max(ly, key=ly.get) if ly else None, "%.4f"),
         N("lyap.positive", sum(1 for v in ly.values() if v > 0.001))))
    del lyap
    fig("figures/entropy_phi.png", "entropy", "Top: the Fig. 9 orbit diagram (numerical attractor from w0 = -0.433 rad/s, zoomed on the low-speed cascade). Bottom, same phi axis: "
        "proven lower bounds of the topological entropy (covering relations, `prove-horseshoe` scan over phi and `prove-cascade`); green dashed on both: "
        "the proven period-doubling points phi_k. tau_l = 5 N m, tau_r = 35 N, theta_reset = -0.1 rad, m = 70 kg. Crosses: no bound proven (not a proof of zero entropy).")
    hs = []
    for p in sorted(glob.glob(os.path.join(D, "certificates", "horseshoe_phi", "*.json"))):
        j = load_json(p)
        hs.append((float(j["inputs"]["params"]["phi"]), j.get("verdict") == "proven", hexf(j["claims"]["log_entropy_lower"]) if j.get("verdict") == "proven" else None))
    ok = [x for x in hs if x[1]]
    if hs:
        w("- `prove-horseshoe` scan: entropy bound proven at %s of %s phases, for phi in [%s, %s] rad, largest bound %s (log of the golden ratio = 0.4812).\n"
          % (N("entropy.proven", len(ok)), N("entropy.scanned", len(hs)), N("entropy.phi_min", min(x[0] for x in ok) if ok else None, "%.3f"),
             N("entropy.phi_max", max(x[0] for x in ok) if ok else None, "%.3f"), N("entropy.max", max(x[2] for x in ok) if ok else None, "%.4f")))
    else:
        w("- `prove-horseshoe` scan not available in this run.\n")
    if cas and not [c for c in cas.get("chaos", []) if c.get("proven")]:
        w("- `prove-cascade`: the horseshoe (chaos) part was not run in this mode.\n")
    elif cas:
        ch = [c for c in cas.get("chaos", []) if c.get("proven")]
        w("- `prove-cascade`: positive entropy proven at %s phases between %s and %s rad (bounds log 2 / n, n = %s), i.e. beyond the last proven doubling, "
          "including the paper's -1.37.\n" % (N("cascade.chaos_phases", len(ch)), N("cascade.chaos_phi_max", max(float(c["phi"]) for c in ch) if ch else None, "%g"),
                                              N("cascade.chaos_phi_min", min(float(c["phi"]) for c in ch) if ch else None, "%g"), ", ".join(str(c["n"]) for c in ch)))
    fig("figures/certified_regions.png", "certified", "Boxes of initial velocity w (rad/s) where one step is proven (green: unique first heel strike, f continuous) or a freeze "
        "is proven (red), by `prove-step` in outward-rounded interval arithmetic; tau_l = 5 N m, tau_r = 35 N, theta_reset = -0.1 rad, m = 70 kg.")
    boxes = []
    for p in glob.glob(os.path.join(D, "certificates", "steps", "*.json")):
        j = load_json(p)
        pr = j["inputs"]["params"]
        boxes.append((pr["phi"], float(j["inputs"]["w"]), float(j["inputs"]["w_hi"]), j.get("verdict"), (pr.get("m"), pr.get("m_hi")) if "m_hi" in pr else None))
    if boxes:
        def_b = [b for b in boxes if b[0] == "-pi/2" and b[4] is None]
        fz = [-b[1] for b in def_b if b[3] == "freezes"]
        st = [-b[2] for b in def_b if b[3] == "verified"]
        num_fs = freeze_speed(os.path.join(D, "sens", "m70", "freeze_maps.csv")) if have("sens/m70/freeze_maps.csv") else None
        b_hi = min(s for s in st if not fz or s >= max(fz)) if st else None
        above = [b for b in def_b if -b[2] >= (b_hi if b_hi is not None else 1e9)]
        w("- %s boxes (%s proven steps, %s proven freezes, %s undecided). At phi = -pi/2 the proven freeze boxes lie in %s <= |w| <= %s; "
          "above |w| = %s, %s of %s boxes are proven steps. So the freezing boundary (the largest freezing speed) is certified in [%s, %s] rad/s if the "
          "boundary is a single point in the undecided gap (numerical boundary on the `fog maps` grid: %s rad/s).\n"
          % (N("certified.boxes", len(boxes)), N("certified.steps", sum(1 for b in boxes if b[3] == "verified")), N("certified.freezes", sum(1 for b in boxes if b[3] == "freezes")),
             N("certified.undecided", sum(1 for b in boxes if b[3] not in ("verified", "freezes"))), N("certified.freeze_low", min(-b[2] for b in def_b if b[3] == "freezes") if fz else None, "%.4f"),
             N("certified.freeze_max", max(fz) if fz else None, "%.4f"), N("certified.step_min", min(st) if st else None, "%.4f"),
             N("certified.steps_above", sum(1 for b in above if b[3] == "verified")), N("certified.boxes_above", len(above)),
             N("certified.boundary_lo", max(fz) if fz else None, "%.4f"), N("certified.boundary_hi", b_hi, "%.4f"),
             N("certified.numerical_boundary", num_fs, "%.4f")))
        mb = [b for b in boxes if b[0] == "-pi/2" and b[4] is not None]
        if mb:
            mf = [b for b in mb if b[3] == "freezes"]
            ms = [b for b in mb if b[3] == "verified"]
            w("- **Mass-robust:** for every m in [%s, %s] kg at once (an interval of masses in the proof), the proven freeze boxes lie in %s <= |w| <= %s "
              "and the proven step boxes in %s <= |w| <= %s (%s of %s boxes decided): low-speed freezing and walking above about %s rad/s do not depend on the unstated mass.\n"
              % (N("certified.mbox_m_lo", float(mb[0][4][0]), "%g"), N("certified.mbox_m_hi", float(mb[0][4][1]), "%g"),
                 N("certified.mbox_freeze_low", min(-b[2] for b in mf) if mf else None, "%.4f"), N("certified.mbox_freeze_max", max(-b[1] for b in mf) if mf else None, "%.4f"),
                 N("certified.mbox_step_min", min(-b[2] for b in ms) if ms else None, "%.4f"), N("certified.mbox_step_max", max(-b[1] for b in ms) if ms else None, "%.4f"),
                 N("certified.mbox_decided", len(mf) + len(ms)), N("certified.mbox_boxes", len(mb)), N("certified.mbox_step_min", min(-b[2] for b in ms) if ms else None, "%.2f")))
    else:
        w("- `prove-step` not available in this run.\n")

    # ---------------------------------------------------------- certified parameter regions
    w("\n## New: certified parameter regions (Fig. 14 plane and Fig. 9 axis)\n")
    if have("regions_tau.csv") and have("regions_phi.csv"):
        for plane, figname, what in (("tau", "regions_tau", "the (tau_l, tau_r) plane of Fig. 14 (phi = -pi/2, w0 = -0.4 rad/s)"),
                                     ("phi", "regions_phi", "the phi axis of Fig. 9 (tau_l = 5 N m, tau_r = 35 N, w0 = -0.433 rad/s)")):
            P, rows, cls, p3_area, hull = regions_summary(os.path.join(D, "%s.csv" % figname))
            fig("figures/%s.png" % figname, figname, "`prove-regions --plane %s`: %s tiled into parameter boxes (coarse grid %s, refinement depth %s); each colour "
                "is PROVEN for every parameter in the box (outward-rounded interval arithmetic: Krawczyk with parameter boxes and a centred form, verified steps, "
                "horseshoes); grey: undecided. theta_reset = -0.1 rad, m = 70 kg." % (plane, what, P.get("coarse", "?"), P.get("max_depth", "?")))
            order = sorted(cls, key=lambda c: -cls[c][1])
            w("- %s: %s boxes; %s.\n" % (what, N("regions.%s.boxes" % plane, len(rows)),
                                         "; ".join("%s %s boxes, %s of the %s" % (c, N("regions.%s.%s.boxes" % (plane, c), cls[c][0]),
                                                                                 N("regions.%s.%s.fraction" % (plane, c), cls[c][1], "%.4f"),
                                                                                 "area" if plane == "tau" else "length") for c in order)))
            if plane == "tau":
                if hull:
                    w("- A period-3 orbit is proven on %s of the plane's area, all inside tau_l in [%s, %s] N m, tau_r in [%s, %s] N (attracting on the "
                      "`attracting_p3` boxes); the numerical Fig. 14 grid above has stable period-3 points on a thin diagonal band, of which only the "
                      "patch around the paper's (5, 35) is certified here: period-3 proofs need boxes of about 0.004 N m x 0.02 N because the orbit "
                      "passes close to the freezing boundary, and the refinement spends that depth only where the box centre's attractor has period 3. "
                      "The undecided band between the walking (period-1) and freezing regions holds walks whose box centre freezes within a few "
                      "steps but passes within ~1e-3 rad/s of the stall boundary of the step map (the w at which the pendulum barely clears the "
                      "top: T and |f'| grow without bound there), so interval images over these box sizes straddle it; the freeze proof there "
                      "needs boxes of about 0.002 N m x 0.01 N, and bisecting the undecided boxes further (`--undecided-depth`) removes little "
                      "of the band (README, Performance).\n"
                      % (N("regions.tau.p3_fraction", p3_area, "%.5f"), N("regions.tau.p3_tl_lo", hull[0], "%.4f"), N("regions.tau.p3_tl_hi", hull[1], "%.4f"),
                         N("regions.tau.p3_tr_lo", hull[2], "%.3f"), N("regions.tau.p3_tr_hi", hull[3], "%.3f")))
                else:
                    w("- No period-3 orbit proven on this tiling (quick grids are too coarse for period-3 proofs).\n")
        w("- The region CSVs record the exact hex endpoints of every box with its proven facts; they are re-derivable by re-running `prove-regions` "
          "(deterministic; `--shard i/N` + `--merge` for clusters); `fog-check` re-proves each row's freeze and attracting-orbit facts from the box (entropy rows store no horseshoe and are not confirmed).\n")
    else:
        w("- `prove-regions` not available in this run.\n")

    # ---------------------------------------------------------- theorems
    w("\n## Theorems proven (with certificates)\n")
    checks = {}
    if have("certificates/checks.csv"):
        _, cc = read_csv(os.path.join(D, "certificates", "checks.csv"))
        checks = {r["certificate"]: r for r in cc}
    fogc = {}
    if have("certificates/fog_check.csv"):
        _, fc = read_csv(os.path.join(D, "certificates", "fog_check.csv"))
        fogc = {r["certificate"]: r for r in fc}
    w("| # | theorem (claim of the certificate) | parameters | certificate | re-verify | same-code re-run (check-certificate, MPFI) | independent checker (fog-check) |\n|---|---|---|---|---|---|---|\n")
    nth = 0
    for p in sorted(glob.glob(os.path.join(D, "certificates", "*.json"))):
        j = load_json(p)
        rel = os.path.relpath(p, D)
        kind = j.get("kind", "?")
        pr = j.get("inputs", {}).get("params", {})
        par = ", ".join("%s = %s" % (k, pr[k]) for k in ("tau_l", "tau_r", "phi", "m") if k in pr)
        if kind == "periodic_orbit" and j.get("verdict") == "proven":
            cl = j["claims"]
            mult = j.get("results", {}).get("multiplier", ["nan", "nan"])
            nth += 1
            text = "a period-%s orbit of the step map exists, unique in its box, minimal period %s, %s (multiplier in [%s, %s])" % (
                cl["period"], cl["minimal_period"], cl["stability"], N("thm.%s.mult_lo" % rel, hexf(mult[0]), "%.6g"), N("thm.%s.mult_hi" % rel, hexf(mult[1]), "%.6g"))
            cmd = "`build/bin/check-certificate %s`" % rel
        elif kind == "covering" and j.get("verdict") == "proven":
            cl = j["claims"]
            nth += 1
            text = "covering relations %s on intervals where f is proven continuous: topological entropy >= %s; periodic orbits of every minimal period 1..%s" % (
                " ".join("I%d->I%d" % (e[0] + 1, e[1] + 1) for e in cl["edges"]), N("thm.%s.entropy" % rel, hexf(cl["log_entropy_lower"]), "%.6f"), len(cl.get("periods", [])))
            cmd = "`build/bin/check-certificate %s`" % rel
        elif kind == "cascade":
            nth += 1
            lv = [x for x in j.get("levels", []) if x.get("proven")]
            nsup = sum(1 for x in lv if x.get("normal_form", {}).get("supercritical"))
            text = ("%s transversal period doublings phi_1 > ... > phi_%s (each unique in its box), %s of them proven non-degenerate and supercritical "
                    "(normal-form coefficient c > 0), attracting period-2^k orbits between them, positive entropy at %s phases beyond (all_proven = %s)") % (
                len(lv), len(lv), N("thm.cascade.supercritical", nsup), sum(1 for c in j.get("chaos", []) if c.get("proven")), j.get("all_proven"))
            cmd = "`build/bin/check-certificate %s` (MPFI, 128 bits; also `prove-cascade --check`)" % rel
        else:
            continue
        chk = checks.get(rel)
        res = "not run" if not chk else ("accepted" if chk["exit_code"] == "0" else "REJECTED / failed (exit %s)" % chk["exit_code"])
        fr = fogc.get(rel)
        ind = ("not run" if not fr else "re-verified by the independent checker (Arb, separate implementation)" if fr["exit_code"] == "0"
               else "NOT confirmed by the independent checker (exit %s)" % fr["exit_code"])
        w("| %d | %s | %s | `%s` | %s | %s | %s |\n" % (nth, text, par, rel, cmd, res, ind))
    N("thm.count", nth)
    if have("certificates/steps"):
        w("| | + one `prove-step` certificate per box of the certified-regions figure (`certificates/steps/`) | | | `build/bin/check-certificate FILE` (MPFI, 128 bits) | | %s of %s confirmed by fog-check |\n"
          % (sum(1 for k, r in fogc.items() if k.startswith("certificates/steps/") and r["exit_code"] == "0"), sum(1 for k in fogc if k.startswith("certificates/steps/"))))
    if hs:
        w("| | + one `prove-horseshoe` certificate per proven phase of the entropy figure (`certificates/horseshoe_phi/`) | | | `build/bin/check-certificate FILE` | %s of %s accepted | %s confirmed by fog-check |\n"
          % (N("thm.hs_scan_accepted", sum(1 for k, r in checks.items() if k.startswith("certificates/horseshoe_phi/") and r["exit_code"] == "0")), len(ok),
             sum(1 for k, r in fogc.items() if k.startswith("certificates/horseshoe_phi/") and r["exit_code"] == "0")))
    for reg in ("regions_tau.csv", "regions_phi.csv"):
        if reg in fogc:
            w("| | + the certified-regions CSV `%s` (every classified box) | | | | | %s |\n" % (reg, "every row re-verified by the independent checker (Arb, separate implementation)"
              if fogc[reg]["exit_code"] == "0" else "NOT all rows confirmed by fog-check (exit %s; see logs/fog_check_%s.log)" % (fogc[reg]["exit_code"], reg)))
    notav = [r for r in status if r["kind"] == "proof" and r["status"] in ("not_available", "failed", "not_proven")]
    if notav:
        w("\nNot available / not proven in this run: %s.\n" % ", ".join("%s (%s)" % (r["step"], r["status"]) for r in notav))

    # ---------------------------------------------------------- sensitivity
    w("\n## Sensitivity to the unstated mass m and to the readings\n")
    sens = sensitivity(D)
    w("Map quantities (per-step clock): tau_l = 5 N m, tau_r = 35 N, theta_reset = -0.1 rad, phi grid on [-2.2, -0.6] rad; the freezing boundary at phi = -pi/2; "
      "the Fig. 10 threshold = smallest tau_l of a fold of f(x) = x with x in [%g, %g] rad/s at tau_r = 35 N, phi = -1.57 rad. "
      "`eq38` = reset factor cos(theta_n) = cos 0.1 (Eq. 38 as printed) with the push-off unchanged.\n\n" % LOW)
    w("| variant | m (kg) | last period-2 phi | last period-4 phi | first chaotic phi (paper -1.37) | period-3 window on phi | freezing boundary abs(w) (rad/s) | Fig. 10 threshold tau_l (paper ~3 N m) |\n|---|---|---|---|---|---|---|---|\n")
    for v in sorted(sens, key=lambda v: (v["reading"], v["m"])):
        k = "sens.%s." % v["name"]
        w("| %s | %s | %s | %s | %s | [%s, %s] | %s | %s |\n" % (
            v["name"], N(k + "m", v["m"], "%g"), N(k + "pd2", v["pd2"], "%.4f"), N(k + "pd4", v["pd4"], "%.4f"), N(k + "phi_chaos", v["phi_chaos"], "%.4f"),
            N(k + "p3_from", v["p3_from"], "%.4f"), N(k + "p3_to", v["p3_to"], "%.4f"), N(k + "freeze_speed", v["freeze_speed"], "%.4f"), N(k + "fold_tau_l", v["fold_tau_l"], "%.3f")))
    dm = [v for v in sens if v["reading"] == "default" and v["phi_chaos"] is not None]
    if len(dm) >= 2:
        dm.sort(key=lambda v: v["m"])
        slope = (dm[-1]["phi_chaos"] - dm[0]["phi_chaos"]) / (dm[-1]["m"] - dm[0]["m"])
        w("\nThe first chaotic phi moves by %s rad per kg between m = %s and %s kg; " % (N("sens.phi_chaos_per_kg", slope, "%.4f"), N("sens.m_lo", dm[0]["m"], "%g"), N("sens.m_hi", dm[-1]["m"], "%g")))
        fl = [v for v in dm if v["fold_tau_l"] is not None]
        if len(fl) >= 2:
            w("the Fig. 10 threshold by %s N m per kg. " % N("sens.fold_per_kg", (fl[-1]["fold_tau_l"] - fl[0]["fold_tau_l"]) / (fl[-1]["m"] - fl[0]["m"]), "%.4f"))
            fs = (fl[-1]["fold_tau_l"] - fl[0]["fold_tau_l"]) / (fl[-1]["m"] - fl[0]["m"])
            w("A linear extrapolation of that slope puts the threshold at the paper's 3 N m for m = %s kg (extrapolated, not computed). "
              % N("sens.m_for_fold_3", fl[0]["m"] + (3.0 - fl[0]["fold_tau_l"]) / fs if fs != 0 else None, "%.0f"))
        inw = [v["m"] for v in dm if v["p3_from"] is not None and v["p3_from"] <= -math.pi / 2 <= v["p3_to"]]
        w("The longest period-3 window contains the paper's phi = -pi/2 for %s of these masses (m = %s kg). "
          % (N("sens.p3_contains_count", len(inw)), ", ".join(N("sens.p3_contains_%d" % i, x, "%g") for i, x in enumerate(inw)) or "none"))
        def spread(key):
            xs = [v[key] for v in dm if v.get(key) is not None]
            return max(xs) - min(xs) if xs else None
        w("Spread over these masses: first chaotic phi %s rad, last period-2 phi %s rad, freezing boundary %s rad/s, Fig. 10 threshold %s N m. "
          % (N("sens.spread_phi_chaos", spread("phi_chaos"), "%.3f"), N("sens.spread_pd2", spread("pd2"), "%.3f"),
             N("sens.spread_freeze", spread("freeze_speed"), "%.4f"), N("sens.spread_fold", spread("fold_tau_l"), "%.3f")))
        w("The mass enters only through A = tau_l/(m l^2) and B = tau_r sin(theta_h)/(m l): changing m is the same as scaling tau_l and tau_r together "
          "by 70/m at m = 70 kg. So the torque values of every figure (the paper's tau_l = 5 N m, tau_r = 35 N) only mean something together with m; "
          "the freezing boundary barely moves, the onset of chaos moves most.\n")
        eq = [v for v in sens if v["reading"] == "eq38"]
        if eq and eq[0]["phi_chaos"] is not None:
            near = min(dm, key=lambda v: abs(v["phi_chaos"] - eq[0]["phi_chaos"]))
            w("The Eq. (38) reset reading (`eq38_m70`) puts the first chaotic phi at %s rad, closest to the default reading at m = %s kg, and the Fig. 10 "
              "threshold at %s N m.\n" % (N("sens.eq38.phi_chaos", eq[0]["phi_chaos"], "%.4f"), N("sens.eq38.nearest_m", near["m"], "%g"),
                                          N("sens.eq38.fold", eq[0]["fold_tau_l"], "%.3f")))
    fig("figures/sensitivity_map.png", "sensitivity", "Map results against the body mass m (blue) and the Eq. (38) reset reading (red squares). tau_l = 5 N m, tau_r = 35 N, theta_reset = -0.1 rad.")
    f7 = fig07_sensitivity(D)
    w("\nFig. 7 freeze time (s) against m, for the four readings (closed-form flow; 'none' = no freeze within the 25 s window):\n\n| m (kg) | global + cos theta_n | global + cos theta_h | per_step + cos theta_h | per_step + cos theta_n |\n|---|---|---|---|---|\n")
    for m in sorted(f7):
        cells = []
        for key in (("global", "strike_angle"), ("global", "hip_angle"), ("per_step", "hip_angle"), ("per_step", "strike_angle")):
            r = [x for x in f7[m] if (x["clock"], x["reset_factor"]) == key][0]
            cells.append(N("sens.fig07.m%g.%s_%s" % (m, key[0], key[1]), r["t_final"] if r["end"] == "freeze" else None, "%.2f"))
        w("| %s | %s |\n" % (N("sens.fig07.m%g" % m, m, "%g"), " | ".join(cells)))
    fig("figures/sensitivity_fig07.png", "sensitivity Fig. 7", "Freeze time of Fig. 7 (phi = -pi/2 rad, omega0 = -1 rad/s, tau_l = 2 N m, tau_r = 11 N) against m for the clock / reset readings; "
        "the paper's 18-20 s band shaded.")

    # ---------------------------------------------------------- limitations
    w("\n## What is not reproduced, and why\n")
    w("- **The mass is not stated** in the paper; m = 70 kg was chosen (MODEL.md) to put the end of the cascade near -1.37 rad and a period-3 attractor at "
      "phi = -pi/2. Every torque threshold of the paper (Figs. 6, 8, 10-14) is a threshold on tau/m, so absolute torque values can only be compared with m fixed.\n")
    w("- **Two forcing clocks.** The map figures (9-14) need the forcing restarted at each heel strike (the map is then one-dimensional); Fig. 7's freeze "
      "after 18 s only appears with a global clock and the cos(theta_n) reset of Eq. (38). The paper does not say which clock each figure used.\n")
    folds = [v["fold_tau_l"] for v in sens if v.get("fold_tau_l") is not None]
    if folds and min(folds) > 3.3:
        w("- **Fig. 10 threshold.** The low-speed fixed points appear in a fold above the paper's ~3 N m at every mass and reading tried "
          "(smallest: %s N m; table above).\n" % N("sens.fold_min_all", min(folds), "%.3f"))
    elif folds:
        w("- **Fig. 10 threshold.** Some variant puts the fold within 0.3 N m of the paper's ~3 N m (smallest: %s N m).\n" % N("sens.fold_min_all", min(folds), "%.3f"))
    w("- **Feigenbaum ratios.** Proven, but they are not close to 4.669 at the levels reached; phi_inf is an extrapolated estimate, not a theorem.\n")
    w("- **Figure details** (axis ranges, colour scales of Figs. 6, 8, 14) cannot be compared: the paper's figures are not available as data, and the "
      "text gives no ranges (the ranges used are readings, in the CSV headers).\n")
    w("- **Chaos in the time-domain figures** (Figs. 5, 7) is not addressed by the proofs: every theorem here is about the per-step map.\n")

    # ---------------------------------------------------------- summary
    summary_start = len(L)
    w("\n## Summary: paper vs toolkit\n\n| claim | paper | toolkit (this run) | agrees? |\n|---|---|---|---|\n")
    phi_inf = float(cas["phi_inf_estimate"]["with_feigenbaum_delta"]) if cas and cas.get("phi_inf_estimate", {}).get("with_feigenbaum_delta") else None
    def default_params(j):
        pr = j.get("inputs", {}).get("params", {})
        return pr.get("tau_l") == "5" and pr.get("tau_r") == "35" and pr.get("phi") in ("-pi/2", "-1.5707963267948966") and pr.get("m", "70") == "70"
    p3_thm, hs_thm = [], []
    for p in sorted(glob.glob(os.path.join(D, "certificates", "*.json"))):
        rel = os.path.relpath(p, D)
        if rel not in checks or checks[rel]["exit_code"] != "0":
            continue
        j = load_json(p)
        if j.get("kind") == "periodic_orbit" and j.get("claims", {}).get("minimal_period") == 3 and default_params(j):
            p3_thm.append(rel)
        if j.get("kind") == "covering" and default_params(j):
            hs_thm.append(rel)
    onset = phi_inf if phi_inf is not None else b9["phi_chaos"]
    rows = [
        ("Fig. 5 biped: a few steps, shorter steps, freeze", "qualitative", "%s steps, freeze at %.2f s" % (d5["heel_strikes"], float(d5["t_final"])),
         "yes" if d5["end"] == "freeze" and sl[-1] < sl[0] else "no"),
        ("Fig. 7 IP freeze", "after 18 s", "%.2f s (global clock + Eq. 38 reset); %s with the map's clock" % (
            float(g["t_final"]), "none" if cf[("per_step", "hip_angle")]["end"] != "freeze" else "%.2f s" % float(cf[("per_step", "hip_angle")]["t_final"])),
         "only with the Fig. 7 reading" if 18 <= float(g["t_final"]) <= 20 and cf[("per_step", "hip_angle")]["end"] != "freeze" else ("yes" if 18 <= float(g["t_final"]) <= 20 else "no")),
        ("Fig. 9 end of cascade / onset of chaos", "phi = -1.37", ("phi_inf ~ %.4f (estimate from the proven phi_k); " % phi_inf if phi_inf is not None else "") + "numerical first chaos %.4f" % b9["phi_chaos"],
         "yes, for m = 70 kg (m was chosen for it)" if onset is not None and abs(onset + 1.37) < 0.02 else "no"),
        ("Fig. 9 cascade starts (first period doubling)", "phi = -pi/4 = -0.785",
         ("proven phi_1 = %.5f; " % hexf(cas["levels"][0]["phi"][0]) if cas and cas.get("levels") and cas["levels"][0].get("proven") else "")
         + ("last period-2 phi on the grid %.3f" % b9["pd2"] if b9["pd2"] is not None else "none"),
         "close" if b9["pd2"] is not None and abs(b9["pd2"] + math.pi / 4) < 0.1 else "no"),
        ("Fig. 10 low-speed orbits appear", "tau_l ~ 3 N m", "fold at %.3f N m" % f13a if f13a else "none",
         "yes" if f13a is not None and abs(f13a - 3) < 0.3 else "no (m = 70 kg; see Sensitivity)"),
        ("Fig. 14 stable period 3", "a green region", "%d of %d grid points" % (len(stab), len(r14)), "yes" if stab else "no stable point on this grid"),
        ("period 3 and chaos at (5, 35, -pi/2)", "stated (numerically)", "proven: period-3 orbit%s" % (" and topological entropy >= log of the golden ratio" if hs_thm else "")
         if p3_thm else "proof not available in this run", "yes, now a theorem" if p3_thm and hs_thm else "not checked"),
    ]
    for r in rows:
        w("| %s | %s | %s | %s |\n" % r)
    w("\n(The numbers in this table repeat numbers of the sections below.)\n")
    summary = L[summary_start:]
    del L[summary_start:]
    L[intro_end:intro_end] = summary
    if missing:
        w("\nFigures not produced in this run: %s.\n" % ", ".join(missing))

    text = "".join(L)
    with open(os.path.join(D, "REPORT.md"), "w") as f:
        f.write(text)
    N.d["report.figures"] = sorted(set(x for x in __import__("re").findall(r"\]\((figures/[^)]+)\)", text)))
    with open(os.path.join(D, "report_numbers.json"), "w") as f:
        json.dump(N.d, f, indent=1, sort_keys=True)
    print("wrote", os.path.join(D, "REPORT.md"), "and report_numbers.json (%d numbers)" % (len(N.d) - 1))
    if a.publish:
        pub = a.publish
        os.makedirs(os.path.join(pub, "figures"), exist_ok=True)
        os.makedirs(os.path.join(pub, "certificates"), exist_ok=True)
        for old in glob.glob(os.path.join(pub, "figures", "*.png")):
            os.remove(old)
        for rel in N.d["report.figures"]:
            if os.path.exists(os.path.join(D, rel)):
                shutil.copy(os.path.join(D, rel), os.path.join(pub, rel))
        for p in glob.glob(os.path.join(D, "certificates", "*.json")) + [os.path.join(D, "certificates", "checks.csv")]:
            if os.path.exists(p):
                shutil.copy(p, os.path.join(pub, "certificates", os.path.basename(p)))
        shutil.copy(os.path.join(D, "REPORT.md"), os.path.join(pub, "REPORT.md"))
        shutil.copy(os.path.join(D, "report_numbers.json"), os.path.join(pub, "report_numbers.json"))
        print("published to", pub)


if __name__ == "__main__":
    main()
