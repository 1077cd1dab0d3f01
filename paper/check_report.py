#!/usr/bin/env python3
"""CI check of the reproduction report: re-derives every number of DIR/report_numbers.json from the
data files in DIR with code of its own (numpy; none of make_report.py is imported), and checks that
every figure REPORT.md references exists and is a non-empty PNG.

  check_report.py --dir OUT        exit 0 = every number re-derived and every figure present

A key of report_numbers.json that this script cannot re-derive is a failure (so a number added to
the report without a check here fails CI).
"""
import argparse
import glob
import json
import math
import os
import re
import sys

import numpy as np

WLO, WHI = -0.6, -0.3


def table(path):
    """Returns (header dict, column names, list of rows as lists of strings)."""
    head, names, rows = {}, None, []
    for raw in open(path):
        line = raw.rstrip("\n")
        if not line.strip():
            continue
        if line[0] == "#":
            m = re.match(r"#\s*([^=]+?)\s+=\s+(.*)$", line)
            if m:
                head[m.group(1)] = m.group(2).strip()
            continue
        cells = next(iter(__import__("csv").reader([line])))
        if names is None:
            names = cells
        else:
            rows.append(cells)
    return head, names, rows


def cols(path):
    head, names, rows = table(path)
    return head, {n: [r[i] for r in rows] for i, n in enumerate(names)}


def fl(xs):
    return np.array([float(x) if x != "" else np.nan for x in xs])


def h2f(s):
    s = str(s)
    return float.fromhex(s) if s.lower().startswith(("0x", "-0x")) else float(s)


class Expect(dict):
    pass


def bif(path):
    _, c = cols(path)
    phi = fl(c["phi"])
    order = np.argsort(phi, kind="stable")
    uq, idx = np.unique(phi, return_index=True)
    reg = np.array(c["regime"], dtype=str)[idx]
    per = np.array([int(x) for x in c["period"]])[idx]
    out = {"n_phi": len(uq), "grid_step": (uq[-1] - uq[0]) / max(1, len(uq) - 1)}
    ch = uq[reg == "chaotic"]
    out["phi_chaos"] = float(ch.max()) if ch.size else None
    out["chaos_fraction"] = float(np.mean(reg == "chaotic"))
    out["freeze_fraction"] = float(np.mean(reg == "freezing"))
    for p in (2, 4, 8):
        sel = uq[(reg == "periodic") & (per == p)]
        out["pd%d" % p] = float(sel.max()) if sel.size else None
    is3 = (reg == "periodic") & (per == 3)
    best = None
    i = 0
    while i < len(uq):
        if is3[i]:
            j = i
            while j + 1 < len(uq) and is3[j + 1]:
                j += 1
            if best is None or uq[j] - uq[i] > best[1] - best[0]:
                best = (float(uq[i]), float(uq[j]))
            i = j + 1
        else:
            i += 1
    out["p3_from"], out["p3_to"] = best if best else (None, None)
    out["p3_mid"] = (best[0] + best[1]) / 2 if best else None
    wk = uq[reg != "freezing"]
    out["walk_from"], out["walk_to"] = (float(wk.min()), float(wk.max())) if wk.size else (None, None)
    inside = (uq > out["walk_from"]) & (uq < out["walk_to"]) if wk.size else np.zeros(uq.size, bool)
    out["freeze_inside_walk"] = int(np.sum(inside & (reg == "freezing")))
    # low-speed band: contiguous walking phi values from the right whose kept w all satisfy w >= -0.6
    allw = fl(c["w"])
    wmin = {}
    wmax = {}
    for q, x in zip(phi, allw):
        if not np.isnan(x):
            wmin[q] = min(wmin.get(q, x), x)
            wmax[q] = max(wmax.get(q, x), x)
    low = None
    k = len(uq) - 1
    while k >= 0 and reg[k] == "freezing" and low is None:
        k -= 1
    while k >= 0 and reg[k] != "freezing" and uq[k] in wmin and wmin[uq[k]] >= WLO:
        low = float(uq[k])
        k -= 1
    out["low_band_from"] = low
    out["low_band_next"] = float(uq[k]) if low is not None and k >= 0 else None
    out["low_band_next_wmax"] = float(-wmax[uq[k]]) if low is not None and k >= 0 and uq[k] in wmax else None
    del order
    return out, dict(zip(uq.tolist(), fl(c["lyapunov"])[idx].tolist()))


def freeze_speed(path):
    _, c = cols(path)
    w = fl(c["w"])
    sel = (np.array(c["n"], dtype=str) == "1") & (np.array(c["fn"], dtype=str) == "")
    return float((-w[sel]).max()) if sel.any() else None


def fold_min(path, qname="tau_l"):
    _, c = cols(path)
    x = fl(c["x"])
    q = fl(c[qname])
    sel = (np.array(c["event"], dtype=str) == "fold") & (x >= WLO) & (x <= WHI)
    return float(q[sel].min()) if sel.any() else None


def clinical_expected(D, E):
    """Numbers of the 'Clinical questions' section, re-derived with numpy from the fog outputs."""
    need = ["variability_phi.csv", "variability_cascade.csv", "variability_tau.csv", "predictability_summary.csv",
            "shrinking_ip_summary.csv", "shrinking_biped_summary.csv"]
    if not all(os.path.exists(os.path.join(D, x)) for x in need):
        return
    lo, hi = 1.58, 2.98
    _, c = cols(os.path.join(D, "variability_phi.csv"))
    cv = fl(c["cv_stride"]) * 100
    ch = cv[np.array(c["regime"]) == "chaotic"]
    if ch.size:
        E["clinical.phi.chaotic"] = int(ch.size)
        E["clinical.phi.chaotic_cv_min"], E["clinical.phi.chaotic_cv_max"] = float(ch.min()), float(ch.max())
        E["clinical.phi.chaotic_cv_median"] = float(np.median(ch))
    _, c = cols(os.path.join(D, "variability_cascade.csv"))
    cv = fl(c["cv_stride"]) * 100
    band = (cv >= lo) & (cv <= hi)
    if band.any():
        phi = fl(c["phi"])
        E["clinical.zoom.band_points"] = int(band.sum())
        E["clinical.zoom.band_phi_from"], E["clinical.zoom.band_phi_to"] = float(phi[band].min()), float(phi[band].max())
        zc = cv[np.array(c["regime"]) == "chaotic"]
        if zc.size:
            E["clinical.zoom.chaotic_cv_min"] = float(zc.min())
    _, c = cols(os.path.join(D, "variability_tau.csv"))
    cv = fl(c["cv_stride"]) * 100
    band = (cv >= lo) & (cv <= hi)
    if band.any():
        chb = band & (np.array(c["regime"]) == "chaotic")
        E["clinical.tau.band_points"], E["clinical.tau.band_chaotic"] = int(band.sum()), int(chb.sum())
        if chb.any():
            E["clinical.tau.band_lyap_max"] = float(fl(c["lyapunov"])[chb].max())
        tl, tr = fl(c["tau_l"]), fl(c["tau_r"])
        E["clinical.tau.band_tl_from"], E["clinical.tau.band_tl_to"] = float(tl[band].min()), float(tl[band].max())
        E["clinical.tau.band_tr_from"], E["clinical.tau.band_tr_to"] = float(tr[band].min()), float(tr[band].max())
        E["clinical.tau.cv_max"] = float(np.nanmax(cv))
    _, c = cols(os.path.join(D, "predictability_summary.csv"))
    med = fl(c["median"])
    ok = ~np.isnan(med)
    if ok.sum() >= 2:
        x = np.log(1 / fl(c["eps"])[ok])
        y = med[ok]
        E["clinical.pred.slope"] = float(np.polyfit(x, y, 1)[0])
        E["clinical.pred.lambda"] = float(fl(c["lambda"])[ok][0])
        fu = fl(c["frac_uncertain"])[ok]
        E["clinical.pred.alpha"] = float(np.polyfit(np.log10(fl(c["eps"])[ok]), np.log10(fu), 1)[0])
        E["clinical.pred.frac_first"], E["clinical.pred.frac_last"] = float(fu[0]), float(fu[-1])
        E["clinical.pred.median_first"], E["clinical.pred.median_last"] = float(y[0]), float(y[-1])
    _, i = cols(os.path.join(D, "shrinking_ip_summary.csv"))
    _, b = cols(os.path.join(D, "shrinking_biped_summary.csv"))
    if i["analysed"][0] not in ("", "0") and b["analysed"][0] not in ("", "0"):
        E["clinical.shr.biped_n"], E["clinical.shr.ip_n"] = int(b["analysed"][0]), int(i["analysed"][0])
        E["clinical.shr.biped_len"] = float(b["frac_len_shrinking"][0])
        E["clinical.shr.biped_slow"] = float(b["frac_slowing"][0])
        E["clinical.shr.ip_T"] = float(i["frac_T_lengthening"][0])
        E["clinical.shr.ip_slow"] = float(i["frac_slowing"][0])


