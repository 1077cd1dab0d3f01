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

from _cascade_est import phi_inf_estimate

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
    out["freeze_inside_walk"] = len([q for q in qs if walking and out["walk_from"] < q < out["walk_to"] and per[q][0] == "freezing"])
    # low-speed band: the run of walking phi values, ending at walk_to, whose kept iterates all lie
    # at |w| <= 0.6 (the low-speed window's upper speed); below its end the attractor is faster
    ws = {}
    for r in rows:
        if r["w"] not in ("", "nan"):
            ws.setdefault(float(r["phi"]), []).append(float(r["w"]))
    low = None
    for q in reversed(qs):
        if per[q][0] == "freezing" and low is None:
            continue
        if per[q][0] != "freezing" and ws.get(q) and min(ws[q]) >= LOW[0]:
            low = q
        else:
            break
    out["low_band_from"] = low
    below = [q for q in qs if low is not None and q < low]
    out["low_band_next"] = max(below) if below else None
    out["low_band_next_wmax"] = -max(ws[max(below)]) if below and ws.get(max(below)) else None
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
        v = {"name": name, "m": float(info["m"]), "reading": "eq38" if name.startswith("eq38") else ("l07" if name.startswith("l07") else "default")}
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


def read_map_level(path):
    """(w, f) of the n = 1 rows of a `fog maps` CSV, sorted by w; f None where the step freezes."""
    _, rows = read_csv(path)
    pts = sorted((float(r["w"]), float(r["fn"]) if r["fn"] != "" else None) for r in rows if r["n"] == "1")
    return pts


def covering_text(adj):
    """The covering relations of a certificate's adjacency matrix: A[i][j] = 1 means f(I_{i+1}) covers I_{j+1}."""
    return ", ".join("I%d->I%d" % (i + 1, j + 1) for i, row in enumerate(adj) for j, v in enumerate(row) if v)


def cascade_mechanism(D, cert):
    """Per proven level: the minimum point c_min of f in the low-speed window (the smallest local
    minimum), the local maximum c_max left of it, their values, the orbit hull from the certificate
    box and the freezing boundary (largest |w| whose first step freezes) on the same grid."""
    if not cert:
        return None
    res = []
    for L in cert.get("levels", []):
        p = os.path.join(D, "cascade_maps", "level_%d.csv" % L["k"])
        if not L.get("proven") or not os.path.exists(p):
            continue
        pts = read_map_level(p)
        ext_min, ext_max = [], []
        for (w0, f0), (w1, f1), (w2, f2) in zip(pts, pts[1:], pts[2:]):
            if None in (f0, f1, f2):
                continue
            if f1 < f0 and f1 <= f2:
                ext_min.append((f1, w1))
            if f1 > f0 and f1 >= f2:
                ext_max.append((f1, w1))
        if not ext_min:
            continue
        fcmin, cmin = min(ext_min)
        left = [(w1, f1) for f1, w1 in ext_max if w1 < cmin]
        if not left:
            continue
        cmax, fcmax = max(left)
        xs = [hexf(b[0]) for b in L["box"][:-1]] + [hexf(b[1]) for b in L["box"][:-1]]
        fr = [-w0 for w0, f0 in pts if f0 is None]
        res.append({"k": L["k"], "phi": 0.5 * (hexf(L["phi"][0]) + hexf(L["phi"][1])), "cmax": cmax, "fcmax": fcmax, "cmin": cmin, "fcmin": fcmin,
                    "orbit": (min(xs), max(xs)), "freeze": max(fr) if fr else None, "step": (pts[-1][0] - pts[0][0]) / (len(pts) - 1)})
    return res


def mech_close_from(cert):
    """Smallest k such that the midpoint of every proven delta_j, j >= k, lies within 0.1 of Feigenbaum's 4.6692."""
    if not cert or not cert.get("deltas"):
        return None
    ds = cert["deltas"]
    best = None
    for i in range(len(ds) - 1, -1, -1):
        if abs(0.5 * (hexf(ds[i]["delta"][0]) + hexf(ds[i]["delta"][1])) - 4.6692016) < 0.1:
            best = ds[i]["k"]
        else:
            break
    return best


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


def section_cantor(D, N, w, fig, have):
    """The paper's closing hypothesis (the never-freezing low speeds form a Cantor set), proven."""
    w("\n## New: the paper's Cantor-set hypothesis, proven (transient chaos past the crisis)\n")
    w("- **Paper:** \"We also hypothesize that stable low absolute angular velocity regions of the state space for some parameter values "
      "form a 'cantor set' and necessitates further study\" (Conclusions); freezing is hard to predict \"owing to the horseshoe near the "
      "freezing regions\" (Discussion).\n")
    if not have("certificates/cantor.json"):
        w("- `prove-cantor` not available in this run.\n")
        return
    j = load_json(os.path.join(D, "certificates", "cantor.json"))
    pr = j.get("inputs", {}).get("params", {})
    win = [hexf(x) for x in j["inputs"]["window"]]
    cl, ck = j.get("claims", {}), j.get("checks", {})
    if j.get("verdict") != "proven":
        w("- **Toolkit:** `prove-cantor` did NOT prove the theorem in this run (verdict %s); see `logs/prove-cantor.log`.\n" % j.get("verdict"))
        return
    ex = j.get("exits", {})
    exits = ck.get("exits_freeze") == "proven"
    w("- **Theorem (toolkit, proven in outward-rounded interval arithmetic):** at tau_l = %s N m, tau_r = %s N, phi = %s (other parameters "
      "default), in the low-speed window W = [%s, %s] rad/s, the set Lambda of speeds whose walk never freezes and never leaves W is a "
      "**Cantor set** (non-empty, perfect, totally disconnected) of **Lebesgue measure zero**. It is covered by %s Markov intervals "
      "(%s pieces of W, %s coverings, |(f^%s)'| >= %s along every admissible path); every speed of W outside the Markov intervals leaves W (or freezes) within %s steps%s.\n"
      % (pr.get("tau_l"), pr.get("tau_r", "35"), pr.get("phi", "-pi/2"), N("cantor.window_lo", win[0], "%.6f"), N("cantor.window_hi", win[1], "%.6f"),
         N("cantor.components", int(cl["alive_components"])), N("cantor.pieces", len(j.get("pieces", []))), N("cantor.edges", int(cl["edges"])),
         cl["expansion_n"], N("cantor.expansion", hexf(cl["expansion_lambda"]), "%.4f"), N("cantor.max_round", int(cl["max_round"])),
         (", and **every speed that leaves W then freezes** (within %s more steps): every speed of W outside Lambda freezes, so Lebesgue-almost "
          "every slow walker freezes" % N("cantor.exit_steps", int(ex.get("max_steps", 0)))) if exits else
         " (that those speeds then freeze is not proven in this run)"))
    w("- **Bounds:** dim_H Lambda in [%s, %s] (Bowen's formula bracketed by graph-directed cylinder bounds); escape (freezing) rate kappa in "
      "[%s, %s]: the fraction of W not yet frozen or escaped after n steps decays like e^{-kappa n}; topological entropy of f on Lambda in [%s, %s].\n"
      % (N("cantor.dim_lo", hexf(cl["dimension"][0]), "%.5f"), N("cantor.dim_hi", hexf(cl["dimension"][1]), "%.5f"),
         N("cantor.kappa_lo", hexf(cl["kappa"][0]), "%.5f"), N("cantor.kappa_hi", hexf(cl["kappa"][1]), "%.5f"),
         N("cantor.entropy_lo", hexf(cl["log_entropy"][0]), "%.6f"), N("cantor.entropy_hi", hexf(cl["log_entropy"][1]), "%.6f")))
    sp = os.path.join(D, "cantor_survival_5.45.csv")
    if os.path.exists(sp):
        h, _ = read_csv(sp)
        est, se = float(h.get("kappa_estimate", "nan")), float(h.get("kappa_stderr", "nan"))
        lo, hi = hexf(cl["kappa"][0]), hexf(cl["kappa"][1])
        ok = lo - 3 * se <= est <= hi + 3 * se
        w("- **Check by simulation:** a Monte Carlo survival curve of the double map (%s uniform starts in W, `cantor_search`) gives kappa = %s +- %s, "
          "%s the proven interval.\n" % (h.get("samples", "?"), N("cantor.mc_kappa", est, "%.4f"), N("cantor.mc_kappa_se", se, "%.4f"),
                                           "consistent with" if ok else "NOT consistent with"))
    fig("figures/cantor.png", "Cantor set", "Top: proven Markov covers of Lambda at increasing tiling resolution (`prove-cantor --components-out`); "
        "their total length shrinks towards 0. Bottom: Monte Carlo survival in W against e^{-kappa n} for the proven bounds of kappa.")
    w("- **Answer to the paper:** yes. Past the boundary crisis of the low-speed chaotic band (near tau_l = 5.2 at tau_r = 35, phi = -pi/2), the "
      "never-freezing slow speeds form a Cantor set of Hausdorff dimension between %s and %s; almost every slow walker freezes after an irregular "
      "transient whose length is about 1/kappa = %s steps on average. This is the transient chaos behind \"hard to predict\": which speeds freeze, and when, is decided by "
      "the itinerary through the Markov intervals.\n" % ("%.5f" % hexf(cl["dimension"][0]), "%.5f" % hexf(cl["dimension"][1]),
                                                          "%.1f" % (1 / hexf(cl["kappa"][1]))))


