// checker/src/basin.cpp -- re-verification of a "basin_boundary" certificate (prove-interventions)
// with the checker's own model (step_box, straddle_box), its own Krawczyk (orbit.cpp) and its own
// window-fate tiling (window_fate of fate.hpp, built on step_box and straddle_box).
//
// Per entry of `results` (one parameter box, or the exact parameters), written from docs/MODEL.md
// and docs/RIGOROUS_API.md ("interventions.hpp"):
//   boundary    the repelling fixed point w*: Krawczyk (period 1) over `uniqueness` and `enclosure`,
//               E inside U, the stated multiplier contains f'(E') (E' = the tightened enclosure) > 1;
//   fast_orbit  the attracting fast fixed point w_f: the same with |f'| < 1;
//   expansion   over U = [U.lo, U.hi]: every w steps, f(U) inside the stated f, f'(U) inside the stated
//               df_dw and f'(U) > 1, and U contains the boundary's enclosure;
//   band        J: every w of J steps, f(J_i) inside the stated image_i, every image inside J, and
//               w_f's enclosure inside J (so J is forward invariant and free of freezes);
//   fast_side   every w in [w_lo, w*) enters J without freezing (argument at prove_fast_side);
//   slow_side   every w in (w*, w_hi] freezes or stays in (w*, 0) forever (argument at
//               prove_slow_side);
//   w_hi_freezes the step at w_hi (and at the windows' upper ends) freezes;
//   no_slow_walking  with w*: every w of the window [U.hi, w_hi] freezes (prove_all_freeze); past the
//               fold (form "no basin boundary"): every w of [w_lo, w_hi] freezes or enters J.
// A parameter box (`param_box`, e.g. tau_r in [46.1, 46.105]) enters as Arb balls; a check that fails
// over the whole box is retried over 2 and 4 slices of it (each slice proven on its own: every
// parameter of the box lies in some slice). The boxes of `results` must tile `inputs.box.enclosure`,
// which must contain the exact box text. `witness`: a periodic orbit at the witness value (Krawczyk,
// minimal period, multiplier, stability) slower than that value's own basin boundary (re-proven
// from `witness.boundary`).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fate.hpp"
#include "model.hpp"
#include "orbit.hpp"
#include "report.hpp"