def expected(D):
    E = {}
    info = dict(l.strip().split(" = ", 1) for l in open(os.path.join(D, "run_info.txt")) if " = " in l)
    E["run.seconds"] = int(info.get("seconds", "0"))
    # Fig 5
    _, c = cols(os.path.join(D, "fig05_readings.csv"))
    i = [k for k in range(len(c["swing_angle"])) if (c["swing_angle"][k], c["hip_rule"][k], c["clock"][k], c["reset_factor"][k]) == ("inertial", "twice_step", "per_step", "hip_angle")][0]
    lens = fl(c["step_lengths"][i].split())
    E["fig05.steps"] = int(c["heel_strikes"][i])
    E["fig05.walking_time"] = float(c["walking_time"][i])
    E["fig05.t_final"] = float(c["t_final"][i])
    E["fig05.first_step"] = float(lens[0])
    E["fig05.last_step"] = float(lens[-1])
    E["fig05.shorter_steps"] = int(np.sum(np.diff(lens) < 0))
    E["fig05.step_pairs"] = int(len(lens) - 1)
    E["fig05.readings"] = len(c["end"])
    E["fig05.readings_freeze"] = int(sum(1 for e in c["end"] if e == "freeze"))
    # Fig 6 / 8
    bvp = {}
    for name in ("fig06", "fig08"):
        for clock in ("per_step", "global"):
            p = os.path.join(D, "%sA_walking_time_%s.csv" % (name, clock))
            if os.path.exists(p):
                _, c = cols(p)
                e = np.array(c["end"], dtype=str)
                E["%s.grid_%s" % (name, clock)] = int(e.size)
                E["%s.walk_%s" % (name, clock)] = int(np.sum(e == "time_limit"))
                E["%s.freeze_%s" % (name, clock)] = int(np.sum(e == "freeze"))
                if name == "fig06" or np.any(e == "diverged"):
                    E["%s.diverged_%s" % (name, clock)] = int(np.sum(e == "diverged"))
        _, c = cols(os.path.join(D, "%sB_speed_diff.csv" % name))
        ok = np.array(c["status"], dtype=str) == "converged"
        tl, tr, sd = fl(c["tau_l"])[ok], fl(c["tau_r"])[ok], fl(c["speed_diff"])[ok]
        E["%s.bvp_converged" % name] = int(ok.sum())
        E["%s.bvp_points" % name] = int(ok.size)
        ul, ur = np.unique(tl), np.unique(tr)
        grid = np.full((ul.size, ur.size), np.nan)
        grid[np.searchsorted(ul, tl), np.searchsorted(ur, tr)] = sd
        a, b = grid[:-1, :], grid[1:, :]
        m = ~np.isnan(a) & ~np.isnan(b)
        E["%s.sd_rises_tau_l" % name] = float(np.mean((a < b)[m])) if m.any() else 0.0
        a, b = grid[:, :-1], grid[:, 1:]
        m = ~np.isnan(a) & ~np.isnan(b)
        E["%s.sd_falls_tau_r" % name] = float(np.mean((a > b)[m])) if m.any() else 0.0
        E["%s.tl_max" % name], E["%s.tr_min" % name] = float(ul[-1]), float(ur[0])
        E["%s.tl_min" % name], E["%s.tr_max" % name] = float(ul[0]), float(ur[-1])
        v = grid[-1, 0]
        E["%s.sd_hi_tl_lo_tr" % name] = None if np.isnan(v) else float(v)
        v = grid[0, -1]
        E["%s.sd_lo_tl_hi_tr" % name] = None if np.isnan(v) else float(v)
        bvp[name] = {(x, y): z for x, y, z in zip(c["tau_l"], c["tau_r"], fl(c["speed_diff"])) if True}
        bvp[name + "ok"] = {(x, y) for x, y, s in zip(c["tau_l"], c["tau_r"], c["status"]) if s == "converged"}
    common = sorted(bvp["fig06ok"] & bvp["fig08ok"])
    E["fig06_08.bvp_common"] = len(common)
    E["fig06_08.bvp_max_diff"] = float(max(abs(bvp["fig06"][k] - bvp["fig08"][k]) for k in common)) if common else None
    # Fig 7
    h7, c = cols(os.path.join(D, "fig07_readings.csv"))
    idx = {(c["clock"][k], c["reset_factor"][k]): k for k in range(len(c["clock"])) if c["method"][k] == "closed-form"}
    k = idx[("global", "strike_angle")]
    E["fig07.global_eq38.heel_strikes"] = int(c["heel_strikes"][k])
    E["fig07.global_eq38.walking_time"] = float(c["walking_time"][k])
    E["fig07.global_eq38.t_final"] = float(c["t_final"][k])
    E["fig07.global_eq38.last_step"] = float(c["last_step_duration"][k])
    E["fig07.t_end"] = float(h7["t_end"])
    E["fig07.per_step_hip.heel_strikes"] = int(c["heel_strikes"][idx[("per_step", "hip_angle")]])
    E["fig07.global_hip.t_final"] = float(c["t_final"][idx[("global", "hip_angle")]])
    # Fig 9
    b9, ly = bif(os.path.join(D, "fig09_bifurcation.csv"))
    for key in ("n_phi", "grid_step", "pd2", "pd4", "pd8", "phi_chaos", "chaos_fraction", "freeze_fraction", "walk_from", "walk_to", "p3_from", "p3_to",
                "freeze_inside_walk", "low_band_from", "low_band_next", "low_band_next_wmax"):
        E["fig09." + key] = b9[key]
    lyv = {q: v for q, v in ly.items() if not math.isnan(v)}
    E["lyap.max"] = max(lyv.values()) if lyv else None
    E["lyap.argmax"] = max(lyv, key=lyv.get) if lyv else None
    E["lyap.positive"] = sum(1 for v in lyv.values() if v > 0.001)
    # cascade
    cp = os.path.join(D, "certificates", "cascade.json")
    if os.path.exists(cp):
        j = json.load(open(cp))
        lv = [x for x in j["levels"] if x.get("proven")]
        E["cascade.levels_proven"] = len(lv)
        for x in lv:
            E["cascade.phi_%d_lo" % x["k"]] = h2f(x["phi"][0])
            E["cascade.phi_%d_hi" % x["k"]] = h2f(x["phi"][1])
        for x in j.get("deltas", []):
            E["cascade.delta_%d_lo" % x["k"]] = h2f(x["delta"][0])
            E["cascade.delta_%d_hi" % x["k"]] = h2f(x["delta"][1])
        nd = [x for x in lv if isinstance(x.get("normal_form"), dict) and x["normal_form"].get("nondegenerate") is True]
        E["cascade.nondegenerate"] = len(nd)
        for x in nd:
            E["cascade.c_%d_lo" % x["k"]] = h2f(x["normal_form"]["c"][0])
            E["cascade.c_%d_hi" % x["k"]] = h2f(x["normal_form"]["c"][1])
        est = j.get("phi_inf_estimate", {}).get("with_feigenbaum_delta")
        E["cascade.phi_inf_estimate"] = float(est) if est else None
        E["cascade.windows_proven"] = sum(1 for x in j.get("windows", []) if x.get("proven"))
        ch = [x for x in j.get("chaos", []) if x.get("proven")]
        E["cascade.chaos_phases"] = len(ch)
        E["cascade.chaos_phi_max"] = max(float(x["phi"]) for x in ch) if ch else None
        E["cascade.chaos_phi_min"] = min(float(x["phi"]) for x in ch) if ch else None
    # all proven levels (levels-only certificate) and the phi_inf extrapolation, recomputed here
    lp = os.path.join(D, "certificates", "cascade_levels.json")
    cl = json.load(open(lp)) if os.path.exists(lp) else (json.load(open(cp)) if os.path.exists(cp) else None)
    if os.path.exists(lp):
        lv = [x for x in cl["levels"] if x.get("proven")]
        E["levels.count"] = len(lv)
        E["levels.phi_prev_lo"], E["levels.phi_prev_hi"] = h2f(lv[-2]["phi"][0]), h2f(lv[-2]["phi"][1])
        E["levels.phi_last_lo"], E["levels.phi_last_hi"] = h2f(lv[-1]["phi"][0]), h2f(lv[-1]["phi"][1])
        for x in cl.get("deltas", []):
            E["levels.delta_%d_lo" % x["k"]], E["levels.delta_%d_hi" % x["k"]] = h2f(x["delta"][0]), h2f(x["delta"][1])
        E["thm.cascade_levels.supercritical"] = sum(1 for L in lv if L.get("normal_form", {}).get("supercritical") is True and h2f(L["normal_form"]["c"][0]) > 0)
    if cl:
        lv = [x for x in cl["levels"] if x.get("proven")]
        ds = cl.get("deltas", [])
        if len(lv) >= 3 and len(ds) >= 2:
            m1 = np.mean([h2f(v) for v in lv[-1]["phi"]])
            m0 = np.mean([h2f(v) for v in lv[-2]["phi"]])
            dl = np.array([[h2f(v) for v in x["delta"]] for x in ds[-2:]])
            E["levels.delta_band_lo"], E["levels.delta_band_hi"] = float(dl[:, 0].min()), float(dl[:, 1].max())
            E["levels.phi_inf"] = float(m1 + (m1 - m0) / (dl[-1].mean() - 1))
            ends = sorted(float(m1 + (m1 - m0) / (d - 1)) for d in (dl[:, 0].min(), dl[:, 1].max()))
            E["levels.phi_inf_lo"], E["levels.phi_inf_hi"] = ends
            E["levels.phi_inf_beyond"] = h2f(lv[-1]["phi"][0]) - ends[1]
        # the map's turning points at every proven phi_k (cascade_maps/level_k.csv, fog maps)
        mech = []
        for L in lv:
            mp = os.path.join(D, "cascade_maps", "level_%d.csv" % L["k"])
            if not os.path.exists(mp):
                continue
            _, c = cols(mp)
            sel = np.array(c["n"], dtype=str) == "1"
            ww, ff = fl(c["w"])[sel], fl(c["fn"])[sel]
            o = np.argsort(ww)
            ww, ff = ww[o], ff[o]
            a, b, cc = ff[:-2], ff[1:-1], ff[2:]
            ok = ~(np.isnan(a) | np.isnan(b) | np.isnan(cc))
            mins = np.where(ok & (b < a) & (b <= cc))[0] + 1
            maxs = np.where(ok & (b > a) & (b >= cc))[0] + 1
            if mins.size == 0:
                continue
            im = mins[np.argmin(ff[mins])]
            lm = maxs[ww[maxs] < ww[im]]
            if lm.size == 0:
                continue
            iM = lm[np.argmax(ww[lm])]
            box = np.array([[h2f(v) for v in b2] for b2 in L["box"][:-1]])
            k = L["k"]
            fr = -ww[np.isnan(ff)]
            rec = {"phi": float(np.mean([h2f(v) for v in L["phi"]])), "cmax": float(ww[iM]), "fcmax": float(ff[iM]), "cmin": float(ww[im]),
                   "fcmin": float(ff[im]), "orbit_lo": float(box.min()), "orbit_hi": float(box.max()), "freeze": float(fr.max()) if fr.size else None}
            rec["gap"] = rec["fcmax"] - rec["cmin"]
            for key, v in rec.items():
                E["mech.%d.%s" % (k, key)] = v
            E["mech.grid_step"] = float((ww[-1] - ww[0]) / (ww.size - 1))
            mech.append(rec)
        if mech:
            E["mech.levels"] = len(mech)
            E["mech.span_both"] = sum(1 for r in mech if r["orbit_lo"] <= r["cmax"] and r["cmin"] <= r["orbit_hi"])
            E["mech.gap_min"] = min(r["gap"] for r in mech)
            E["mech.gap_max"] = max(r["gap"] for r in mech)
            E["mech.turning_distance"] = mech[-1]["cmin"] - mech[-1]["cmax"]
            E["mech.orbit_freeze_margin"] = -mech[-1]["orbit_hi"] - mech[-1]["freeze"]
            close = None
            for x in reversed(ds):
                if abs(np.mean([h2f(v) for v in x["delta"]]) - 4.6692016) < 0.1:
                    close = x["k"]
                else:
                    break
            E["mech.delta_close_from"] = close
    # Sec. 4 torque peaks (closed form from the run parameters)
    h, _ = cols(os.path.join(D, "fig10_maps.csv"))
    lg, th = float(h["l"]), float(h["theta_h"])
    E["torque.l"], E["torque.theta_h"] = lg, th
    E["torque.coef_r"] = 2 * lg * math.sin(th)
    E["torque.ratio"] = 1 / (lg * math.sin(th))
    E["torque.paper_ratio"] = 2 / 0.23
    E["torque.theta_h_for_023"] = math.asin(0.115 / lg)
    E["torque.coef_r_l07"] = 1.4 * math.sin(th)
    E["torque.ratio_l07"] = 1 / (0.7 * math.sin(th))
    E["torque.ratio_diff_pct"] = 100 * (1 - E["torque.ratio"] / E["torque.paper_ratio"])
    # Figs 10-12
    for f, fam in (("fig10", "tau_l"), ("fig11", "phi"), ("fig12a", "tau_r"), ("fig12b", "theta_reset")):
        _, mp = cols(os.path.join(D, f + "_maps.csv"))
        _, cr = cols(os.path.join(D, f + "_crossings.csv"))
        mv, mw, mn, mf = fl(mp[fam]), fl(mp["w"]), np.array(mp["n"], dtype=str), np.array(mp["fn"], dtype=str)
        hm, _ = cols(os.path.join(D, f + "_maps.csv"))
        E["%s.w_step" % f] = (float(hm["w_to"]) - float(hm["w_from"])) / (int(hm["w_steps"]) - 1)
        cv, cw, cn, cm = fl(cr[fam]), fl(cr["w"]), np.array(cr["n"], dtype=str), np.array(cr["min_period"], dtype=str)
        for i, v in enumerate(np.unique(mv)):
            E["%s.value_%d" % (f, i)] = float(v)
            inwin = (cv == v) & (cw >= WLO) & (cw <= WHI)
            E["%s.p1_low_%d" % (f, i)] = int(np.sum(inwin & (cn == "1")))
            E["%s.p3_low_%d" % (f, i)] = int(np.sum(inwin & (cn == "3") & (cm == "3")))
            sel = (mv == v) & (mn == "1") & (mf == "")
            E["%s.freeze_speed_%d" % (f, i)] = float((-mw[sel]).max()) if sel.any() else None
    E["fig13a.fold_tau_l"] = fold_min(os.path.join(D, "fig13a_events.csv"))
    h, c = cols(os.path.join(D, "fig13a_events.csv"))
    E["fig13a.q_max"] = float(h["q_max"])
    E["fig13a.high_speed_folds"] = int(np.sum((np.array(c["event"], dtype=str) == "fold") & (fl(c["x"]) < WLO)))
    panels = ["fig13a", "fig13b", "fig13c", "fig13d", "fig13p3"]
    panels += sorted(os.path.basename(x)[:-11] for x in glob.glob(os.path.join(D, "fig13?_tr*_events.csv")))
    for f in panels:
        h, c = cols(os.path.join(D, f + "_events.csv"))
        q = h.get("param", "tau_l")
        ev = np.array(c["event"], dtype=str)
        fast = np.sort(fl(c[q])[(ev == "fold") & (fl(c["x"]) < WLO)])
        if f in ("fig13a", "fig13b") or f.startswith("fig13d"):
            if fast.size:
                E[f + ".fast_fold"] = float(fast[0])
            else:
                _, cc = cols(os.path.join(D, f + "_curves.csv"))
                st = (np.array(cc["stable"], dtype=str) == "1") & (fl(cc["x"]) < WLO)
                E[f + ".fast_mult_max"] = float(fl(cc["multiplier"])[st].max()) if st.any() else None
        _, cc = cols(os.path.join(D, f + "_curves.csv"))
        qq, cu, sb = fl(cc[q]), np.array(cc["curve"], dtype=str), np.array(cc["stable"], dtype=str) == "1"
        same_curve = cu[1:] == cu[:-1]
        E[f + ".stable_extent"] = float(np.sum(np.abs(np.diff(qq))[same_curve & sb[1:] & sb[:-1]]))
        fo = np.sort(fl(c[q])[ev == "fold"])
        fp = np.sort(fl(c[q])[ev == "flip"])
        E[f + ".folds"], E[f + ".flips"] = int(fo.size), int(fp.size)
        for i, x in enumerate(fo):
            E["%s.fold_%d" % (f, i)] = float(x)
        for i, x in enumerate(fp):
            E["%s.flip_%d" % (f, i)] = float(x)
    # Fig 14
    _, c = cols(os.path.join(D, "fig14_period3.csv"))
    tl, tr = fl(c["tau_l"]), fl(c["tau_r"])
    st = (np.array([int(x) for x in c["p3_stable"]]) > 0) | (np.array(c["attractor_period"], dtype=str) == "3")
    E["fig14.points"] = int(tl.size)
    E["fig14.p3_exist"] = int(np.sum(np.array([int(x) for x in c["p3_points"]]) > 0))
    E["fig14.p3_stable"] = int(st.sum())
    for k, arr in (("tl", tl), ("tr", tr)):
        E["fig14.stable_%s_min" % k] = float(arr[st].min()) if st.any() else None
        E["fig14.stable_%s_max" % k] = float(arr[st].max()) if st.any() else None
    # entropy scan
    hs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(D, "certificates", "horseshoe_phi", "*.json")))]
    if hs:
        ok = [(float(j["inputs"]["params"]["phi"]), h2f(j["claims"]["log_entropy_lower"])) for j in hs if j.get("verdict") == "proven"]
        E["entropy.proven"], E["entropy.scanned"] = len(ok), len(hs)
        E["entropy.phi_min"] = min(p for p, _ in ok) if ok else None
        E["entropy.phi_max"] = max(p for p, _ in ok) if ok else None
        E["entropy.max"] = max(h for _, h in ok) if ok else None
    # certified regions
    bx = [json.load(open(p)) for p in glob.glob(os.path.join(D, "certificates", "steps", "*.json"))]
    if bx:
        E["certified.boxes"] = len(bx)
        E["certified.steps"] = sum(1 for j in bx if j.get("verdict") == "verified")
        E["certified.freezes"] = sum(1 for j in bx if j.get("verdict") == "freezes")
        E["certified.undecided"] = len(bx) - E["certified.steps"] - E["certified.freezes"]
        d = [j for j in bx if j["inputs"]["params"]["phi"] == "-pi/2" and "m_hi" not in j["inputs"]["params"]]
        mb = [j for j in bx if j["inputs"]["params"]["phi"] == "-pi/2" and "m_hi" in j["inputs"]["params"]]
        if mb:
            E["certified.mbox_m_lo"] = float(mb[0]["inputs"]["params"]["m"])
            E["certified.mbox_m_hi"] = float(mb[0]["inputs"]["params"]["m_hi"])
            spd = lambda j, k: -float(j["inputs"][k])  # noqa: E731
            mf = [j for j in mb if j.get("verdict") == "freezes"]
            ms = [j for j in mb if j.get("verdict") == "verified"]
            E["certified.mbox_freeze_low"] = min(spd(j, "w_hi") for j in mf) if mf else None
            E["certified.mbox_freeze_max"] = max(spd(j, "w") for j in mf) if mf else None
            E["certified.mbox_step_min"] = min(spd(j, "w_hi") for j in ms) if ms else None
            E["certified.mbox_step_max"] = max(spd(j, "w") for j in ms) if ms else None
            E["certified.mbox_decided"] = len(mf) + len(ms)
            E["certified.mbox_boxes"] = len(mb)
        fz_hi = [-float(j["inputs"]["w"]) for j in d if j.get("verdict") == "freezes"]
        fz_lo = [-float(j["inputs"]["w_hi"]) for j in d if j.get("verdict") == "freezes"]
        stp = [-float(j["inputs"]["w_hi"]) for j in d if j.get("verdict") == "verified"]
        E["certified.freeze_low"] = min(fz_lo) if fz_lo else None
        E["certified.freeze_max"] = max(fz_hi) if fz_hi else None
        E["certified.step_min"] = min(stp) if stp else None
        E["certified.boundary_lo"] = max(fz_hi) if fz_hi else None
        above = [s for s in stp if not fz_hi or s >= max(fz_hi)]
        E["certified.boundary_hi"] = min(above) if stp else None
        bh = E["certified.boundary_hi"]
        up = [j for j in d if bh is not None and -float(j["inputs"]["w_hi"]) >= bh]
        E["certified.steps_above"] = sum(1 for j in up if j.get("verdict") == "verified")
        E["certified.boxes_above"] = len(up)
        p = os.path.join(D, "sens", "m70", "freeze_maps.csv")
        E["certified.numerical_boundary"] = freeze_speed(p) if os.path.exists(p) else None
    # theorems
    checks = {}
    cc = os.path.join(D, "certificates", "checks.csv")
    if os.path.exists(cc):
        _, c = cols(cc)
        checks = dict(zip(c["certificate"], c["exit_code"]))
    n = 0
    for p in sorted(glob.glob(os.path.join(D, "certificates", "*.json"))):
        j = json.load(open(p))
        rel = "certificates/" + os.path.basename(p)
        if j.get("kind") == "periodic_orbit" and j.get("verdict") == "proven":
            n += 1
            m = j["results"]["multiplier"]
            E["thm.%s.mult_lo" % rel], E["thm.%s.mult_hi" % rel] = h2f(m[0]), h2f(m[1])
        elif j.get("kind") == "covering" and j.get("verdict") == "proven":
            n += 1
            E["thm.%s.entropy" % rel] = h2f(j["claims"]["log_entropy_lower"])
        elif j.get("kind") == "cascade" and rel.endswith("cascade_levels.json"):
            n += 1
        elif j.get("kind") == "cascade":
            n += 1
            E["thm.cascade.supercritical"] = sum(1 for L in j.get("levels", []) if L.get("proven") and "normal_form" in L
                                                 and L["normal_form"].get("supercritical") is True and h2f(L["normal_form"]["c"][0]) > 0)
        elif j.get("kind") == "cantor" and j.get("verdict") == "proven":
            n += 1
            cl = j["claims"]
            E["thm.cantor.dim_lo"], E["thm.cantor.dim_hi"] = h2f(cl["dimension"][0]), h2f(cl["dimension"][1])
            E["thm.cantor.kappa_lo"], E["thm.cantor.kappa_hi"] = h2f(cl["kappa"][0]), h2f(cl["kappa"][1])
    E["thm.count"] = n
    # the Cantor-set section: from the certificate's own pieces (counts recomputed) and claims
    cp = os.path.join(D, "certificates", "cantor.json")
    if os.path.exists(cp):
        j = json.load(open(cp))
        if j.get("verdict") == "proven":
            cl, pcs = j["claims"], j["pieces"]
            E["cantor.window_lo"], E["cantor.window_hi"] = h2f(j["inputs"]["window"][0]), h2f(j["inputs"]["window"][1])
            E["cantor.pieces"] = len(pcs)
            E["cantor.max_round"] = max(int(q[3]) for q in pcs)
            # components: maximal runs of survivor pieces (round 0); those in G are claimed alive
            runs, prev = 0, False
            for q in pcs:
                cur = int(q[3]) == 0
                runs += cur and not prev
                prev = cur
            E["cantor.components"] = int(cl["alive_components"])
            if runs < E["cantor.components"]:
                E["cantor.components"] = None  # more alive components than survivor runs: inconsistent
            E["cantor.edges"] = int(cl["edges"])
            E["cantor.expansion"] = h2f(cl["expansion_lambda"])
            E["cantor.dim_lo"], E["cantor.dim_hi"] = h2f(cl["dimension"][0]), h2f(cl["dimension"][1])
            E["cantor.kappa_lo"], E["cantor.kappa_hi"] = h2f(cl["kappa"][0]), h2f(cl["kappa"][1])
            E["cantor.entropy_lo"], E["cantor.entropy_hi"] = h2f(cl["log_entropy"][0]), h2f(cl["log_entropy"][1])
            if j.get("checks", {}).get("exits_freeze") == "proven":
                E["cantor.exit_steps"] = int(j["exits"]["max_steps"])
            sp = os.path.join(D, "cantor_survival_5.45.csv")
            if os.path.exists(sp):
                hs_, _, _ = table(sp)
                E["cantor.mc_kappa"] = float(hs_["kappa_estimate"])
                E["cantor.mc_kappa_se"] = float(hs_["kappa_stderr"])
    if hs:
        E["thm.hs_scan_accepted"] = sum(1 for k, v in checks.items() if k.startswith("certificates/horseshoe_phi/") and v == "0")
    # certified parameter regions (prove-regions CSVs), recomputed here from the rows
    for plane in ("tau", "phi"):
        rp = os.path.join(D, "regions_%s.csv" % plane)
        if not os.path.exists(rp):
            continue
        h, c = cols(rp)
        n = len(c["class"])
        if plane == "tau":
            sz = [(float(c["tau_l_hi"][i]) - float(c["tau_l_lo"][i])) * (float(c["tau_r_hi"][i]) - float(c["tau_r_lo"][i])) for i in range(n)]
        else:
            sz = [float(c["phi_hi"][i]) - float(c["phi_lo"][i]) for i in range(n)]
        tot = sum(sz) or 1.0
        E["regions.%s.boxes" % plane] = n
        for k in set(c["class"]):
            E["regions.%s.%s.boxes" % (plane, k)] = sum(1 for x in c["class"] if x == k)
            E["regions.%s.%s.fraction" % (plane, k)] = sum(sz[i] for i in range(n) if c["class"][i] == k) / tot
        if plane == "tau":
            p3 = [i for i in range(n) if c["period3"][i] == "1" or c["class"][i] == "attracting_p3"]
            E["regions.tau.p3_fraction"] = sum(sz[i] for i in p3) / tot
            if p3:
                E["regions.tau.p3_tl_lo"] = min(float(c["tau_l_lo"][i]) for i in p3)
                E["regions.tau.p3_tl_hi"] = max(float(c["tau_l_hi"][i]) for i in p3)
                E["regions.tau.p3_tr_lo"] = min(float(c["tau_r_lo"][i]) for i in p3)
                E["regions.tau.p3_tr_hi"] = max(float(c["tau_r_hi"][i]) for i in p3)
    # sensitivity
    dm = []
    for vd in sorted(glob.glob(os.path.join(D, "sens", "*"))):
        if not os.path.exists(os.path.join(vd, "bifurcation.csv")):
            continue
        name = os.path.basename(vd)
        m = float([l.split(" = ", 1)[1] for l in open(os.path.join(vd, "variant.txt")) if l.startswith("m = ")][0])
        b, _ = bif(os.path.join(vd, "bifurcation.csv"))
        k = "sens.%s." % name
        E[k + "m"] = m
        for key in ("pd2", "pd4", "phi_chaos", "p3_from", "p3_to"):
            E[k + key] = b[key]
        E[k + "freeze_speed"] = freeze_speed(os.path.join(vd, "freeze_maps.csv"))
        E[k + "fold_tau_l"] = fold_min(os.path.join(vd, "fold_events.csv"))
        if name.startswith("m"):
            dm.append((m, b["phi_chaos"], E[k + "fold_tau_l"], b["p3_from"], b["p3_to"], E[k + "freeze_speed"], b["pd2"]))
        if name.startswith("l07"):
            E["sens.l07.phi_chaos"], E["sens.l07.freeze"], E["sens.l07.fold"] = b["phi_chaos"], E[k + "freeze_speed"], E[k + "fold_tau_l"]
    dm_all = sorted(dm, key=lambda x: x[0])
    dm = [x for x in dm_all if x[1] is not None]
    if len(dm) >= 2:
        E["sens.jump_first"], E["sens.m_first_lo"], E["sens.m_first_hi"] = dm[1][1] - dm[0][1], dm[0][0], dm[1][0]
        if len(dm) > 2:
            E["sens.jump_second"], E["sens.m_second_lo"], E["sens.m_second_hi"] = dm[2][1] - dm[1][1], dm[1][0], dm[2][0]
        E["sens.m_lo"], E["sens.m_hi"], E["sens.masses"] = dm_all[0][0], dm_all[-1][0], len(dm_all)
        fo_ = [x for x in dm_all if x[2] is not None]
        if fo_:
            E["sens.fold_at_m_lo"], E["sens.fold_m_lo"] = fo_[0][2], fo_[0][0]
            E["sens.fold_at_m_hi"], E["sens.fold_m_hi"] = fo_[-1][2], fo_[-1][0]
            le3 = [x for x in fo_ if x[2] <= 3.0]
            if le3:
                E["sens.m_fold_3"], E["sens.phi_chaos_at_fold_3"], E["sens.pd2_at_fold_3"] = le3[0][0], le3[0][1], le3[0][6]
        inw = [x[0] for x in dm_all if x[3] is not None and x[3] <= -math.pi / 2 <= x[4]]
        E["sens.p3_contains_count"] = len(inw)
        for i, x in enumerate(inw):
            E["sens.p3_contains_%d" % i] = x
        for key, idx in (("phi_chaos", 1), ("pd2", 6), ("freeze", 5), ("fold", 2)):
            xs = [x[idx] for x in dm_all if x[idx] is not None]
            E["sens.spread_" + key] = (max(xs) - min(xs)) if xs else None
    if "sens.eq38_m70.phi_chaos" in E and E["sens.eq38_m70.phi_chaos"] is not None and dm:
        E["sens.eq38.phi_chaos"] = E["sens.eq38_m70.phi_chaos"]
        E["sens.eq38.nearest_m"] = min(dm, key=lambda x: abs(x[1] - E["sens.eq38_m70.phi_chaos"]))[0]
        E["sens.eq38.fold"] = E["sens.eq38_m70.fold_tau_l"]
    fo = [v for k, v in E.items() if k.startswith("sens.") and k.endswith(".fold_tau_l") and v is not None]
    if fo:
        E["sens.fold_min_all"] = min(fo)
    for p in sorted(glob.glob(os.path.join(D, "sens", "fig07_m*", "fig07_readings.csv"))):
        h, c = cols(p)
        m = float(h["m"])
        E["sens.fig07.m%g" % m] = m
        for k in range(len(c["clock"])):
            if c["method"][k] == "closed-form":
                E["sens.fig07.m%g.%s_%s" % (m, c["clock"][k], c["reset_factor"][k])] = float(c["t_final"][k]) if c["end"][k] == "freeze" else None
    clinical_expected(D, E)
    E.update(noise_expected(D))
    E.update(nonlinear_expected(D))
    E.update(interventions_expected(D))
    return E


