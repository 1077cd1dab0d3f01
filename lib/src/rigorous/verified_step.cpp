// Verified step of the IP map: see fog/rigorous/verified_step.hpp.
//
// Proof obligations and where they are discharged (for every w in W and parameters in the boxes):
//  (a) omega < 0 on [0, t_b]: every marching cell [t_i, t_{i+1}] covering [0, t_b] has an
//      interval enclosure of omega (closed-form flow over cell x W) with upper bound < 0.
//  (b) g = theta - theta_reset > 0 at t_p and < 0 at t_b (point evaluations over W). With (a), g
//      is strictly decreasing on [0, t_b], so for each w there is exactly one root T(w) in
//      (t_p, t_b), no root in [0, t_p], and T(w) is the first crossing.
//  (c) Interval Newton N(T) = m - g(m, W) / G', G' an enclosure of omega over T x W (certainly
//      negative), keeps T(w) (mean value theorem at fixed w), so T stays an enclosure under
//      T <- N(T) intersect T.
//  (d) f, T', f' are the closed-form expressions of ip_map_jet evaluated on (T, W).
// Freeze: g > 0 certain on [0, t_b] (cells and points), omega(t_b) > 0 certain: for every w,
// omega has a zero in (t_a, t_b) while theta > theta_reset.
// Cells have dyadic end points t = n 2^-40 <= 30 s: exactly representable, so no rounding of the
// cell boundaries (the cover of [0, t_b] has no gaps).
#include "fog/rigorous/verified_step.hpp"

#include "fog/io.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/rigorous/nonlinear_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace fog::rigorous {

std::string to_string(VStatus s) {
  switch (s) {
    case VStatus::verified: return "verified";
    case VStatus::not_verified: return "not_verified";
    case VStatus::freezes: return "freezes";
    case VStatus::domain_error: return "domain_error";
  }
  return "?";
}

