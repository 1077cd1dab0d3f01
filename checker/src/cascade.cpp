// checker/src/cascade.cpp -- prove-cascade certificates (kind "cascade" / "fog.cascade_certificate").
//
// From the exact parameter texts and the stored boxes only (no number of the prover is trusted):
//   level k (p = 2^(k-1)): the checker's Krawczyk test of the extended system (x_0..x_{p-1}, phi)
//     over the stored box (K inside the interior): a unique flip point; Z = K cap box tightened;
//     the stated phi (hex and decimal) must contain Z_phi; minimal period (every proper divisor);
//     transversality d(multiplier)/dphi (Schur complement) != 0 and inside the stated slope;
//     normal form c = (g''/2)^2 + g'''/6 (composed Taylor jets), g', g'', g''' inside the stated
//     ones, non-degenerate / supercritical / subcritical flags implied by the checker's c.
//   window j: plain Krawczyk at the exact phase, |multiplier| < 1 inside the stated one, minimal
//     period, the phase certainly inside (phi_{j+1}, phi_j) of confirmed levels.
//   delta_k: (phi_k - phi_{k-1}) / (phi_{k+1} - phi_k) from the stated (confirmed) phi
//     enclosures must lie inside the stated delta (hex and decimal).
//   chaos: f^n at u1 < u2m < u2p < u3, the covering inequalities of the variant, continuity of
//     f^n on [u1, u2m] and [u2p, u3] (verified n-step chains on a cover), stated images contain
//     the checker's, entropy_lower_bound <= log(2)/n, beyond_last_level.
//   regions: prove-cascade no longer writes them (the phi axis is classified by prove-regions, whose
//     CSV fog-check re-proves); such entries carry no boxes or points to re-prove from, so any
//     classified region of an older certificate is "not confirmed".
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "model.hpp"
#include "nonlinear.hpp"
#include "orbit.hpp"
#include "report.hpp"