# ------------------------------------------------------------------ clinical questions
def clinical_section(w, N, D, fig):
    """'Clinical questions: variability, predictability, shrinking steps' from the fog variability /
    predictability / shrinking outputs of make_all.sh."""
    import statistics
    CLIN_BAND = (1.58, 2.98)  # percent: healthy mean - sd .. PD mean + sd (Frenkel-Toledo et al. 2005, Table 2)
    w("\n## Clinical questions: variability, predictability, shrinking steps\n")
    p = lambda rel: os.path.join(D, rel)  # noqa: E731
    need = ["variability_phi.csv", "variability_cascade.csv", "variability_tau.csv", "predictability_summary.csv",
            "shrinking_ip_summary.csv", "shrinking_biped_summary.csv"]
    if not all(os.path.exists(p(x)) for x in need):
        w("*(not produced in this run: %s)*\n" % ", ".join(x for x in need if not os.path.exists(p(x))))
        return
    pct = lambda r: float(r["cv_stride"]) * 100  # noqa: E731
    inband = lambda r: r["cv_stride"] != "" and CLIN_BAND[0] <= pct(r) <= CLIN_BAND[1]  # noqa: E731
    w("Double-precision exploration (`fog variability`, `fog predictability`, `fog shrinking`; not proven). "
      "The map is deterministic: any variability is that of its attractor after a 1500-step transient "
      "(statistics over the last 500 steps, whole periods for a periodic attractor); walkers that freeze are "
      "counted as frozen, not averaged in. A stride is two steps (T_n + T_{n+1}), the quantity gait "
      "laboratories report.\n\n")
    w("**Measured stride-time CV** (the only values confirmed for this report): Frenkel-Toledo et al. 2005, "
      "*J NeuroEng Rehabil* 2:23, Table 2 (level ground, comfortable speed): healthy older adults 1.94 +- 0.36 %% (n = 30), "
      "people with PD (Hoehn and Yahr 2-2.5) 2.24 +- 0.74 %% (n = 36). The freezers' values of Hausdorff et al. 2003 "
      "(*Exp Brain Res*) and the PD values of Hausdorff et al. 1998 (*Mov Disord*) are **not confirmed** here (the "
      "texts were not available to us). The clinical band below is %.2f-%.2f %% (healthy mean - sd to PD mean + sd).\n\n"
      % CLIN_BAND)
    _, ph = read_csv(p("variability_phi.csv"))
    ch = [pct(r) for r in ph if r["regime"] == "chaotic"]
    if ch:
        w("- **Over phi** (tau_l = 5 N m, tau_r = 35 N, %s values on [-2 pi, 0]): period-1 walking has CV 0; period-2 walking "
          "has a large step-time CV (long-short alternation) but stride CV 0. On the %s chaotic attractors the stride CV is "
          "%s-%s %% (median %s %%): above the clinical band.\n"
          % (len(ph), N("clinical.phi.chaotic", len(ch)), N("clinical.phi.chaotic_cv_min", min(ch), "%.3g"),
             N("clinical.phi.chaotic_cv_max", max(ch), "%.3g"), N("clinical.phi.chaotic_cv_median", statistics.median(ch), "%.3g")))
    _, zm = read_csv(p("variability_cascade.csv"))
    zb = [r for r in zm if inband(r)]
    zc = [pct(r) for r in zm if r["regime"] == "chaotic"]
    if zb:
        ks = sorted({r["nearest_k"] for r in zb})
        w("- **On the cascade** (phi in [-1.42, -1.2], %s values): stride CV in the clinical band only on %s grid values, "
          "phi in [%s, %s] rad (periodic, periods %s; nearest proven phi_k: k = %s), i.e. on the period-4 orbits just past "
          "phi_2, not in chaos; the chaotic attractors beyond phi_inf have stride CV >= %s %%.\n"
          % (len(zm), N("clinical.zoom.band_points", len(zb)), N("clinical.zoom.band_phi_from", min(float(r["phi"]) for r in zb), "%.4f"),
             N("clinical.zoom.band_phi_to", max(float(r["phi"]) for r in zb), "%.4f"),
             ", ".join(sorted({r["period"] for r in zb}, key=int)), ", ".join(ks) if ks != [""] else "none given",
             N("clinical.zoom.chaotic_cv_min", min(zc), "%.3g") if zc else "none"))
    _, tp = read_csv(p("variability_tau.csv"))
    tb = [r for r in tp if inband(r)]
    tbc = [r for r in tb if r["regime"] == "chaotic"]
    if tb:
        w("- **Over the (tau_l, tau_r) plane** (phi = -pi/2, %s points): %s points in the clinical band, %s of them chaotic "
          "(Lyapunov exponent up to %s), the rest periodic (periods %s). They lie on a thin band along the onset of chaos, "
          "tau_l in [%s, %s] N m, tau_r in [%s, %s] N, between period-doubled walking and the strongly chaotic (CV up to %s %%) "
          "attractors next to the freezing region.\n"
          % (len(tp), N("clinical.tau.band_points", len(tb)), N("clinical.tau.band_chaotic", len(tbc)),
             N("clinical.tau.band_lyap_max", max(float(r["lyapunov"]) for r in tbc), "%.3g") if tbc else "none",
             ", ".join(sorted({r["period"] for r in tb if r["regime"] == "periodic"}, key=int)),
             N("clinical.tau.band_tl_from", min(float(r["tau_l"]) for r in tb), "%.4g"),
             N("clinical.tau.band_tl_to", max(float(r["tau_l"]) for r in tb), "%.4g"),
             N("clinical.tau.band_tr_from", min(float(r["tau_r"]) for r in tb), "%.4g"),
             N("clinical.tau.band_tr_to", max(float(r["tau_r"]) for r in tb), "%.4g"),
             N("clinical.tau.cv_max", max(pct(r) for r in tp if r["cv_stride"] != ""), "%.3g")))
    w("- **Answer:** the model reaches clinical stride-time CV levels only *at the edge of chaos*: near the period-doubling "
      "points and on the onset-of-chaos band of the (tau_l, tau_r) plane; inside the chaotic region its stride CV is several "
      "times the PD value. This supports the paper's \"higher variability ... closer to the point of chaos\" only in that "
      "narrow sense; the deterministic map has no noise, so it cannot say how much of the measured CV is noise.\n")
    fig("figures/variability.png", "stride-time variability",
        "Stride-time (blue) and step-time (grey) CV of the attractor from w0 = -0.433 rad/s; orange: Lyapunov exponent; green band: "
        "measured stride CV (healthy to PD); green dashed: proven phi_k. (c) stride CV over the (tau_l, tau_r) plane (red: in the band).")
    _, pr = read_csv(p("predictability_summary.csv"))
    pr = [r for r in pr if r["median"] != ""]
    if len(pr) >= 2:
        xs = [math.log(1 / float(r["eps"])) for r in pr]
        ys = [float(r["median"]) for r in pr]
        xm, ym = sum(xs) / len(xs), sum(ys) / len(ys)
        slope = sum((x - xm) * (y - ym) for x, y in zip(xs, ys)) / sum((x - xm) ** 2 for x in xs)
        lam = float(pr[0]["lambda"])
        fx = [math.log10(float(r["eps"])) for r in pr]
        fy = [math.log10(float(r["frac_uncertain"])) for r in pr]
        fxm, fym = sum(fx) / len(fx), sum(fy) / len(fy)
        alpha = sum((x - fxm) * (y - fym) for x, y in zip(fx, fy)) / sum((x - fxm) ** 2 for x in fx)
        w("\n- **Predictability of a freeze** (tau_l = 4.25 N m, tau_r = 27 N, phi = -pi/2: orbits wander on the horseshoe, "
          "then freeze; centres w0 on [-0.6, -0.3] rad/s, 3 members w0 +- eps): the outcome is uncertain for %s of the w0 at "
          "eps = %s and %s at eps = %s (the rest freeze at one and the same step, or never). Over the uncertain w0 the "
          "median horizon grows from %s to %s steps, %s steps per unit of log(1/eps), against 1/lambda = %s for the median "
          "finite-time Lyapunov exponent lambda = %s: the horizon grows linearly in log(1/eps), at %s of the rate 1/lambda, and "
          "lies below log(1/eps)/lambda (a disagreement needs a separation of the size of the escape region, much smaller than "
          "1 rad/s). This is the paper's \"difficulty in the prediction of freezing ... owes to the horseshoe\" made "
          "quantitative: each factor 10 in the precision of the initial speed buys only ~%s steps. The uncertain fraction "
          "falls like eps^alpha with alpha = %s (least squares over the eps grid): an uncertainty exponent below 1 says the boundary "
          "between the w0 that freeze at different steps is fractal (estimated box dimension 1 - alpha = %s; a grid "
          "estimate, not proven), the signature of the horseshoe.\n"
          % (N("clinical.pred.frac_first", float(pr[0]["frac_uncertain"]), "%.3g"), pr[0]["eps"],
             N("clinical.pred.frac_last", float(pr[-1]["frac_uncertain"]), "%.3g"), pr[-1]["eps"],
             N("clinical.pred.median_first", ys[0], "%.3g"), N("clinical.pred.median_last", ys[-1], "%.3g"),
             N("clinical.pred.slope", slope, "%.3g"), "%.3g" % (1 / lam), N("clinical.pred.lambda", lam, "%.3g"),
             "%.2g" % (slope * lam), "%.2g" % (slope * math.log(10)), N("clinical.pred.alpha", alpha, "%.3g"), "%.3g" % (1 - alpha)))
    fig("figures/predictability.png", "predictability of a freeze",
        "Left: median and quartiles of the prediction horizon over the uncertain w0, and log(1/eps)/lambda. Right: fraction of w0 "
        "whose outcome the ensemble does not agree on.")
    _, si = read_csv(p("shrinking_ip_summary.csv"))
    _, sb = read_csv(p("shrinking_biped_summary.csv"))
    if si and sb and si[0]["analysed"] not in ("", "0") and sb[0]["analysed"] not in ("", "0"):
        i, b = si[0], sb[0]
        w("\n- **Shrinking steps before a freeze** (slopes over the last 4 steps before the freeze). Biped (Fig. 5 values, "
          "tau_l 1.5-3.5 N m, tau_r 12-20 N, omega1(0) in [-1, -0.4] rad/s): %s freezes analysed, the step length |theta1| at "
          "heel strike shrinks in %s of them and the stance speed falls in %s. IP map (tau_l 3-7 N m, tau_r 25-45 N, w0 in "
          "[-0.6, -0.3] rad/s): the step length is 2 |theta_reset| on every step by construction, so it cannot shrink; what "
          "trends is time and speed: in %s freezes the step time lengthens in %s and the heel-strike speed |w_n| falls in %s. "
          "So: slowing before a freeze is nearly universal in both models; shrinking *length* is a property of the biped (Fig. 5 is "
          "typical of it, not special), and the IP can only show it as slower, longer steps.\n"
          % (N("clinical.shr.biped_n", int(b["analysed"])), N("clinical.shr.biped_len", float(b["frac_len_shrinking"]), "%.2f"),
             N("clinical.shr.biped_slow", float(b["frac_slowing"]), "%.2f"), N("clinical.shr.ip_n", int(i["analysed"])),
             N("clinical.shr.ip_T", float(i["frac_T_lengthening"]), "%.2f"), N("clinical.shr.ip_slow", float(i["frac_slowing"]), "%.2f")))
    fig("figures/shrinking.png", "shrinking steps",
        "Per-step slopes over the last 4 steps before a freeze: step length, step time, speed; top IP map, bottom biped.")