namespace fogcheck {

namespace {

bool stated_proven(const json& res, const std::string& name) {
  if (!res.contains("checks") || !res["checks"].is_object() || !res["checks"].contains(name)) return false;
  const json& v = res["checks"][name];
  return v.is_string() && v.get<std::string>().rfind("proven", 0) == 0;
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

/// The parameters of one result: the base parameters with the boxed ones replaced.
struct Ctx {
  Params P;
  std::vector<Ball Params::*> boxed;
  Ball w_lo, w_hi;  ///< the exact inputs
};

std::vector<Params> slices(const Ctx& x, int n) {
  if (x.boxed.empty() || n == 1) return {x.P};
  std::vector<std::vector<Ball>> parts;
  for (auto f : x.boxed) parts.push_back(split_ball(x.P.*f, n));
  std::vector<Params> out;
  // the boxed parameters move together (slice i of each): the intervention has one parameter, or
  // the pair f1 = f2 (cadence), whose diagonal the paired slices cover
  for (int i = 0; i < n; ++i) {
    Params q = x.P;
    for (size_t k = 0; k < x.boxed.size(); ++k) q.*x.boxed[k] = parts[k][size_t(i)];
    if (q.theta_h_from_reset) q.theta_h = Ball(-2) * q.theta_reset;
    out.push_back(q);
  }
  return out;
}

/// pred over the whole parameter box, else over 2, then 4 slices (every slice must pass).
bool over_box(const Ctx& x, const std::function<bool(const Params&, std::string&)>& pred, std::string& why) {
  for (int n : {1, 2, 4}) {
    bool all = true;
    for (const Params& q : slices(x, n)) {
      std::string w;
      if (!pred(q, w)) {
        all = false;
        why = w + (n > 1 ? " (over " + std::to_string(n) + " slices of the parameter box)" : "");
        break;
      }
    }
    if (all) return true;
    if (debug_enabled()) std::fprintf(stderr, "  over_box: %d slice(s) failed: %s\n", n, why.c_str());
    // no parameter box, or a failure that slicing it cannot cure: no retry
    if (x.boxed.empty() || why.find("not resolvable by halving") != std::string::npos) return false;
  }
  return false;
}

enum class Cv { ok, split, fail };

/// Every point of the ball D satisfies f (pieces bisected while f says split, down to 2^-40 of D).
bool cover(const Ball& D, int n0, const std::function<Cv(const Ball&, std::string&)>& f, std::string& why) {
  std::vector<Ball> st = split_ball(D, n0);
  std::reverse(st.begin(), st.end());
  const double min_rad = std::max(1e-300, D.rad_d() * 0x1p-40);
  long pieces = 0;
  while (!st.empty()) {
    Ball W = st.back();
    st.pop_back();
    if (++pieces > 200000) {
      why = "piece limit reached";
      return false;
    }
    std::string w;
    Cv r = f(W, w);
    if (r == Cv::ok) continue;
    if (r == Cv::fail || W.rad_d() < min_rad) {
      why = (r == Cv::fail ? "" : "undecided at the finest resolution: ") + w + " for w in " + W.str(17);
      return false;
    }
    for (const Ball& h : split_ball(W, 2)) st.push_back(h);
    std::swap(st[st.size() - 1], st[st.size() - 2]);
  }
  if (debug_enabled()) std::fprintf(stderr, "  cover of %s: %ld pieces from %d\n", D.str(6).c_str(), pieces, n0);
  return true;
}

/// A periodic orbit from the stated boxes: Krawczyk over U (uniqueness) and E (existence), E in U,
/// minimal period p, the multiplier over the tightened enclosure inside M, and `want`: +1 multiplier
/// > 1 (repelling, as the basin boundary), -1 |multiplier| < 1 (attracting). On success Z is the
/// tightened enclosure.
bool orbit_ok(const Params& q, const std::vector<Interval>& U, const std::vector<Interval>& E, const Interval& M, int want,
              std::string& why) {
  const int p = int(E.size());
  if (p < 1 || int(U.size()) != p) {
    why = "uniqueness and enclosure have different lengths";
    return false;
  }
  for (int i = 0; i < p; ++i)
    if (!U[size_t(i)].contains(E[size_t(i)])) {
      why = "the enclosure is not inside the uniqueness box";
      return false;
    }
  std::vector<Ball> KE;
  for (const auto* X : {&U, &E}) {
    std::vector<Ball> B;
    for (auto& I : *X) B.push_back(I.ball());
    KrawczykResult k = krawczyk(q, B, false);
    if (!k.ok) {
      why = "Krawczyk operator not computable: " + k.why;
      return false;
    }
    for (int i = 0; i < p; ++i)
      if (!(*X)[size_t(i)].contains_interior(k.K[size_t(i)])) {
        why = std::string("K(X) not inside int(X) for the ") + (X == &U ? "uniqueness box" : "enclosure") + ": K = " + k.K[size_t(i)].str(17);
        return false;
      }
    KE = k.K;
  }
  std::vector<Ball> Z(static_cast<size_t>(p));
  for (int i = 0; i < p; ++i) intersect(KE[size_t(i)], E[size_t(i)].ball(), Z[size_t(i)]);
  tighten(q, Z, false, 2);
  if (p > 1 && !minimal_period(Z, p, why)) return false;
  Ball mult;
  if (!multiplier(q, Z, mult, why)) return false;
  if (!M.contains(mult)) {
    why = "stated multiplier " + M.str() + " does not contain the checker's " + mult.str(17);
    return false;
  }
  if (want > 0 && !gt(mult, Ball(1))) {
    why = "multiplier " + mult.str(17) + " not > 1";
    return false;
  }
  if (want < 0 && !lt(abs(mult), Ball(1))) {
    why = "|multiplier| " + abs(mult).str(17) + " not < 1";
    return false;
  }
  return true;
}

bool in_some(const std::vector<Interval>& J, const Interval& b) {
  for (auto& I : J)
    if (I.contains(b)) return true;
  return false;
}

/// An exact double end (certificate ends are doubles).
double dbl(arf_srcptr a) { return arf_get_d(a, ARF_RND_NEAR); }

/// The hull of several balls.
Ball hull_of(const std::vector<Ball>& v) {
  Ball h = v.front();
  for (size_t i = 1; i < v.size(); ++i) h = union_of(h, v[i]);
  return h;
}

/// One entry of `results` (or `witness.boundary`): the checks it states proven are re-proven;
/// `conf` receives the confirmed names.
void check_basin_result(const json& res, const std::string& where, const Ctx& x, Report& r, std::vector<std::string>& conf) {
  auto t_start = std::chrono::steady_clock::now();
  auto lap = [&](const std::string& name) {
    if (!debug_enabled()) return;
    auto now = std::chrono::steady_clock::now();
    std::fprintf(stderr, "  %s: %.3f s\n", name.c_str(), std::chrono::duration<double>(now - t_start).count());
    t_start = now;
  };
  auto ok = [&](const std::string& name, const std::string& what) {
    lap(name);
    conf.push_back(name);
    r.pass(name, where + ": " + what);
  };
  auto bad = [&](const std::string& name, const std::string& why) {
    lap(name);
    r.fail(name, where, why);
  };
  // ---- parse what is stated
  std::vector<Interval> bU, bE, fU, fE, J, Jimg;
  Interval bM, fM, xU, xF, xD;
  const bool has_b = res.contains("boundary"), has_f = res.contains("fast_orbit"), has_band = res.contains("band"),
             has_x = res.contains("expansion");
  // a stated fixed point: its uniqueness box, enclosure (one interval) and multiplier
  auto fixed_point = [&](const std::string& key, std::vector<Interval>& U, std::vector<Interval>& E, Interval& M) {
    const json& b = res[key];
    const std::string at = where + "." + key;
    U = intervals_of(field(b, "uniqueness", at), at + ".uniqueness");
    E = intervals_of(field(b, "enclosure", at), at + ".enclosure");
    M = interval_of(field(b, "multiplier", at), at + ".multiplier");
    if (E.size() != 1) throw BadInput(at + ".enclosure: one interval (a fixed point) expected");
  };
  if (has_b) fixed_point("boundary", bU, bE, bM);
  if (has_f) fixed_point("fast_orbit", fU, fE, fM);
  if (has_band) {
    const json& b = res["band"];
    J = intervals_of(field(b, "J", where + ".band"), where + ".band.J");
    Jimg = intervals_of(field(b, "image", where + ".band"), where + ".band.image");
    if (J.empty() || J.size() != Jimg.size()) throw BadInput(where + ".band: J and image must be non-empty and of equal length");
  }
  if (has_x) {
    const json& b = res["expansion"];
    xU = interval_of(field(b, "U", where + ".expansion"), where + ".expansion.U");
    xF = interval_of(field(b, "f", where + ".expansion"), where + ".expansion.f");
    xD = interval_of(field(b, "df_dw", where + ".expansion"), where + ".expansion.df_dw");
  }
  // the speeds the result speaks of: inside the exact [w_lo, w_hi] the checks below cover (below
  // w_lo nothing is checked; above w_hi every speed freezes, which w_hi_freezes proves)
  if (res.contains("w_range")) {
    const Interval R = interval_of(res["w_range"], where + ".w_range");
    if (!le(x.w_lo, R.lo_ball()) || !le(R.hi_ball(), x.w_hi))
      bad("w_range", R.str() + " is not inside the inputs' [w_lo, w_hi] = [" + x.w_lo.str(17) + ", " + x.w_hi.str(17) + "]");
    else ok("w_range", R.str() + " inside the inputs' [w_lo, w_hi]");
  }
  std::string why;
  // ---- boundary and fast orbit
  if (stated_proven(res, "boundary")) {
    if (!has_b) bad("boundary", "stated proven but no boundary boxes");
    else if (!over_box(x, [&](const Params& q, std::string& w) { return orbit_ok(q, bU, bE, bM, +1, w); }, why)) bad("boundary", why);
    else ok("boundary", "w* in " + bE[0].str() + " (Krawczyk: unique fixed point in " + bU[0].str() + "), f'(w*) in " + bM.str() + ", > 1");
  }
  if (stated_proven(res, "fast_orbit")) {
    if (!has_f) bad("fast_orbit", "stated proven but no fast_orbit boxes");
    else if (!over_box(x, [&](const Params& q, std::string& w) { return orbit_ok(q, fU, fE, fM, -1, w); }, why)) bad("fast_orbit", why);
    else ok("fast_orbit", "w_f in " + fE[0].str() + " (Krawczyk, unique in " + fU[0].str() + "), |f'(w_f)| < 1");
  }
  // ---- expansion: f'(U) > 1 on a neighbourhood U of w*
  if (stated_proven(res, "expansion")) {
    if (!has_x || !has_b) bad("expansion", "stated proven but no expansion (or no boundary) stated");
    else if (!xU.contains(bE[0])) bad("expansion", "U = " + xU.str() + " does not contain the boundary enclosure " + bE[0].str());
    else if (!over_box(x, [&](const Params& q, std::string& w) {
               const Consts c = make_consts(q);
               return cover(xU.ball(), 8, [&](const Ball& W, std::string& ww) {
                 StepBox s = step_box(c, W, true, true);
                 if (s.status == StepStatus::freeze) { ww = "freezes"; return Cv::fail; }
                 if (s.status != StepStatus::step) { ww = "undecided: " + s.why; return Cv::split; }
                 if (!xF.contains(s.f) && !xF.ball().overlaps(s.f)) { ww = "f = " + s.f.str(17) + " refutes the stated f " + xF.str(); return Cv::fail; }
                 if (!xD.contains(s.df) && !xD.ball().overlaps(s.df)) { ww = "f' = " + s.df.str(17) + " refutes the stated df_dw " + xD.str(); return Cv::fail; }
                 if (le(s.df, Ball(1))) { ww = "f' = " + s.df.str(17) + " <= 1 (no expansion)"; return Cv::fail; }
                 if (!xF.contains(s.f) || !xD.contains(s.df) || !gt(s.df, Ball(1))) {
                   ww = "f = " + s.f.str(17) + ", f' = " + s.df.str(17) + " (stated f " + xF.str() + ", df_dw " + xD.str() + ", f' > 1)";
                   return Cv::split;
                 }
                 return Cv::ok;
               }, w);
             }, why))
      bad("expansion", why);
    else ok("expansion", "every w of U = " + xU.str() + " steps, f(U) in " + xF.str() + ", f'(U) in " + xD.str() + " and f'(U) > 1; U contains w*'s enclosure");
  }
  // ---- band: J forward invariant, no freeze in it, w_f in it
  if (stated_proven(res, "band")) {
    bool pre = has_band && has_f && has(conf, "fast_orbit");
    bool inside = pre;
    for (auto& I : Jimg) inside = inside && in_some(J, I);
    if (!pre) bad("band", "needs the band and a confirmed fast orbit");
    else if (!inside) bad("band", "a stated image is not inside J");
    else if (!in_some(J, fE[0])) bad("band", "w_f's enclosure " + fE[0].str() + " is not inside J");
    else if (!over_box(x, [&](const Params& q, std::string& w) {
               const Consts c = make_consts(q);
               for (size_t i = 0; i < J.size(); ++i) {
                 const Interval& img = Jimg[i];
                 if (!cover(J[i].ball(), 16, [&](const Ball& W, std::string& ww) {
                       StepBox s = step_box(c, W, true, false, false);
                       if (s.status == StepStatus::freeze) { ww = "freezes"; return Cv::fail; }
                       if (s.status != StepStatus::step) { ww = "undecided: " + s.why; return Cv::split; }
                       if (!img.ball().overlaps(s.f)) { ww = "f = " + s.f.str(17) + " is outside the stated image " + img.str(); return Cv::fail; }
                       if (!img.contains(s.f)) { ww = "f = " + s.f.str(17) + " not inside the stated image " + img.str(); return Cv::split; }
                       return Cv::ok;
                     }, w))
                   return false;
               }
               return true;
             }, why))
      bad("band", why);
    else {
      std::string js;
      for (auto& I : J) js += (js.empty() ? "" : " u ") + I.str();
      ok("band", "J = " + js + ": every w steps, f(J) inside the stated image inside J, w_f in J (J is forward invariant, no freeze)");
    }
    // width: informational decimal, must agree with the hull of J
    if (res["band"].contains("width") && res["band"]["width"].is_string()) {
      const double wd = approx_value(res["band"]["width"].get<std::string>(), where + ".band.width");
      const double hw = arf_get_d(J.back().hi(), ARF_RND_NEAR) - arf_get_d(J.front().lo(), ARF_RND_NEAR);
      if (!(std::fabs(wd - hw) <= 1e-9 * (1 + std::fabs(hw)))) bad("band.width", "stated " + std::to_string(wd) + " but J.hi - J.lo = " + std::to_string(hw));
    }
  }
  std::vector<Seg> seeds_J;  // J: every point walks forever in J (forward invariant, no freeze)
  for (auto& I : J) seeds_J.push_back({dbl(I.lo()), dbl(I.hi()), 0});
  // ---- w_hi freezes: at the exact w_hi and at the stated windows' upper ends (their hull)
  std::vector<Ball> his{x.w_hi};
  for (const char* k : {"slow_fate", "no_slow_walking"})
    if (res.contains(k)) his.push_back(interval_of(field(res[k], "window", where + "." + k), where + "." + k + ".window").hi_ball());
  const Ball hi_hull = hull_of(his);
  if (stated_proven(res, "w_hi_freezes")) {
    if (!hi_hull.neg()) bad("w_hi_freezes", "w_hi (or a window end) is not < 0");
    else if (!over_box(x, [&](const Params& q, std::string& w) {
               StepBox s = step_box(make_consts(q), hi_hull, false, false);
               if (s.status != StepStatus::freeze) w = "the step from " + hi_hull.str(17) + " is " + to_string(s.status) + ": " + s.why;
               return s.status == StepStatus::freeze;
             }, why))
      bad("w_hi_freezes", why);
    else ok("w_hi_freezes", "the step from every w of " + hi_hull.str(17) + " freezes; by the monotone-freeze lemma every w above it (up to 0) freezes too");
  }
  const bool basin = has(conf, "boundary") && has(conf, "expansion");
  // ---- fast side.
  // Claim: every w in [w_lo, w*) enters J without freezing. (a) w in the window [W.lo, W.hi] with
  // W.lo <= w_lo and W.hi >= U.lo: followed step by step (every step verified, no freeze) until
  // inside J (J is forward invariant and freeze-free: band). (b) w in (W.hi, w*), inside U: while
  // x_n in U and x_n < w*, x_{n+1} = f(x_n) is a verified step and by the mean value theorem
  // x_{n+1} - w* = f'(xi) (x_n - w*) <= lambda (x_n - w*) < 0 with xi in (x_n, w*) inside U and
  // lambda = min f'(U) > 1: the distance to w* grows by lambda each step, so the orbit leaves U, below
  // (it stays < w*), at some x_n in f(U) below U.lo, i.e. in [min f(U), U.lo) inside the window when
  // min f(U) >= W.lo (the stated f.lo, which contains the checker's f(U)); then (a).
  if (stated_proven(res, "fast_side")) {
    if (!res.contains("fast_fate")) bad("fast_side", "stated proven but no fast_fate");
    else if (!basin || !has(conf, "band")) bad("fast_side", "needs a confirmed boundary, expansion and band");
    else {
      const json& ff = res["fast_fate"];
      Interval W = interval_of(field(ff, "window", where + ".fast_fate"), where + ".fast_fate.window");
      const int max_steps = int(int_field(ff, "max_steps", where + ".fast_fate", 0, 1000000));
      if (!le(W.lo_ball(), x.w_lo)) bad("fast_side", "fast_fate.window " + W.str() + " does not start at or below w_lo = " + x.w_lo.str(17));
      else if (arf_cmp(W.hi(), xU.lo()) < 0) bad("fast_side", "fast_fate.window " + W.str() + " does not reach U.lo (gap below U = " + xU.str() + ")");
      else if (arf_cmp(xF.lo(), W.lo()) < 0) bad("fast_side", "f(U) (stated " + xF.str() + ") reaches below the window");
      else if (!over_box(x, [&](const Params& q, std::string& w) {
                 return fate_within(q, dbl(W.lo()), dbl(W.hi()), seeds_J, false, max_steps, w);
               }, why))
        bad("fast_side", why);
      else ok("fast_side", "every w of " + W.str() + " enters J within " + std::to_string(max_steps) +
                               " steps, no freeze; [U.lo, w*) leaves U below by the expansion: every w in [w_lo, w*) enters J");
    }
  }
  // ---- slow side.
  // Claim: every w in (w*, w_hi] freezes or stays in (w*, 0) forever. The set (w*, 0) is forward
  // invariant for the orbits that do not freeze: (i) w in (w*, U.hi] (inside U): f(w) - w* =
  // f'(xi) (w - w*) > 0 (mean value theorem, f' > 1 > 0 on U), and f(w) < 0 (a step ends with
  // omega(T) < 0, cos(theta_h) > 0); (ii) w in the window [S.lo, S.hi] with S.lo <= U.hi: each piece
  // freezes, or steps into (E.hi, 0) (E = the boundary enclosure, E.hi >= w*), or straddles the freezing
  // boundary with straddle_box's enclosure of its stepping points' images inside (E.hi, 0);
  // (iii) w in (S.hi, 0): freezes, by the monotone-freeze lemma (docs/MODEL.md): theta(t; w) and
  // omega(t; w) increase in w (w enters the closed form only through b = (w - p'(0))/k, with
  // coefficients sinh(kt)/k > 0 in theta and cosh(kt) > 0 in omega), so if S.hi freezes (omega(t*) = 0
  // while theta > theta_reset on [0, t*]) every w' in (S.hi, 0) has omega(t*; w') > 0 with theta above
  // theta_reset up to t*: omega(.; w') crosses 0 before t*, a freeze. The freeze at S.hi is w_hi_freezes
  // (over the hull with the exact w_hi, for every parameter of the box).
  if (stated_proven(res, "slow_side")) {
    if (!res.contains("slow_fate")) bad("slow_side", "stated proven but no slow_fate");
    else if (!basin || !has(conf, "w_hi_freezes")) bad("slow_side", "needs a confirmed boundary, expansion and w_hi_freezes");
    else {
      Interval S = interval_of(field(res["slow_fate"], "window", where + ".slow_fate"), where + ".slow_fate.window");
      const Ball Ehi = bE[0].hi_ball();
      if (arf_cmp(S.lo(), xU.hi()) > 0) bad("slow_side", "slow_fate.window " + S.str() + " does not start at or below U.hi (gap above U = " + xU.str() + ")");
      else if (!over_box(x, [&](const Params& q, std::string& w) {
                 const Consts c = make_consts(q);
                 return cover(S.ball(), 16, [&](const Ball& W, std::string& ww) {
                   StepBox s = step_box(c, W, true, false, false);
                   if (s.status == StepStatus::freeze) return Cv::ok;
                   if (s.status == StepStatus::step) {
                     if (gt(s.f, Ehi) && s.f.neg()) return Cv::ok;
                     if (lt(s.f, bE[0].lo_ball()) && 2 * s.f.rad_d() < 1e-3 * (1 + 2 * W.rad_d())) {
                       ww = "steps to " + s.f.str(17) + ", faster than w*";
                       return Cv::fail;
                     }
                     ww = "steps to " + s.f.str(17) + ", not above w*'s enclosure";
                     return Cv::split;
                   }
                   if (W.rad_d() < 5e-6) {
                     StraddleBox sb = straddle_box(c, W);
                     if (sb.ok && (sb.all_freeze || (gt(sb.f, Ehi) && sb.f.neg()))) return Cv::ok;
                   }
                   ww = "undecided: " + s.why;
                   return Cv::split;
                 }, w);
               }, why))
        bad("slow_side", why);
      else ok("slow_side", "every piece of " + S.str() + " freezes or steps into (E.hi, 0); (w*, U.hi] maps into (w*, 0) by the expansion; "
                           "above the window every speed freezes (monotone-freeze lemma): every w in (w*, w_hi] freezes or stays slower than w*");
    }
  }
  // ---- no slow walking
  if (stated_proven(res, "no_slow_walking")) {
    if (!res.contains("no_slow_walking")) bad("no_slow_walking", "stated proven but no no_slow_walking object");
    else {
      const json& nj = res["no_slow_walking"];
      const std::string form = str_field(nj, "form", where + ".no_slow_walking");
      Interval N = interval_of(field(nj, "window", where + ".no_slow_walking"), where + ".no_slow_walking.window");
      const int max_steps = int(int_field(nj, "max_steps", where + ".no_slow_walking", 0, 1000000));
      const bool with_b = form.find("no basin boundary") == std::string::npos;
      if (!has(conf, "w_hi_freezes")) bad("no_slow_walking", "needs a confirmed w_hi_freezes (the speeds above the window)");
      else if (with_b && !basin) bad("no_slow_walking", "form \"" + form + "\" needs a confirmed boundary and expansion");
      else if (with_b && arf_cmp(N.lo(), xU.hi()) > 0) bad("no_slow_walking", "window " + N.str() + " does not start at or below U.hi");
      else if (!with_b && !has(conf, "band")) bad("no_slow_walking", "form \"" + form + "\" needs a confirmed band");
      else if (!with_b && !le(N.lo_ball(), x.w_lo)) bad("no_slow_walking", "window " + N.str() + " does not start at or below w_lo");
      else if (!over_box(x, [&](const Params& q, std::string& w) {
                 // with a boundary every speed must freeze (J is no seed); above the window every
                 // speed freezes in one step (w_hi_freezes and the monotone-freeze lemma)
                 std::vector<Seg> seeds = with_b ? std::vector<Seg>{} : seeds_J;
                 seeds.push_back({dbl(N.hi()), 0.0, 1});
                 return fate_within(q, dbl(N.lo()), dbl(N.hi()), seeds, true, max_steps, w);
               }, why))
        bad("no_slow_walking", why);
      // with w*: every w of [N.lo, N.hi] freezes; (w*, U.hi) leaves U above by the expansion
      // (f(w) - w* >= lambda (w - w*)), into (U.hi, 0), i.e. into the window or above it, where
      // every speed freezes (monotone-freeze lemma): every w in (w*, w_hi] freezes.
      else if (with_b) ok("no_slow_walking", "every w of " + N.str() + " freezes within " + std::to_string(max_steps) +
                                                 " steps; with the expansion and the monotone-freeze lemma every w in (w*, w_hi] freezes");
      else ok("no_slow_walking", "every w of " + N.str() + " freezes or enters J within " + std::to_string(max_steps) +
                                     " steps (no basin boundary needed): no slow walking");
    }
  }
  check_stated_checks(res, {"boundary", "fast_orbit", "expansion", "band", "fast_side", "slow_side", "w_hi_freezes", "no_slow_walking"},
                      conf, r);
}

/// The boxed Params members named by a param_box key.
Ball Params::*param_member(const std::string& k, const std::string& where) {
  static const std::pair<const char*, Ball Params::*> names[] = {
      {"m", &Params::m}, {"tau_l", &Params::tau_l}, {"tau_r", &Params::tau_r}, {"phi", &Params::phi}, {"g", &Params::g},
      {"l", &Params::l}, {"theta_reset", &Params::theta_reset}, {"f1", &Params::f1}, {"f2", &Params::f2}};
  for (auto& [n, f] : names)
    if (k == n) return f;
  throw BadInput(where + "." + k + ": unknown parameter");
}

std::vector<std::string> members_of_parameter(const std::string& p) {
  if (p == "f1=f2") return {"f1", "f2"};
  return {p};
}

}  // namespace

void check_basin_boundary(const json& j, Report& r) {
  const json& in = field(j, "inputs", "certificate");
  const json& pj = field(in, "params", "inputs");
  Params P = params_from_json(pj, true, "inputs.params");
  Ctx base;
  base.P = P;
  base.w_lo = parse_value(str_field(in, "w_lo", "inputs"), "inputs.w_lo");
  base.w_hi = parse_value(str_field(in, "w_hi", "inputs"), "inputs.w_hi");
  if (!lt(base.w_lo, base.w_hi) || !base.w_hi.neg()) throw BadInput("inputs.w_hi: need w_lo < w_hi < 0");
  const std::string claim = str_field(in, "claim", "inputs");
  if (claim != "basin_boundary" && claim != "no_slow_walking") throw BadInput("inputs.claim: basin_boundary or no_slow_walking");
  const json& rs = field(j, "results", "certificate");
  if (!rs.is_array() || rs.empty()) throw BadInput("results: must be a non-empty array");
  const bool boxed = claim == "no_slow_walking";
  std::string param;
  bool tiling_ok = true;
  if (boxed) {
    param = str_field(in, "parameter", "inputs");
    const json& bx = field(in, "box", "inputs");
    Interval enc = interval_of(field(bx, "enclosure", "inputs.box"), "inputs.box.enclosure");
    const json& tx = field(bx, "text", "inputs.box");
    if (!tx.is_array() || tx.size() != 2 || !tx[0].is_string() || !tx[1].is_string()) throw BadInput("inputs.box.text: [lo, hi] texts");
    const Ball tlo = parse_value(tx[0].get<std::string>(), "inputs.box.text[0]"), thi = parse_value(tx[1].get<std::string>(), "inputs.box.text[1]");
    const bool exact = bool_field(bx, "exact_value", "inputs.box");
    const long pieces = int_field(bx, "pieces", "inputs.box", 1, 4096);
    if (long(rs.size()) != pieces) { r.fail("inputs.box", "", "pieces = " + std::to_string(pieces) + " but " + std::to_string(rs.size()) + " results"); tiling_ok = false; }
    const auto mem = members_of_parameter(param);
    for (auto& m : mem) param_member(m, "inputs.parameter");
    if (exact) {
      // one exact value: the parameters must be it, and no result states a parameter box
      for (auto& m : mem)
        if (!pj.contains(m) || !pj[m].is_string() || !arb_equal(parse_value(pj[m].get<std::string>(), "inputs.params." + m).get(), tlo.get()) ||
            !arb_equal(tlo.get(), thi.get())) {
          r.fail("inputs.box", "", "exact_value: inputs.params." + m + " is not the box text " + tx[0].get<std::string>());
          tiling_ok = false;
        }
      for (auto& e : rs)
        if (e.contains("param_box") && !e["param_box"].empty()) { r.fail("param_box", "", "an exact value states a parameter box"); tiling_ok = false; }
    } else {
      if (!le(enc.lo_ball(), tlo) || !le(thi, enc.hi_ball())) {
        r.fail("inputs.box", "", "enclosure " + enc.str() + " does not contain the exact box [" + tx[0].get<std::string>() + ", " + tx[1].get<std::string>() + "]");
        tiling_ok = false;
      }
      // the results' boxes tile the enclosure in order: each inside it, starting at its lower end,
      // each starting at or below where the last ended, the last reaching its upper end
      arf_t reach;
      arf_init(reach);
      arf_set(reach, enc.lo());
      for (size_t i = 0; i < rs.size() && tiling_ok; ++i) {
        const std::string w = "results[" + std::to_string(i) + "].param_box";
        const json& pb = field(rs[i], "param_box", "results[" + std::to_string(i) + "]");
        if (!pb.is_object() || pb.size() != mem.size()) { r.fail("param_box", w, "must box exactly the intervention parameter " + param); tiling_ok = false; break; }
        Interval first;
        for (size_t k = 0; k < mem.size(); ++k) {
          if (!pb.contains(mem[k])) { r.fail("param_box", w, "does not box " + mem[k]); tiling_ok = false; break; }
          Interval I = interval_of(pb[mem[k]], w + "." + mem[k]);
          if (k == 0) first = I;
          else if (arf_cmp(I.lo(), first.lo()) != 0 || arf_cmp(I.hi(), first.hi()) != 0) { r.fail("param_box", w, "f1 and f2 boxes differ (f1 = f2)"); tiling_ok = false; }
        }
        if (!tiling_ok) break;
        if (!enc.contains(first)) { r.fail("param_box", w, first.str() + " is not inside inputs.box.enclosure " + enc.str()); tiling_ok = false; break; }
        if (arf_cmp(first.lo(), reach) > 0) { r.fail("param_box", w, first.str() + " leaves a gap after " + std::to_string(arf_get_d(reach, ARF_RND_NEAR))); tiling_ok = false; break; }
        if (arf_cmp(first.hi(), reach) > 0) arf_set(reach, first.hi());
      }
      if (tiling_ok && arf_cmp(reach, enc.hi()) < 0) { r.fail("param_box", "", "the boxes do not reach the end of inputs.box.enclosure"); tiling_ok = false; }
      arf_clear(reach);
    }
    if (tiling_ok) r.pass("inputs.box", "the results' parameter boxes tile " + param + " in [" + tx[0].get<std::string>() + ", " + tx[1].get<std::string>() + "]" + (exact ? " (one exact value)" : ""));
  } else {
    for (auto& e : rs)
      if (e.contains("param_box") && !e["param_box"].empty()) { r.fail("param_box", "", "a basin_boundary claim at the given parameters states a parameter box"); tiling_ok = false; }
  }
  if (!tiling_ok) {
    check_stated_checks(j, {}, {}, r);
    return;
  }
  std::vector<std::vector<std::string>> confs(rs.size());
  for (size_t i = 0; i < rs.size(); ++i) {
    Ctx x = base;
    std::string where = "results[" + std::to_string(i) + "]";
    if (rs[i].contains("param_box")) {
      const json& pb = rs[i]["param_box"];
      if (!pb.is_object()) throw BadInput(where + ".param_box: must be an object");
      for (auto it = pb.begin(); it != pb.end(); ++it) {
        Ball Params::*f = param_member(it.key(), where + ".param_box");
        Interval I = interval_of(it.value(), where + ".param_box." + it.key());
        x.P.*f = I.ball();
        x.boxed.push_back(f);
        where += " " + it.key() + " in " + I.str();
      }
      if (x.P.theta_h_from_reset) x.P.theta_h = Ball(-2) * x.P.theta_reset;
    }
    check_basin_result(rs[i], where, x, r, confs[i]);
  }
  // ---- the witness: slow walking exists at the witness value
  std::vector<std::string> top_conf;
  if (j.contains("witness") && stated_proven(j, "witness")) {
    const json& wj = j["witness"];
    json wp = pj;
    const std::string val = str_field(wj, "value", "witness");
    for (auto& m : members_of_parameter(param.empty() ? std::string("?") : param)) wp[m] = val;
    Params Q = params_from_json(wp, true, "witness (inputs.params with the witness value)");
    Ctx wx = base;
    wx.P = Q;
    std::vector<std::string> wconf;
    check_basin_result(field(wj, "boundary", "witness"), "witness.boundary " + param + " = " + val, wx, r, wconf);
    std::string why;
    const long p = int_field(wj, "period", "witness", 1, 64);
    std::vector<Interval> U = intervals_of(field(wj, "uniqueness", "witness"), "witness.uniqueness");
    std::vector<Interval> E = intervals_of(field(wj, "enclosure", "witness"), "witness.enclosure");
    Interval M = interval_of(field(wj, "multiplier", "witness"), "witness.multiplier");
    const std::string st = str_field(wj, "stability", "witness");
    const int want = st == "attracting" ? -1 : (st == "repelling" ? 2 : 0);
    if (long(E.size()) != p) r.fail("witness", "", "period " + std::to_string(p) + " but " + std::to_string(E.size()) + " boxes");
    else if (!has(wconf, "boundary")) r.fail("witness", "", "the witness value's basin boundary is not confirmed");
    else if (!orbit_ok(Q, U, E, M, want == 2 ? 0 : want, why)) r.fail("witness", "", why);
    else if (want == 2 && !gt(abs(M.ball()), Ball(1))) r.fail("witness", "", "stated repelling, |multiplier| not > 1");
    else {
      const json& wb = field(field(wj, "boundary", "witness"), "boundary", "witness.boundary");
      Interval bE = intervals_of(field(wb, "enclosure", "witness.boundary.boundary"), "witness.boundary.boundary.enclosure")[0];
      bool slow = true;
      for (auto& I : E) slow = slow && arf_cmp(I.lo(), bE.hi()) > 0 && arf_sgn(I.hi()) < 0;
      // the stated search window must hold the orbit (the certificate says the orbit lies in it)
      if (slow && wj.contains("window")) {
        const Interval Wn = interval_of(wj["window"], "witness.window");
        for (auto& I : E) slow = slow && Wn.contains(I);
        if (!slow) r.fail("witness window", Wn.str(), "does not contain the orbit's enclosure");
      }
      if (!slow) r.fail("witness", "", "the orbit is not slower than the witness value's w* (or not in the stated window)");
      else {
        top_conf.push_back("witness");
        r.pass("witness", param + " = " + val + ": a " + st + " period-" + std::to_string(p) + " orbit (Krawczyk, minimal period) in (w*, 0): slow walking exists there");
      }
    }
  }
  // ---- top-level checks: an aggregate over the results
  auto all_have = [&](const std::string& n, bool only_with_boundary, std::string& note) {
    size_t vacuous = 0;
    for (size_t i = 0; i < rs.size(); ++i) {
      if (only_with_boundary && !has(confs[i], "boundary") && !stated_proven(rs[i], "boundary")) {
        note += (note.empty() ? "" : ", ") + std::to_string(i);
        ++vacuous;
        continue;  // no boundary in this box: the side claims do not apply there
      }
      if (!has(confs[i], n)) return false;
    }
    // vacuous in every box (past the fold no box has a boundary): not a claim that holds anywhere
    return vacuous < rs.size();
  };
  for (const char* n : {"boundary", "band", "fast_side", "slow_side", "no_slow_walking"}) {
    if (!stated_proven(j, n)) continue;
    std::string note;
    // in a no_slow_walking certificate the prover's aggregate of boundary / slow_side / fast_side
    // reads "in every box that has a basin boundary" (past the fold there is none)
    const bool per_boundary = boxed && (std::string(n) == "boundary" || std::string(n) == "slow_side" || std::string(n) == "fast_side");
    if (all_have(n, per_boundary, note)) {
      top_conf.push_back(n);
      if (!note.empty())
        r.note(std::string("checks.") + n + " \"proven\" is vacuous for results [" + note + "] (no basin boundary stated there); confirmed for the others");
    }
  }
  const std::vector<std::string> known{"boundary", "band", "fast_side", "slow_side", "no_slow_walking", "witness"};
  check_stated_checks(j, known, top_conf, r);
  // ---- verdict
  if (str_field(j, "verdict", "certificate") == "proven") {
    std::vector<std::string> need;
    if (boxed) {
      need = {"no_slow_walking"};
      if (j.contains("witness")) need.push_back("witness");
      for (size_t i = 0; i < rs.size(); ++i)
        if (stated_proven(rs[i], "boundary") && !has(confs[i], "slow_side"))
          r.fail("verdict", "results[" + std::to_string(i) + "]", "a box with a basin boundary needs its slow side confirmed");
    } else {
      need = {"boundary", "band", "slow_side"};
      const json& c = field(j, "checks", "certificate");
      if (!(c.contains("fast_side") && c["fast_side"] == "not_asked")) need.push_back("fast_side");
    }
    bool all = true;
    for (auto& n : need) all = all && has(top_conf, n);
    if (!all) r.fail("verdict", "", "\"proven\" needs " + std::string(boxed ? "no_slow_walking (and the witness)" : "boundary, band, slow_side and fast_side") + " confirmed");
    else r.pass("verdict", "proven: every check the claim \"" + claim + "\" needs is confirmed");
  }
}

}  // namespace fogcheck