namespace fogcheck {

namespace {

Interval decimal_interval(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_string() || !v[1].is_string())
    throw BadInput(where + ": expected [\"lo\", \"hi\"] decimal strings");
  Ball a = parse_value(v[0].get<std::string>(), where + "[0]"), b = parse_value(v[1].get<std::string>(), where + "[1]");
  Interval I;
  // [lo, hi] with lo rounded down and hi rounded up (a decimal interval claim, enclosed outward:
  // the claim is the REAL interval between the decimals; an arf bracket slightly outside it is
  // only used if the decimal is not a binary number, and then contains it)
  arb_get_lbound_arf(I.lo(), a.get(), prec() + 64);
  arb_get_ubound_arf(I.hi(), b.get(), prec() + 64);
  return I;
}

void require_known(const json& e, const std::set<std::string>& known, const std::string& name, Report& r) {
  if (!e.is_object()) return;
  for (auto it = e.begin(); it != e.end(); ++it)
    if (!known.count(it.key())) r.fail(name + "." + it.key(), "", "a field fog-check does not know (cannot re-prove it)");
}

struct Level {
  bool ok = false;
  Interval phi;
};

std::string boxes_text(const std::vector<Interval>& X) {
  std::string s;
  for (auto& I : X) s += (s.empty() ? "" : " x ") + I.str();
  return s.size() > 300 ? s.substr(0, 297) + "..." : s;
}

// The zero of the (extended) periodic-orbit system in the stated box X. Krawczyk over X; where the
// checker's own enclosures are a little wider than the prover's and K(X) pokes out of X, the
// iteration B <- K(B) meet B (every zero of F in B lies in K(B), for any preconditioner) until
// K(B) lies in int(B): then F has exactly one zero in B, and as every zero in X lies in B, at most
// one in X. The zero's enclosure Z (tightened) must lie in X: the zero is proven inside the stated
// box. `how` says whether the iteration was needed.
bool krawczyk_inside(const Params& P, const std::vector<Interval>& X, bool ext, std::vector<Ball>& Z, std::string& why,
                     std::string* how = nullptr) {
  std::vector<Ball> B;
  for (auto& I : X) B.push_back(I.ball());
  std::string first_why;
  for (int round = 0; round < 4; ++round) {
    KrawczykResult k = krawczyk(P, B, ext);
    if (!k.ok) {
      why = (first_why.empty() ? "" : first_why + "; then ") + "Krawczyk operator not computable: " + k.why;
      return false;
    }
    size_t out = B.size();
    for (size_t i = 0; i < B.size() && out == B.size(); ++i)
      if (!(round == 0 ? X[i].contains_interior(k.K[i]) : bool(arb_contains_interior(B[i].get(), k.K[i].get())))) out = i;
    if (out == B.size()) {
      Z.resize(B.size());
      for (size_t i = 0; i < B.size(); ++i) intersect(k.K[i], B[i], Z[i]);
      tighten(P, Z, ext, 2);
      for (size_t i = 0; i < X.size(); ++i)
        if (!X[i].contains(Z[i])) {
          why = first_why + "; the zero's enclosure " + Z[i].str(17) + " is not inside the stated box (component " +
                std::to_string(i + 1) + ")";
          return false;
        }
      if (how && round > 0) *how = " (K(X) pokes out of X; " + std::to_string(round) + " rounds of B <- K(B) meet B, then K(B) in int(B))";
      return true;
    }
    if (first_why.empty())
      first_why = "K(box) not inside int(box) in component " + std::to_string(out + 1) + ": K = " + k.K[out].str(17);
    for (size_t i = 0; i < B.size(); ++i) {
      Ball t;
      if (!intersect(k.K[i], B[i], t)) {
        why = first_why + "; K(B) misses B in component " + std::to_string(i + 1) + ": no zero in the box";
        return false;
      }
      B[i] = t;
    }
  }
  why = first_why;
  return false;
}

void check_level(const Params& P0, const json& L, const std::string& name, std::map<int, Level>& levels, Report& r) {
  const int k = static_cast<int>(int_field(L, "k", name, 1, 20));
  const int p = 1 << (k - 1);
  require_known(L, {"k", "period", "arithmetic", "proven", "reason", "seconds", "phi", "phi_decimal", "slope", "transversal",
                    "minimal_period", "box", "normal_form"},
                name, r);
  if (levels.count(k)) {
    r.fail(name, "", "duplicate level");
    return;
  }
  if (!L.contains("proven") || L["proven"] != true) {
    r.fail(name, "", "not claimed proven (a partial cascade is not confirmed)");
    return;
  }
  if (L.contains("period") && L["period"] != p) {
    r.fail(name + " period", "", "must be 2^(k-1) = " + std::to_string(p));
    return;
  }
  std::vector<Interval> X = intervals_of(field(L, "box", name), name + ".box");
  if (int(X.size()) != p + 1) {
    r.fail(name, "", "box must have p + 1 = " + std::to_string(p + 1) + " components, has " + std::to_string(X.size()));
    return;
  }
  Interval phi = interval_of(field(L, "phi", name), name + ".phi");
  Params P = P0;
  std::vector<Ball> Z;
  std::string why, how;
  if (!krawczyk_inside(P, X, true, Z, why, &how)) {
    r.fail(name, boxes_text(X), why);
    return;
  }
  bool all = true;
  const Ball& zphi = Z[size_t(p)];
  if (!phi.contains(zphi)) {
    r.fail(name + " phi", phi.str(), "does not contain the checker's phi_k enclosure " + zphi.str(17));
    all = false;
  }
  if (L.contains("phi_decimal")) {
    Interval pd = decimal_interval(L["phi_decimal"], name + ".phi_decimal");
    if (!pd.contains(zphi)) {
      r.fail(name + " phi_decimal", pd.str(), "does not contain the checker's phi_k enclosure " + zphi.str(17));
      all = false;
    }
  }
  std::vector<Ball> x(Z.begin(), Z.begin() + p);
  if (L.contains("minimal_period") && bool_field(L, "minimal_period", name)) {
    if (!minimal_period(x, p, why)) {
      r.fail(name + " minimal_period", boxes_text(X), why);
      all = false;
    }
  } else {
    r.fail(name + " minimal_period", "", "not claimed: a level needs its minimal period 2^(k-1)");
    all = false;
  }
  Ball slope;
  if (!flip_slope(P, Z, slope, why)) {
    r.fail(name + " slope", boxes_text(X), why);
    all = false;
  } else {
    bool transversal = !slope.has_zero();
    if (L.contains("transversal") && bool_field(L, "transversal", name) && !transversal) {
      r.fail(name + " transversal", "", "d(multiplier)/dphi in " + slope.str(17) + " may vanish");
      all = false;
    }
    if (!transversal) {
      r.fail(name + " transversal", "", "not proven: d(multiplier)/dphi in " + slope.str(17));
      all = false;
    }
    if (L.contains("slope")) {
      Interval S = interval_of(L["slope"], name + ".slope");
      if (!S.contains(slope)) {
        r.fail(name + " slope", S.str(), "does not contain the checker's d(multiplier)/dphi " + slope.str(17));
        all = false;
      }
    }
  }
  // "claimed": false (the nonlinear model's certificates) states no normal form: nothing to re-prove
  const bool nf_claimed = L.contains("normal_form") &&
                          !(L["normal_form"].is_object() && L["normal_form"].contains("claimed") &&
                            L["normal_form"]["claimed"].is_boolean() && !L["normal_form"]["claimed"].get<bool>());
  if (L.contains("normal_form") && !nf_claimed)
    r.note(name + " normal_form: not claimed by the certificate (nothing re-proven)");
  if (nf_claimed) {
    const json& nf = L["normal_form"];
    const std::string nm = name + " normal_form";
    require_known(nf, {"c", "g1", "g2", "g3", "nondegenerate", "supercritical", "box", "reason", "seconds", "claimed"}, nm, r);
    Ball g1, g2, g3, c;
    if (!flip_normal_form(P, Z, g1, g2, g3, c, why)) {
      r.fail(nm, boxes_text(X), why);
      all = false;
    } else {
      const std::pair<const char*, Ball*> fields[] = {{"c", &c}, {"g1", &g1}, {"g2", &g2}, {"g3", &g3}};
      for (const auto& f : fields) {
        if (!nf.contains(f.first)) continue;
        Interval S = interval_of(nf[f.first], nm + "." + f.first);
        if (!S.contains(*f.second)) {
          r.fail(nm + "." + f.first, S.str(), "does not contain the checker's " + f.second->str(17));
          all = false;
        }
      }
      bool nondeg = nf.contains("nondegenerate") && bool_field(nf, "nondegenerate", nm);
      if (nondeg && c.has_zero()) {
        r.fail(nm + " nondegenerate", "", "0 may lie in the checker's c = " + c.str(17));
        all = false;
      }
      if (nf.contains("supercritical") && nondeg) {
        bool sup = bool_field(nf, "supercritical", nm);
        if (sup && !c.pos()) {
          r.fail(nm + " supercritical", "", "claimed, but c > 0 is not proven: c in " + c.str(17));
          all = false;
        }
        if (!sup && !c.neg()) {
          r.fail(nm + " supercritical", "", "claimed subcritical (false), but c < 0 is not proven: c in " + c.str(17));
          all = false;
        }
      }
      if (all)
        r.pass(nm, "c = (g''/2)^2 + g'''/6 in " + c.str(17) + (c.pos() ? " > 0: supercritical" : c.neg() ? " < 0: subcritical" : "") +
                       ", g' in " + g1.str(17));
    }
  }
  if (!all) return;
  levels[k] = {true, phi};
  r.pass(name, "unique period-" + std::to_string(p) + " orbit with multiplier -1 at phi_" + std::to_string(k) + " in " + zphi.str(17) +
                   ", minimal period " + std::to_string(p) + ", d(multiplier)/dphi in " + slope.str(17) + " (transversal)" + how);
}

const Level* level_needed(const std::map<int, Level>& levels, int k) {
  auto it = levels.find(k);
  return (it == levels.end() || !it->second.ok) ? nullptr : &it->second;
}

void check_window(const Params& P0, const json& W, const std::string& name, const std::map<int, Level>& levels, Report& r) {
  require_known(W, {"window", "period", "phi", "proven", "reason", "multiplier", "box"}, name, r);
  const int w = static_cast<int>(int_field(W, "window", name, 0, 19));
  const int p = 1 << w;
  if (!W.contains("proven") || W["proven"] != true) {
    r.fail(name, "", "not claimed proven");
    return;
  }
  if (W.contains("period") && W["period"] != p) {
    r.fail(name + " period", "", "must be 2^window = " + std::to_string(p));
    return;
  }
  std::string ph = str_field(W, "phi", name);
  Params P = P0;
  P.phi = parse_value(ph, name + ".phi");
  std::vector<Interval> X = intervals_of(field(W, "box", name), name + ".box");
  if (int(X.size()) != p) {
    r.fail(name, "", "box must have " + std::to_string(p) + " components");
    return;
  }
  std::vector<Ball> Z;
  std::string why;
  if (!krawczyk_inside(P, X, false, Z, why)) {
    r.fail(name, boxes_text(X), why + " (phi = " + ph + ")");
    return;
  }
  Ball mult;
  if (!multiplier(P, Z, mult, why)) {
    r.fail(name, boxes_text(X), why);
    return;
  }
  bool ok = true;
  if (!lt(abs(mult), Ball(1))) {
    r.fail(name + " attracting", "", "|multiplier| < 1 not proven: " + mult.str(17));
    ok = false;
  }
  if (W.contains("multiplier")) {
    Interval M = interval_of(W["multiplier"], name + ".multiplier");
    if (!M.contains(mult)) {
      r.fail(name + " multiplier", M.str(), "does not contain the checker's " + mult.str(17));
      ok = false;
    }
  }
  if (!minimal_period(Z, p, why)) {
    r.fail(name + " minimal_period", boxes_text(X), why);
    ok = false;
  }
  if (w >= 1) {
    const Level* up = level_needed(levels, w);
    if (!up) {
      r.fail(name + " phase", ph, "needs level " + std::to_string(w) + " (not confirmed)");
      ok = false;
    } else if (!lt(P.phi, up->phi.lo_ball())) {
      r.fail(name + " phase", ph, "not certainly below phi_" + std::to_string(w));
      ok = false;
    }
  }
  const Level* lo = level_needed(levels, w + 1);
  if (!lo) {
    r.fail(name + " phase", ph, "needs level " + std::to_string(w + 1) + " (not confirmed)");
    ok = false;
  } else if (!gt(P.phi, lo->phi.hi_ball())) {
    r.fail(name + " phase", ph, "not certainly above phi_" + std::to_string(w + 1));
    ok = false;
  }
  if (ok)
    r.pass(name, "phi = " + ph + " in (phi_" + std::to_string(w + 1) + ", " + (w >= 1 ? "phi_" + std::to_string(w) : std::string("+inf")) +
                     "): unique period-" + std::to_string(p) + " orbit, minimal period " + std::to_string(p) + ", multiplier in " +
                     mult.str(17) + " (attracting)");
}

void check_delta(const json& D, const std::string& name, const std::map<int, Level>& levels, Report& r) {
  require_known(D, {"k", "delta", "decimal"}, name, r);
  const int k = static_cast<int>(int_field(D, "k", name, 2, 19));
  const Level *a = level_needed(levels, k - 1), *b = level_needed(levels, k), *c = level_needed(levels, k + 1);
  if (!a || !b || !c) {
    r.fail(name, "", "needs confirmed levels k-1, k, k+1");
    return;
  }
  // delta(a, b, c) = (b - a) / (c - b) over the box of the three stated phi enclosures. With
  // c - b < 0, b - a < 0 and c - a < 0 certain, delta is increasing in a and c and decreasing in
  // b (d/da = -1/(c-b), d/dc = -(b-a)/(c-b)^2, d/db = (c-a)/(c-b)^2), so its exact range is
  // [delta(a_lo, b_hi, c_lo), delta(a_hi, b_lo, c_hi)], each end enclosed by Arb.
  const Ball A = a->phi.ball(), B = b->phi.ball(), C = c->phi.ball();
  if (!((C - B).neg() && (B - A).neg() && (C - A).neg())) {
    r.fail(name, "", "phi_{k+1} < phi_k < phi_{k-1} not certain");
    return;
  }
  auto dl = [](const Ball& x, const Ball& y, const Ball& z) { return (y - x) / (z - y); };
  // the two ends are kept as separate balls: an interval contains the range iff it contains both
  // (a ball hull of two distant points would be rounded outward by Arb's radius arithmetic)
  Ball d_lo = dl(a->phi.lo_ball(), b->phi.hi_ball(), c->phi.lo_ball()), d_hi = dl(a->phi.hi_ball(), b->phi.lo_ball(), c->phi.hi_ball());
  Ball d = union_of(d_lo, d_hi);
  Interval S = interval_of(field(D, "delta", name), name + ".delta");
  bool ok = S.contains(d_lo) && S.contains(d_hi);
  if (!ok) r.fail(name, S.str(), "does not contain the re-computed ratio " + d.str(17));
  if (D.contains("decimal")) {
    Interval Sd = decimal_interval(D["decimal"], name + ".decimal");
    if (!(Sd.contains(d_lo) && Sd.contains(d_hi))) {
      r.fail(name + " decimal", Sd.str(), "does not contain the re-computed ratio " + d.str(17));
      ok = false;
    }
  }
  if (ok) r.pass(name, "(phi_k - phi_{k-1}) / (phi_{k+1} - phi_k) in " + d.str(17) + ", inside the stated interval");
}

void check_chaos(const Params& P0, const json& C, const std::string& name, const std::map<int, Level>& levels, Report& r) {
  require_known(C, {"phi", "n", "variant", "u1", "u2m", "u2p", "u3", "proven", "reason", "beyond_last_level", "last_level",
                    "entropy_lower_bound", "entropy_lower_bound_decimal", "images"},
                name, r);
  if (!C.contains("proven") || C["proven"] != true) {
    r.fail(name, "", "not claimed proven");
    return;
  }
  std::string ph = str_field(C, "phi", name);
  Params P = P0;
  P.phi = parse_value(ph, name + ".phi");
  Consts c = make_consts(P);
  const int n = static_cast<int>(int_field(C, "n", name, 1, 256));
  std::string var = str_field(C, "variant", name);
  if (var != "low" && var != "high") throw BadInput(name + ".variant: must be \"low\" or \"high\"");
  const bool high = var == "high";
  const char* keys[4] = {"u1", "u2m", "u2p", "u3"};
  Ball u[4];
  for (int i = 0; i < 4; ++i) u[i] = hex_ball(field(C, keys[i], name), name + "." + keys[i]);
  if (!(lt(u[0], u[1]) && lt(u[1], u[2]) && lt(u[2], u[3]) && u[3].neg())) {
    r.fail(name, "", "need u1 < u2m < u2p < u3 < 0");
    return;
  }
  std::string box = "I1 = " + Ball(union_of(u[0], u[1])).str(17) + ", I2 = " + Ball(union_of(u[2], u[3])).str(17);
  Ball F[4];
  std::string why;
  for (int i = 0; i < 4; ++i)
    if (!iterate(c, u[i], n, F[i], why)) {
      r.fail(name, box, std::string("f^n(") + keys[i] + "): " + why);
      return;
    }
  bool cover = high ? (gt(F[0], u[3]) && gt(F[3], u[3]) && lt(F[1], u[0]) && lt(F[2], u[0]))
                    : (lt(F[0], u[0]) && lt(F[3], u[0]) && gt(F[1], u[3]) && gt(F[2], u[3]));
  if (!cover) {
    r.fail(name + " coverings", box, "the covering inequalities of variant " + var + " do not hold: f^n(u1) " + F[0].str(17) +
                                         ", f^n(u2m) " + F[1].str(17) + ", f^n(u2p) " + F[2].str(17) + ", f^n(u3) " + F[3].str(17));
    return;
  }
  bool ok = true;
  if (C.contains("images")) {
    const json& im = C["images"];
    const char* ik[4] = {"f^n(u1)", "f^n(u2m)", "f^n(u2p)", "f^n(u3)"};
    require_known(im, {ik[0], ik[1], ik[2], ik[3]}, name + ".images", r);
    for (int i = 0; i < 4; ++i) {
      if (!im.contains(ik[i])) continue;
      Interval S = interval_of(im[ik[i]], name + ".images." + ik[i]);
      if (!S.contains(F[i])) {
        r.fail(name + " images." + ik[i], S.str(), "does not contain the checker's " + F[i].str(17));
        ok = false;
      }
    }
  }
  // continuity of f^n on both intervals: every piece of a cover has a verified n-step chain
  int pieces = 0;
  for (int part = 0; part < 2 && ok; ++part) {
    Ball a = u[2 * part], b = u[2 * part + 1];
    std::vector<std::pair<Ball, Ball>> stack;
    const int n0 = 8;
    std::vector<Ball> pts;
    for (int i = 0; i <= n0; ++i) pts.push_back(i == 0 ? a : i == n0 ? b : a + (b - a) * Ball(i) / Ball(n0));
    for (int i = n0 - 1; i >= 0; --i) stack.push_back({pts[size_t(i)], pts[size_t(i) + 1]});
    while (!stack.empty()) {
      auto [lo, hi] = stack.back();
      stack.pop_back();
      if (++pieces > 8192) {
        r.fail(name + " continuity", box, "piece limit reached: " + why);
        ok = false;
        break;
      }
      Ball out;
      if (iterate(c, union_of(lo, hi), n, out, why)) continue;
      if (debug_enabled()) std::fprintf(stderr, "split %s: %s\n", union_of(lo, hi).str(17).c_str(), why.c_str());
      Ball mid = ((lo + hi) / Ball(2)).mid();
      if (!(lt(lo, mid) && lt(mid, hi)) || (hi - lo).mid_d() < 1e-15) {
        r.fail(name + " continuity", box, "cannot split further: " + why);
        ok = false;
        break;
      }
      stack.push_back({mid, hi});
      stack.push_back({lo, mid});
    }
  }
  if (!ok) return;
  Ball stated = hex_ball(field(C, "entropy_lower_bound", name), name + ".entropy_lower_bound");
  Ball bound = log(Ball(2)) / Ball(n);
  if (!stated.pos() || !le(stated, bound)) {
    r.fail(name + " entropy_lower_bound", stated.str(17), "exceeds log(2)/" + std::to_string(n) + " in " + bound.str(17) + " (or is not > 0)");
    return;
  }
  if (C.contains("entropy_lower_bound_decimal")) {
    std::string t = str_field(C, "entropy_lower_bound_decimal", name);
    if (t != "log(2)/" + std::to_string(n)) {
      r.fail(name + " entropy_lower_bound_decimal", t, "is not log(2)/" + std::to_string(n));
      return;
    }
  }
  if (C.contains("beyond_last_level") && bool_field(C, "beyond_last_level", name)) {
    int lk = static_cast<int>(int_field(C, "last_level", name, 1, 20));
    const Level* lv = level_needed(levels, lk);
    if (!lv || !lt(P.phi, lv->phi.lo_ball())) {
      r.fail(name + " beyond_last_level", ph, "phase not certainly below a confirmed phi_" + std::to_string(lk));
      return;
    }
  }
  r.pass(name, "2-horseshoe of f^" + std::to_string(n) + " (variant " + var + ", " + std::to_string(pieces) +
                   " continuity pieces): h_top >= log(2)/" + std::to_string(n) + " >= stated");
}

}  // namespace