namespace {

std::string fmt(const char* f, double x) {
  if (f[0] == '%' && f[1] == '.' && f[2] == '1' && f[3] == '7' && f[4] == 'g' && f[5] == 0)
    return fmt_double(x);  // shortest round-trip text (to_chars): exact like %.17g, and cheap
  char buf[128];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

template <class I>
double mid_d(const I& x) {
  return 0.5 * IV<I>::lo_d(x) + 0.5 * IV<I>::hi_d(x);
}

template <class I>
constexpr bool kMultiprecision = !std::is_same_v<I, IntervalD>;

/// Cell enclosures of the flow marched across dyadic time cells with incremental recurrences
/// instead of fresh transcendental calls in every cell. State at the cell start ta: enclosures of
/// E = e^{k ta}, Ei = e^{-k ta}, (s1, c1) = sin/cos(W1 ta + phi), (s2, c2) = sin/cos(W2 ta), valid
/// for every parameter of the boxes inside c. For a cell [ta, ta + h] (s in [0, h]):
///   e^{k(ta+s)} = E e^{ks},  e^{ks} in [1, e^{k_hi h}];   e^{-k(ta+s)} = Ei e^{-ks} in Ei [e^{-k_hi h}, 1];
///   sin(theta + W s) = sin(theta) cos(W s) + cos(theta) sin(W s), cos(...) = cos cos - sin sin, with
///   W s in [0, W_hi h] subset [0, 1.5] (checked), where cos(W s) in [cos(W_hi h), 1] and
///   sin(W s) in [0, sin(W_hi h)] (monotone there);
/// and at the cell end (s = h) the same identities with the enclosures of e^{kh}, sin/cos(W h):
/// E(ta + h) = E e^{kh} etc. (a product of enclosures encloses the product, for every parameter).
/// The per-width constants are computed once per dyadic h (one exp and two sincos). The cell-end
/// enclosures widen a little per step (wrapping of the rotation, rounding), so the state is
/// re-evaluated afresh every kSync cells. Where W_hi h > 1.5 the caller evaluates the cell directly.
template <class I>
struct PerH {
  double h;
  I eh, ehi, E_rng, Ei_rng, s1h, c1h, s2h, c2h, S1, C1, S2, C2;
};

/// Per-parameter constants of the march: the per-width constants depend only on k, W1, W2, and
/// the particular solution at t = 0 on (the constants and) sin/cos(phi). They are kept per
/// thread across calls with the same constants (an orbit proof, a sweep over w) and recomputed
/// when any end point changes. IntervalD only (the key compares end points exactly).
template <class I>
struct SharedConstants {
  std::vector<PerH<I>>* table = nullptr;  ///< per-width constants, or null: keep them per call
  bool have_p0 = false;
  Particular<I> p0;  ///< ip_particular(c, 0)
};
template <class I>
SharedConstants<I> shared_constants(const IPConstants<I>& c) {
  SharedConstants<I> out;
  if constexpr (std::is_same_v<I, IntervalD>) {
    struct Cache {
      std::vector<double> key;
      std::vector<PerH<I>> table;
      Particular<I> p0;
    };
    thread_local Cache cache;
    std::vector<double> key;
    key.reserve(28);
    map_constants(c, [&key](const I& x) {
      key.push_back(x.lower());
      key.push_back(x.upper());
      return 0;
    });
    if (key != cache.key) {
      cache.key = key;
      cache.table.clear();
      cache.table.reserve(64);
      cache.p0 = ip_particular(c, Math<I>::from_int(0));
    }
    out.table = &cache.table;
    out.have_p0 = true;
    out.p0 = cache.p0;
  } else {
    (void)c;
  }
  return out;
}

template <class I>
class Marcher {
 public:
  static constexpr int kSync = 16;
  Marcher(const IPFlow<I>& fl, std::vector<PerH<I>>* shared) : fl_(fl), c_(fl.c), cache_(shared) {
    if (!cache_) {
      own_.reserve(64);
      cache_ = &own_;
    }
    // t = 0: e^0 = 1 exactly, sin/cos(phi) from the flow's particular solution at 0, W2 * 0 = 0
    E_ = Ei_ = Math<I>::from_int(1);
    s1_ = fl.p0.s1;
    c1_ = fl.p0.c1;
    s2_ = Math<I>::from_int(0);
    c2_ = Math<I>::from_int(1);
    w_s1_ = IV<I>::width(s1_);
    w_E_ = w_s2_ = 0;
  }
  double t() const { return ta_; }
  /// The state at ta + delta (delta an interval, |k delta|, |W delta| <= 1/2): the recurrence state
  /// at ta times e^{+-k delta} and rotated by W delta, those by the small-argument series
  /// exp_small / sincos_small (IntervalD; no library call). False where it does not apply.
  bool at_offset(const I& delta, FlowState<I>& out) const {
    if constexpr (!std::is_same_v<I, IntervalD>) {
      (void)delta;
      (void)out;
      return false;
    } else {
      using V = IV<I>;
      const I kd = c_.k * delta, w1d = c_.W1 * delta, w2d = c_.W2 * delta;
      auto mag = [](const I& x) { return std::max(std::fabs(V::lo_d(x)), std::fabs(V::hi_d(x))); };
      if (!(mag(kd) <= 0.5 && mag(w1d) <= 0.5 && mag(w2d) <= 0.5)) return false;
      const I e = exp_small(kd), ei = exp_small(-kd);
      I sw1, cw1, sw2, cw2;
      sincos_small(w1d, sw1, cw1);
      sincos_small(w2d, sw2, cw2);
      out = fl_.from_exp(I(0), E_ * e, Ei_ * ei,
                         ip_particular_sc(fl_.pk, s1_ * cw1 + c1_ * sw1, c1_ * cw1 - s1_ * sw1, s2_ * cw2 + c2_ * sw2,
                                          c2_ * cw2 - s2_ * sw2));
      return true;
    }
  }
  /// The state at ta + dt (dyadic dt <= the largest cell), from the recurrences: no fresh calls.
  bool point_at(double dt, FlowState<I>& out) {
    const PerH<I>* ph = per_h(dt);
    if (!ph) return false;
    out = fl_.from_exp(I(0), E_ * ph->eh, Ei_ * ph->ehi,
                       ip_particular_sc(fl_.pk, s1_ * ph->c1h + c1_ * ph->s1h, c1_ * ph->c1h - s1_ * ph->s1h,
                                        s2_ * ph->c2h + c2_ * ph->s2h, c2_ * ph->c2h - s2_ * ph->s2h));
    return true;
  }
  /// Enclosures over [ta, ta + h] and at ta + h; false if the range formulas do not apply.
  bool cell(double h, FlowState<I>& over, FlowState<I>& end) {
    const PerH<I>* ph = per_h(h);
    if (!ph) return false;
    const I Ec = E_ * ph->E_rng, Eic = Ei_ * ph->Ei_rng;
    const I s1c = s1_ * ph->C1 + c1_ * ph->S1, c1c = c1_ * ph->C1 - s1_ * ph->S1;
    const I s2c = s2_ * ph->C2 + c2_ * ph->S2, c2c = c2_ * ph->C2 - s2_ * ph->S2;
    over = fl_.from_exp(I(0), Ec, Eic, ip_particular_sc(fl_.pk, s1c, c1c, s2c, c2c));
    nE_ = E_ * ph->eh;
    nEi_ = Ei_ * ph->ehi;
    ns1_ = s1_ * ph->c1h + c1_ * ph->s1h;
    nc1_ = c1_ * ph->c1h - s1_ * ph->s1h;
    ns2_ = s2_ * ph->c2h + c2_ * ph->s2h;
    nc2_ = c2_ * ph->c2h - s2_ * ph->s2h;
    end = fl_.from_exp(I(0), nE_, nEi_, ip_particular_sc(fl_.pk, ns1_, nc1_, ns2_, nc2_));
    pending_ = ta_ + h;
    return true;
  }
  /// Moves the cell start to tb (the end of the last cell() call, or a fresh evaluation at tb).
  void advance(double tb) {
    using V = IV<I>;
    // re-evaluate afresh once the marched enclosures widened beyond 4x their fresh width plus 2^-40
    // (relative): a parameter box's wide rotation must not grow by wrapping, a thin one may
    const bool drifted = tb == pending_ && (V::width(ns1_) > 4 * w_s1_ + 0x1p-40 || V::width(ns2_) > 4 * w_s2_ + 0x1p-40 ||
                                            V::width(nE_) > 4 * w_E_ + 0x1p-40 * V::hi_d(nE_));
    if (tb == pending_ && ++since_sync_ < kSync && !drifted) {
      E_ = nE_, Ei_ = nEi_, s1_ = ns1_, c1_ = nc1_, s2_ = ns2_, c2_ = nc2_;
      ta_ = tb;
    } else {
      sync(tb);
    }
    pending_ = -1;
  }

 private:
  const PerH<I>* per_h(double h) {
    for (const PerH<I>& p : *cache_)
      if (p.h == h) return &p;
    if (cache_->size() >= 64) return nullptr;  // (dyadic widths: never more than ~45 distinct)
    using V = IV<I>;
    using M = Math<I>;
    const double W1h = V::hi_d(c_.W1) * h, W2h = V::hi_d(c_.W2) * h;  // exact: h dyadic
    if (!(V::certainly_pos(c_.W1) && V::certainly_pos(c_.W2) && W1h <= 1.5 && W2h <= 1.5)) return nullptr;
    PerH<I> p;
    p.h = h;
    const I hh = V::make_point(h);
    p.eh = M::exp(c_.k * hh);
    p.ehi = M::from_int(1) / p.eh;
    const I one = M::from_int(1), zero = M::from_int(0);
    p.E_rng = V::hull(one, V::make_point(V::hi_d(M::exp(V::make_point(V::hi_d(c_.k) * h)))));
    p.Ei_rng = V::hull(one, one / p.E_rng);
    M::sincos(c_.W1 * hh, p.s1h, p.c1h);
    M::sincos(c_.W2 * hh, p.s2h, p.c2h);
    I sw, cw;
    M::sincos(V::make_point(W1h), sw, cw);
    p.S1 = V::hull(zero, V::make_point(V::hi_d(sw)));
    p.C1 = V::hull(one, V::make_point(V::lo_d(cw)));
    M::sincos(V::make_point(W2h), sw, cw);
    p.S2 = V::hull(zero, V::make_point(V::hi_d(sw)));
    p.C2 = V::hull(one, V::make_point(V::lo_d(cw)));
    cache_->push_back(p);
    return &cache_->back();
  }
  void sync(double t) {
    using M = Math<I>;
    const I tt = IV<I>::make_point(t);
    E_ = M::exp(c_.k * tt);
    Ei_ = M::from_int(1) / E_;
    M::sincos(c_.W1 * tt + c_.phi, s1_, c1_);
    M::sincos(c_.W2 * tt, s2_, c2_);
    ta_ = t;
    since_sync_ = 0;
    w_s1_ = IV<I>::width(s1_);
    w_s2_ = IV<I>::width(s2_);
    w_E_ = IV<I>::width(E_);
  }
  const IPFlow<I>& fl_;
  const IPConstants<I>& c_;
  double ta_ = 0, pending_ = -1;
  double w_s1_ = 0, w_s2_ = 0, w_E_ = 0;  ///< widths right after the last fresh evaluation
  int since_sync_ = 0;
  std::vector<PerH<I>>* cache_;
  std::vector<PerH<I>> own_;
  I E_, Ei_, s1_, c1_, s2_, c2_, nE_, nEi_, ns1_, nc1_, ns2_, nc2_;
};

template <class I>
VerifiedStep<I> impl(const IPConstants<I>& c, const I& w, const VerifiedStepOptions& opt) {
  using V = IV<I>;
  VerifiedStep<I> r;
  r.T = r.f = r.df_dw = r.dT_dw = r.t_freeze_bound = Math<I>::from_int(0);
  auto fail = [&](VStatus st, std::string why) {
    r.status = st;
    r.reason = std::move(why);
    return r;
  };
  if (!(opt.max_subdivisions > 0 && std::isfinite(opt.t_max) && opt.t_max > 0 && opt.t_max <= 1e4 &&
        opt.h_min > 0 && opt.h_min <= opt.h_initial && opt.h_initial <= opt.h_max && opt.h_max <= 1 &&
        opt.max_newton > 0))
    return fail(VStatus::domain_error, "invalid VerifiedStepOptions (need 0 < h_min <= h_initial <= h_max <= 1, "
                                       "0 < t_max <= 1e4, max_subdivisions > 0, max_newton > 0)");
  if (!V::is_finite(w) || !V::certainly_neg(w))
    return fail(VStatus::domain_error, "w box " + V::str(w) + " must be finite and certainly < 0 (walking forward)");
  for (const I* p : {&c.k, &c.k2, &c.A, &c.B, &c.c, &c.W1, &c.W2, &c.phi, &c.D1, &c.D2, &c.theta_reset,
                     &c.cos_th, &c.sin_th})
    if (!V::is_finite(*p)) return fail(VStatus::domain_error, "non-finite IP constant " + V::str(*p));
  if (!V::certainly_pos(c.k)) return fail(VStatus::domain_error, "k = sqrt(g/l) must be certainly > 0");
  if (!V::certainly_neg(c.theta_reset))
    return fail(VStatus::domain_error, "theta_reset box " + V::str(c.theta_reset) + " must be certainly < 0");

  const I zero = Math<I>::from_int(0);
  // The homogeneous part in exponential form (IPFlow::at_exp): far less dependency
  // overestimation over a time cell than a cosh + b sinh.
  const SharedConstants<I> shared = shared_constants(c);
  const IPFlow<I> flow = shared.have_p0 ? IPFlow<I>(c, -c.theta_reset, w, zero, shared.p0)
                                        : IPFlow<I>(c, -c.theta_reset, w, zero);
  auto fl_at = [&flow](const I& t) { return flow.at_exp(t); };
  Marcher<I> march(flow, shared.table);
  auto g_of = [&](const FlowState<I>& s) -> I { return s.theta - c.theta_reset; };

  // t = 0: omega(0) = w < 0, g(0) = -2 theta_reset > 0 (checked above), so the invariants hold.
  double ta = 0, tp = 0;  // omega < 0 on [0, ta]; g > 0 on [0, tp]
  double h = opt.h_initial;
  bool have_om = false;   // hull of omega over the cells of [tp, ta]
  I om_hull = zero;

  for (;;) {
    if (r.cells >= opt.max_subdivisions)
      return fail(VStatus::not_verified, "subdivision limit (" + std::to_string(opt.max_subdivisions) +
                                             " cells) reached at t = " + fmt("%.17g", ta) +
                                             " s; raise max_subdivisions or split w");
    if (ta >= opt.t_max)
      return fail(VStatus::not_verified, "no heel strike or freeze proven within t_max = " + fmt("%g", opt.t_max) +
                                             " s (omega < 0 proven on [0, t_max])");
    double tb = ta + h;  // exact: dyadic
    I cell = V::from_bounds(ta, tb);
    // Cell enclosures (Marcher: incremental recurrences; directly where they do not apply),
    // intersected, when they do not decide the cell, with the centred (mean value) form around
    // the midpoint tm: omega(t) = omega(tm) + alpha(xi) (t - tm), g(t) = g(tm) + omega(xi) (t - tm),
    // xi in the cell (for each w). The centred form removes most of the dependency
    // overestimation of the cancelling modes; it costs one more evaluation, so it is computed
    // only when the plain cell enclosure does not prove omega < 0 and g > 0 on the cell.
    FlowState<I> s, s_end;
    bool have_end = march.cell(h, s, s_end);
    if (!have_end) s = fl_at(cell);
    ++r.cells;
    I gcell = g_of(s);
    I tm = V::mid(cell);
    FlowState<I> sm;
    bool have_sm = false;
    if (!(V::certainly_neg(s.omega) && V::certainly_pos(gcell))) {
      if (!(have_end && march.point_at(0.5 * h, sm))) sm = fl_at(tm);
      have_sm = true;
      ++r.cells;
      I dt = cell - tm, tmp;
      if (V::intersect(s.omega, sm.omega + s.alpha * dt, tmp)) s.omega = tmp;
      if (V::intersect(gcell, g_of(sm) + s.omega * dt, tmp)) gcell = tmp;
    }
    if (V::certainly_neg(s.omega)) {
      if (V::certainly_pos(gcell)) {
        ta = tp = tb;
        march.advance(tb);
        have_om = false;
        h = std::min(2 * h, opt.h_max);
        continue;
      }
      om_hull = have_om ? V::hull(om_hull, s.omega) : s.omega;
      have_om = true;
      FlowState<I> sb = have_end ? s_end : fl_at(V::make_point(tb));
      if (!have_end) ++r.cells;
      I gb = g_of(sb);
      if (V::certainly_pos(gb) || !V::certainly_neg(gb)) {
        ta = tb;
        march.advance(tb);
        if (V::certainly_pos(gb)) {
          tp = tb;
          have_om = false;
        }
        continue;  // (not certainly negative: the root set of the w box extends past tb)
      }
      ta = tb;
      // ---- bracket [tp, tb]: refine T ----
      // (1) candidate T* by a safeguarded Newton iteration on the same closed form in double
      //     (heuristic only: it picks where to look);
      // (2) proof: one interval Newton step from the point T*: for every w of the box,
      //     T(w) = T* - g_w(T*) / omega_w(xi) with xi between T(w) and T* inside [tp, tb], where
      //     omega_w(xi) lies in om_hull (the hull of the proven cell enclosures, < 0), so
      //     T(w) in (T* - g(T*) / om_hull) cap [tp, tb]: one point evaluation;
      // (3) further interval Newton steps (multiprecision, or a bracket still wide) contract it.
      I T = V::from_bounds(tp, tb);
      {
        const IPConstants<double> cd = map_constants(c, [](const I& x) { return mid_d(x); });
        const IPFlow<double> fd(cd, -cd.theta_reset, mid_d(w), 0.0);
        double lo = tp, hi = tb, t = 0.5 * (tp + tb);
        for (int it = 0; it < 64; ++it) {
          const FlowState<double> sd = fd.at_exp(t);
          const double g = sd.theta - cd.theta_reset;
          if (g > 0) lo = t;
          else hi = t;
          double tn = t - g / sd.omega;
          if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
          if (tn == t || !(hi > lo)) break;
          t = tn;
        }
        const I ts = V::make_point(t);
        FlowState<I> st;
        if (!march.at_offset(ts - V::make_point(march.t()), st)) st = fl_at(ts);
        const I N = ts - g_of(st) / om_hull;
        ++r.cells;
        ++r.newton_iterations;
        I Tn;
        if (V::intersect(N, T, Tn)) T = Tn;
      }
      for (int it = 0; it < opt.max_newton && (kMultiprecision<I> || V::width(T) > std::ldexp(std::max(1.0, V::hi_d(T)), -40));
           ++it) {
        I m = V::mid(T);
        I gm = g_of(fl_at(m));
        FlowState<I> sT = fl_at(T);
        r.cells += 2;
        I dg = om_hull;
        if (V::certainly_neg(sT.omega)) {
          I tmp;
          if (V::intersect(sT.omega, om_hull, tmp)) dg = tmp;
        }
        I N = m - gm / dg;
        I Tn;
        ++r.newton_iterations;
        if (!V::intersect(N, T, Tn))
          return fail(VStatus::not_verified, "internal: interval Newton image disjoint from the bracket (T in " +
                                                 V::str(T) + ")");
        bool stalled = !(V::width(Tn) < 0.9 * V::width(T));
        T = Tn;
        if (stalled) break;
      }
      // The jet of ip_map_jet (f = cos_th omega(T), T' = -sinh(kT) / (k omega(T)),
      // f' = cos_th [cosh(kT) + alpha(T) T']) on (T, W), with omega(T x W) intersected with the
      // hull of the cell enclosures over [tp, tb] (proven < 0) and with its centred form.
      MapJet<I> j;
      j.T = T;
      if (!march.at_offset(T - V::make_point(march.t()), j.at_T)) j.at_T = fl_at(T);
      {
        ++r.cells;
        I om = j.at_T.omega, tmp;
        if (V::intersect(om, om_hull, tmp)) om = tmp;
        if (!V::is_point(w)) {  // (for a point w the plain enclosure over the thin T is as tight)
          I tm = V::mid(T);
          FlowState<I> smT = fl_at(tm);
          ++r.cells;
          if (V::intersect(om, smT.omega + j.at_T.alpha * (T - tm), tmp)) om = tmp;
        }
        if (!V::certainly_neg(om))
          return fail(VStatus::not_verified, "internal: omega(T) not proven < 0 at T = " + V::str(T));
        j.at_T.omega = om;
        j.f = om * c.cos_th;
        j.dT_dw = -j.at_T.sh / (c.k * om);
        j.df_dw = c.cos_th * (j.at_T.ch + j.at_T.alpha * j.dT_dw);
        // the same f' in the form without the cancellation of cosh(kT) against alpha T'
        // (cascade_point.hpp, stable_map_jet): over a wide T the two differ a lot
        const I df_stable = c.cos_th * (c.k2 * flow.b + c.k * j.at_T.dp * j.at_T.ch - j.at_T.ddp * j.at_T.sh) / (c.k * om);
        if (V::intersect(j.df_dw, df_stable, tmp)) j.df_dw = tmp;
      }
      if (!V::is_finite(j.f) || !V::is_finite(j.df_dw) || !V::is_finite(j.dT_dw))
        return fail(VStatus::not_verified, "non-finite jet enclosure at T = " + V::str(T));
      r.T = T;
      r.f = j.f;
      r.dT_dw = j.dT_dw;
      r.df_dw = j.df_dw;
      r.status = VStatus::verified;
      r.reason = "omega < 0 proven on [0, " + fmt("%.17g", tb) + "] s; theta - theta_reset > 0 at " +
                 fmt("%.17g", tp) + " s and < 0 at " + fmt("%.17g", tb) +
                 " s for the whole box: unique first crossing T in the enclosure";
      return r;
    }
    // omega not certainly negative on [ta, tb]: freeze, or refine the cell
    if (tp == ta) {
      // look for a time t* in (ta, ta + 8h] with omega(t*) > 0 certain, then prove g > 0 on
      // [ta, t*]. Looking beyond the cell matters: cells accepted near a zero of omega shrink
      // geometrically (overestimation ~ h), so the cell end never passes the zero by itself.
      // Probes: multiples of h, and the zero of omega extrapolated linearly from the midpoint
      // (any double ts > ta will do: [ta, ts] is only used as one more cell).
      double probes[8];
      int np = 0;
      double om_m = have_sm ? 0.5 * (V::lo_d(sm.omega) + V::hi_d(sm.omega)) : 0.0;
      double al_m = have_sm ? 0.5 * (V::lo_d(sm.alpha) + V::hi_d(sm.alpha)) : 0.0;
      double tmd = 0.5 * (ta + tb);
      if (have_sm && al_m > 0 && om_m < 0 && std::isfinite(om_m / al_m)) {
        double d = -om_m / al_m;
        probes[np++] = tmd + 1.1 * d;
        probes[np++] = tmd + 2 * d;
      }
      for (double mult : {0.5, 1.0, 2.0, 4.0, 8.0}) probes[np++] = ta + h * mult;
      for (int ip = 0; ip < np; ++ip) {
        double ts = probes[ip];
        if (!(ts > ta) || !(ts <= ta + 1.0)) continue;
        FlowState<I> sb = fl_at(V::make_point(ts));
        ++r.cells;
        if (!V::certainly_pos(sb.omega)) continue;
        I sub = V::from_bounds(ta, ts);
        I gsub = ts == tb ? gcell : g_of(fl_at(sub));
        ++r.cells;
        if (V::certainly_pos(gsub) && V::certainly_pos(g_of(sb))) {
          r.status = VStatus::freezes;
          r.t_freeze_bound = sub;
          r.reason = "omega < 0 and theta > theta_reset proven on [0, " + fmt("%.17g", ta) +
                     "] s, theta > theta_reset on [" + fmt("%.17g", ta) + ", " + fmt("%.17g", ts) + "] s and omega(" +
                     fmt("%.17g", ts) + ") > 0 for the whole box: omega reaches 0 before theta reaches theta_reset";
          return r;
        }
        break;
      }
    }
    if (h * 0.5 >= opt.h_min) {
      h *= 0.5;
      continue;
    }
    // cannot decide: explain
    FlowState<I> sa = fl_at(V::make_point(tb));
    ++r.cells;
    std::string where = " near t = " + fmt("%.17g", ta) + " s";
    if (tp < ta)
      return fail(VStatus::not_verified,
                  "theta reaches theta_reset for part of the box (from t = " + fmt("%.17g", tp) +
                      " s) but omega < 0 cannot be proven" + where +
                      ": the w box straddles the freezing boundary (or is too wide): split w");
    if (V::possibly_zero(sa.omega))
      return fail(VStatus::not_verified, "the sign of omega is undecided over the box" + where + " (omega in " +
                                             V::str(sa.omega) +
                                             "): the w box straddles the freezing boundary (omega touches 0): split w");
    return fail(VStatus::not_verified, "could not prove the sign of omega or of theta - theta_reset on a cell of width " +
                                           fmt("%g", h) + where + ": split w");
  }
}

}  // namespace

// For a non-degenerate w box: T(W) in T(wm) + T'(W) (W - wm) and f(W) in f(wm) + f'(W) (W - wm)
// (mean value theorem in w; f and T are C^1 on W because the step is verified on all of W).
template <class I>
VerifiedStep<I> impl_box(const IPConstants<I>& c, const I& w, const VerifiedStepOptions& opt) {
  using V = IV<I>;
  const auto core = [&](const I& x) { return impl(c, x, opt); };
  // Second derivatives by forward AD through the same closed-form jet: with T = Dual(T box,
  // T' box) and w = Dual(W, 1), the .d parts of ip_map_jet enclose T''(w) and f''(w) on W
  // (chain rule; T(w) in T, T'(w) in T' for every w). Then T'(W) in T'(wm) + T''(W)(W - wm),
  // f'(W) in f'(wm) + f''(W)(W - wm).
  const auto refine = [&](VerifiedStep<I>& r, const VerifiedStep<I>& pm, const I& dw) {
    using D = Dual<I>;
    I tmp;
    const IPConstants<D> cd = lift_constants<D>(c);
    MapJet<D> jd = ip_map_jet(cd, D(w, Math<I>::from_int(1)), D(r.T, r.dT_dw));
    if (V::is_finite(jd.dT_dw.d) && V::intersect(r.dT_dw, pm.dT_dw + jd.dT_dw.d * dw, tmp)) r.dT_dw = tmp;
    if (V::is_finite(jd.df_dw.d) && V::intersect(r.df_dw, pm.df_dw + jd.df_dw.d * dw, tmp)) r.df_dw = tmp;
    // and f'' from the cancellation-free form of f' (stable_map_jet)
    D f, dT, df, th, om;
    cascade::stable_map_jet(cd, D(w, Math<I>::from_int(1)), D(r.T, r.dT_dw), f, dT, df, th, om);
    if (V::is_finite(df.d) && V::intersect(r.df_dw, pm.df_dw + df.d * dw, tmp)) r.df_dw = tmp;
  };
  return step_detail::box_step<I>(core, w, refine);
}

template <class I>
VerifiedStep<I> verified_step(const IPConstants<I>& c, const I& w, const VerifiedStepOptions& opt) {
  if (opt.model == StepModel::nonlinear) {
    if constexpr (std::is_same_v<I, IntervalD>) {
      return nonlinear_step<I>(c, w, nonlinear_options(opt));
    } else {
      VerifiedStep<I> r;
      r.status = VStatus::not_verified;
      r.reason = "the nonlinear model is implemented for IntervalD only (no IntervalMP instantiation yet)";
      return r;
    }
  }
  return step_detail::guarded<I>([&] { return impl_box(c, w, opt); });
}

template VerifiedStep<IntervalD> verified_step<IntervalD>(const IPConstants<IntervalD>&, const IntervalD&,
                                                          const VerifiedStepOptions&);
template VerifiedStep<IntervalMP> verified_step<IntervalMP>(const IPConstants<IntervalMP>&, const IntervalMP&,
                                                            const VerifiedStepOptions&);

StraddleStep verified_step_straddle(const IPConstants<IntervalD>& c, const IntervalD& w, const VerifiedStepOptions& opt) {
  using V = IV<IntervalD>;
  StraddleStep r;
  auto fail = [&](std::string why) {
    r.status = VStatus::not_verified;
    r.reason = std::move(why);
    return r;
  };
  if (!V::is_finite(w) || !V::certainly_neg(w)) {
    r.status = VStatus::domain_error;
    r.reason = "w box " + V::str(w) + " must be finite and certainly < 0";
    return r;
  }
  if (!V::certainly_pos(c.k) || !V::certainly_neg(c.theta_reset) || !V::certainly_pos(c.cos_th)) {
    r.status = VStatus::domain_error;
    r.reason = "need k > 0, theta_reset < 0 and cos(theta_h) > 0 certain";
    return r;
  }
  try {
    const IntervalD zero(0);
    // phi(t) = w_ref - omega(t, w_ref) / cosh(kt) for any reference speed (the flow is affine in w);
    // with w_ref in the box the trajectory stays bounded and its omega enclosure is tight (from
    // w_ref = 0 the terms grow like e^{kt} and cancel)
    const IntervalD w_ref = V::mid(w);
    const IPFlow<IntervalD> flow0(c, -c.theta_reset, w_ref, zero);
    // W'(t) = [W.lo, w_freeze]: a superset of the points with omega < 0 on [0, t]
    double w_freeze = w.upper();
    bool crossing = false;
    IntervalD om_cross(0), t_cross(0);
    double ta = 0, h = opt.h_initial;
    const double h_floor = 0x1p-12;
    const int max_cells = 4 * opt.max_subdivisions;  // the touch zone is long and resolved finely
    while (r.cells < max_cells) {
      if (ta >= opt.t_max) return fail("the stepping points are not all proven to cross before t_max");
      const IntervalD Wp = V::from_bounds(w.lower(), w_freeze);
      const IPFlow<IntervalD> fl(c, -c.theta_reset, Wp, zero);
      const double tb = ta + h;
      const IntervalD cell = V::from_bounds(ta, tb);
      FlowState<IntervalD> s = fl.at_exp(cell);
      const IntervalD tm = V::mid(cell), dt = cell - tm;
      const FlowState<IntervalD> sm = fl.at_exp(tm);
      r.cells += 2;
      IntervalD om = s.omega, g = s.theta - c.theta_reset, tmp;
      if (V::intersect(om, sm.omega + s.alpha * dt, tmp)) om = tmp;
      if (V::intersect(g, (sm.theta - c.theta_reset) + om * dt, tmp)) g = tmp;
      const bool may_cross = !V::certainly_pos(g);
      if (may_cross && V::width(om) > 0.03 && 0.5 * h >= h_floor) {
        h *= 0.5;  // a crossing may happen here: resolve its speed
        continue;
      }
      if (may_cross) {
        // a stepping point of W' crossing in this cell has omega in om and <= 0 there
        const IntervalD oc = V::from_bounds(std::min(om.lower(), 0.0), std::min(om.upper(), 0.0));
        om_cross = crossing ? V::hull(om_cross, oc) : oc;
        t_cross = crossing ? V::hull(t_cross, cell) : cell;
        crossing = true;
      }
      if (!V::certainly_neg(om)) {
        // points above phi's upper bound on this cell have omega > 0 on it: they froze (or
        // stepped in an earlier cell, already recorded)
        FlowState<IntervalD> s0 = flow0.at_exp(cell);
        const FlowState<IntervalD> s0m = flow0.at_exp(tm);
        r.cells += 2;
        IntervalD om0 = s0.omega, t0;
        if (V::intersect(om0, s0m.omega + s0.alpha * dt, t0)) om0 = t0;
        const IntervalD phi = w_ref - om0 / s0.ch;
        w_freeze = std::min(w_freeze, phi.upper());
        if (w_freeze < w.lower()) {
          r.status = VStatus::verified;
          r.all_freeze = !crossing;
          r.w_freeze = w_freeze;
          r.f = crossing ? om_cross * c.cos_th : zero;
          r.T = t_cross;
          r.reason = crossing ? "every w freezes or steps with f in " + V::str(r.f)
                              : "every w of the box freezes (omega > 0 while theta > theta_reset)";
          return r;
        }
      }
      ta = tb;
      // done when every point of W' has crossed: g < 0 at the cell end
      const IntervalD Wq = V::from_bounds(w.lower(), w_freeze);
      const IntervalD ge = IPFlow<IntervalD>(c, -c.theta_reset, Wq, zero).at_exp(V::make_point(tb)).theta - c.theta_reset;
      ++r.cells;
      if (crossing && V::certainly_neg(ge)) {
        r.status = VStatus::verified;
        r.w_freeze = w_freeze;
        r.T = t_cross;
        r.f = om_cross * c.cos_th;
        r.reason = "every w > " + hex(w_freeze) + " freezes; every stepping w crosses at T in " + V::str(r.T) + " with f in " +
                   V::str(r.f);
        return r;
      }
      h = std::min(2 * h, may_cross ? 0x1p-8 : opt.h_max);
    }
    return fail("cell limit reached (split w)");
  } catch (const DomainError& e) {
    r.status = VStatus::domain_error;
    r.reason = std::string("domain error in the interval evaluation: ") + e.what();
    return r;
  }
}

FreezingBoundary verify_freezing_boundary(const IPConstants<IntervalD>& c, double w_lo, double w_hi, double tol,
                                          int max_probes, const VerifiedStepOptions& opt) {
  FreezingBoundary fb;
  if (!(std::isfinite(w_lo) && std::isfinite(w_hi) && w_lo < w_hi && w_hi < 0 && tol > 0 && max_probes > 2)) {
    fb.status = VStatus::domain_error;
    fb.reason = "need finite w_lo < w_hi < 0, tol > 0, max_probes > 2";
    return fb;
  }
  auto probe = [&](double w) {
    ++fb.probes;
    return verified_step<IntervalD>(c, IntervalD(w), opt).status;
  };
  double a = w_lo, b = w_hi;
  VStatus sa = probe(a), sb = probe(b);
  auto decided = [](VStatus s) { return s == VStatus::verified || s == VStatus::freezes; };
  if (!decided(sa) || !decided(sb) || sa == sb) {
    fb.status = VStatus::not_verified;
    fb.reason = "the end points must be proven with different outcomes (got " + to_string(sa) + " at w_lo, " +
                to_string(sb) + " at w_hi)";
    fb.a = a;
    fb.b = b;
    fb.status_a = sa;
    fb.status_b = sb;
    return fb;
  }
  while (b - a > tol && fb.probes < max_probes) {
    double m = 0.5 * (a + b);
    if (!(m > a && m < b)) break;
    VStatus sm = probe(m);
    if (sm == sa) {
      a = m;
    } else if (sm == sb) {
      b = m;
    } else {
      break;  // undecided at m: keep the proven bracket [a, b]
    }
  }
  fb.a = a;
  fb.b = b;
  fb.status_a = sa;
  fb.status_b = sb;
  fb.status = VStatus::verified;
  fb.reason = "proven " + to_string(sa) + " at w = " + hex(a) + " and " + to_string(sb) + " at w = " + hex(b) +
              ": the outcome changes in between";
  return fb;
}

}  // namespace fog::rigorous