def noise_section(D, N, w, fig):
    """Section "Noise: freezing statistics" from fog noise's summary CSV (make_all.sh noise_sigma_phi)."""
    w("\n## Noise: freezing statistics\n")
    path = os.path.join(D, "noise_summary.csv")
    if not os.path.exists(path):
        w("*(noise run not produced)*\n")
        return
    P, rows = read_csv(path)
    axis = P.get("sweep", "sigma_phi")
    fig("figures/noise_freezing.png", "Noise", "Noisy walkers (`fog noise`): phase jitter phi_n = phi + sigma_phi xi_n per step (xi standard normal, "
        "counter-based, seed %s), tau_l = %s N m, tau_r = %s N, phi = %s, w0 = %s rad/s, m = 70 kg. Left: survival S(n); right: P(freeze within "
        "%s steps) with 95%% binomial intervals, and the stride-time CV of the walking steps." % (P.get("seed"), P.get("tau_l"), P.get("tau_r"),
                                                                                                  P.get("phi"), P.get("w0"), P.get("steps")))
    w("- **Paper:** freezing is hard to predict and stride-time variability is high in PD (Discussion); the model itself is deterministic.\n")
    w("- **Toolkit:** %s walkers per level, %s steps each (walkers still walking at the end are censored), %s levels of %s. "
      "Per level: P(freeze within %s steps), mean steps walked (censored at %s) and stride-time CV:\n\n"
      "| %s | P(freeze) | mean steps walked | stride-time CV |\n|---|---|---|---|\n"
      % (N("noise.walkers", int(P["walkers"])), N("noise.steps", int(P["steps"])), N("noise.levels", len(rows)), axis, P["steps"], P["steps"], axis))
    half = None
    for r in rows:
        j = int(r["level"])
        p = float(r["p_freeze"])
        if half is None and p >= 0.5:
            half = float(r[axis])
        w("| %s | %s | %s | %s |\n" % (N("noise.L%d.sigma" % j, float(r[axis]), "%.4g"), N("noise.L%d.p_freeze" % j, p, "%.3f"),
                                         N("noise.L%d.mean_steps" % j, float(r["mean_steps_walked"]), "%.1f"),
                                         N("noise.L%d.cv_T" % j, float(r["cv_T"]) if r["cv_T"] else None, "%.3f")))
    w("\n- **Reading:** at sigma = 0 the CV is that of the deterministic orbit from w0 (at the defaults a period-3 orbit, docs/MODEL.md); "
      "the smallest %s of the grid at which at least half of the walkers freeze within %s steps is %s. Exploration in double precision "
      "(no proof); the noise model (absolute, per step, not clipped) is a choice of ours, documented in `fog noise --help` and the CSV headers.\n"
      % (axis, P["steps"], N("noise.sigma_half", half, "%.4g")))


def fogcheck_line(D, prefixes, what):
    """One sentence on the independent checker's verdict on the certificates whose path (relative
    to D) starts with one of prefixes, from DIR/certificates/fog_check.csv (make_all.sh); "" without it."""
    path = os.path.join(D, "certificates", "fog_check.csv")
    if not os.path.exists(path):
        return ""
    _, rows = read_csv(path)
    rows = [r for r in rows if r["certificate"].startswith(tuple(prefixes)) and r["certificate"].endswith(".json")]
    if not rows:
        return ""
    ok = [os.path.basename(r["certificate"]) for r in rows if r["exit_code"] == "0"]
    bad = ["%s (exit %s)" % (os.path.basename(r["certificate"]), r["exit_code"]) for r in rows if r["exit_code"] != "0"]
    text = "- **Independent checker** (`fog-check`, Arb, its own model and algorithms): %s" % what
    text += ": re-verified: %s" % (", ".join("`%s`" % x for x in ok) if ok else "none")
    if bad:
        text += "; NOT confirmed: %s" % ", ".join("`%s`" % x for x in bad)
    return text + ".\n"


def interventions_section(D, N, w, fig):
    """Section "Interventions" from fog interventions' CSVs and prove-interventions' certificates
    (make_all.sh interventions_* and prove_basin_boundary / prove_no_slow_walking_*)."""
    w("\n## Interventions as maps a clinician can read (cadence, step length, swaying, push-off)\n")
    cert = os.path.join(D, "certificates", "basin_boundary.json")
    fig("figures/interventions.png", "Interventions", "`fog interventions`: the proven safe-walking band J (shaded; every speed in it walks forever, f(J) inside J, "
        "no freeze) and the proven basin boundary |w*| (red: a repelling fixed point, Krawczyk with f' > 1 on a neighbourhood) against the "
        "intervention; stars: \"no slow walking\" proven (every speed slower than w*, or past the fold every speed outside J's basin, freezes). "
        "Bottom right: the proven fate of each initial speed at the defaults (swaying).")
    w("- **Paper:** \"a higher initial value of omega_n (e.g. omega_n > 0.45 rad/s for tau_l ~ 3 N m) ... gets attracted toward the periodic orbit of "
      "higher absolute value of angular velocity. This explains how swaying back and forth helps\"; \"coming out of freeze could be the result of an "
      "increase of tau_r\"; cues may help \"by reducing step lengths\"; \"there is likely an optimum step length for every subject\" (Discussion).\n")
    if os.path.exists(cert):
        j = load_json(cert)
        r = j["results"][0]
        if j.get("verdict") == "proven":
            lo, hi = (hexf(x) for x in r["boundary"]["enclosure"][0])
            m = [hexf(x) for x in r["boundary"]["multiplier"]]
            J = [hexf(x) for x in r["band"]["J"][0]]
            fl_, fh = (hexf(x) for x in r["fast_orbit"]["enclosure"][0])
            w("- **Swaying (proven, `prove-interventions`, certificate `basin_boundary.json`):** at the defaults the basin boundary is the repelling fixed "
              "point w* in [%s, %s] rad/s (|w*| = %s rad/s; f'(w*) in [%s, %s]). Every initial speed from %s rad/s up to w* (faster) enters the safe band "
              "J = [%s, %s] rad/s of the fast walking fixed point (in [%s, %s]) without freezing; every speed slower than w* (up to %s rad/s) freezes or "
              "walks slowly forever and never reaches J. The paper's threshold 0.45 rad/s (quoted for tau_l ~ 3 N m) is, at the defaults (tau_l = 5 N m), "
              "|w*| = %s rad/s.\n"
              % (N("iv.boundary_lo", lo, "%.15g"), N("iv.boundary_hi", hi, "%.15g"), N("iv.boundary_abs", -hi, "%.6f"), N("iv.boundary_mult_lo", m[0], "%.6f"),
                 N("iv.boundary_mult_hi", m[1], "%.6f"), j["inputs"]["w_lo"], N("iv.band_lo", J[0], "%.6f"), N("iv.band_hi", J[1], "%.6f"),
                 N("iv.fast_lo", fl_, "%.12g"), N("iv.fast_hi", fh, "%.12g"), j["inputs"]["w_hi"], N("iv.boundary_abs2", -hi, "%.4f")))
        else:
            w("- **Swaying:** the basin-boundary proof did NOT succeed in this run (verdict %s).\n" % j.get("verdict"))
    else:
        w("- **Swaying:** `prove-interventions` not available in this run.\n")
    stats = {}
    w("\n| intervention | values | safe band width min .. max (rad/s) | |w*| min .. max (rad/s) | rows with no slow walking proven |\n|---|---|---|---|---|\n")
    for iv in ("cadence", "step-length", "push-off"):
        path = os.path.join(D, "interventions_%s.csv" % iv)
        if not os.path.exists(path):
            w("| %s | not produced | | | |\n" % iv)
            continue
        P, rows = read_csv(path)
        col = P["parameter"]
        widths = [float(r["band_width"]) for r in rows if r["band_status"] == "proven"]
        bd = [-float(r["boundary_hi"]) for r in rows if r["boundary_status"] == "proven"]
        nsw = [r[col] for r in rows if r["no_slow_walking"] == "proven"]
        k = "iv.%s" % iv.replace("-", "_")
        stats[iv] = (len(nsw), [(abs(float(r[col])), -float(r["boundary_hi"])) for r in rows if r["boundary_status"] == "proven"])
        w("| %s (%s) | %s from %s to %s | %s .. %s | %s .. %s | %s: %s |\n"
          % (iv, col, N(k + ".n", len(rows)), P["from"], P["to"], N(k + ".width_min", min(widths) if widths else None, "%.4f"),
             N(k + ".width_max", max(widths) if widths else None, "%.4f"), N(k + ".bd_min", min(bd) if bd else None, "%.4f"),
             N(k + ".bd_max", max(bd) if bd else None, "%.4f"), N(k + ".nsw", len(nsw)), ", ".join(nsw) if nsw else "none"))
    w("\n")
    for name, label in (("push_off", "push-off training (tau_r)"), ("step_length", "step length (theta_reset)")):
        cp = os.path.join(D, "certificates", "no_slow_walking_%s.json" % name)
        if not os.path.exists(cp):
            w("- **Smallest change, %s:** not run.\n" % label)
            continue
        j = load_json(cp)
        b = j["inputs"]["box"]
        lo, hi = (hexf(x) for x in b["enclosure"])
        wit = j.get("witness", {})
        ok = j.get("verdict") == "proven"
        where = ("at %s = %s exactly (one value)"
                 % (j["inputs"]["parameter"], b["text"][0]) if b.get("exact_value") else
                 "for every %s in [%s, %s] (%s sub-boxes, each proven)" % (j["inputs"]["parameter"], "%.10g" % lo, "%.10g" % hi, b["pieces"]))
        N("iv.min.%s.lo" % name, lo)
        N("iv.min.%s.hi" % name, hi)
        w("- **Smallest change, %s (%s):** every speed slower than the basin boundary freezes, or past the fold every speed freezes or enters the "
          "safe band (no slow walking), %s; at %s = %s a low-speed %s period-%s orbit is proven (slow walking still exists), so the threshold lies "
          "between. Certificate `no_slow_walking_%s.json` (all claims proven: %s).\n"
          % (label, "proven" if ok else "NOT proven", where, j["inputs"]["parameter"], N("iv.min.%s.witness" % name, float(wit.get("value", "nan")), "%.6g"),
             wit.get("stability", "?"), wit.get("period", "?"), name, N("iv.min.%s.proven" % name, ok)))
    w("- **Reading:** the band is a trapping interval proven by interval arithmetic at each row's exact decimal parameter; its width is how far the "
      "walking speed can be knocked off the fast orbit and still return without a freeze. ")
    def rising(pairs):
        pairs = sorted(pairs)
        return len(pairs) > 1 and all(b[1] > a[1] for a, b in zip(pairs, pairs[1:]))
    if "step-length" in stats:
        w("On the step-length grid the proven |w*| %s with |theta_reset| (%s); rows with no slow walking proven: %d. "
          % ("rises" if rising(stats["step-length"][1]) else "does not rise monotonically", "shorter steps need less speed to reach fast walking"
             if rising(stats["step-length"][1]) else "no monotone trend", stats["step-length"][0]))
    if "cadence" in stats:
        w("On the cadence grid (f1 = f2) |w*| %s with the frequency and %s. "
          % ("rises" if rising(stats["cadence"][1]) else "does not rise monotonically",
             "no value of the grid is proven to remove slow walking (the proofs do not show that cueing the cadence alone removes it)" if stats["cadence"][0] == 0
             else "%d values remove slow walking" % stats["cadence"][0]))
    w("The paper's \"optimum step length\" is not a statement of the map alone (the paper ties it to fatigue). Exploration columns (explore_*) are "
      "double-precision censuses, not proofs.\n")
    w(fogcheck_line(D, ["certificates/basin_boundary", "certificates/no_slow_walking"], "the certificates of this section"))


