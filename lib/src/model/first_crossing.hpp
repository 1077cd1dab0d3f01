// first_crossing.hpp -- the one implementation of the double-precision first-crossing search of
// the IP step map (private to fog_explore; exploration code, NOT rigorous). fog::step and
// fog::dyn::TabulatedStepper differ only in how they obtain the flow at the cell ends t_i = i h:
//   fog::step         incremental exp / sin / cos recurrences, resynchronised every 16 cells
//                     (RecurrenceCells in step_map.cpp), nothing kept between calls;
//   TabulatedStepper  a per-parameter table of the w-independent parts (cosh, sinh of k t_i and
//                     the particular solution p, p', p'', p''' at t_i), each computed directly.
// Everything else (the cell walk, the split at maxima of omega, freeze detection, the root
// polishes and the jet T, f, T', f') is first_crossing() below. The algorithm and its
// assumption are described in fog/step_map.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/step_map.hpp"

namespace fog::detail {

/// theta, omega = theta', alpha = theta'', jerk = theta''' at one time.
struct FlowPoint {
  double theta, omega, alpha, jerk;
};

/// The closed-form flow (docs/MODEL.md) from theta(0) = -theta_reset, omega(0) = w:
///   theta(t) = a cosh(k t) + b sinh(k t) + p(t),  p(t) = pconst - a1 sin(W1 t + phi) + b2 sin(W2 t),
/// where a = -theta_reset - p(0) does not depend on w and b = (w - p'(0)) / k does.
struct ClosedFormFlow {
  /// fog::step keeps its polishes as they were (its results stay bit for bit as before); see
  /// BasisFlow::kFastPolish.
  static constexpr bool kFastPolish = false;
  const IPConstants<double>& c;
  double a1, b2, pconst;  ///< particular solution
  double a, dp0;          ///< a and p'(0)
  double b = 0;           ///< (w - p'(0)) / k; set by set_velocity

  explicit ClosedFormFlow(const IPConstants<double>& cst) : c(cst) {
    a1 = c.A / c.D1;
    b2 = c.B / c.D2;
    pconst = -c.c / c.k2;
    double p0 = pconst - a1 * std::sin(c.phi);  // sin(W2 0) = 0
    dp0 = -a1 * c.W1 * std::cos(c.phi) + b2 * c.W2;
    a = -c.theta_reset - p0;
  }
  /// From the w-independent coefficients of an existing flow (no libm calls).
  ClosedFormFlow(const IPConstants<double>& cst, double a1_, double b2_, double pconst_, double a_, double dp0_)
      : c(cst), a1(a1_), b2(b2_), pconst(pconst_), a(a_), dp0(dp0_) {}

  void set_velocity(double w) { b = (w - dp0) / c.k; }