def interventions_expected(D):
    """iv.* numbers: band widths recomputed as band_hi - band_lo from the CSV rows (not the
    band_width column), |w*| from boundary_hi, the no-slow-walking rows counted from the status
    columns; the boundary, band and minimal changes read again from the certificates' hex fields."""
    E = {}
    cp = os.path.join(D, "certificates", "basin_boundary.json")
    if os.path.exists(cp):
        j = json.load(open(cp))
        if j.get("verdict") == "proven":
            r = j["results"][0]
            lo, hi = (h2f(x) for x in r["boundary"]["enclosure"][0])
            assert lo <= hi
            E["iv.boundary_lo"], E["iv.boundary_hi"] = lo, hi
            E["iv.boundary_abs"] = E["iv.boundary_abs2"] = -hi
            E["iv.boundary_mult_lo"], E["iv.boundary_mult_hi"] = (h2f(x) for x in r["boundary"]["multiplier"])
            E["iv.band_lo"], E["iv.band_hi"] = (h2f(x) for x in r["band"]["J"][0])
            E["iv.fast_lo"], E["iv.fast_hi"] = (h2f(x) for x in r["fast_orbit"]["enclosure"][0])
    for iv in ("cadence", "step-length", "push-off"):
        path = os.path.join(D, "interventions_%s.csv" % iv)
        if not os.path.exists(path):
            continue
        h, c = cols(path)
        k = "iv.%s" % iv.replace("-", "_")
        n = len(c["index"])
        E[k + ".n"] = n
        wd = [h2f(c["band_hi"][i]) - h2f(c["band_lo"][i]) for i in range(n) if c["band_status"][i] == "proven"]
        bd = [-h2f(c["boundary_hi"][i]) for i in range(n) if c["boundary_status"][i] == "proven"]
        E[k + ".width_min"] = min(wd) if wd else None
        E[k + ".width_max"] = max(wd) if wd else None
        E[k + ".bd_min"] = min(bd) if bd else None
        E[k + ".bd_max"] = max(bd) if bd else None
        E[k + ".nsw"] = sum(1 for x in c["no_slow_walking"] if x == "proven")
    for name in ("push_off", "step_length"):
        cp = os.path.join(D, "certificates", "no_slow_walking_%s.json" % name)
        if not os.path.exists(cp):
            continue
        j = json.load(open(cp))
        b = j["inputs"]["box"]
        E["iv.min.%s.lo" % name], E["iv.min.%s.hi" % name] = (h2f(x) for x in b["enclosure"])
        E["iv.min.%s.witness" % name] = float(j.get("witness", {}).get("value", "nan"))
        ok = j.get("verdict") == "proven" and all(r["checks"]["no_slow_walking"] == "proven" for r in j["results"]) and \
            j.get("witness", {}).get("status") == "verified"
        E["iv.min.%s.proven" % name] = ok
    return E