void check_cascade(const json& j, Report& r) {
  const json& in = field(j, "inputs", "certificate");
  const json& pj = in.contains("params") ? in["params"] : field(j, "params", "certificate");
  Params P = params_from_json(pj, false, "inputs.params");
  P.model = model_of_inputs(in, "inputs");  // ip-nonlinear: the validated integrator of nonlinear.cpp
  P.phi = Ball(0);  // replaced per item
  require_known(j, {"schema_version", "kind", "generator", "inputs", "claims", "levels", "deltas", "windows", "chaos", "regions",
                    "all_proven", "feigenbaum_delta", "phi_inf_estimate", "git_hash", "created_utc", "tool", "compiler",
                    "arithmetic", "precision_bits", "params", "checks", "verdict"},
                "certificate", r);
  if (!j.contains("all_proven") || j["all_proven"] != true)
    r.fail("all_proven", "", "the certificate does not claim all_proven = true (a partial proof is not confirmed)");
  if (j.contains("feigenbaum_delta")) {
    std::string fd = str_field(j, "feigenbaum_delta", "certificate");
    if (fd.rfind("4.669201609102990671853203820466201617258185577475768632745651343004134", 0) != 0)
      r.fail("feigenbaum_delta", fd, "not Feigenbaum's constant 4.669201609102990671853203820466201617...");
  }
  if (j.contains("phi_inf_estimate") && j["phi_inf_estimate"].is_object() && j["phi_inf_estimate"].value("proven", false))
    r.fail("phi_inf_estimate", "", "claimed proven; it is an extrapolation, fog-check cannot re-prove it");
  std::map<int, Level> levels;
  auto list = [&](const char* key, bool required) -> json {
    if (!j.contains(key)) {
      if (required) throw BadInput(std::string("certificate.") + key + ": missing");
      return json::array();
    }
    if (!j[key].is_array()) throw BadInput(std::string("certificate.") + key + ": must be an array");
    return j[key];
  };
  json LV = list("levels", true);
  int f0 = r.failed();
  if (LV.empty()) r.fail("levels", "", "no levels");
  for (size_t i = 0; i < LV.size(); ++i) {
    std::string name = "level " + (LV[i].is_object() && LV[i].contains("k") ? LV[i]["k"].dump() : "#" + std::to_string(i + 1));
    check_level(P, LV[i], name, levels, r);
  }
  const bool levels_ok = r.failed() == f0;
  f0 = r.failed();
  for (const auto& W : list("windows", false))
    check_window(P, W, "window " + (W.is_object() && W.contains("window") ? W["window"].dump() : std::string("?")), levels, r);
  const bool windows_ok = r.failed() == f0 && !list("windows", false).empty();
  f0 = r.failed();
  for (const auto& D : list("deltas", false))
    check_delta(D, "delta_" + (D.is_object() && D.contains("k") ? D["k"].dump() : std::string("?")), levels, r);
  const bool deltas_ok = r.failed() == f0 && !list("deltas", false).empty();
  f0 = r.failed();
  for (const auto& C : list("chaos", false))
    check_chaos(P, C, "chaos phi=" + (C.is_object() && C.contains("phi") && C["phi"].is_string() ? C["phi"].get<std::string>() : std::string("?")),
                levels, r);
  const bool chaos_ok = r.failed() == f0 && !list("chaos", false).empty();
  f0 = r.failed();
  for (const auto& R : list("regions", false)) {
    if (!R.is_object()) throw BadInput("regions: entries must be objects");
    std::string st = R.value("status", std::string("?"));
    std::string box = "phi in [" + R.value("phi_lo", std::string("?")) + ", " + R.value("phi_hi", std::string("?")) + "]";
    if (st == "undecided") continue;  // no claim
    r.fail("region", box, "claims \"" + st + "\"; the entry stores no orbit boxes, horseshoe points or w0 to re-prove it from");
  }
  const bool regions_ok = r.failed() == f0;
  std::vector<std::string> conf;
  if (levels_ok) conf.insert(conf.end(), {"levels", "normal_form", "transversality"});
  if (windows_ok) conf.push_back("windows");
  if (deltas_ok) conf.push_back("deltas");
  if (chaos_ok) conf.push_back("chaos");
  if (regions_ok) conf.push_back("regions");
  check_stated_checks(j, {"levels", "normal_form", "transversality", "windows", "deltas", "chaos", "regions"}, conf, r);
  if (j.contains("verdict") && j["verdict"] == "proven" && !(levels_ok && (windows_ok || list("windows", false).empty()) &&
                                                           (chaos_ok || list("chaos", false).empty())))
    r.fail("verdict", "", "\"proven\" but not every level, window and chaos item is confirmed");
}

}  // namespace fogcheck