  /// From sinh, cosh of k t and sin, cos of W1 t + phi and of W2 t.
  FlowPoint from(double sh, double ch, double s1, double c1, double s2, double c2) const {
    double hom = a * ch + b * sh;
    double dhom = c.k * (a * sh + b * ch);
    double W1 = c.W1, W2 = c.W2;
    FlowPoint p;
    p.theta = hom + pconst - a1 * s1 + b2 * s2;
    p.omega = dhom - a1 * W1 * c1 + b2 * W2 * c2;
    p.alpha = c.k2 * hom + a1 * W1 * W1 * s1 - b2 * W2 * W2 * s2;
    p.jerk = c.k2 * dhom + a1 * W1 * W1 * W1 * c1 - b2 * W2 * W2 * W2 * c2;
    return p;
  }
  /// Direct evaluation at t (libm), also returning sinh and cosh of k t.
  FlowPoint at(double t, double& sh, double& ch) const {
    Math<double>::sinhcosh(c.k * t, sh, ch);
    double s1 = std::sin(c.W1 * t + c.phi), c1 = std::cos(c.W1 * t + c.phi);
    double s2 = std::sin(c.W2 * t), c2 = std::cos(c.W2 * t);
    return from(sh, ch, s1, c1, s2, c2);
  }
  FlowPoint at(double t) const {
    double sh, ch;
    return at(t, sh, ch);
  }
};

/// sinh, cosh of x (|x| <= 0.5: Taylor series to x^19, relative error below 1e-17; larger |x|
/// by libm) and sin, cos of x (the same). Used for the offsets d = t - t_i inside one cell.
inline void small_sinhcosh(double x, double& s, double& ch) {
  if (std::fabs(x) <= 0.07) {  // x^11 / 11! < 5e-21 x: terms to x^9 and x^10
    const double x2 = x * x;
    s = x * (1 + x2 * (1.0 / 6) * (1 + x2 * (1.0 / 20) * (1 + x2 * (1.0 / 42) * (1 + x2 * (1.0 / 72)))));
    ch = 1 + x2 * (1.0 / 2) * (1 + x2 * (1.0 / 12) * (1 + x2 * (1.0 / 30) * (1 + x2 * (1.0 / 56) * (1 + x2 * (1.0 / 90)))));
    return;
  }
  if (!(std::fabs(x) <= 0.5)) {
    Math<double>::sinhcosh(x, s, ch);
    return;
  }
  const double x2 = x * x;
  s = x * (1 + x2 * (1.0 / 6) * (1 + x2 * (1.0 / 20) * (1 + x2 * (1.0 / 42) * (1 + x2 * (1.0 / 72) * (1 + x2 * (1.0 / 110) * (1 + x2 * (1.0 / 156) * (1 + x2 * (1.0 / 210) * (1 + x2 * (1.0 / 272)))))))));
  ch = (1 + x2 * (1.0 / 2) * (1 + x2 * (1.0 / 12) * (1 + x2 * (1.0 / 30) * (1 + x2 * (1.0 / 56) * (1 + x2 * (1.0 / 90) * (1 + x2 * (1.0 / 132) * (1 + x2 * (1.0 / 182) * (1 + x2 * (1.0 / 240) * (1 + x2 * (1.0 / 306))))))))));
}
inline void small_sincos(double x, double& s, double& c) {
  if (std::fabs(x) <= 0.07) {
    const double x2 = x * x;
    s = x * (1 - x2 * (1.0 / 6) * (1 - x2 * (1.0 / 20) * (1 - x2 * (1.0 / 42) * (1 - x2 * (1.0 / 72)))));
    c = 1 - x2 * (1.0 / 2) * (1 - x2 * (1.0 / 12) * (1 - x2 * (1.0 / 30) * (1 - x2 * (1.0 / 56) * (1 - x2 * (1.0 / 90)))));
    return;
  }
  if (!(std::fabs(x) <= 0.5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  const double x2 = x * x;
  s = x * (1 - x2 * (1.0 / 6) * (1 - x2 * (1.0 / 20) * (1 - x2 * (1.0 / 42) * (1 - x2 * (1.0 / 72) * (1 - x2 * (1.0 / 110) * (1 - x2 * (1.0 / 156) * (1 - x2 * (1.0 / 210) * (1 - x2 * (1.0 / 272)))))))));
  c = (1 - x2 * (1.0 / 2) * (1 - x2 * (1.0 / 12) * (1 - x2 * (1.0 / 30) * (1 - x2 * (1.0 / 56) * (1 - x2 * (1.0 / 90) * (1 - x2 * (1.0 / 132) * (1 - x2 * (1.0 / 182) * (1 - x2 * (1.0 / 240) * (1 - x2 * (1.0 / 306))))))))));
}

/// The t-only basis functions of the closed-form flow at one grid time t_i = i h:
/// cosh, sinh of k t_i, sin, cos of W1 t_i and of W2 t_i (each by libm, directly).
// struct BasisRow {e, ei, s1, c1, s2, c2} is declared in fog/step_map.hpp.
inline BasisRow basis_row(const IPConstants<double>& c, double t) {
  BasisRow r;
  r.e = std::exp(c.k * t);
  r.ei = std::exp(-c.k * t);
  r.s1 = std::sin(c.W1 * t);
  r.c1 = std::cos(c.W1 * t);
  r.s2 = std::sin(c.W2 * t);
  r.c2 = std::cos(c.W2 * t);
  return r;
}

/// The closed-form flow with THIS step's forcing (phase phi, amplitudes A, B in the units of
/// IPConstants) over a table of basis rows. With S1 = sin(W1 t + phi) = cos(phi) s1 + sin(phi) c1
/// (and C1 likewise) the flow is linear in (w, A cos phi, A sin phi, A, B):
///   theta(t) = a ch + b sh + pconst - a1 S1 + b2 s2,  a1 = A/D1, b2 = B/D2, pconst = -(A-B)/k^2,
/// a = -theta_reset - p(0), b = (w - p'(0))/k. The homogeneous part is evaluated as
/// P e^{kt} + Q e^{-kt} (P, Q = (a +- b)/2): a walking step has a small growing-mode coefficient
/// P, so this does not cancel like a cosh(kt) + b sinh(kt) does for t near 1 s (rounding noise
/// of theta near T about 1e-17 instead of 1e-15, so the root polishes converge in few steps). g, l, f1, f2, theta_reset, theta_h come from c
/// (its A, B, phi are NOT used). Between grid times, at(t) takes the nearest row t_i and the
/// addition theorems with the small offset d = t - t_i (small_sinhcosh / small_sincos): no libm
/// call per evaluation. rows must hold every index round(t / h) asked for (clamped to the last).
struct BasisFlow {
  /// Faster polishes: the Hermite-guess iteration stops once it moved by <= 1e-9 (of the cell),
  /// and a Newton iteration stops as soon as its step g/g' is below the tolerance (without it, a
  /// step smaller than half an ulp rounds x_new to the bracket end x, is rejected as outside the
  /// bracket, and the polish falls back to some 30 bisections: this flow's smooth, nearly
  /// exact values hit that case often).
  static constexpr bool kFastPolish = true;
  const IPConstants<double>& c;
  const std::vector<BasisRow>& rows;
  double h, inv_h, inv_k;
  double a1, b2, pconst, cphi, sphi, a, dp0;
  double b = 0, P = 0, Q = 0;
  double a1W1, a1W1sq, a1W1cu, b2W2, b2W2sq, b2W2cu;
  double force_a, force_j;  ///< |a1| W1^2 + |b2| W2^2 and |a1| W1^3 + |b2| W2^3 (quiet_block)


  BasisFlow(const IPConstants<double>& cst, const std::vector<BasisRow>& r, double h_, const BasisInverses& inv,
            double sin_phi, double cos_phi, double A, double B)
      : c(cst), rows(r), h(h_), inv_h(inv.h), inv_k(inv.k), cphi(cos_phi), sphi(sin_phi) {
    a1 = A * inv.D1;
    b2 = B * inv.D2;
    pconst = -(A - B) * inv.k2;
    double p0 = pconst - a1 * sphi;
    dp0 = -a1 * c.W1 * cphi + b2 * c.W2;
    a = -c.theta_reset - p0;
    a1W1 = a1 * c.W1;
    a1W1sq = a1W1 * c.W1;
    a1W1cu = a1W1sq * c.W1;
    b2W2 = b2 * c.W2;
    b2W2sq = b2W2 * c.W2;
    b2W2cu = b2W2sq * c.W2;
    force_a = std::fabs(a1W1sq) + std::fabs(b2W2sq);
    force_j = std::fabs(a1W1cu) + std::fabs(b2W2cu);
  }
  void set_velocity(double w) {
    b = (w - dp0) * inv_k;
    P = 0.5 * (a + b);
    Q = 0.5 * (a - b);
  }

  /// From e^{kt}, e^{-kt} and sin, cos of W1 t and of W2 t.
  FlowPoint from(double e, double ei, double s1, double c1, double s2, double c2) const {
    double S1 = cphi * s1 + sphi * c1, C1 = cphi * c1 - sphi * s1;
    double pe = P * e, qe = Q * ei;
    double hom = pe + qe;
    double dhom = c.k * (pe - qe);
    FlowPoint p;
    p.theta = hom + pconst - a1 * S1 + b2 * s2;
    p.omega = dhom - a1W1 * C1 + b2W2 * c2;
    p.alpha = c.k2 * hom + a1W1sq * S1 - b2W2sq * s2;
    p.jerk = c.k2 * dhom + a1W1cu * C1 - b2W2cu * c2;
    return p;
  }
  FlowPoint cell(int i) const {
    const BasisRow& q = rows[static_cast<size_t>(i)];
    return from(q.e, q.ei, q.s1, q.c1, q.s2, q.c2);
  }
  FlowPoint at(double t, double& sh, double& ch) const {
    long i = t > 0 ? static_cast<long>(t * inv_h + 0.5) : 0;  // nearest grid time
    const long last = static_cast<long>(rows.size()) - 1;
    if (i > last) i = last;
    const BasisRow& q = rows[static_cast<size_t>(i)];
    double d = t - static_cast<double>(i) * h;
    double shd, chd, s1d, c1d, s2d, c2d;
    small_sinhcosh(c.k * d, shd, chd);
    small_sincos(c.W1 * d, s1d, c1d);
    if (c.W2 == c.W1) {  // f1 = f2 (the paper's default): the same offsets
      s2d = s1d;
      c2d = c1d;
    } else {
      small_sincos(c.W2 * d, s2d, c2d);
    }
    double e = q.e * (chd + shd), ei = q.ei * (chd - shd);
    sh = 0.5 * (e - ei);
    ch = 0.5 * (e + ei);
    double s1 = q.s1 * c1d + q.c1 * s1d, c1 = q.c1 * c1d - q.s1 * s1d;
    double s2 = q.s2 * c2d + q.c2 * s2d, c2 = q.c2 * c2d - q.s2 * s2d;
    return from(e, ei, s1, c1, s2, c2);
  }
  FlowPoint at(double t) const {
    double sh, ch;
    return at(t, sh, ch);
  }

  /// True if every fine cell of the block [t_s, t_e] (H = t_e - t_s, fine width h) is quiet in
  /// first_crossing, i.e. would be passed over with no split, freeze or crossing: omega < 0 at
  /// every cell end, theta > theta_reset at the block end (so at every cell end, theta being
  /// decreasing), and max(omega) + 2 h (max|alpha| + h max|jerk|) < 0 for every cell (the
  /// no-split test). Bounds on the block: with a ch + b sh = P e^{kt} + Q e^{-kt},
  ///   |a ch + b sh|, |a sh + b ch| <= H0 = |P| e^{k t_e} + |Q| e^{-k t_s},
  ///   |alpha| <= k^2 H0 + |a1| W1^2 + |b2| W2^2,  |jerk| <= k^3 H0 + |a1| W1^3 + |b2| W2^3,
  ///   omega <= max(omega_s, omega_e) + max|jerk| H^2 / 8   (|omega''| = |jerk|),
  /// with a margin of 1e-12 rad/s for rounding. Skipping a quiet block leaves the walk's
  /// decisions, and so its result, unchanged.
  bool quiet_block(const FlowPoint& s, const FlowPoint& e, const BasisRow& rs, const BasisRow& re, double H) const {
    double H0 = std::fabs(P) * re.e + std::fabs(Q) * rs.ei;
    double Ab = c.k2 * H0 + force_a, Jb = c.k2 * c.k * H0 + force_j;
    double om_ub = std::max(s.omega, e.omega) + Jb * H * H * 0.125;
    double test = om_ub + 2 * h * (Ab + h * Jb);
    // one branch for the caller, not four (the outcome is data-dependent); NaN compares false
    return static_cast<bool>(static_cast<int>(test < -1e-12) & static_cast<int>(e.theta > c.theta_reset) &
                             static_cast<int>(std::fabs(e.theta) < 1e300));
  }
};

/// No block skipping (fog::step: its recurrences need every cell in order).
struct NoSkip {
  bool operator()(int&, FlowPoint&) const { return false; }
};

/// Bracketed Newton from the secant guess: g(lo), g(hi) of opposite signs (or one is 0); returns
/// a root in [lo, hi]. g_dg(x, g, dg) evaluates g and g' at x; evals counts the calls, limit is
/// set when max_it iterations did not converge (the bracket midpoint is returned).
template <class F>
double polish_root(F&& g_dg, double lo, double hi, double glo, double ghi, int max_it, int& evals, bool& limit,
                   bool ulp_stop = false) {
  if (glo == 0.0) return lo;
  if (ghi == 0.0) return hi;
  const double eps = std::numeric_limits<double>::epsilon();
  double x = lo + (hi - lo) * glo / (glo - ghi);
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int it = 0; it < max_it; ++it) {
    double g, dg;
    g_dg(x, g, dg);
    ++evals;
    if (g == 0.0) return x;
    if (ulp_stop && dg != 0.0 && std::isfinite(dg) && std::fabs(g / dg) <= 2 * eps * std::fabs(x)) return x - g / dg;
    if ((g > 0) == (glo > 0)) lo = x; else hi = x;
    double xn = (dg != 0.0 && std::isfinite(dg)) ? x - g / dg : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (std::fabs(xn - x) <= 2 * eps * std::fabs(x) || hi - lo <= 4 * eps * std::fabs(x)) return xn;
    x = xn;
  }
  limit = true;
  return 0.5 * (lo + hi);
}

/// log(x) for x > 0, absolute error below 3e-8 (an initial guess only): x = m 2^e with m in
/// [1/sqrt 2, sqrt 2), log m = 2 atanh(s), s = (m - 1)/(m + 1), |s| < 0.172, to s^7.
inline double fast_log(double x) {
  // x = m 2^e with m in [1, 2) from the bits (x normal and finite, as the callers' E > 1)
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  int e = static_cast<int>((u >> 52) & 0x7ff) - 1023;
  u = (u & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
  double m;
  std::memcpy(&m, &u, sizeof m);
  if (m > 1.4142135623730951) {
    m *= 0.5;
    ++e;
  }
  const double s = (m - 1) / (m + 1), s2 = s * s;
  return e * 0.6931471805599453 + 2 * s * (1 + s2 * (1.0 / 3 + s2 * (1.0 / 5 + s2 * (1.0 / 7))));
}

/// A step's result from its crossing time T and the flow p (with sinh, cosh of k x) at the last
/// evaluation x = T - dx: f, T', f' by the implicit-function formulas of ip_map_jet, first order
/// in dx (|dx| <= a few ulps), or with `second` second order in dx for omega, sinh, cosh and
/// first order for alpha (|dx| up to about 1e-6 x; the neglected terms are O(dx^3), O(dx^2)).
inline void set_crossing(StepResult& r, const IPConstants<double>& c, const FlowPoint& p, double sh, double ch, double T,
                         double dx, bool second = false, bool derivs = true) {
  const double k = c.k;
  double omT = p.omega + p.alpha * dx, shT = sh + k * ch * dx, chT = ch + k * sh * dx, alT = p.alpha;
  if (second) {
    const double h2 = 0.5 * dx * dx;
    omT += p.jerk * h2;
    shT += c.k2 * sh * h2;
    chT += c.k2 * ch * h2;
    alT += p.jerk * dx;
  }
  r.status = StepStatus::step;
  r.T = T;
  r.w_next = omT * c.cos_th;
  if (!derivs) return;  // T and w_next only (dT_dw, df_dw left 0)
  r.dT_dw = -shT / (k * omT);
  r.df_dw = c.cos_th * (chT + alT * r.dT_dw);
}

/// The fast path of the tabulated step, for speeds whose omega stays negative for all t >= 0 by
/// a closed-form bound: omega(t) = h(t) + p'(t) with h(t) = k (P e^{kt} - Q e^{-kt}),
/// P = (a + b)/2 < 0, Q = (a - b)/2, and |p'| <= |a1| W1 + |b2| W2. h' = k^2 (P e^{kt} + Q e^{-kt})
/// vanishes only at e^{2kt*} = -Q/P: for -Q/P > 1 (t* > 0) the maximum of h over t >= 0 is
/// h(t*) = -2k sqrt(-P Q), else h decreases and its maximum is h(0) = k (P - Q). When that maximum
/// plus the bound on |p'| is below -1e-12 (the margin of BasisFlow::quiet_block) theta decreases
/// strictly from theta(0) = -theta_reset > theta_reset to -infinity: no freeze and exactly one
/// crossing, the decisions first_crossing would take. The crossing is then found by bracketed
/// Halley iteration on the closed form from a guess that depends only on this step's inputs (the
/// root of P E + Q / E = theta_reset - p(0) in E = e^{kT}), so the result is a pure function of
/// (w, forcing), like the walk's. Returns false (nothing set) where the bound does not hold or the
/// iteration leaves [0, t_max]: the caller walks the cells. grow(t) makes f's table reach t.
/// The state of monotone_crossing's search (its bracket [lo, hi], iterate x, iterations), kept
/// between calls so that a caller may interleave the searches of independent steps
/// (TabulatedStepper::step2): each search runs the same operations as monotone_crossing's.
struct MonotoneSearch {
  double lo = 0, hi = 0, x = 0;
  int it = 0;
};

/// monotone_crossing's bound and guess: false where the bound does not hold (the caller walks).
inline bool monotone_start(const BasisFlow& f, double t_max, MonotoneSearch& m) {
  const IPConstants<double>& c = f.c;
  const double k = c.k, th_r = c.theta_reset;
  if (!(f.P < 0)) return false;
  const double h_max = f.Q > -f.P ? -2 * k * std::sqrt(-f.P * f.Q) : k * (f.P - f.Q);  // -Q/P > 1, P < 0
  const double om_ub = h_max + std::fabs(f.a1W1) + std::fabs(f.b2W2);
  if (!(om_ub < -1e-12)) return false;
  // guess: P E^2 - R E + Q = 0 with R = theta_reset - p(0), the root E > 1 of the growing mode
  // (a guess only: log by fast_log, absolute error below 3e-8)
  const double R = th_r - (f.pconst - f.a1 * f.sphi);
  const double disc = R * R - 4 * f.P * f.Q;
  double x = 0.5;
  if (disc >= 0) {
    const double E = (R - std::sqrt(disc)) / (2 * f.P);
    if (E > 1 && E < 1e300) x = fast_log(E) * f.inv_k;
  }
  if (!(x > 0 && x < t_max)) x = 0.5 * std::min(t_max, 1.0);
  m.lo = 0;
  m.hi = t_max;
  m.x = x;
  m.it = 0;
  return true;
}

/// One iteration of monotone_crossing's search: 1 = the crossing is set in r, 0 = not yet,
/// -1 = failed (the caller walks the cells; r is not to be used).
template <class Grow>
int monotone_iterate(const BasisFlow& f, double t_max, int max_it, Grow&& grow, MonotoneSearch& m, StepResult& r,
                     bool derivs = true) {
  if (m.it >= max_it) return -1;
  ++m.it;
  const IPConstants<double>& c = f.c;
  const double th_r = c.theta_reset;
  double sh = 0, ch = 0;
  const double x = m.x;
  grow(x);
  const FlowPoint p = f.at(x, sh, ch);
  ++r.evaluations;
  const double g = p.theta - th_r, om = p.omega;
  if (!std::isfinite(g) || !(om < 0)) return -1;
  if (g == 0) {
    set_crossing(r, c, p, sh, ch, x, 0.0, false, derivs);
    return 1;
  }
  if (g > 0) m.lo = x; else m.hi = x;
  // Halley, x - 2 g g' / (2 g'^2 - g g''), where its denominator is within a factor 2 of 2 g'^2
  // (else Newton, x - g / g'): one division
  const double om2 = om * om, D = 2 * om2 - g * p.alpha;
  const double step = (D > om2 && D < 4 * om2) ? 2 * g * om / D : g / om;
  if (std::fabs(g) <= 1e-6 * std::fabs(x * om)) {
    // x is within about |g / g'| <= 1e-6 x of the root: the Halley step's error is O((g/g')^3),
    // below 1e-17 x (|theta'''/theta'| is about k^2); the jet from x to second order
    if (!(x - step < t_max)) return -1;
    set_crossing(r, c, p, sh, ch, x - step, -step, true, derivs);
    return 1;
  }
  double xn = x - step;
  if (!(xn > m.lo && xn < m.hi)) xn = 0.5 * (m.lo + m.hi);
  m.x = xn;
  return 0;
}

template <class Grow>
bool monotone_crossing(const BasisFlow& f, double t_max, int max_it, Grow&& grow, StepResult& r) {
  MonotoneSearch m;
  if (!monotone_start(f, t_max, m)) return false;
  for (;;) {
    const int s = monotone_iterate(f, t_max, max_it, grow, m, r);
    if (s != 0) return s > 0;
  }
}

/// One step of the map from omega(0) = w (already in f, via f.set_velocity(w); w checked by the
/// caller). cell(i) returns the flow at t_i = i h; it is called once for each i = 0, 1, 2, ...
/// in increasing order (so a source may use recurrences). n_cells = ceil(t_max / h).
/// Flow is ClosedFormFlow (libm at every off-grid time) or BasisFlow (table + addition theorems):
/// it provides c (theta_reset, k, cos_th) and at(t), at(t, sh, ch).
/// skip(j, prev): given the last visited cell end j and its flow prev, may advance j over a
/// block of cells that are all quiet (see BasisFlow::quiet_block) and set prev = cell(j) for
/// the new j (< n_cells); returns whether it did.
template <class Flow, class Cells, class Skip = NoSkip>
StepResult first_crossing(const Flow& f, Cells&& cell, const StepOptions& opt, int n_cells, Skip&& skip = Skip{}) {
  StepResult r;
  const IPConstants<double>& c = f.c;
  const double th_r = c.theta_reset;
  auto omega_fn = [&](double t, double& g, double& dg) {
    FlowPoint p = f.at(t);
    g = p.omega;
    dg = p.alpha;
  };
  auto alpha_fn = [&](double t, double& g, double& dg) {
    FlowPoint p = f.at(t);
    g = p.alpha;
    dg = p.jerk;
  };
  const double h = opt.h;
  FlowPoint prev = cell(0);
  double t_prev = 0.0;
  for (int i = 1; i <= n_cells; ++i) {
    int j = i - 1;
    if (skip(j, prev)) {
      i = j + 1;
      t_prev = j * h;
    }
    double t = i * h;
    FlowPoint cur = cell(i);
    if (!std::isfinite(cur.theta) || !std::isfinite(cur.omega) || !std::isfinite(cur.alpha)) {
      r.status = StepStatus::no_event;  // overflow of exp(k t): horizon too long for these parameters
      r.overflow = true;
      return r;
    }
    // Split the cell at an interior maximum of omega (alpha from + to -), so that omega is
    // monotone on each piece; a maximum >= 0 inside the cell is a freeze without a sign change
    // of omega at the cell ends. The split matters only if omega could get near 0 inside the
    // cell: skip it when max(omega ends) + 2 h (max|alpha| + h max|jerk|) < 0 (then omega < 0
    // on the whole cell and theta is monotone there; the first crossing and freeze decisions
    // are those of the split cell).
    double pieces[3] = {t_prev, t, t};
    int np = 1;
    bool split = false;
    if (prev.alpha > 0 && cur.alpha < 0) {
      double amax = std::max(std::fabs(prev.alpha), std::fabs(cur.alpha)) +
                    h * std::max(std::fabs(prev.jerk), std::fabs(cur.jerk));
      split = !(std::max(prev.omega, cur.omega) + 2 * h * amax < 0);
    }
    if (split) {
      pieces[1] = polish_root(alpha_fn, t_prev, t, prev.alpha, cur.alpha, opt.max_newton, r.evaluations,
                              r.root_iteration_limit, Flow::kFastPolish);
      np = 2;
    }
    FlowPoint left = prev;
    for (int kk = 0; kk < np; ++kk) {
      double lo = pieces[kk], hi = pieces[kk + 1];
      FlowPoint right = (kk + 1 == np) ? cur : f.at(hi);
      double t_end = hi;
      bool freezes = false;
      if (right.omega >= 0.0) {
        // omega monotone on [lo, hi] and changes sign: unique root t_z
        t_end = polish_root(omega_fn, lo, hi, left.omega, right.omega, opt.max_newton, r.evaluations,
                            r.root_iteration_limit, Flow::kFastPolish);
        freezes = true;
      }
      FlowPoint end = freezes ? f.at(t_end) : right;
      if (end.theta <= th_r) {
        // theta strictly decreasing on [lo, t_end] (omega < 0 there): unique first crossing.
        // Initial guess: root of the cubic Hermite interpolant of theta (values and slopes omega
        // at both ends), then bracketed Newton on the closed form (typically 2 evaluations).
        double lo_t = lo, hi_t = t_end, glo = left.theta - th_r, ghi = end.theta - th_r;
        double L = hi_t - lo_t;
        double x0;
        {
          double s0 = glo / (glo - ghi);
          if (!(s0 > 0 && s0 < 1)) s0 = 0.5;
          for (int it = 0; it < 6; ++it) {  // Newton on the Hermite cubic in s in [0, 1]
            double s2 = s0 * s0, s3 = s2 * s0;
            double H = (2 * s3 - 3 * s2 + 1) * glo + (s3 - 2 * s2 + s0) * L * left.omega + (-2 * s3 + 3 * s2) * ghi +
                       (s3 - s2) * L * end.omega;
            double dH = (6 * s2 - 6 * s0) * glo + (3 * s2 - 4 * s0 + 1) * L * left.omega + (-6 * s2 + 6 * s0) * ghi +
                        (3 * s2 - 2 * s0) * L * end.omega;
            double sn = (dH != 0) ? s0 - H / dH : 0.5;
            if (!(sn > 0 && sn < 1)) break;
            if constexpr (Flow::kFastPolish) {  // the guess is refined by Newton below anyway
              if (std::fabs(sn - s0) <= 1e-9) {
                s0 = sn;
                break;
              }
            }
            s0 = sn;
          }
          x0 = lo_t + s0 * L;
        }
        const double eps = std::numeric_limits<double>::epsilon();
        double x = x0, sh = 0, ch = 0, dx = 0, T = x0;
        FlowPoint p{};
        bool done = false;
        for (int it = 0; it < opt.max_newton; ++it) {
          p = f.at(x, sh, ch);
          ++r.evaluations;
          double g = p.theta - th_r;
          if (g == 0) {
            T = x;
            dx = 0;
            done = true;
            break;
          }
          if constexpr (Flow::kFastPolish) {
            double st = (p.omega != 0 && std::isfinite(p.omega)) ? g / p.omega : 1.0;
            if (std::fabs(st) <= 4 * eps * std::fabs(x)) {
              T = x - st;
              dx = -st;
              done = true;
              break;
            }
          }
          if ((g > 0) == (glo > 0)) lo_t = x; else hi_t = x;
          double xn = (p.omega != 0 && std::isfinite(p.omega)) ? x - g / p.omega : 0.5 * (lo_t + hi_t);
          if (!(xn > lo_t && xn < hi_t)) xn = 0.5 * (lo_t + hi_t);
          dx = xn - x;
          if (std::fabs(dx) <= 4 * eps * std::fabs(x) || hi_t - lo_t <= 4 * eps * std::fabs(x)) {
            T = xn;
            done = true;
            break;
          }
          x = xn;
        }
        if (!done) {
          r.root_iteration_limit = true;
          T = 0.5 * (lo_t + hi_t);
          p = f.at(T, sh, ch);
          dx = 0;
        }
        set_crossing(r, c, p, sh, ch, T, dx);
        return r;
      }
      if (freezes) {
        r.status = StepStatus::freeze;
        r.t_freeze = t_end;
        r.theta_freeze = end.theta;
        return r;
      }
      left = right;
    }
    prev = cur;
    t_prev = t;
  }
  r.status = StepStatus::no_event;
  return r;
}

}  // namespace fog::detail