namespace fog::rigorous {

FreezeThreshold freeze_threshold(const IPConstants<IntervalD>& c, double w_lo, double w_hi, double tol, int max_probes,
                                 const VerifiedStepOptions& opt) {
  FreezeThreshold ft;
  if (!(std::isfinite(w_lo) && std::isfinite(w_hi) && w_lo < w_hi && w_hi < 0 && tol > 0 && max_probes >= 1)) {
    ft.status = VStatus::domain_error;
    ft.reason = "need finite w_lo < w_hi < 0, tol > 0, max_probes >= 1";
    return ft;
  }
  if (opt.model != StepModel::small_angle) {
    ft.reason = "the monotone-freeze lemma is proven for the small-angle (closed-form) flow only";
    return ft;
  }
  auto frozen = [&](double w) {
    ++ft.probes;
    return verified_step<IntervalD>(c, IntervalD(w), opt).status == VStatus::freezes;
  };
  if (!frozen(w_hi)) {
    ft.reason = "w = " + hex(w_hi) + " is not proven to freeze";
    return ft;
  }
  double b = w_hi, a = w_lo;
  if (frozen(a)) {
    b = a;
  } else {
    while (b - a > tol && ft.probes < max_probes) {
      const double m = 0.5 * a + 0.5 * b;
      if (!(m > a && m < b)) break;
      if (frozen(m)) b = m;
      else a = m;
    }
  }
  ft.w_freeze = b;
  ft.w_below = a;
  ft.status = VStatus::verified;
  ft.reason = "w = " + hex(b) + " freezes (verified): by the monotone-freeze lemma every w in [" + hex(b) + ", 0) freezes";
  return ft;
}

CrossingImages verified_crossing_images(const IPConstants<IntervalD>& c, const IntervalD& X, double f_tol,
                                        const VerifiedStepOptions& opt) {
  using V = IV<IntervalD>;
  CrossingImages r;
  auto fail = [&](VStatus st, std::string why) {
    r.status = st;
    r.reason = std::move(why);
    r.f.clear();
    return r;
  };
  if (opt.model != StepModel::small_angle)
    return fail(VStatus::not_verified, "the crossing curve needs the small-angle (affine in w) flow");
  if (!V::is_finite(X) || !V::certainly_neg(X)) return fail(VStatus::domain_error, "w box " + V::str(X) + " must be finite and certainly < 0");
  if (!V::certainly_pos(c.k) || !V::certainly_neg(c.theta_reset) || !V::certainly_pos(c.cos_th))
    return fail(VStatus::domain_error, "need k > 0, theta_reset < 0 and cos(theta_h) > 0 certain");
  try {
    const IntervalD zero(0), one(1), two(2);
    const ParticularCoeffs<IntervalD> pk = particular_coeffs(c);
    const Particular<IntervalD> p0 = ip_particular(c, zero);
    const IntervalD tr = c.theta_reset;
    const IntervalD a = -tr - p0.p;
    // coth(k t) and 1 / sinh(k t) at a (narrow) t > 0: coth = 1 + 2 / (E^2 - 1), 1/sinh = 2 / (E - 1/E)
    auto hyp = [&](double t, IntervalD& coth, IntervalD& invsh) {
      const IntervalD E = rigorous::exp(c.k * IntervalD(t));
      coth = one + two / (E * E - one);
      invsh = two / (E - one / E);
    };
    // the tail: every w crossing at t >= t_end (and the one speed with bounded theta)
    const IntervalD Pm = boost::numeric::abs(tr - pk.p_c) + boost::numeric::abs(pk.a1) + boost::numeric::abs(pk.b2);
    const double Pup = Pm.upper();
    double t_end = 4;
    IntervalD tail(0), ce(1), ie(0);
    bool tail_meets = false;
    for (;;) {
      hyp(t_end, ce, ie);
      tail = p0.dp - c.k * a * V::from_bounds(1.0, ce.upper()) + c.k * V::from_bounds(-Pup, Pup) * ie;
      if (tail.lower() > X.upper() || tail.upper() < X.lower()) break;
      if (2 * t_end > std::min(8.0, opt.t_max)) {
        tail_meets = true;
        break;
      }
      t_end = 2 * t_end;
    }
    r.t_end = t_end;
    std::vector<IntervalD> kept;
    if (tail_meets) {
      // Speeds of X may cross after t_end (they linger near the bounded solution p). With equal
      // forcing frequencies p is periodic with period Pd = 2 pi / W, and a time t >= t_end is
      // s + n Pd with s in [t_end, t_end + Pd): p(t) = p(s), coth(kt) in [1, coth(k t_end)],
      // 1 / sinh(kt) in [0, 1 / sinh(k t_end)]. Each phase cell S gives the crossing speeds
      // w_c(S) and their Omega(S) for every such t; kept cells are recorded as above.
      if (!(c.W1.lower() == c.W2.lower() && c.W1.upper() == c.W2.upper()))
        return fail(VStatus::not_verified, "the crossing-curve tail " + V::str(tail) + " meets the w box (and f1 != f2: no period)");
      const IntervalD Pd = two * rigorous::pi_d() / c.W1;
      const double s_hi = (IntervalD(t_end) + Pd).upper();
      const IntervalD CO = V::from_bounds(1.0, ce.upper()), IS = V::from_bounds(0.0, ie.upper());
      std::vector<std::pair<double, double>> st{{t_end, s_hi}};
      while (!st.empty()) {
        auto [sa, sb] = st.back();
        st.pop_back();
        if (++r.cells > 4 * opt.max_subdivisions) return fail(VStatus::not_verified, "cell limit reached in the tail (split w)");
        const IntervalD S = V::from_bounds(sa, sb);
        IntervalD s1, co1, s2, co2;
        rigorous::sincos(c.W1 * S + c.phi, s1, co1);
        rigorous::sincos(c.W2 * S, s2, co2);
        const Particular<IntervalD> q = ip_particular_sc(pk, s1, co1, s2, co2);
        const IntervalD wc = p0.dp + c.k * (tr - q.p) * IS - c.k * a * CO;
        if (wc.lower() > X.upper() || wc.upper() < X.lower()) continue;
        const IntervalD Om = q.dp + c.k * CO * (tr - q.p) - c.k * a * IS;
        if (V::certainly_pos(Om)) continue;
        const double mid = 0.5 * sa + 0.5 * sb;
        if (V::width(Om) > f_tol && sb - sa > 0x1p-20 && mid > sa && mid < sb) {
          st.push_back({mid, sb});
          st.push_back({sa, mid});
          continue;
        }
        kept.push_back(c.cos_th * V::from_bounds(Om.lower(), std::min(Om.upper(), 0.0)));
      }
    }
    const IPFlow<IntervalD> flow(c, -tr, X, zero);
    const double h0 = opt.h_initial, hmin = std::max(opt.h_min, 0x1p-30);
    std::vector<std::pair<double, double>> stack;
    for (double t = t_end; t > 0;) {
      const double lo = std::max(0.0, t - h0);
      stack.push_back({lo, t});
      t = lo;
    }
    const int max_cells = 4 * opt.max_subdivisions;
    while (!stack.empty()) {
      auto [ta, tb] = stack.back();
      stack.pop_back();
      if (++r.cells > max_cells) return fail(VStatus::not_verified, "cell limit reached (split w)");
      const IntervalD cell = V::from_bounds(ta, tb);
      bool have = false;
      IntervalD Om(0);
      if (ta > 0) {
        IntervalD c1, i1, c2, i2;
        hyp(ta, c1, i1);
        hyp(tb, c2, i2);
        const IntervalD coth = V::hull(c1, c2), invsh = V::hull(i1, i2);
        IntervalD s1, co1, s2, co2;
        rigorous::sincos(c.W1 * cell + c.phi, s1, co1);
        rigorous::sincos(c.W2 * cell, s2, co2);
        const Particular<IntervalD> q = ip_particular_sc(pk, s1, co1, s2, co2);
        const IntervalD wc = p0.dp + c.k * (tr - q.p) * invsh - c.k * a * coth;
        if (wc.lower() > X.upper() || wc.upper() < X.lower()) continue;  // no speed of X crosses here
        Om = q.dp + c.k * coth * (tr - q.p) - c.k * a * invsh;
        if (V::certainly_pos(Om)) continue;  // a crossing from below: never a first crossing
        have = true;
      }
      {  // theta > theta_reset on the cell for every w of X: no crossing here
        const FlowState<IntervalD> s = flow.at_exp(cell);
        if (V::certainly_pos(s.theta - tr)) continue;
      }
      const double h = tb - ta, mid = 0.5 * ta + 0.5 * tb;
      if ((!have || V::width(Om) > f_tol) && h > hmin && mid > ta && mid < tb) {
        stack.push_back({mid, tb});
        stack.push_back({ta, mid});
        continue;
      }
      if (!have) return fail(VStatus::not_verified, "a crossing near t = 0 is not excluded");
      kept.push_back(c.cos_th * V::from_bounds(Om.lower(), std::min(Om.upper(), 0.0)));
    }
    std::sort(kept.begin(), kept.end(), [](const IntervalD& x, const IntervalD& y) { return x.lower() < y.lower(); });
    for (const IntervalD& y : kept) {
      if (!r.f.empty() && y.lower() <= r.f.back().upper()) r.f.back() = V::hull(r.f.back(), y);
      else r.f.push_back(y);
    }
    r.status = VStatus::verified;
    r.reason = r.f.empty() ? "every w of the box freezes (no first crossing before t_end, none after it)"
                           : "every w of the box freezes or steps into " + std::to_string(r.f.size()) + " image intervals (crossing curve, t_end " +
                                 fmt_double(t_end) + ")";
    return r;
  } catch (const DomainError& e) {
    return fail(VStatus::domain_error, std::string("domain error in the interval evaluation: ") + e.what());
  }
}

}  // namespace fog::rigorous