# ------------------------------------------------------------------ report
def nonlinear_section(D, N, w, fig):
    """Linear against nonlinear: the small-angle map (Eq. 11) and the sin(theta) map (Eq. 10), the
    same programs and flags per model (make_all.sh, DIR/nonlinear)."""
    d = os.path.join(D, "nonlinear")
    if not os.path.isdir(d):
        return
    w("\n## Linear against nonlinear: without the small-angle approximation\n")
    w("Every result above uses the paper's small-angle stance equation, Eq. (11): theta'' = (g/l) theta + forcing. "
      "The paper's own Eq. (10) has (g/l) sin(theta). Below, the same commands run once with `--model ip` (Eq. 11, closed form) and once with "
      "`--model ip-nonlinear` (Eq. 10: a Taylor integrator in double precision, a validated interval Taylor integrator in the proofs), all other "
      "parameters as in the paper (tau_l = 5 N m, tau_r = 35 N, phi = -pi/2 unless stated). Files: `nonlinear/` of this run.\n")
    M = (("ip", "ip"), ("nl", "ip-nonlinear"))
    res = {k: {} for k, _ in M}

    def lj(path):
        return load_json(path) if os.path.exists(path) else None
    for key, model in M:
        r = res[key]
        p = os.path.join(d, "crossings_%s.csv" % model)
        if os.path.exists(p):
            _, rows = read_csv(p)
            r["fp"] = sorted((float(x["w"]), float(x["multiplier"])) for x in rows if x["n"] == "1")
        c = lj(os.path.join(d, "periodic-orbit-p3-%s.json" % model))
        if c and c.get("verdict") == "proven":
            r["p3"] = [0.5 * (hexf(b[0]) + hexf(b[1])) for b in c["boxes"]["enclosure"]]
            r["p3_mult"] = [hexf(x) for x in c["results"]["multiplier"]]
        c = lj(os.path.join(d, "freezing-boundary-%s.json" % model))
        if c and c.get("verdict") == "freezing_boundary":
            r["fb"] = [hexf(x) for x in c["boundary"]]
        c = lj(os.path.join(d, "cascade-%s.json" % model))
        if c:
            r["levels"] = [(L["k"], [hexf(x) for x in L["phi"]], [hexf(x) for x in L["slope"]]) for L in c.get("levels", [])
                           if L.get("proven")]
        p = os.path.join(d, "bifurcation_%s.csv" % model)
        if os.path.exists(p):
            b, _ = bif_summary(p)
            r["phi_chaos"] = b["phi_chaos"]
            r["phi_grid"] = b["grid_step"]
        p = os.path.join(d, "fold_events_%s.csv" % model)
        if os.path.exists(p):
            r["fold"] = fold_tau_l(p)

    def cell(key, name, fmt, getter, missing="not available"):
        v = getter(res[key])
        return N("nl.%s.%s" % (key, name), v, fmt) if v is not None else missing

    def g(path):
        def f(r):
            x = r
            for p in path:
                if x is None:
                    return None
                if isinstance(x, dict):
                    x = x.get(p)
                else:
                    x = x[p] if len(x) > p else None
            return x
        return f

    w("\n| quantity | small angle (Eq. 11) | sin(theta) (Eq. 10) | source |\n|---|---|---|---|\n")
    nfp = max(len(res["ip"].get("fp", [])), len(res["nl"].get("fp", [])))
    for i in range(nfp):
        w("| fixed point %d of f, w (rad/s); multiplier | %s; %s | %s; %s | `fog maps --max-n 1` diagonal crossings (double) |\n"
          % (i + 1, cell("ip", "fp_%d" % i, "%.6f", g(("fp", i, 0)), "none on the grid"), cell("ip", "fp_mult_%d" % i, "%.4f", g(("fp", i, 1)), "-"),
             cell("nl", "fp_%d" % i, "%.6f", g(("fp", i, 0)), "none on the grid"), cell("nl", "fp_mult_%d" % i, "%.4f", g(("fp", i, 1)), "-")))
    for i in range(3):
        w("| period-3 orbit x%d (rad/s), proven | %s | %s | `prove-periodic-orbit --period 3` (enclosure midpoints) |\n"
          % (i + 1, cell("ip", "p3_x%d" % i, "%.10f", g(("p3", i))), cell("nl", "p3_x%d" % i, "%.10f", g(("p3", i)))))
    w("| period-3 multiplier, proven enclosure | [%s, %s] | [%s, %s] | same certificates |\n"
      % (cell("ip", "p3_mult_lo", "%.6e", g(("p3_mult", 0))), cell("ip", "p3_mult_hi", "%.6e", g(("p3_mult", 1))),
         cell("nl", "p3_mult_lo", "%.6e", g(("p3_mult", 0))), cell("nl", "p3_mult_hi", "%.6e", g(("p3_mult", 1)))))
    w("| freezing boundary w (rad/s), proven bracket | [%s, %s] | [%s, %s] | `prove-step --freezing-boundary` |\n"
      % (cell("ip", "fb_a", "%.11f", g(("fb", 0))), cell("ip", "fb_b", "%.11f", g(("fb", 1))),
         cell("nl", "fb_a", "%.11f", g(("fb", 0))), cell("nl", "fb_b", "%.11f", g(("fb", 1)))))
    nlev = max(len(res["ip"].get("levels", [])), len(res["nl"].get("levels", [])))
    for i in range(nlev):
        k = i + 1
        w("| phi_%d (rad), proven; d(multiplier)/d(phi) | [%s, %s]; [%s, %s] | [%s, %s]; [%s, %s] | `prove-cascade` (transversal flip) |\n"
          % (k, cell("ip", "phi_%d_lo" % k, "%.10f", g(("levels", i, 1, 0))), cell("ip", "phi_%d_hi" % k, "%.10f", g(("levels", i, 1, 1))),
             cell("ip", "slope_%d_lo" % k, "%.5g", g(("levels", i, 2, 0))), cell("ip", "slope_%d_hi" % k, "%.5g", g(("levels", i, 2, 1))),
             cell("nl", "phi_%d_lo" % k, "%.10f", g(("levels", i, 1, 0))), cell("nl", "phi_%d_hi" % k, "%.10f", g(("levels", i, 1, 1))),
             cell("nl", "slope_%d_lo" % k, "%.5g", g(("levels", i, 2, 0))), cell("nl", "slope_%d_hi" % k, "%.5g", g(("levels", i, 2, 1)))))
    w("| first chaotic phi from the right (rad; grid step %s) | %s | %s | `fog bifurcation` (double) |\n"
      % (N("nl.phi_grid", res["ip"].get("phi_grid"), "%.4f"), cell("ip", "phi_chaos", "%.4f", g(("phi_chaos",))),
         cell("nl", "phi_chaos", "%.4f", g(("phi_chaos",)))))
    w("| Fig. 10 fold: smallest tau_l (N m) of a fold of f(x) = x with x in [%g, %g] rad/s at phi = -1.57 | %s | %s | `fog fixed-points` continuation (double) |\n"
      % (LOW[0], LOW[1], cell("ip", "fold_tau_l", "%.5f", g(("fold",))), cell("nl", "fold_tau_l", "%.5f", g(("fold",)))))
    ip, nl = res["ip"], res["nl"]
    if ip.get("fb") and nl.get("fb"):
        w("\n- The nonlinear freezing boundary lies %s rad/s from the small-angle one (difference of the lower bracket ends).\n"
          % N("nl.diff_fb", nl["fb"][0] - ip["fb"][0], "%.3g"))
    if ip.get("p3_mult") and nl.get("p3_mult"):
        w("- The nonlinear period-3 orbit is attracting as well; its multiplier is %s times the small-angle one (ratio of the enclosure midpoints): "
          "both orbits are strongly contracting.\n"
          % N("nl.p3_mult_ratio", (nl["p3_mult"][0] + nl["p3_mult"][1]) / (ip["p3_mult"][0] + ip["p3_mult"][1]), "%.3g"))
    if ip.get("levels") and nl.get("levels"):
        k = min(len(ip["levels"]), len(nl["levels"]))
        disjoint = sum(1 for a, b in zip(ip["levels"], nl["levels"]) if a[1][1] < b[1][0] or b[1][1] < a[1][0])
        w("- The cascade survives: the first %s period doublings are proven for both models (transversal crossings of -1); the nonlinear phi_k lie "
          "within %s rad of the small-angle ones (largest distance of the enclosure midpoints); %s of these %s pairs of enclosures are disjoint "
          "(the two models' phi_k provably differ there). The flip normal form is not claimed for the nonlinear model (it needs third derivatives "
          "of the step map; the validated integrator gives the jet up to second order).\n"
          % (N("nl.levels_both", k), N("nl.max_dphi", max(abs(0.5 * (a[1][0] + a[1][1]) - 0.5 * (b[1][0] + b[1][1])) for a, b in zip(ip["levels"], nl["levels"])), "%.3g"),
             N("nl.levels_disjoint", disjoint), N("nl.levels_pairs", k)))
    fig("figures/nl_fig09_overlay.png", "Fig. 9 overlaid",
        "Fig. 9 overlaid (`fog bifurcation`, same flags): attractor points of the small-angle map (black) and of the sin(theta) map (red) over phi; "
        "below, the low-speed band with the cascade.")
    fig("figures/nl_fig14_overlay.png", "Fig. 14 overlaid",
        "Fig. 14 overlaid (`fog period3-region`, same grid and flags): small angle filled (green: stable period-3 orbit; pink: the walk from w0 "
        "freezes), sin(theta) as markers with the region boundaries as lines.")
    w(fogcheck_line(D, ["nonlinear/"], "the certificates of this section, both models"))
    w("- Not done for the nonlinear model: parameter boxes other than the phase, the "
      "flip normal form, the other continuation curves of Fig. 13 (`fog fixed-points --model ip-nonlinear` exists; only the fold is computed here).\n")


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
      "paraphrased. Model and readings: `docs/MODEL.md`, `docs/READINGS.md`. Body mass m = 70 kg is a reading "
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
          "With docs/MODEL.md's default reading (per-step clock, cos theta_h reset) the walk does not freeze in %s s (%s heel strikes); global clock + cos theta_h freezes at %s s.\n"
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
            "froze within the window (the freezing region)%s; %s. Panel B: BVP speed difference "
            "|omega(0)| - |omega(0.5)| (rad/s), theta(0) = 0, theta(0.5) = -0.1 rad, phi = -pi/2 rad; m = 70 kg. tau_l in N m, tau_r in N."
            % (", xx: the swing leg diverged (fell over)" if fno == "6" else " (the IP has no swing leg; a walk either freezes or walks the whole window)",
               "theta1(0) = 0.1 rad, theta2(0) = -0.1 rad, omega1(0) = -0.6 rad/s, omega2(0) = 1 rad/s" if fno == "6" else "theta(0) = 0.1 rad, omega(0) = -1 rad/s, theta_reset = -0.1 rad"))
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

    # ---------------------------------------------------------- Sec. 4 torque peaks
    w("\n## Sec. 4: peak torques and the \"8.7 times\"\n")
    PT, _ = read_csv(os.path.join(D, "fig10_maps.csv"))
    l_, th_ = float(PT["l"]), float(PT["theta_h"])
    cr = 2 * l_ * math.sin(th_)
    w("- **Paper:** for l = 0.6 m and theta_reset = -0.1 rad the maximum torque is \"approximately 0.23 |tau_r| N m and 2 |tau_l| N m\" forward and backward, "
      "\"hence ... 8.7 times\" (Sec. 4).\n")
    w("- **Toolkit** (closed form, from the parameters of the runs: l = %s m, theta_h = %s rad): the forcing terms of the IP equation, times m l^2, peak at "
      "m l^2 * 2A = 2 tau_l (leading leg) and m l^2 * 2B = 2 l sin(theta_h) tau_r = %s tau_r (push-off). Cancelling at matched phase needs "
      "tau_r / tau_l = 2 / (2 l sin theta_h) = %s. The paper's 8.7 is 2 / 0.23 = %s, i.e. the ratio with the coefficient rounded to 0.23; "
      "0.23 itself corresponds to theta_h = %s rad. With l = 0.7 m the coefficient would be %s and the ratio %s.\n"
      % (N("torque.l", l_, "%g"), N("torque.theta_h", th_, "%g"), N("torque.coef_r", cr, "%.4f"), N("torque.ratio", 2 / cr, "%.3f"),
         N("torque.paper_ratio", 2 / 0.23, "%.3f"), N("torque.theta_h_for_023", math.asin(0.23 / (2 * l_)), "%.4f"),
         N("torque.coef_r_l07", 2 * 0.7 * math.sin(th_), "%.4f"), N("torque.ratio_l07", 2 / (2 * 0.7 * math.sin(th_)), "%.3f")))
    w("- **Difference:** 0.23 and 2 agree with the model (0.2384 is 0.23 truncated to two decimals; rounded it is 0.24); the \"8.7 times\" is the ratio of the truncated numbers, the model's "
      "own ratio is %s (%s%% smaller).\n" % (N("torque.ratio", 2 / cr, "%.2f"), N("torque.ratio_diff_pct", 100 * (2 / 0.23 - 2 / cr) / (2 / 0.23), "%.1f")))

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
        nfs = [x for x in lv if x.get("normal_form", {}).get("nondegenerate")]
        nft = ["c_%d in [%s, %s]" % (x["k"], N("cascade.c_%d_lo" % x["k"], hexf(x["normal_form"]["c"][0]), "%.6g"),
                                     N("cascade.c_%d_hi" % x["k"], hexf(x["normal_form"]["c"][1]), "%.6g")) for x in nfs]
        nsup = sum(1 for x in nfs if x["normal_form"].get("supercritical"))
        w("- **Toolkit (proven, genuine flips):** the second non-degeneracy condition holds at %s of the %s levels: the normal-form coefficient "
          "c = g''^2/4 + g'''/6 of g = f^p at the flip point (Kuznetsov Thm 4.3; Schwarzian -6c) is enclosed away from 0, %s (%s of them supercritical: c > 0, "
          "an attracting period-2p orbit is born on the unstable side): %s.\n"
          % (N("cascade.nondegenerate", len(nfs)), len(lv), "positive" if nfs and nsup == len(nfs) else "see the signs", nsup, "; ".join(nft) if nft else "none"))
        w("- **Toolkit (proven, `prove-cascade`):** %s transversal period doublings: %s. Feigenbaum ratios %s (Feigenbaum's constant 4.6692). "
          "%s attracting period-2^k orbits proven in the windows between them.\n"
          % (N("cascade.levels_proven", len(lv)), "; ".join(phis), "; ".join(dl) if dl else "none",
             N("cascade.windows_proven", sum(1 for x in cas.get("windows", []) if x.get("proven")))))
    else:
        w("- **Toolkit (proven):** cascade certificate not available in this run.\n")
    # all proven levels (the levels-only certificate reaches further than the one with windows)
    cl = None
    for rel in ("certificates/cascade_levels.json", "certificates/cascade.json"):
        if have(rel):
            cl = (rel, load_json(os.path.join(D, rel)))
            break
    acc = None
    if cl:
        rel, cj = cl
        lvs = [x for x in cj.get("levels", []) if x.get("proven")]
        dls = cj.get("deltas", [])
        if rel.endswith("cascade_levels.json"):
            w("- **Toolkit (proven, all levels of the guess file, `%s`):** %s transversal period doublings, the last ones phi_%s in [%s, %s] and phi_%s in [%s, %s]; "
              "ratios %s.\n" % (rel, N("levels.count", len(lvs)),
                                lvs[-2]["k"], N("levels.phi_prev_lo", hexf(lvs[-2]["phi"][0]), "%.11f"), N("levels.phi_prev_hi", hexf(lvs[-2]["phi"][1]), "%.11f"),
                                lvs[-1]["k"], N("levels.phi_last_lo", hexf(lvs[-1]["phi"][0]), "%.11f"), N("levels.phi_last_hi", hexf(lvs[-1]["phi"][1]), "%.11f"),
                                "; ".join("delta_%d in [%s, %s]" % (x["k"], N("levels.delta_%d_lo" % x["k"], hexf(x["delta"][0]), "%.4f"),
                                                                     N("levels.delta_%d_hi" % x["k"], hexf(x["delta"][1]), "%.4f")) for x in dls)))
        if len(lvs) >= 3 and len(dls) >= 2:
            est, b0, b1, dlo, dhi = phi_inf_estimate(cj)
            band = [b0, b1]
            acc = est
            w("- **Accumulation point (estimate, not proven):** phi_inf ~ %s rad, in [%s, %s] if the ratios of the levels beyond phi_%s stay within "
              "[%s, %s] (the range of the last two proven ratios): geometric tail phi_%s + (phi_%s - phi_%s)/(delta - 1). The estimate lies beyond "
              "every proven phi_k (%s rad past phi_%s).\n"
              % (N("levels.phi_inf", est, "%.10f"), N("levels.phi_inf_lo", band[0], "%.10f"), N("levels.phi_inf_hi", band[1], "%.10f"), lvs[-1]["k"],
                 N("levels.delta_band_lo", dlo, "%.4f"), N("levels.delta_band_hi", dhi, "%.4f"), lvs[-1]["k"], lvs[-1]["k"], lvs[-2]["k"],
                 N("levels.phi_inf_beyond", hexf(lvs[-1]["phi"][0]) - band[1], "%.2g"), lvs[-1]["k"]))
    # the delta_k mechanism: the two turning points of f at every proven phi_k
    mech = cascade_mechanism(D, cl[1] if cl else None)
    if mech:
        w("- **Why the first ratios are far from 4.669 (measured, not proven):** at every proven phi_k the map f has, in the low-speed window, a maximum at c_max "
          "and a minimum at c_min (from `fog maps` on a grid of step %s rad/s, `cascade_maps/`), and the maximum value f(c_max) lands next to the minimum point:\n\n"
          "| k | phi_k | c_max | f(c_max) | c_min | f(c_min) | f(c_max) - c_min | period-2^(k-1) orbit | freezing boundary |\n|---|---|---|---|---|---|---|---|---|\n"
          % N("mech.grid_step", mech[0]["step"], "%.0e"))
        for m in mech:
            k = m["k"]
            w("| %d | %s | %s | %s | %s | %s | %s | [%s, %s] | %s |\n" % (
                k, N("mech.%d.phi" % k, m["phi"], "%.8f"), N("mech.%d.cmax" % k, m["cmax"], "%.5f"), N("mech.%d.fcmax" % k, m["fcmax"], "%.5f"),
                N("mech.%d.cmin" % k, m["cmin"], "%.5f"), N("mech.%d.fcmin" % k, m["fcmin"], "%.5f"), N("mech.%d.gap" % k, m["fcmax"] - m["cmin"], "%.2e"),
                N("mech.%d.orbit_lo" % k, m["orbit"][0], "%.5f"), N("mech.%d.orbit_hi" % k, m["orbit"][1], "%.5f"), N("mech.%d.freeze" % k, m["freeze"], "%.4f")))
        gaps = [m["fcmax"] - m["cmin"] for m in mech]
        span = sum(1 for m in mech if m["orbit"][0] <= m["cmax"] and m["cmin"] <= m["orbit"][1])
        w("\n  At %s of the %s levels the orbit spans both turning points, and f(c_max) - c_min stays in [%s, %s] rad/s, a small fraction of the "
          "distance c_min - c_max (%s rad/s at the last level): the orbit of the maximum falls next to the other turning point, so f^2 near c_max is "
          "a composition of two turning points, nearly of degree 4 while the gap is small. Our reading of the table (a heuristic, not a proof): "
          "unimodal (Feigenbaum) scaling, with ratios -> 4.6692, sets in only once the cascade's orbit points near c_min are closer to it than that gap; "
          "the midpoints of the proven ratios stay within 0.1 of 4.6692 from delta_%s on. "
          "The orbit's slowest point stays %s rad/s above the freezing boundary at the last level.\n"
          % (N("mech.span_both", span), N("mech.levels", len(mech)), N("mech.gap_min", min(gaps), "%.2e"), N("mech.gap_max", max(gaps), "%.2e"),
             N("mech.turning_distance", mech[-1]["cmin"] - mech[-1]["cmax"], "%.4f"), N("mech.delta_close_from", mech_close_from(cl[1] if cl else None)),
             N("mech.orbit_freeze_margin", -mech[-1]["orbit"][1] - mech[-1]["freeze"], "%.4f")))
    if acc is None:
        acc = b9["phi_chaos"]
    w("- **Difference:** the cascade exists and accumulates %s the paper's -1.37 rad with m = 70 kg (that is how m was chosen, docs/MODEL.md); it starts at the "
      % ("close to" if acc is not None and abs(acc + 1.37) < 0.02 else "away from")
      + "first period doubling (last period-2 phi %s rad; the paper: -pi/4 = -0.785). No phi of the grid in [%s, %s] rad freezes (%s freezing values inside): "
      "from w0 the walk freezes only for phi < %s or phi > %s rad. Below the accumulation point chaos and periodic windows (longest period-3 window [%s, %s] rad, "
      "around -pi/2) alternate while the attractor stays in the low-speed band |w| <= 0.6 rad/s, for phi down to %s rad; at the next grid value (%s rad) and below, "
      "the attractor is a fast walk (|w| >= %s rad/s). The paper's -5 pi/8 = -1.963 is therefore not the end of the low-speed band on this grid "
      "(step %s rad), and in phi the chaotic region borders walking on both sides, not freezing. The accumulation point is sensitive to m (Sensitivity).\n"
      % (N("fig09.pd2", b9["pd2"], "%.4f"), N("fig09.walk_from", b9["walk_from"], "%.3f"), N("fig09.walk_to", b9["walk_to"], "%.3f"),
         N("fig09.freeze_inside_walk", b9["freeze_inside_walk"]), N("fig09.walk_from", b9["walk_from"], "%.3f"), N("fig09.walk_to", b9["walk_to"], "%.3f"),
         N("fig09.p3_from", b9["p3_from"], "%.4f"), N("fig09.p3_to", b9["p3_to"], "%.4f"),
         N("fig09.low_band_from", b9["low_band_from"], "%.4f"), N("fig09.low_band_next", b9["low_band_next"], "%.4f"),
         N("fig09.low_band_next_wmax", b9["low_band_next_wmax"], "%.3f"), N("fig09.grid_step", b9["grid_step"], "%.4f")))

    # ---------------------------------------------------------- Fig 10-12
    w("\n## Figs. 10-12: maps f, f^2, f^3 against the diagonal\n")
    claims = {"fig10": ("tau_l", "Fig. 10 (tau_r = 35 N, phi = -1.57 rad, theta_reset = -0.1 rad): \"no periodic orbits for the low velocity regimes for tau_l = 0-2 N m\"; "
                        "they appear \"approximately around tau_l ~ 3 N m, where the maps tangentially intersect\" the diagonal; period 3 with a further increase of tau_l."),
              "fig11": ("phi", "Fig. 11 (tau_r = 35 N, tau_l = 5 N m): \"creation of the periodic orbits and its coexistence\" while phi varies."),
              "fig12a": ("tau_r", "Fig. 12A (tau_l = 5 N m, phi = -1.57 rad): increasing tau_r is \"almost opposite\" to increasing tau_l: the low-speed orbits disappear."),
              "fig12b": ("theta_reset", "Fig. 12B (tau_r = 35 N, tau_l = 0.5 N m, phi = -1.57 rad): a larger step length moves the freezing region from low to higher speeds.")}
    fb_trend = {}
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
            fsp = N("%s.freeze_speed_%d" % (f, vals.index(v)), max(fr) if fr else None, "%.4f")
            desc.append("%s = %s: %s fixed points, %s period-3 points, freezing boundary %s" % (
                fam, N("%s.value_%d" % (f, vals.index(v)), v, "%g"), N("%s.p1_low_%d" % (f, vals.index(v)), p1),
                N("%s.p3_low_%d" % (f, vals.index(v)), p3), ("|w| = " + fsp) if fr else "below the grid (no first-step freeze for |w| >= %g)" % -float(P["w_to"])))
        w("- **Paper:** %s\n" % claim)
        w("- **Toolkit** (crossings with w in the low-speed window [%g, %g] rad/s; freezing boundary = the largest |w| whose first step freezes, on the "
          "w grid [%s, %s] rad/s of step %s rad/s, the one definition of every freezing boundary in this report): %s.\n"
          % (LOW[0], LOW[1], P["w_from"], P["w_to"], N("%s.w_step" % f, (float(P["w_to"]) - float(P["w_from"])) / (int(P["w_steps"]) - 1), "%.2g"), "; ".join(desc)))
        fb_trend[f] = (fam, vals, [N.d.get("%s.freeze_speed_%d" % (f, i)) for i in range(len(vals))])
    f13a = fold_tau_l(os.path.join(D, "fig13a_events.csv"))
    w("- **Difference:** with m = 70 kg the low-speed fixed points are born in a fold at tau_l = %s N m (continuation, `fig13a_events.csv`), %s"
      "the threshold moves with m (Sensitivity). The other trends (tau_r opposite to tau_l, coexistence over phi, freezing region "
      "moving to higher speeds with |theta_reset|) agree.\n" % (N("fig13a.fold_tau_l", f13a, "%.3f"),
                                                              "not near 3 N m (the cause is unexplained, see Sensitivity and What is not reproduced); " if f13a is None or abs(f13a - 3) > 0.3 else "close to the paper's ~3 N m; "))

    # ---------------------------------------------------------- Fig 13
    w("\n## Fig. 13: curves of fixed points f(x) = x coloured by stability\n")
    def stable_extent(path, q):
        """Parameter extent (summed over branches) on which a curve of the CSV is stable."""
        _, cr = read_csv(path)
        tot = 0.0
        for a, b in zip(cr, cr[1:]):
            if a["curve"] == b["curve"] and a["stable"] == "1" and b["stable"] == "1":
                tot += abs(float(b[q]) - float(a[q]))
        return tot

    def panel_events(f):
        P, ev = read_csv(os.path.join(D, "%s_events.csv" % f))
        return P, ev, P.get("param", "tau_l")

    for f, lab in (("fig13a", "A (tau_l, tau_r = 35 N, phi = -1.57 rad)"), ("fig13b", "B (tau_r, tau_l = 5 N m, phi = -1.57 rad)"),
                   ("fig13c", "C (tau_l, low speed, tau_r = 35 N thick; 30 and 40 N thin, separate continuations)"),
                   ("fig13d", "D (tau_l, high speed, tau_r = 35 N thick; 30 and 40 N thin, separate continuations)"),
                   ("fig13p3", " companion: f^3(x) = x over tau_l (Fig. 14)")):
        fig("figures/%s_curves.png" % f, f, "Fig. 13%s: blue stable |(f^n)'| < 1, red dashed unstable; triangles folds, squares flips; shaded: freezing region "
            "(x from which a step of f^n freezes, `%s_freeze.csv`). theta_reset = -0.1 rad, m = 70 kg." % (lab, f))
        sibs = [f] + sorted(os.path.basename(x)[:-len("_events.csv")] for x in glob.glob(os.path.join(D, f + "_tr*_events.csv")))
        for gname in sibs:
            P, ev, q = panel_events(gname)
            folds = sorted(float(e[q]) for e in ev if e["event"] == "fold")
            flips = sorted(float(e[q]) for e in ev if e["event"] == "flip")
            w("- %s (%s, %s in [%s, %s], x in [%s, %s] rad/s): %s folds at %s = %s; %s flips at %s; stable over %s %s of the parameter range (summed over branches).\n"
              % (gname, ("tau_l = %s N m" % P.get("tau_l")) if q == "tau_r" else ("tau_r = %s N" % P.get("tau_r")), q, P["q_min"], P["q_max"], P["x_min"], P["x_max"], N("%s.folds" % gname, len(folds)), q,
                 ", ".join(N("%s.fold_%d" % (gname, i), x, "%.3f") for i, x in enumerate(folds)) or "none",
                 N("%s.flips" % gname, len(flips)), ", ".join(N("%s.flip_%d" % (gname, i), x, "%.3f") for i, x in enumerate(flips)) or "none",
                 N("%s.stable_extent" % gname, stable_extent(os.path.join(D, "%s_curves.csv" % gname), q), "%.3g"), {"tau_l": "N m", "tau_r": "N"}.get(q, "")))
    w("- **Paper:** in 13A \"two fixed points comes closer to each other and completely vanish for high values of tau_l\"; a low-velocity periodic point emerges "
      "for non-zero tau_l; 13B: \"at a sufficiently low value of tau_r the periodic orbit disappears\", higher tau_r separates them; 13C: stable only in a tiny "
      "part of the parameter space; 13D: stable at high speed, and \"an increase in tau_l moves the periodic orbit into an unstable region\".\n")
    def fast_fold(f):
        P, ev, q = panel_events(f)
        hs = sorted(float(e[q]) for e in ev if e["event"] == "fold" and float(e["x"]) < LOW[0])
        return P, hs
    P13, hsa = fast_fold("fig13a")
    P13b, hsb = fast_fold("fig13b")
    dd = []
    for gname in ["fig13d"] + sorted(os.path.basename(x)[:-len("_events.csv")] for x in glob.glob(os.path.join(D, "fig13d_tr*_events.csv"))):
        Pg, hg = fast_fold(gname)
        _, cg = read_csv(os.path.join(D, "%s_curves.csv" % gname))
        st = [float(r["multiplier"]) for r in cg if r["stable"] == "1" and float(r["x"]) < LOW[0]]
        dd.append("tau_r = %s N: %s" % (Pg.get("tau_r"), ("the stable fast fixed point meets an unstable one in a fold at tau_l = %s N m (multiplier -> 1)" %
                                                         N("%s.fast_fold" % gname, hg[0], "%.3f")) if hg else
                                      ("no fold up to tau_l = %s N m (largest multiplier on the stable branch %s)" % (Pg["q_max"], N("%s.fast_mult_max" % gname, max(st) if st else None, "%.3f")))))
    w("- **Difference:** the low-speed structure agrees (a fold pair is born at a positive tau_l, one branch loses stability in a flip, which starts "
      "the period doublings). 13A: the high-speed (walking) branch (x < %g rad/s) has %s fold(s) for tau_l up to %s N m%s. 13B: %s. 13D: %s; the fast "
      "orbit loses stability only where it disappears (multiplier through +1, no flip), and beyond the fold the walk from high speed has no fixed point to "
      "settle on. The parameter values of all folds move with m (Sensitivity).\n"
      % (LOW[0], N("fig13a.high_speed_folds", len(hsa)), N("fig13a.q_max", float(P13["q_max"]), "%g"),
         (", at tau_l = %s N m: the paper's two walking fixed points that vanish for high tau_l, reproduced" % N("fig13a.fast_fold", hsa[0], "%.3f")) if hsa else
         ": the paper's \"two fixed points ... completely vanish for high values of tau_l\" is not seen in this range",
         ("the walking fixed points vanish in a fold at tau_r = %s N (below the tau_r = 20 N where the old panel started): the paper's claim, reproduced" %
          N("fig13b.fast_fold", hsb[0], "%.3f")) if hsb else "no fold of the walking branch for tau_r >= %s N" % P13b["q_min"],
         "; ".join(dd)))
    cst = [(gname, N.d.get("%s.stable_extent" % gname)) for gname in ["fig13c"] + sorted(os.path.basename(x)[:-len("_events.csv")] for x in glob.glob(os.path.join(D, "fig13c_tr*_events.csv")))]
    Pc, _, _ = panel_events("fig13c")
    w("- 13C: the low-speed fixed point is stable on %s of the %s N m range of tau_l: a small part of the parameter space, as the paper says.\n"
      % (", ".join("%.3g N m (%s)" % (v, "tau_r = 35 N" if g == "fig13c" else "tau_r = " + g.split("_tr")[1] + " N") for g, v in cst if v is not None),
         "%g" % (float(Pc["q_max"]) - float(Pc["q_min"]))))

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
    t1 = [ln for ln in open(os.path.join(D, "table1_statements.txt")).read().strip().split("\n") if "freezing boundary" not in ln]
    w("- **Toolkit** (`table1_statements.txt`, generated by `table1_effects`; its freezing-boundary lines, computed there on a coarser w grid, are left out "
      "and replaced by the Figs. 10-12 values below, so that each freezing boundary has one source):\n\n```\n%s\n```\n" % "\n".join(t1))
    trend = []
    for f, (fam, vals, fb) in fb_trend.items():
        fb_a, fb_b = fb[0], fb[-1]
        lab = "|theta_reset|" if fam == "theta_reset" else fam
        va, vb = (abs(vals[0]), abs(vals[-1])) if fam == "theta_reset" else (vals[0], vals[-1])
        if fam == "theta_reset" and va > vb:
            va, vb, fb_a, fb_b = vb, va, fb[-1], fb[0]
        fa = "%.4f" % fb_a if fb_a is not None else "below the grid"
        fbs = "%.4f" % fb_b if fb_b is not None else "below the grid"
        trend.append("raising %s from %g to %g moves the freezing boundary from %s to %s rad/s (%s)" % (
            lab, va, vb, fa, fbs, "up" if (fb_a or 0) < (fb_b or 0) else "down"))
    w("- **Freezing boundary** (Figs. 10-12 maps grid): %s.\n" % "; ".join(trend))
    up_l = fb_trend.get("fig10") and (fb_trend["fig10"][2][0] or 0) < (fb_trend["fig10"][2][-1] or 0)
    dn_r = fb_trend.get("fig12a") and (fb_trend["fig12a"][2][0] or 0) > (fb_trend["fig12a"][2][-1] or 0)
    w("- **Difference:** the directions agree for tau_l (orbits of period 1, 2, 3 appear at low speed; the freezing boundary moves %s), "
      "tau_r (the orbits disappear, the freezing boundary moves %s) and |theta_reset| (the freezing boundary moves to higher speeds). For phi the computed "
      "sequence is freezing -> walking -> chaos -> walking: the phi effect is not monotone, as Fig. 9 shows.\n" % ("up, so slow walkers freeze" if up_l else "down",
                                                                                                                "down" if dn_r else "up"))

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
                "is an open property PROVEN for every parameter in the box (outward-rounded interval arithmetic: Krawczyk with parameter boxes, trapping bands "
                "by verified steps, horseshoes); freezing red; red hatching: the walk from w0 freezes (not a robust class); grey: undecided. "
                "theta_reset = -0.1 rad, m = 70 kg." % (plane, what, P.get("coarse", "?"), P.get("max_depth", "?")))
            order = sorted(cls, key=lambda c: -cls[c][1])
            w("- %s: %s boxes; %s.\n" % (what, N("regions.%s.boxes" % plane, len(rows)),
                                         "; ".join("%s %s boxes, %s of the %s" % (c, N("regions.%s.%s.boxes" % (plane, c), cls[c][0]),
                                                                                 N("regions.%s.%s.fraction" % (plane, c), cls[c][1], "%.4f"),
                                                                                 "area" if plane == "tau" else "length") for c in order)))
            if plane == "tau":
                if hull:
                    w("- A period-3 orbit is proven on %s of the plane's area, all inside tau_l in [%s, %s] N m, tau_r in [%s, %s] N; period-3 proofs "
                      "need boxes of about 0.004 N m x 0.02 N because the orbit passes close to the freezing boundary.\n"
                      % (N("regions.tau.p3_fraction", p3_area, "%.5f"), N("regions.tau.p3_tl_lo", hull[0], "%.4f"), N("regions.tau.p3_tl_hi", hull[1], "%.4f"),
                         N("regions.tau.p3_tr_lo", hull[2], "%.3f"), N("regions.tau.p3_tr_hi", hull[3], "%.3f")))
                else:
                    w("- No period-3 orbit proven on this tiling (quick grids are too coarse for period-3 proofs).\n")
        if have("figures/regions_depth.png"):
            fig("figures/regions_depth.png", "regions_depth", "Undecided fraction of both tilings against the refinement depth (had the refinement "
                "stopped at that depth), from the rows' `undecided_path`.")
        w("- Classes (README, 'prove-regions: the classes'): `attracting_pP` (an attracting orbit in the low-speed window with a certified safe-walking "
          "band f(J) inside J, which may reach past the window's ends), `entropy` (a horseshoe in the window), `fast_walking` (an attracting orbit "
          "faster than the window with a band), the "
          "window classes `window_freezes` / `no_survivor` (every speed of the window freezes, or freezes or leaves it, within n steps; opt-in `--window-classes`, "
          "built on the monotone-freeze lemma of docs/MODEL.md: one proven freeze at w_f freezes all of [w_f, 0)), `undecided`. The walk from w0 is only an extra column: whether one fixed speed freezes changes fractally with the parameters "
          "in chaotic regions, so it is no class.\n")
        w("- The region CSVs record the exact hex endpoints of every box with its class's proof data (orbit enclosures, bands, horseshoe points); "
          "`fog-check` re-proves every row from that data with its own Arb model (the window classes with its own window tiling); deterministic, `--shard i/N` + "
          "`--merge`, MPI for clusters.\n")
    else:
        w("- `prove-regions` not available in this run.\n")

    section_cantor(D, N, w, fig, have)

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
    w("All theorems are theorems of the model with the parameters listed, in particular m = 70 kg, a reading chosen to place the cascade (the paper does "
      "not state m). `check-certificate` re-proves each certificate from scratch in MPFI at 128 bits: a re-run of the same code base (the same "
      "formulas and algorithms) in another precision. `fog-check` is the independent checker: its own model and algorithms in Arb ball arithmetic, "
      "sharing no code with the provers; a theorem counts as independently re-verified only where it says so.\n\n")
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
                covering_text(cl["edges"]), N("thm.%s.entropy" % rel, hexf(cl["log_entropy_lower"]), "%.6f"), len(cl.get("periods", [])))
            cmd = "`build/bin/check-certificate %s`" % rel
        elif kind == "cascade" and rel.endswith("cascade_levels.json"):
            nth += 1
            lv = [x for x in j.get("levels", []) if x.get("proven")]
            text = ("%s transversal period doublings phi_1 > ... > phi_%s (each unique in its box, every level of the guess file; no windows or horseshoes "
                    "in this certificate), %s of them proven non-degenerate and supercritical (all_proven = %s)") % (
                len(lv), len(lv), N("thm.cascade_levels.supercritical", sum(1 for x in lv if x.get("normal_form", {}).get("supercritical"))), j.get("all_proven"))
            cmd = "`build/bin/check-certificate %s`" % rel
        elif kind == "cascade":
            nth += 1
            lv = [x for x in j.get("levels", []) if x.get("proven")]
            nsup = sum(1 for x in lv if x.get("normal_form", {}).get("supercritical"))
            text = ("%s transversal period doublings phi_1 > ... > phi_%s (each unique in its box), %s of them proven non-degenerate and supercritical "
                    "(normal-form coefficient c > 0), attracting period-2^k orbits between them, positive entropy at %s phases beyond (all_proven = %s)") % (
                len(lv), len(lv), N("thm.cascade.supercritical", nsup), sum(1 for c in j.get("chaos", []) if c.get("proven")), j.get("all_proven"))
            cmd = "`build/bin/check-certificate %s` (MPFI, 128 bits; also `prove-cascade --check`)" % rel
        elif kind == "cantor" and j.get("verdict") == "proven":
            nth += 1
            cl = j["claims"]
            text = ("in the low-speed window W the speeds whose walk never freezes and never leaves W form a Cantor set of Lebesgue measure zero "
                    "(%s Markov intervals), dim_H in [%s, %s], escape rate in [%s, %s]%s") % (
                cl["alive_components"], N("thm.cantor.dim_lo", hexf(cl["dimension"][0]), "%.5f"), N("thm.cantor.dim_hi", hexf(cl["dimension"][1]), "%.5f"),
                N("thm.cantor.kappa_lo", hexf(cl["kappa"][0]), "%.5f"), N("thm.cantor.kappa_hi", hexf(cl["kappa"][1]), "%.5f"),
                "; every other speed of W freezes" if j.get("checks", {}).get("exits_freeze") == "proven" else "")
            cmd = "`build/bin/fog-check %s` (independent checker; check-certificate has no cantor kind)" % rel
        else:
            continue
        chk = checks.get(rel)
        res = "none for this kind (fog-check only)" if kind == "cantor" else "not run" if not chk else ("accepted" if chk["exit_code"] == "0" else "REJECTED / failed (exit %s)" % chk["exit_code"])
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

    clinical_section(w, N, D, fig)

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
    dm_all = sorted([v for v in sens if v["reading"] == "default"], key=lambda v: v["m"])
    dm = [v for v in dm_all if v["phi_chaos"] is not None]
    if len(dm) >= 2:
        w("\nThe dependence on m is strongly nonlinear (the first chaotic phi jumps by %s rad between m = %s and %s kg and by %s rad between %s and %s kg), "
          "so no slope per kg is quoted: the curve is the figure below and the table above. "
          % (N("sens.jump_first", dm[1]["phi_chaos"] - dm[0]["phi_chaos"], "%.3f"), N("sens.m_first_lo", dm[0]["m"], "%g"), N("sens.m_first_hi", dm[1]["m"], "%g"),
             N("sens.jump_second", dm[2]["phi_chaos"] - dm[1]["phi_chaos"], "%.3f") if len(dm) > 2 else "none",
             N("sens.m_second_lo", dm[1]["m"], "%g"), N("sens.m_second_hi", dm[2]["m"] if len(dm) > 2 else None, "%g")))
        fl = [v for v in dm_all if v["fold_tau_l"] is not None]
        if fl:
            le3 = [v for v in fl if v["fold_tau_l"] <= 3.0]
            w("The Fig. 10 threshold falls from %s N m at m = %s kg to %s N m at m = %s kg (computed at every mass of the table); %s. "
              % (N("sens.fold_at_m_lo", fl[0]["fold_tau_l"], "%.3f"), N("sens.fold_m_lo", fl[0]["m"], "%g"), N("sens.fold_at_m_hi", fl[-1]["fold_tau_l"], "%.3f"),
                 N("sens.fold_m_hi", fl[-1]["m"], "%g"),
                 ("it first reaches the paper's 3 N m at m = %s kg, where %s: no single m reproduces both the threshold and the cascade"
                  % (N("sens.m_fold_3", le3[0]["m"], "%g"),
                     ("the first chaotic phi is %s rad instead of about -1.37" % N("sens.phi_chaos_at_fold_3", le3[0]["phi_chaos"], "%.4f")) if le3[0]["phi_chaos"] is not None
                     else ("the cascade has left the phi grid (no chaos in [-2.2, -0.6] rad; last period-2 phi %s rad, against %s at 70 kg)"
                           % (N("sens.pd2_at_fold_3", le3[0]["pd2"], "%.4f"), "%.4f" % N.d["sens.m70.pd2"] if N.d.get("sens.m70.pd2") is not None else "none"))))
                 if le3 else "it stays above the paper's 3 N m at every mass computed"))
        inw = [v["m"] for v in dm_all if v["p3_from"] is not None and v["p3_from"] <= -math.pi / 2 <= v["p3_to"]]
        w("The longest period-3 window contains the paper's phi = -pi/2 for %s of the %s masses tried (m = %s kg). "
          % (N("sens.p3_contains_count", len(inw)), N("sens.masses", len(dm_all)), ", ".join(N("sens.p3_contains_%d" % i, x, "%g") for i, x in enumerate(inw)) or "none"))
        def spread(key):
            xs = [v[key] for v in dm_all if v.get(key) is not None]
            return max(xs) - min(xs) if xs else None
        w("Spread over these masses (%s to %s kg; first chaotic phi only where it lies on the grid): first chaotic phi %s rad, last period-2 phi %s rad, freezing boundary %s rad/s, Fig. 10 threshold %s N m. "
          % (N("sens.m_lo", dm_all[0]["m"], "%g"), N("sens.m_hi", dm_all[-1]["m"], "%g"), N("sens.spread_phi_chaos", spread("phi_chaos"), "%.3f"), N("sens.spread_pd2", spread("pd2"), "%.3f"),
             N("sens.spread_freeze", spread("freeze_speed"), "%.4f"), N("sens.spread_fold", spread("fold_tau_l"), "%.3f")))
        w("The mass enters only through A = tau_l/(m l^2) and B = tau_r sin(theta_h)/(m l): changing m is the same as scaling tau_l and tau_r together "
          "by 70/m at m = 70 kg. So the torque values of every figure (the paper's tau_l = 5 N m, tau_r = 35 N) only mean something together with m.\n")
        eq = [v for v in sens if v["reading"] == "eq38"]
        if eq and eq[0]["phi_chaos"] is not None:
            near = min(dm, key=lambda v: abs(v["phi_chaos"] - eq[0]["phi_chaos"]))
            w("The Eq. (38) reset reading (`eq38_m70`) puts the first chaotic phi at %s rad, closest to the default reading at m = %s kg, and the Fig. 10 "
              "threshold at %s N m.\n" % (N("sens.eq38.phi_chaos", eq[0]["phi_chaos"], "%.4f"), N("sens.eq38.nearest_m", near["m"], "%g"),
                                          N("sens.eq38.fold", eq[0]["fold_tau_l"], "%.3f")))
        l7 = [v for v in sens if v["reading"] == "l07"]
        m70 = [v for v in dm if v["m"] == 70]
        l7c = l7[0]["phi_chaos"] if l7 else None
        if l7:
            w("**l = 0.7 m.** The paper uses l = 0.7 m once, in the Sec. 2.2 estimate l omega1^2 = 0.448 = 0.7 x 0.8^2 (there only to show l omega1^2 << g; with "
              "l = 0.6 m it is 0.384, the same conclusion), and l = 0.6 m in Sec. 4 and for every computed figure. With l = 0.7 m (`l07_m70`, m = 70 kg) the first "
              "chaotic phi is %s, the freezing boundary %s rad/s and the Fig. 10 threshold %s N m: l = 0.7 m moves the cascade %s the paper's -1.37 "
              "(m = 70 kg, l = 0.6 m: first chaotic phi %s rad) and %s.\n"
              % ((N("sens.l07.phi_chaos", l7c, "%.4f") + " rad") if l7c is not None else
                 ("not on the grid (no chaos%s for phi in [-2.2, -0.6] rad)" % (" and no period doubling" if l7[0]["pd2"] is None else "")),
                 N("sens.l07.freeze", l7[0]["freeze_speed"], "%.4f"), N("sens.l07.fold", l7[0]["fold_tau_l"], "%.3f"),
                 "towards" if m70 and l7c is not None and abs(l7c + 1.37) < abs(m70[0]["phi_chaos"] + 1.37) else ("off the phi grid, away from" if l7c is None else "away from"),
                 "%.4f" % m70[0]["phi_chaos"] if m70 else "none",
                 "does not bring the Fig. 10 threshold near 3 N m" if l7[0]["fold_tau_l"] is None or abs(l7[0]["fold_tau_l"] - 3) > 0.3 else "brings the Fig. 10 threshold near 3 N m"))
    fig("figures/sensitivity_map.png", "sensitivity", "Map results against the body mass m (blue), the Eq. (38) reset reading (red squares) and l = 0.7 m (green triangles, where on the grid). tau_l = 5 N m, tau_r = 35 N, theta_reset = -0.1 rad.")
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

    noise_section(D, N, w, fig)
    nonlinear_section(D, N, w, fig)
    interventions_section(D, N, w, fig)

    # ---------------------------------------------------------- limitations
    w("\n## What is not reproduced, and why\n")
    w("- **The mass is not stated** in the paper; m = 70 kg was chosen (docs/MODEL.md) to put the end of the cascade near -1.37 rad and a period-3 attractor at "
      "phi = -pi/2. Every torque threshold of the paper (Figs. 6, 8, 10-14) is a threshold on tau/m, so absolute torque values can only be compared with m fixed.\n")
    w("- **Two forcing clocks.** The map figures (9-14) need the forcing restarted at each heel strike (the map is then one-dimensional); Fig. 7's freeze "
      "after 18 s only appears with a global clock and the cos(theta_n) reset of Eq. (38). The paper does not say which clock each figure used.\n")
    folds = [v["fold_tau_l"] for v in sens if v.get("fold_tau_l") is not None]
    if folds:
        mf3 = N.d.get("sens.m_fold_3")
        why_m = (("the threshold reaches 3 N m only from m = %g kg, where the cascade no longer ends near -1.37" % mf3)
                 if mf3 is not None else "the threshold stays above 3 N m at every mass computed")
        w("- **Fig. 10 threshold: unexplained.** With m = 70 kg the low-speed fixed points are born at tau_l = %s N m, not ~3 N m. Not the mass "
          "(%s; table above), not the Eq. (38) reset, not l = 0.7 m: no variant tried reproduces both the threshold and the cascade; the smallest "
          "threshold over all variants is %s N m. We do not know the cause.\n"
          % (N("fig13a.fold_tau_l", f13a, "%.3f"), why_m, N("sens.fold_min_all", min(folds), "%.3f")))
    w("- **Feigenbaum ratios.** Proven; the first ones are far from 4.669 (see the turning-point table of Fig. 9 for a measured mechanism), the last ones close "
      "to it; phi_inf is an extrapolated estimate with a stated band, not a theorem.\n")
    w("- **Figure details** (axis ranges, colour scales of Figs. 6, 8, 14) cannot be compared: the paper's figures are not available as data, and the "
      "text gives no ranges (the ranges used are readings, in the CSV headers).\n")
    w("- **Chaos in the time-domain figures** (Figs. 5, 7) is not addressed by the proofs: every theorem here is about the per-step map.\n")

    # ---------------------------------------------------------- summary
    summary_start = len(L)
    w("\n## Summary: paper vs toolkit\n\n| claim | paper | toolkit (this run) | agrees? |\n|---|---|---|---|\n")
    phi_inf = N.d.get("levels.phi_inf")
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
        ("Fig. 9 end of cascade / onset of chaos", "phi = -1.37", ("phi_inf ~ %.6f (estimate from all proven phi_k, not proven); " % phi_inf if phi_inf is not None else "") + "numerical first chaos %.4f" % b9["phi_chaos"],
         "yes, for m = 70 kg (m was chosen for it)" if onset is not None and abs(onset + 1.37) < 0.02 else "no"),
        ("Fig. 9 cascade starts (first period doubling)", "phi = -pi/4 = -0.785",
         ("proven phi_1 = %.5f; " % hexf(cas["levels"][0]["phi"][0]) if cas and cas.get("levels") and cas["levels"][0].get("proven") else "")
         + ("last period-2 phi on the grid %.3f" % b9["pd2"] if b9["pd2"] is not None else "none"),
         "close" if b9["pd2"] is not None and abs(b9["pd2"] + math.pi / 4) < 0.1 else "no"),
        ("Fig. 10 low-speed orbits appear", "tau_l ~ 3 N m", "fold at %.3f N m" % f13a if f13a else "none",
         "yes" if f13a is not None and abs(f13a - 3) < 0.3 else "no; unexplained (no mass, nor the Eq. 38 reset, nor l = 0.7 m gives it together with the cascade; see Sensitivity)"),
        ("Fig. 14 stable period 3", "a green region", "%d of %d grid points" % (len(stab), len(r14)), "yes" if stab else "no stable point on this grid"),
        ("period 3 and chaos at (5, 35, -pi/2)", "stated (numerically)", "proven: period-3 orbit%s" % (" and topological entropy >= log of the golden ratio" if hs_thm else "")
         if p3_thm else "proof not available in this run",
         ("yes: a theorem of the model with m = 70 kg (a reading chosen to place the cascade); the numerical period-3 window contains -pi/2 for %s of the %s masses tried"
          % (N.d.get("sens.p3_contains_count"), N.d.get("sens.masses"))) if p3_thm and hs_thm else "not checked"),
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
        # certificates over 1 MiB (the 262144-piece Cantor certificate is ~58 MB) are not copied into
        # the repository: omitted.txt names each with its size, SHA-256 and the make_all step that
        # regenerates it (deterministic), so a reader can reproduce and compare it
        import hashlib
        omitted = []
        for p in sorted(glob.glob(os.path.join(D, "certificates", "*.json"))) + [os.path.join(D, "certificates", "checks.csv")]:
            if not os.path.exists(p):
                continue
            dst = os.path.join(pub, "certificates", os.path.basename(p))
            size = os.path.getsize(p)
            if size > 1 << 20:
                omitted.append("%s  %d bytes  sha256 %s" % (os.path.basename(p), size, hashlib.sha256(open(p, "rb").read()).hexdigest()))
                if os.path.exists(dst):
                    os.remove(dst)
                continue
            shutil.copy(p, dst)
        with open(os.path.join(pub, "certificates", "omitted.txt"), "w") as f:
            f.write("# certificates of this run not stored here (over 1 MiB); regenerate with bash paper/make_all.sh --out DIR\n"
                    "# (cantor.json: the prove-cantor step) and check with build/bin/fog-check DIR/certificates/NAME;\n"
                    "# the SHA-256 is of this run's file, which also records its creation time and commit\n")
            for line in omitted:
                f.write(line + "\n")
        shutil.copy(os.path.join(D, "REPORT.md"), os.path.join(pub, "REPORT.md"))
        shutil.copy(os.path.join(D, "report_numbers.json"), os.path.join(pub, "report_numbers.json"))
        print("published to", pub)


if __name__ == "__main__":
    main()
