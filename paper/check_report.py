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
    for key in ("n_phi", "grid_step", "pd2", "pd4", "pd8", "phi_chaos", "chaos_fraction", "freeze_fraction", "walk_from", "walk_to", "p3_from", "p3_to"):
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
    # Figs 10-12
    for f, fam in (("fig10", "tau_l"), ("fig11", "phi"), ("fig12a", "tau_r"), ("fig12b", "theta_reset")):
        _, mp = cols(os.path.join(D, f + "_maps.csv"))
        _, cr = cols(os.path.join(D, f + "_crossings.csv"))
        mv, mw, mn, mf = fl(mp[fam]), fl(mp["w"]), np.array(mp["n"], dtype=str), np.array(mp["fn"], dtype=str)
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
    for f in ("fig13a", "fig13b", "fig13c", "fig13d", "fig13p3"):
        h, c = cols(os.path.join(D, f + "_events.csv"))
        q = h.get("param", "tau_l")
        ev = np.array(c["event"], dtype=str)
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
        elif j.get("kind") == "cascade":
            n += 1
            E["thm.cascade.supercritical"] = sum(1 for L in j.get("levels", []) if L.get("proven") and "normal_form" in L
                                                 and L["normal_form"].get("supercritical") is True and h2f(L["normal_form"]["c"][0]) > 0)
    E["thm.count"] = n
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
        if not name.startswith("eq38"):
            dm.append((m, b["phi_chaos"], E[k + "fold_tau_l"]))
    dm = sorted(x for x in dm if x[1] is not None)
    if len(dm) >= 2:
        E["sens.phi_chaos_per_kg"] = (dm[-1][1] - dm[0][1]) / (dm[-1][0] - dm[0][0])
        E["sens.m_lo"], E["sens.m_hi"] = dm[0][0], dm[-1][0]
        fl_ = [x for x in dm if x[2] is not None]
        if len(fl_) >= 2:
            E["sens.fold_per_kg"] = (fl_[-1][2] - fl_[0][2]) / (fl_[-1][0] - fl_[0][0])
            sl = E["sens.fold_per_kg"]
            E["sens.m_for_fold_3"] = fl_[0][0] + (3.0 - fl_[0][2]) / sl if sl != 0 else None
    inw = sorted(E["sens.m%g.m" % x[0]] for x in dm
                 if E["sens.m%g.p3_from" % x[0]] is not None and E["sens.m%g.p3_from" % x[0]] <= -math.pi / 2 <= E["sens.m%g.p3_to" % x[0]])
    if len(dm) >= 2:
        E["sens.p3_contains_count"] = len(inw)
        for i, x in enumerate(inw):
            E["sens.p3_contains_%d" % i] = x
    dd = [n for n in glob.glob(os.path.join(D, "sens", "m*")) if os.path.exists(os.path.join(n, "bifurcation.csv"))]
    if len(dm) >= 2:
        for key, col in (("phi_chaos", "phi_chaos"), ("pd2", "pd2"), ("freeze", "freeze_speed"), ("fold", "fold_tau_l")):
            xs = [E["sens.%s.%s" % (os.path.basename(n), col)] for n in dd]
            xs = [x for x in xs if x is not None]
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
    return E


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
    for f in fails:
        print("FAIL:", f)
    print("check_report: %d numbers re-derived, %d figures present, %d failures" % (checked, len(figs), len(fails)))
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