def nonlinear_expected(D):
    """Linear against nonlinear (DIR/nonlinear): the same quantities per model, re-derived here."""
    E = {}
    d = os.path.join(D, "nonlinear")
    if not os.path.isdir(d):
        return E
    per = {}
    for key, model in (("ip", "ip"), ("nl", "ip-nonlinear")):
        r = per[key] = {}
        p = os.path.join(d, "crossings_%s.csv" % model)
        if os.path.exists(p):
            _, c = cols(p)
            n = np.array(c["n"], dtype=str) == "1"
            wv, mv = fl(c["w"])[n], fl(c["multiplier"])[n]
            o = np.argsort(wv)
            for i, j in enumerate(o):
                E["nl.%s.fp_%d" % (key, i)] = float(wv[j])
                E["nl.%s.fp_mult_%d" % (key, i)] = float(mv[j])
        p = os.path.join(d, "periodic-orbit-p3-%s.json" % model)
        if os.path.exists(p):
            j = json.load(open(p))
            if j.get("verdict") == "proven":
                for i, b in enumerate(j["boxes"]["enclosure"]):
                    E["nl.%s.p3_x%d" % (key, i)] = (h2f(b[0]) + h2f(b[1])) / 2
                r["mult"] = [h2f(x) for x in j["results"]["multiplier"]]
                E["nl.%s.p3_mult_lo" % key], E["nl.%s.p3_mult_hi" % key] = r["mult"]
        p = os.path.join(d, "freezing-boundary-%s.json" % model)
        if os.path.exists(p):
            j = json.load(open(p))
            if j.get("verdict") == "freezing_boundary":
                r["fb"] = [h2f(x) for x in j["boundary"]]
                E["nl.%s.fb_a" % key], E["nl.%s.fb_b" % key] = r["fb"]
        p = os.path.join(d, "cascade-%s.json" % model)
        if os.path.exists(p):
            j = json.load(open(p))
            r["lv"] = []
            for L in j.get("levels", []):
                if not L.get("proven"):
                    continue
                k = L["k"]
                ph, sl = [h2f(x) for x in L["phi"]], [h2f(x) for x in L["slope"]]
                r["lv"].append(ph)
                E["nl.%s.phi_%d_lo" % (key, k)], E["nl.%s.phi_%d_hi" % (key, k)] = ph
                E["nl.%s.slope_%d_lo" % (key, k)], E["nl.%s.slope_%d_hi" % (key, k)] = sl
        p = os.path.join(d, "bifurcation_%s.csv" % model)
        if os.path.exists(p):
            _, c = cols(p)
            phi, reg = fl(c["phi"]), np.array(c["regime"], dtype=str)
            ch = phi[reg == "chaotic"]
            E["nl.%s.phi_chaos" % key] = float(ch.max()) if ch.size else None
            if key == "ip":
                u = np.unique(phi)
                E["nl.phi_grid"] = float((u[-1] - u[0]) / (u.size - 1))
        p = os.path.join(d, "fold_events_%s.csv" % model)
        if os.path.exists(p):
            _, c = cols(p)
            ev, q, x = np.array(c["event"], dtype=str), fl(c["tau_l"]), fl(c["x"])
            sel = (ev == "fold") & (x >= WLO) & (x <= WHI)
            E["nl.%s.fold_tau_l" % key] = float(q[sel].min()) if sel.any() else None
    ip, nl = per["ip"], per["nl"]
    if "fb" in ip and "fb" in nl:
        E["nl.diff_fb"] = nl["fb"][0] - ip["fb"][0]
    if "mult" in ip and "mult" in nl:
        E["nl.p3_mult_ratio"] = sum(nl["mult"]) / sum(ip["mult"])
    if ip.get("lv") and nl.get("lv"):
        k = min(len(ip["lv"]), len(nl["lv"]))
        E["nl.levels_both"] = k
        E["nl.levels_pairs"] = k
        E["nl.max_dphi"] = max(abs(sum(a) / 2 - sum(b) / 2) for a, b in zip(ip["lv"][:k], nl["lv"][:k]))
        E["nl.levels_disjoint"] = sum(1 for a, b in zip(ip["lv"][:k], nl["lv"][:k]) if a[1] < b[0] or b[1] < a[0])
    return E


def noise_expected(D):
    """noise.* numbers from the WALKER rows of fog noise (not its summary): freeze fraction, mean
    steps walked censored at --steps, pooled stride-time CV (per-walker Welford sums combined as
    sum n m / sum n and M2 = sum m2 + sum n (m - mean)^2)."""
    E = {}
    wp = os.path.join(D, "noise_walkers.csv")
    if not os.path.exists(wp):
        return E
    h, c = cols(wp)
    steps = int(h["steps"])
    axis = h.get("sweep", "sigma_phi")
    E["noise.walkers"], E["noise.steps"] = int(h["walkers"]), steps
    lev = np.array([int(x) for x in c["level"]])
    E["noise.levels"] = int(lev.max()) + 1
    frozen = np.array([x == "frozen" for x in c["outcome"]])
    walked = np.minimum(np.array([int(x) for x in c["steps_walked"]]), steps)
    n, mT, m2T = fl(c["cv_n"]), fl(c["mean_T"]), fl(c["m2_T"])
    sig = fl(c[axis])
    half = None
    for j in range(E["noise.levels"]):
        s = lev == j
        E["noise.L%d.sigma" % j] = float(sig[s][0])
        p = float(frozen[s].mean())
        E["noise.L%d.p_freeze" % j] = p
        E["noise.L%d.mean_steps" % j] = float(walked[s].mean())
        nn = n[s].sum()
        if nn > 1:
            mean = float((n[s] * mT[s]).sum() / nn)
            M2 = float(m2T[s].sum() + (n[s] * (mT[s] - mean) ** 2).sum())
            E["noise.L%d.cv_T" % j] = math.sqrt(M2 / (nn - 1)) / mean
        else:
            E["noise.L%d.cv_T" % j] = None
        if half is None and p >= 0.5:
            half = float(sig[s][0])
    E["noise.sigma_half"] = half
    return E


def section(text, title_start):
    """The text of the REPORT.md section whose '## ' title starts with title_start."""
    parts = re.split(r"\n(?=## )", text)
    for p in parts:
        if p.startswith("## " + title_start):
            return p
    return ""


def spectral_radius(adj):
    a = np.array(adj, dtype=float)
    return float(max(abs(np.linalg.eigvals(a)))) if a.size else 0.0


STATEMENT_CHECKS = 10  # groups in text_checks(): coverings, phi_inf, Fig. 9 freezing, overclaims, IP swing leg, freezing-boundary sources (2), fig09 inset, map limits, region colours


def text_checks(D, text, E):
    """Checks of the report's statements (not only its numbers) against the data. Each one was added
    because the report once said something the data contradict."""
    fails = []
    # covering relations: printed from the adjacency matrix (A[i][j] = 1: f(I_i+1) covers I_j+1), and
    # consistent with the stated entropy bound (log spectral radius of the matrix)
    for p in sorted(glob.glob(os.path.join(D, "certificates", "*.json"))):
        j = json.load(open(p))
        if j.get("kind") != "covering" or j.get("verdict") != "proven":
            continue
        adj = j["claims"]["edges"]
        want = ["I%d->I%d" % (i + 1, k + 1) for i, row in enumerate(adj) for k, v in enumerate(row) if v]
        rel = "certificates/" + os.path.basename(p)
        row = [ln for ln in text.split("\n") if "`%s`" % rel in ln and ln.startswith("|")]
        if not row:
            fails.append("theorem table has no row for %s" % rel)
            continue
        m = re.search(r"covering relations (.*?) on intervals", row[0])
        got = [x.strip() for x in m.group(1).split(",")] if m else []
        if sorted(got) != sorted(want):
            fails.append("covering relations of %s printed as %s, the adjacency matrix %s gives %s" % (rel, got, adj, want))
        h = h2f(j["claims"]["log_entropy_lower"])
        if h > math.log(spectral_radius(adj)) + 1e-12:
            fails.append("%s: entropy bound %.6f exceeds log(spectral radius) %.6f of the printed relations" % (rel, h, math.log(spectral_radius(adj))))
    # the phi_inf estimate lies beyond every proven phi_k (of every cascade certificate)
    if E.get("levels.phi_inf_hi") is not None:
        for p in glob.glob(os.path.join(D, "certificates", "cascade*.json")):
            for L in json.load(open(p)).get("levels", []):
                if L.get("proven") and not E["levels.phi_inf_hi"] < h2f(L["phi"][0]):
                    fails.append("phi_inf band end %.12f does not lie beyond phi_%d = %s (%s)" % (E["levels.phi_inf_hi"], L["k"], L["phi"][0], os.path.basename(p)))
    if "phi_inf ~" in text and E.get("levels.phi_inf") is None:
        fails.append("REPORT.md quotes a phi_inf estimate but no proven levels give one")
    # Fig. 9: freezing inside the walking range only if the data have it
    s9 = section(text, "Fig. 9")
    if E.get("fig09.freeze_inside_walk") == 0 and re.search(r"freezing\s+alternate|and freezing alternate|freezing .{0,20}alternate", s9):
        fails.append("Fig. 9 text says freezing alternates with chaos, but no phi in the walking range freezes")
    # overclaims that the data never supported
    for pat, why in ((r"now a theorem", "a theorem only of the model with m = 70 kg"),
                     (r"(?<!not an )independent check(?!er)", "check-certificate is a same-code re-run, not an independent check (the independent checker is fog-check)"),
                     (r"rad per kg", "a linear slope over a nonlinear curve"),
                     (r"folds and a freezing set close to the attractor", "unsupported mechanism for delta_k")):
        if re.search(pat, text):
            fails.append("REPORT.md says '%s' (%s)" % (pat, why))
    # IP sections: no swing leg
    for t in ("Fig. 7", "Fig. 8"):
        if re.search(r"swing leg diverged", section(text, t)):
            fails.append("%s section mentions a diverging swing leg: the IP has none" % t)
    # one source per freezing boundary: every number quoted right after 'freezing boundary' is a
    # re-derived freezing value (maps grid, sensitivity, certified boxes, cascade maps)
    fz = [v for k, v in E.items() if isinstance(v, float) and (".freeze_speed" in k or k.startswith("certified.") or k.endswith(".freeze")
                                                                or k.startswith("sens.spread_freeze") or k == "sens.l07.freeze")]
    # linear against nonlinear: the proven brackets of both models and their distance (quoted unsigned)
    fz += [abs(v) for k, v in E.items() if isinstance(v, float) and k.startswith("nl.") and ("fb" in k)]
    for m in re.finditer(r"freezing boundary(?: \|w\|)?[^0-9\n|:;]{0,80}?(\d+\.\d+)", text):
        x = float(m.group(1))
        dig = len(m.group(1).split(".")[1])
        if not any(abs(x - v) <= 0.5 * 10 ** -dig + 1e-12 for v in fz):
            fails.append("freezing boundary %s quoted in REPORT.md is none of the re-derived freezing values" % m.group(1))
    if E.get("fig10.freeze_speed_5") is not None and E.get("fig12a.freeze_speed_1") is not None and E["fig10.freeze_speed_5"] != E["fig12a.freeze_speed_1"]:
        fails.append("freezing boundary at (tau_l, tau_r) = (5, 35) differs between Fig. 10 and Fig. 12A")
    # fig09: the inset hides no walking phi
    ip = os.path.join(D, "figures", "fig09_bifurcation.png.inset.json")
    if os.path.exists(ip):
        box = json.load(open(ip))
        _, c = cols(os.path.join(D, "fig09_bifurcation.csv"))
        ph, rg = fl(c["phi"]), np.array(c["regime"], dtype=str)
        hid = (ph >= box["phi_from"]) & (ph <= box["phi_to"]) & (rg != "freezing")
        if hid.any():
            fails.append("fig09 inset covers %d walking points (phi %.3f..%.3f)" % (int(hid.sum()), box["phi_from"], box["phi_to"]))
    elif os.path.exists(os.path.join(D, "figures", "fig09_bifurcation.png")):
        fails.append("fig09 inset position not recorded (figures/fig09_bifurcation.png.inset.json)")
    # maps: nothing runs off the plot
    for f in ("fig10", "fig11", "fig12a", "fig12b"):
        ap = os.path.join(D, "figures", f + "_maps.png.axes.json")
        if not os.path.exists(ap):
            fails.append("%s axis limits not recorded" % f)
            continue
        ax = json.load(open(ap))
        h, c = cols(os.path.join(D, f + "_maps.csv"))
        fam = h.get("family", ax["family"])
        vals, fn = np.array(c[fam], dtype=str), fl(c["fn"])
        for v, (lo, hi) in ax["ylim"].items():
            y = fn[(vals == v) & ~np.isnan(fn)]
            if y.size and (y.min() < lo or y.max() > hi):
                fails.append("%s panel %s = %s: values in [%.3f, %.3f] outside the plotted [%.3f, %.3f]" % (f, fam, v, y.min(), y.max(), lo, hi))
    # regions: freezing is red there as in every other figure
    src = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_regions.py")).read()
    m = re.search(r'"window_freezes":\s*"#([0-9a-fA-F]{6})"', src)
    if not m:
        fails.append("plot_regions.py: no colour for 'window_freezes'")
    else:
        r_, g_, b_ = (int(m.group(1)[i:i + 2], 16) for i in (0, 2, 4))
        if not (r_ > 1.5 * g_ and r_ > 1.5 * b_):
            fails.append("plot_regions.py draws freezing in #%s, not red as in the other figures" % m.group(1))
    return fails


def same(a, b):
    if a is None or b is None:
        return a is None and b is None
    if isinstance(a, bool) or isinstance(b, bool):
        return a == b
    a, b = float(a), float(b)
    return abs(a - b) <= 1e-9 * (1 + abs(a))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", required=True)
    a = ap.parse_args()
    D = a.dir
    fails = []
    rep = os.path.join(D, "REPORT.md")
    if not os.path.exists(rep):
        print("FAIL: %s missing" % rep)
        return 1
    text = open(rep).read()
    figs = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    if not figs:
        fails.append("REPORT.md references no figure")
    for f in figs:
        p = os.path.join(D, f)
        if not os.path.exists(p):
            fails.append("figure %s referenced by REPORT.md does not exist" % f)
        elif os.path.getsize(p) < 1000 or open(p, "rb").read(8) != b"\x89PNG\r\n\x1a\n":
            fails.append("figure %s is not a valid PNG" % f)
        pdf = p[:-4] + ".pdf"
        if p.endswith(".png") and not os.path.exists(pdf):
            fails.append("PDF companion %s missing" % os.path.relpath(pdf, D))
    nums = json.load(open(os.path.join(D, "report_numbers.json")))
    if sorted(nums.get("report.figures", [])) != sorted(set(figs)):
        fails.append("report_numbers.json figure list differs from REPORT.md")
    E = expected(D)
    checked = 0
    for k, v in sorted(nums.items()):
        if k == "report.figures":
            continue
        if k not in E:
            fails.append("number %s = %r: no independent derivation in check_report.py" % (k, v))
            continue
        if not same(v, E[k]):
            fails.append("number %s: report says %r, data give %r" % (k, v, E[k]))
        checked += 1
    tf = text_checks(D, text, E)
    fails += tf
    for f in fails:
        print("FAIL:", f)
    print("check_report: %d numbers re-derived, %d statements checked against the data (%d failed), %d figures present, %d failures" % (checked, STATEMENT_CHECKS, len(tf), len(figs), len(fails)))
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
