// krawczyk.cpp -- the one orbit engine: Krawczyk proofs of periodic orbits and period-doubling
// points of the IP step map (see fog/rigorous/krawczyk.hpp for the mathematics).
#include "fog/rigorous/krawczyk.hpp"
#include "fog/rigorous/guess_step.hpp"
#include "fog/rigorous/nonlinear_step.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <type_traits>
#include <cmath>
#include <limits>
#include <exception>
#include <sstream>

namespace fog::rigorous {

std::string to_string(ProofStatus s) {
  switch (s) {
    case ProofStatus::verified: return "verified";
    case ProofStatus::not_verified: return "not_verified";
    case ProofStatus::domain_error: return "domain_error";
  }
  return "?";
}

std::string to_string(Stability s) {
  switch (s) {
    case Stability::attracting: return "attracting";
    case Stability::repelling: return "repelling";
    case Stability::unknown: return "unknown";
  }
  return "?";
}

std::string ParamBox::invalid() const {
  auto bad = [](const std::optional<ParamBounds>& v) {
    return v && !(std::isfinite(v->lo) && std::isfinite(v->hi) && v->lo <= v->hi);
  };
  const std::pair<const char*, const std::optional<ParamBounds>*> all[] = {
      {"g", &g},   {"l", &l},   {"m", &m},         {"theta_reset", &theta_reset}, {"f1", &f1},
      {"f2", &f2}, {"phi", &phi}, {"tau_l", &tau_l}, {"tau_r", &tau_r}};
  for (const auto& [name, v] : all)
    if (bad(*v)) return std::string(name) + " box: need finite lo <= hi";
  return "";
}

template <class I>
int proven_minimal_period(const std::vector<I>& E, std::string& reason) {
  using V = IV<I>;
  const std::size_t p = E.size();
  if (p == 0) {
    reason = "no enclosure";
    return 0;
  }
  if (p == 1) {
    reason = "p = 1: a fixed point has minimal period 1";
    return 1;
  }
  std::ostringstream os;
  for (std::size_t q = 1; q < p; ++q) {
    if (p % q) continue;
    bool excluded = false;
    std::size_t witness = 0;
    for (std::size_t i = 0; i < p && !excluded; ++i) {
      const I& a = E[i];
      const I& b = E[(i + q) % p];
      if (V::certainly_lt(a, b) || V::certainly_gt(a, b)) {
        excluded = true;
        witness = i;
      }
    }
    if (!excluded) {
      reason = "cannot exclude period " + std::to_string(q) + " (E_i meets E_{i+" + std::to_string(q) +
               "} for every i: the orbit may be a period-" + std::to_string(q) + " orbit traversed " +
               std::to_string(p / q) + " times)";
      return 0;
    }
    os << "period " << q << " excluded: E_" << (witness + 1) << " and E_" << ((witness + q) % p + 1)
       << " are disjoint; ";
  }
  os << "so the minimal period is " << p;
  reason = os.str();
  return static_cast<int>(p);
}

template <class I>
Stability classify_multiplier(const I& mult) {
  using V = IV<I>;
  const I one(1), mone(-1);
  if (V::certainly_gt(mult, mone) && V::certainly_lt(mult, one)) return Stability::attracting;
  if (V::certainly_gt(mult, one) || V::certainly_lt(mult, mone)) return Stability::repelling;
  return Stability::unknown;
}

template <class I>
double PeriodicOrbitProof<I>::max_width() const {
  double w = 0;
  for (auto& e : x) w = std::max(w, IV<I>::width(e));
  return w;
}

namespace {

using cascade::JetConstants;
using cascade::StepJet;

template <class I>
double mid_d(const I& x) {
  return 0.5 * IV<I>::lo_d(x) + 0.5 * IV<I>::hi_d(x);
}
template <class I>
double mag_d(const I& x) {  // upper bound of |x|
  return std::max(std::fabs(IV<I>::lo_d(x)), std::fabs(IV<I>::hi_d(x)));
}
template <class I>
unsigned precision_of();
template <>
unsigned precision_of<IntervalD>() {
  return 53;
}
template <>
unsigned precision_of<IntervalMP>() {
  return mp_precision_bits();
}

/// The bordered cyclic Jacobian over a box: A_ii = a_i, A_{i,i+1} = -1, last column b / e,
/// last row c (the border exists only when phi is an unknown).
template <class I>
struct Border {
  std::size_t p = 0;
  bool with_phi = false;
  std::vector<I> a, b, c;
  I e;
  I multiplier;  ///< prod f'(x_i) over the box
  std::size_t n() const { return p + (with_phi ? 1 : 0); }
};

template <class I>
struct Evaluation {
  bool ok = false;
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  std::vector<I> G;
  Border<I> J;
  I multiplier;
  /// G at the midpoint of X, G_i = f(mid X_i) - mid X_{i+1}, where every step proved f(mid X_i)
  /// alongside (the nonlinear steps at a fixed phase); empty otherwise
  std::vector<I> Gmid;
};

/// Reset-time hulls: for orbit point i, verified_step over a hull box (x_i +- rho, phi +- rho)
/// proves, for every (w, phi) in the hull, a unique first crossing T(w, phi) inside T_hull. Any
/// sub-box then gets its T enclosure by a parametric interval Newton contraction of T_hull
/// (valid since T(w, phi) lies in the convex T_hull, where omega < 0 is re-checked for the
/// sub-box): a few closed-form evaluations instead of a full first-crossing search.
template <class I>
struct HullEntry {
  bool valid = false;
  I x, phi, T;
  I tau_l, tau_r, theta_reset, theta_h;  ///< the parameter boxes the hull was proven for (a query must lie inside)
};
template <class I>
struct ResetCache {
  std::vector<HullEntry<I>> e;
  double rho = 1e-8;
};

/// Parametric interval Newton: T(w) in T_hull for every w in the box and every parameter in c;
/// returns a narrower enclosure, or false if omega < 0 on T_hull cannot be confirmed.
template <class I>
bool contract_reset(const IPConstants<I>& c, const I& w, const I& T_hull, I& T) {
  using V = IV<I>;
  T = T_hull;
  FlowState<I> sT = cascade::stable_state(c, w, T);
  if (!V::certainly_neg(sT.omega)) return false;
  I dg = sT.omega;
  auto newton = [&](const I& m) {  // T <- (m - g(m) / dg) cap T; false if empty (invalid hull)
    I N = m - (cascade::stable_state(c, w, m).theta - c.theta_reset) / dg, Tn;
    if (!V::intersect(N, T, Tn)) return false;
    T = Tn;
    return true;
  };
  if constexpr (std::is_same_v<I, IntervalD>) {
    // binary64: the Newton point is a double candidate (Newton on the same closed form in double,
    // heuristic only), so two interval steps reach the rounding level
    const IPConstants<double> cd = map_constants(c, [](const I& x) { return mid_d(x); });
    const IPFlow<double> fd(cd, -cd.theta_reset, mid_d(w), 0.0);
    const double lo = V::lo_d(T), hi = V::hi_d(T);
    double t = 0.5 * (lo + hi);
    for (int it = 0; it < 8; ++it) {
      const FlowState<double> s = fd.at_exp(t);
      const double tn = t - (s.theta - cd.theta_reset) / s.omega;
      if (!(tn >= lo && tn <= hi) || tn == t) break;
      t = tn;
    }
    if (!newton(V::make_point(t))) return false;
    FlowState<I> s2 = cascade::stable_state(c, w, T);
    I tmp;
    if (V::certainly_neg(s2.omega) && V::intersect(s2.omega, dg, tmp)) dg = tmp;
    return newton(V::mid(T));
  }
  for (int it = 0; it < 40; ++it) {
    const double wprev = V::width(T);
    if (!newton(V::mid(T))) return false;
    bool stalled = !(V::width(T) < 0.5 * wprev);
    if (stalled && it > 1) break;
    FlowState<I> s2 = cascade::stable_state(c, w, T);
    if (V::certainly_neg(s2.omega)) dg = s2.omega;
  }
  return true;
}

/// Centred form in T: jet(T*) in jet(T_m) + d jet/dT([T]) ([T] - T_m), d/dT by a dual number.
template <class I>
StepJet<I> centred_jet(const JetConstants<I>& jc, const JetConstants<Dual<I>>& jc2, const I& w, const I& T,
                       bool need_phi) {
  using V = IV<I>;
  using D = Dual<I>;
  // a thin T (a point orbit coordinate): the plain evaluation over T is as tight as the centred
  // form, at a quarter of the cost (no second-order duals). At a fixed exact phase (no phase
  // derivatives needed) the box jets enter the Krawczyk operator only through f' and f'' times
  // (X - m) after the mean-value form of evaluate(), so the plain evaluation is used for any T
  // narrower than 2^-16 (relative) there as well.
  const int thin_exp = need_phi ? -30 : -16;
  if (V::width(T) <= std::ldexp(std::max(1.0, V::hi_d(T)), thin_exp)) return cascade::step_jet_stable(jc, w, T, need_phi);
  I Tm = V::mid(T);
  StepJet<I> j0 = cascade::step_jet_stable(jc, w, Tm, need_phi);
  StepJet<D> jt = cascade::step_jet_stable(jc2, D(w), D(T, I(1)), need_phi);
  I dT = T - Tm;
  StepJet<I> j;
  j.T = T;
  j.f = j0.f + jt.f.d * dT;
  j.fx = j0.fx + jt.fx.d * dT;
  j.fphi = j0.fphi + jt.fphi.d * dT;
  j.d = j0.d + jt.d.d * dT;
  j.dx = j0.dx + jt.dx.d * dT;
  j.dphi = j0.dphi + jt.dphi.d * dT;
  j.T_x = j0.T_x + jt.T_x.d * dT;
  j.T_phi = j0.T_phi + jt.T_phi.d * dT;
  return j;
}

/// Jet over the box w (phi box inside jc) for orbit point i, using / filling the hull cache.
template <class I>
BoxJet<I> cached_jet(const IPRaw<I>& base, bool with_phi, const JetConstants<I>& jc, const JetConstants<Dual<I>>& jc2,
                     const I& w, const I& phibox,
                     std::size_t i, ResetCache<I>* cache, const VerifiedStepOptions& so, long& calls,
                     bool need_phi = true) {
  using V = IV<I>;
  if (cache && so.model == StepModel::small_angle) {  // the hull contraction uses the closed form
    if (cache->e.size() <= i) cache->e.resize(i + 1);
    HullEntry<I>& h = cache->e[i];
    bool inside = h.valid && V::subset(w, h.x) && V::subset(phibox, h.phi) && V::subset(base.tau_l, h.tau_l) &&
                  V::subset(base.tau_r, h.tau_r) && V::subset(base.theta_reset, h.theta_reset) &&
                  V::subset(base.theta_h, h.theta_h);
    if (!inside) {
      HullEntry<I> nh;
      const I R = V::from_bounds(-cache->rho, cache->rho);
      nh.x = w + R;
      nh.phi = with_phi ? phibox + R : phibox;
      nh.tau_l = base.tau_l;
      nh.tau_r = base.tau_r;
      nh.theta_reset = base.theta_reset;
      nh.theta_h = base.theta_h;
      IPRaw<I> raw = base;
      raw.phi = nh.phi;
      IPConstants<I> cH = ip_constants(raw);
      VerifiedStep<I> vs = verified_step(cH, nh.x, so);
      ++calls;
      if (vs.status == VStatus::verified) {
        nh.T = vs.T;
        nh.valid = true;
        h = nh;
        inside = true;
      }
    }
    if (inside) {
      I T;
      if (contract_reset(jc.c, w, h.T, T)) {
        BoxJet<I> out;
        out.jet = centred_jet(jc, jc2, w, T, need_phi);
        out.status = ProofStatus::verified;
        return out;
      }
    }
  }
  ++calls;
  return box_jet(jc, w, so, need_phi);
}

/// Evaluates G and the Jacobian over the box X (x boxes, and phi box if with_phi), for every
/// parameter in the box pbox (if given; with_phi: X's phase replaces pbox->phi).
/// d theta_h / d theta_reset of boxed_raw's theta_h: -2 where the hip rule ties theta_h to the
/// step (theta_h = -2 theta_reset), 0 for a fixed theta_h.
int theta_h_slope(const IPParams& P) { return P.hip_rule == HipAngleRule::fixed ? 0 : -2; }

template <class I>
Evaluation<I> evaluate(const IPRaw<I>& base, int th_slope, bool with_phi, const std::vector<I>& X,
                       const VerifiedStepOptions& so, long& calls, ResetCache<I>* cache = nullptr) {
  Evaluation<I> ev;
  const std::size_t p = X.size() - (with_phi ? 1 : 0);
  if (so.model == StepModel::nonlinear) {
    // the nonlinear jet has the phase derivatives (phase unknown or phase box), not those in the
    // other parameters
    bool point_params = true;
    for (const I* q : {&base.g, &base.l, &base.m, &base.theta_reset, &base.f1, &base.f2, &base.tau_l, &base.tau_r})
      point_params = point_params && IV<I>::width(*q) <= std::ldexp(std::max(1.0, mag_d(*q)), -50);
    if (!point_params) {
      ev.status = ProofStatus::not_verified;
      ev.reason = "the nonlinear model supports boxes in the phase only (its step has no derivatives in the other "
                  "parameters yet)";
      return ev;
    }
  }
  try {
    IPRaw<I> raw = base;
    if (with_phi) raw.phi = X[p];
    JetConstants<I> jc(raw);
    JetConstants<Dual<I>> jc2(cascade::lift_raw(raw, false));
    std::vector<I> x(X.begin(), X.begin() + static_cast<long>(p));
    std::vector<StepJet<I>> jets(p);
    // the phase derivatives are needed for the extended system (phi unknown) and for the
    // mean-value form over a phase box; a fixed exact phase needs none
    // (the nonlinear step takes a phase box of a few ulps, as -pi/2 is, by plain evaluation of its
    // field: its width costs nothing there, and without phase derivatives the step is the plain
    // 2-D integration, several times cheaper than the phase-augmented one)
    const bool thin_phase = IV<I>::width(raw.phi) <= std::ldexp(std::max(1.0, mag_d(raw.phi)), -40);
    const bool need_phi_x = with_phi || !(IV<I>::is_point(raw.phi) || (so.model == StepModel::nonlinear && thin_phase));
    for (std::size_t i = 0; i < p; ++i) {
      BoxJet<I> bj = cached_jet(raw, with_phi, jc, jc2, x[i], raw.phi, i, cache, so, calls, need_phi_x);
      if (bj.status != ProofStatus::verified) {
        ev.status = bj.status;
        ev.reason = "step from orbit point " + std::to_string(i) + " " + IV<I>::str(x[i]) + ": " + bj.reason;
        return ev;
      }
      jets[i] = bj.jet;
      if (!with_phi && bj.has_f_mid) ev.Gmid.push_back(bj.f_mid);
    }
    if (ev.Gmid.size() == p)
      for (std::size_t i = 0; i < p; ++i) ev.Gmid[i] -= IV<I>::mid(x[(i + 1) % p]);
    else
      ev.Gmid.clear();
    if (!with_phi) {
      // Fixed-phase proofs over boxes: mean-value forms in x and in the phase box tighten
      // f and f' (the naive box evaluation loses the correlation between w and T(w)).
      //   f'(X, Phi) in f'(m, pc) + d f'/dphi(m, Phi) (Phi - pc) + f''(X, Phi) (X - m), same for f.
      // Amplitude boxes (tau_l, tau_r) and a step-length box (theta_reset) likewise: + sum_k
      // d/dq_k (m, box) (q_k - q_k centre), the derivatives from constants seeded in q_k
      // (param_seeded), the centre jet at all boxed parameters' midpoints (multivariate mean value
      // theorem).
      using VV = IV<I>;
      const bool phibox = !VV::is_point(raw.phi);
      const bool tbox[2] = {!VV::is_point(raw.tau_l), !VV::is_point(raw.tau_r)};
      // a step-length box: theta_reset moves the initial angle, the crossing level and (tied
      // hip rule) theta_h. An exact decimal such as -0.1 is enclosed by an interval of one ulp:
      // that is no box (its plain evaluation costs nothing in width; the seeded jet would cost
      // half the proof)
      const bool rbox = VV::width(raw.theta_reset) > std::ldexp(std::max(1.0, mag_d(raw.theta_reset)), -40);
      const bool parbox = phibox || tbox[0] || tbox[1] || rbox;
      IPRaw<I> rawc = raw;
      rawc.phi = VV::mid(raw.phi);
      rawc.tau_l = VV::mid(raw.tau_l);
      rawc.tau_r = VV::mid(raw.tau_r);
      if (rbox) {
        rawc.theta_reset = VV::mid(raw.theta_reset);
        if (th_slope != 0) rawc.theta_h = I(-(rawc.theta_reset + rawc.theta_reset));
      }
      JetConstants<I> jcc(rawc);
      JetConstants<Dual<I>> jcc2(cascade::lift_raw(rawc, false));
      std::vector<JetConstants<I>> jct;
      std::vector<JetConstants<Dual<I>>> jct2;
      std::vector<I> dtau;
      for (int k = 0; k < 2; ++k)
        if (tbox[k]) {
          const cascade::Seed sk = k == 0 ? cascade::Seed::tau_l : cascade::Seed::tau_r;
          jct.push_back(cascade::param_seeded(raw, sk));
          jct2.push_back(cascade::param_seeded(cascade::lift_raw(raw, false), sk));
          dtau.push_back(k == 0 ? raw.tau_l - rawc.tau_l : raw.tau_r - rawc.tau_r);
        }
      if (rbox) {
        jct.push_back(cascade::param_seeded(raw, cascade::Seed::theta_reset, th_slope));
        jct2.push_back(cascade::param_seeded(cascade::lift_raw(raw, false), cascade::Seed::theta_reset, th_slope));
        dtau.push_back(raw.theta_reset - rawc.theta_reset);
      }
      for (std::size_t i = 0; i < p; ++i) {
        const bool xbox = !VV::is_point(x[i]);
        if (!xbox && !parbox) continue;
        // the nonlinear jet's f, f' are already tightened by mean value forms in (w, phi) inside
        // the step (no amplitude derivatives: amplitude boxes are refused above)
        if (so.model == StepModel::nonlinear) continue;
        I xm = VV::mid(x[i]);
        StepJet<I> jm = jets[i];
        if (xbox) {
          BoxJet<I> b = cached_jet(raw, with_phi, jc, jc2, xm, raw.phi, i, cache, so, calls, need_phi_x);
          if (b.status != ProofStatus::verified) continue;
          jm = b.jet;
        }
        I dm = jm.d, fm = jm.f, tmp;
        if (parbox) {
          BoxJet<I> b = cached_jet(rawc, with_phi, jcc, jcc2, xm, rawc.phi, i, cache, so, calls, false);
          bool ok = b.status == ProofStatus::verified;
          I mvd = b.jet.d, mvf = b.jet.f;
          if (ok && phibox) {
            I dphi = raw.phi - rawc.phi;
            mvd += jm.dphi * dphi;
            mvf += jm.fphi * dphi;
          }
          for (std::size_t k = 0; ok && k < jct.size(); ++k) {
            BoxJet<I> t = cached_jet(raw, with_phi, jct[k], jct2[k], xm, raw.phi, i, cache, so, calls);
            ok = t.status == ProofStatus::verified;
            if (ok) {
              mvd += t.jet.dphi * dtau[k];
              mvf += t.jet.fphi * dtau[k];
            }
          }
          if (ok) {
            if (VV::intersect(dm, mvd, tmp)) dm = tmp;
            if (VV::intersect(fm, mvf, tmp)) fm = tmp;
          }
        }
        I a = dm, f = fm;
        if (xbox) {
          I dx = x[i] - xm;
          a = dm + jets[i].dx * dx;
          f = fm + jets[i].fx * dx;
        }
        if (VV::intersect(jets[i].d, a, tmp)) jets[i].d = jets[i].fx = tmp;
        if (VV::intersect(jets[i].f, f, tmp)) jets[i].f = tmp;
      }
    }
    cascade::ExtendedSystem<I> E = cascade::extended_system(x, jets);
    ev.G.assign(E.G.begin(), E.G.begin() + static_cast<long>(p + (with_phi ? 1 : 0)));
    ev.J.p = p;
    ev.J.with_phi = with_phi;
    ev.J.a = E.a;
    ev.J.b = E.b;
    ev.J.c = E.c;
    ev.J.e = E.e;
    ev.multiplier = E.multiplier;
    ev.J.multiplier = E.multiplier;
    ev.ok = true;
    ev.status = ProofStatus::verified;
  } catch (const std::exception& e) {
    ev.status = ProofStatus::domain_error;
    ev.reason = std::string("interval evaluation failed: ") + e.what();
  }
  return ev;
}

/// Preconditioner: inverse of the midpoint Jacobian (double).
template <class I>
bool preconditioner(const Border<I>& B, Eigen::MatrixXd& C) {
  const std::size_t p = B.p, n = B.n();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(static_cast<long>(n), static_cast<long>(n));
  for (std::size_t i = 0; i < p; ++i) {
    long li = static_cast<long>(i);
    J(li, li) += mid_d(B.a[i]);
    J(li, static_cast<long>((i + 1) % p)) -= 1.0;
    if (B.with_phi) {
      J(li, static_cast<long>(p)) = mid_d(B.b[i]);
      J(static_cast<long>(p), li) = mid_d(B.c[i]);
    }
  }
  if (B.with_phi) J(static_cast<long>(p), static_cast<long>(p)) = mid_d(B.e);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
  C = lu.inverse();
  return C.allFinite();
}

/// C * v in interval arithmetic (C exact doubles).
template <class I>
std::vector<I> mul_C(const Eigen::MatrixXd& C, const std::vector<I>& v) {
  const std::size_t n = v.size();
  std::vector<I> out(n, I(0));
  for (std::size_t r = 0; r < n; ++r) {
    I acc(0);
    for (std::size_t j = 0; j < n; ++j) acc += I(C(static_cast<long>(r), static_cast<long>(j))) * v[j];
    out[r] = acc;
  }
  return out;
}

/// (Id - C J) Z for every J in the interval Jacobian B, computed row by row (O(n^2), no matrix stored).
template <class I>
std::vector<I> apply_M(const Eigen::MatrixXd& C, const Border<I>& B, const std::vector<I>& Z) {
  const std::size_t p = B.p, n = B.n();
  std::vector<I> out(n, I(0));
  const I one(1), zero(0);
  for (std::size_t r = 0; r < n; ++r) {
    const long lr = static_cast<long>(r);
    I acc(0);
    I crp = B.with_phi ? I(C(lr, static_cast<long>(p))) : zero;
    for (std::size_t j = 0; j < p; ++j) {
      I cj = I(C(lr, static_cast<long>(j))) * B.a[j] - I(C(lr, static_cast<long>((j + p - 1) % p)));
      if (B.with_phi) cj += crp * B.c[j];
      I m = (r == j ? one : zero) - cj;
      acc += m * Z[j];
    }
    if (B.with_phi) {
      I s = crp * B.e;
      for (std::size_t i = 0; i < p; ++i) s += I(C(lr, static_cast<long>(i))) * B.b[i];
      acc += ((r == p ? one : zero) - s) * Z[p];
    }
    out[r] = acc;
  }
  return out;
}

template <class I>
I symmetric(double r) {
  return IV<I>::from_bounds(-r, r);
}

struct KrawczykOutcome {
  bool ok = false;
  std::string reason;
  int refinements = 0, iterations = 0;
};

/// NON-RIGOROUS centre refinement of a fixed-phase orbit guess by Newton on the double step map
/// (guess_step.hpp: the double integrator for the nonlinear model), for the cyclic shooting
/// system f(m_i) - m_{i+1} = 0. Only a starting centre: the Krawczyk test below proves or rejects
/// whatever it returns. Returns false (m unchanged) when a double step fails, a Newton step is not
/// finite or Newton has not settled (correction <= 1e-15 relative) within 8 steps. For the
/// nonlinear model one validated integration costs as much as hundreds of double ones, and each
/// interval refinement of the centre is one validated integration per orbit point.
template <class I>
bool refine_centre_double(const IPRaw<I>& base, std::vector<I>& m, StepModel model, Eigen::MatrixXd& Jout) {
  const IPConstants<double> cd = ip_constants<double>(map_raw(base, [](const I& x) { return mid_d(x); }));
  const std::size_t p = m.size();
  Eigen::VectorXd x(static_cast<long>(p));
  for (std::size_t i = 0; i < p; ++i) x[static_cast<long>(i)] = mid_d(m[i]);
  bool settled = false;
  for (int it = 0; it < 8 && !settled; ++it) {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(static_cast<long>(p), static_cast<long>(p));
    Eigen::VectorXd G(static_cast<long>(p));
    for (std::size_t i = 0; i < p; ++i) {
      const long li = static_cast<long>(i), lj = static_cast<long>((i + 1) % p);
      const DStep d = dstep(cd, x[li], 30.0, 0.02, model);  // untrusted
      if (!d.ok) return false;
      G[li] = d.f - x[lj];
      J(li, li) += d.df;
      J(li, lj) -= 1.0;
    }
    const Eigen::VectorXd dx = J.partialPivLu().solve(G);
    if (!dx.allFinite()) return false;
    x -= dx;
    Jout = J;
    settled = dx.cwiseAbs().maxCoeff() <= 1e-15 * std::max(1.0, x.cwiseAbs().maxCoeff());
  }
  if (!settled) return false;
  for (std::size_t i = 0; i < p; ++i) m[i] = I(x[static_cast<long>(i)]);
  return true;
}

/// Generic Krawczyk driver: refines the centre m, then inflates a box around it until
/// K(X) lies in the interior of X. On success X holds K(X) intersected with X and B the
/// interval Jacobian over the last (larger) box.
template <class I>
KrawczykOutcome krawczyk(const IPParams& P, bool with_phi, std::vector<I>& m, std::vector<I>& X, std::vector<I>& Xv,
                         Border<I>& Bx, Eigen::MatrixXd& C, const OrbitOptions& opt, ResetCache<I>& cache,
                         long& calls) {
  using V = IV<I>;
  KrawczykOutcome out;
  const std::size_t n = m.size();
  const double ulp = std::ldexp(1.0, -static_cast<int>(precision_of<I>()));
  ParamBox pbox = opt.params;
  if (with_phi) pbox.phi.reset();  // phi is an unknown
  if (std::string bad = pbox.invalid(); !bad.empty()) {
    out.reason = bad;
    return out;
  }
  // the exact parameters enclosed once per proof (boxes applied), not in every evaluation
  const IPRaw<I> base = pbox.any() ? boxed_raw<I>(P, pbox) : ip_raw<I>(P);
  Evaluation<I> em;
  // ---- centre refinement (non-rigorous: any centre is fine for the proof) ----
  // the nonlinear model at a fixed phase: first in double, so that the first interval evaluation
  // is usually the last (its correction already at the rounding level: m is then kept as it is)
  bool refined_double = false;
  Eigen::MatrixXd Jd;
  if constexpr (std::is_same_v<I, IntervalD>)
    if (opt.step.model == StepModel::nonlinear && !with_phi)
      refined_double = refine_centre_double(base, m, opt.step.model, Jd);
  if (refined_double) {
    // Krawczyk from the box evaluations alone: each validated integration over X_i also proves
    // f(mid X_i) (Evaluation::Gmid), so K(X) = c - C G(c) + (Id - C J(X))(X - c) with c = mid X
    // (a point of X) needs one integration per orbit point and inflation step, and no separate
    // evaluation at a centre. C: the inverse of the double Jacobian (any C is valid). The first
    // radius 2^-41 max(1, |m_i|) is a few times the usual enclosure of C G(c). Where this does
    // not succeed the general driver below runs from the refined centre.
    const Eigen::MatrixXd Cd = Jd.inverse();
    if (Cd.allFinite()) {
      std::vector<double> rr(n);
      for (std::size_t i = 0; i < n; ++i) rr[i] = std::ldexp(std::max(1.0, mag_d(m[i])), -41);
      for (int it = 0; it < 4; ++it) {
        std::vector<I> Xt(n), c(n), D(n);
        for (std::size_t i = 0; i < n; ++i) {
          Xt[i] = m[i] + symmetric<I>(rr[i]);
          c[i] = V::mid(Xt[i]);
          D[i] = Xt[i] - c[i];
        }
        Evaluation<I> ex = evaluate(base, theta_h_slope(P), false, Xt, opt.step, calls, &cache);
        if (!ex.ok || ex.Gmid.size() != n) break;
        const std::vector<I> CG = mul_C(Cd, ex.Gmid), MD = apply_M(Cd, ex.J, D);
        bool inside = true;
        std::vector<I> K(n);
        for (std::size_t i = 0; i < n; ++i) {
          K[i] = c[i] - CG[i] + MD[i];
          if (!V::interior(K[i], Xt[i])) inside = false;
        }
        out.iterations = it + 1;
        if (inside) {
          m = c;
          C = Cd;
          Xv = Xt;
          X.resize(n);
          for (std::size_t i = 0; i < n; ++i) V::intersect(K[i], Xt[i], X[i]);
          Bx = ex.J;
          out.ok = true;
          return out;
        }
        for (std::size_t i = 0; i < n; ++i) rr[i] = std::max(opt.inflation * mag_d(K[i] - c[i]), 2 * rr[i]);
      }
    }
  }
  double prev_rel = 1e300;
  for (int it = 0;; ++it) {
    em = evaluate(base, theta_h_slope(P), with_phi, m, opt.step, calls, &cache);
    if (!em.ok) {
      out.reason = "at the centre: " + em.reason;
      return out;
    }
    if (!preconditioner(em.J, C)) {
      out.reason = "singular midpoint Jacobian";
      return out;
    }
    if (it >= opt.max_refine) break;
    std::vector<I> d = mul_C(C, em.G);
    double rel = 0;
    for (std::size_t i = 0; i < n; ++i) rel = std::max(rel, std::fabs(mid_d(d[i])) / std::max(1.0, mag_d(m[i])));
    if (refined_double && it == 0 && rel < 16 * ulp) break;  // em is the evaluation at this m
    for (std::size_t i = 0; i < n; ++i) m[i] = V::mid(m[i] - d[i]);
    out.refinements = it + 1;
    // stop at the rounding level, or when the Newton correction stops shrinking (it is then
    // dominated by the width of G(m), e.g. over a parameter box)
    bool stalled = it >= 2 && rel > 0.25 * prev_rel;
    prev_rel = rel;
    if (rel < 16 * ulp || stalled) {
      em = evaluate(base, theta_h_slope(P), with_phi, m, opt.step, calls, &cache);
      if (!em.ok || !preconditioner(em.J, C)) {
        out.reason = "at the refined centre: " + em.reason;
        return out;
      }
      break;
    }
  }
  // ---- Krawczyk with epsilon-inflation ----
  std::vector<I> CG = mul_C(C, em.G);
  std::vector<double> r(n), floor_r(n);
  for (std::size_t i = 0; i < n; ++i) {
    floor_r[i] = 8 * ulp * std::max(mag_d(m[i]), 1e-300);
    r[i] = std::max(2 * mag_d(CG[i]), floor_r[i]);
  }
  for (int it = 0; it < opt.max_iterations; ++it) {
    out.iterations = it + 1;
    X.resize(n);
    std::vector<I> D(n);
    for (std::size_t i = 0; i < n; ++i) {
      X[i] = m[i] + symmetric<I>(r[i]);
      D[i] = X[i] - m[i];  // encloses x - m for every x in X (X may be rounded outward)
    }
    Evaluation<I> ex = evaluate(base, theta_h_slope(P), with_phi, X, opt.step, calls, &cache);
    if (!ex.ok) {
      out.reason = "over the box (radius " + std::to_string(*std::max_element(r.begin(), r.end())) + "): " + ex.reason;
      return out;
    }
    std::vector<I> MD = apply_M(C, ex.J, D);
    bool inside = true;
    std::vector<I> K(n);
    for (std::size_t i = 0; i < n; ++i) {
      K[i] = m[i] - CG[i] + MD[i];
      if (!V::interior(K[i], X[i])) inside = false;
    }
    if (inside) {
      Xv = X;
      for (std::size_t i = 0; i < n; ++i) {
        I k;
        V::intersect(K[i], X[i], k);
        X[i] = k;
      }
      Bx = ex.J;
      out.ok = true;
      return out;
    }
    for (std::size_t i = 0; i < n; ++i) {
      double dev = mag_d(K[i] - m[i]);
      r[i] = std::max(opt.inflation * dev + floor_r[i], r[i]);
    }
  }
  out.reason = "Krawczyk operator not inside the box after " + std::to_string(opt.max_iterations) +
               " inflation steps (ill-conditioned or precision exhausted)";
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

template <class I>
BoxJet<I> box_jet(const JetConstants<I>& jc, const I& w, const VerifiedStepOptions& opt, bool need_phi) {
  BoxJet<I> out;
  if constexpr (std::is_same_v<I, IntervalD>) {
    if (opt.model == StepModel::nonlinear && !need_phi) {
      // a fixed phase: the 2-D integration with its w column gives T, f, T', f' (the mean value
      // form in w from the centre's trajectory inside the step); no phase-augmented field
      const VerifiedStep<I> vs = nonlinear_step(jc.c, w, nonlinear_options(opt));
      if (vs.status != VStatus::verified) {
        out.status = (vs.status == VStatus::domain_error) ? ProofStatus::domain_error : ProofStatus::not_verified;
        out.reason = "nonlinear step " + to_string(vs.status) + ": " + vs.reason;
        return out;
      }
      const I zero(0);
      out.jet.T = vs.T;
      out.jet.T_x = vs.dT_dw;
      out.jet.f = vs.f;
      out.jet.fx = out.jet.d = vs.df_dw;
      out.jet.dx = out.jet.fphi = out.jet.dphi = out.jet.T_phi = zero;  // not computed
      out.f_mid = vs.f_mid;
      out.has_f_mid = vs.has_f_mid;
      out.status = ProofStatus::verified;
      return out;
    }
    if (opt.model == StepModel::nonlinear) {
      // the whole jet from the validated integrator on the phase-augmented field (first crossing
      // proven for every w and phase of the boxes)
      NonlinearJet<I> nj = nonlinear_step_jet(jc.c, w, nonlinear_options(opt));
      if (nj.step.status != VStatus::verified) {
        out.status = (nj.step.status == VStatus::domain_error) ? ProofStatus::domain_error : ProofStatus::not_verified;
        out.reason = "nonlinear step " + to_string(nj.step.status) + ": " + nj.step.reason;
        return out;
      }
      out.jet = nj.jet;
      out.status = ProofStatus::verified;
      return out;
    }
  }
  VerifiedStep<I> vs = verified_step(jc.c, w, opt);
  if (vs.status != VStatus::verified) {
    out.status = (vs.status == VStatus::domain_error) ? ProofStatus::domain_error : ProofStatus::not_verified;
    out.reason = "verified_step " + to_string(vs.status) + ": " + vs.reason;
    return out;
  }
  try {
    out.jet = cascade::step_jet(jc, w, vs.T);
    out.status = ProofStatus::verified;
  } catch (const std::exception& e) {
    out.status = ProofStatus::domain_error;
    out.reason = std::string("jet evaluation: ") + e.what();
  }
  return out;
}

template <class I>
PeriodDoublingProof<I> prove_period_doubling(const IPParams& P, const std::vector<I>& x_guess, const I& phi_guess,
                                             const OrbitOptions& opt) {
  using V = IV<I>;
  auto t0 = std::chrono::steady_clock::now();
  PeriodDoublingProof<I> pr;
  const std::size_t p = x_guess.size();
  pr.period = static_cast<int>(p);
  if (p == 0) {
    pr.reason = "empty orbit guess";
    return pr;
  }
  std::vector<I> m(x_guess);
  for (auto& v : m) v = V::mid(v);
  m.push_back(V::mid(phi_guess));
  std::vector<I> X;
  Border<I> B;
  Eigen::MatrixXd C;
  ResetCache<I> cache;
  KrawczykOutcome ko = krawczyk(P, true, m, X, pr.box, B, C, opt, cache, pr.step_calls);
  pr.refinements = ko.refinements;
  pr.iterations = ko.iterations;
  if (!ko.ok) {
    pr.reason = ko.reason;
    pr.seconds = seconds_since(t0);
    return pr;
  }
  pr.x.assign(X.begin(), X.begin() + static_cast<long>(p));
  pr.phi = X[p];
  pr.minimal_period = proven_minimal_period(pr.x, pr.period_reason);
  // transversality: y = J^{-1} e_p by linear Krawczyk with the same preconditioner; y_p = 1/slope
  try {
    const std::size_t n = p + 1;
    std::vector<I> Ce(n);
    for (std::size_t i = 0; i < n; ++i) Ce[i] = I(C(static_cast<long>(i), static_cast<long>(p)));
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = 2 * mag_d(Ce[i]) + 1e-300;
    bool ok = false;
    std::vector<I> Y(n), K(n);
    for (int it = 0; it < opt.max_iterations && !ok; ++it) {
      for (std::size_t i = 0; i < n; ++i) Y[i] = Ce[i] + symmetric<I>(r[i]);
      std::vector<I> MY = apply_M(C, B, Y);
      ok = true;
      for (std::size_t i = 0; i < n; ++i) {
        K[i] = Ce[i] + MY[i];
        if (!V::interior(K[i], Y[i])) ok = false;
      }
      for (std::size_t i = 0; i < n && !ok; ++i) r[i] = std::max(opt.inflation * mag_d(K[i] - Ce[i]), r[i]);
    }
    if (ok && !V::possibly_zero(K[p])) {
      pr.slope = I(1) / K[p];
      pr.transversal = true;
    }
  } catch (const std::exception&) {
    pr.transversal = false;
  }
  pr.status = ProofStatus::verified;
  pr.reason = "Krawczyk K(X) in int(X): unique zero of the extended system; multiplier = -1 at phi in " +
              V::str(pr.phi) + (pr.transversal ? "; transversal crossing proven" : "; slope not enclosed") +
              (pr.minimal_period_proven() ? "" : "; minimal period NOT proven: " + pr.period_reason);
  pr.seconds = seconds_since(t0);
  return pr;
}

template <class I>
PeriodicOrbitProof<I> prove_periodic_orbit(const IPParams& P, const std::vector<I>& guess, const OrbitOptions& opt) {
  using V = IV<I>;
  auto t0 = std::chrono::steady_clock::now();
  PeriodicOrbitProof<I> pr;
  const std::size_t p = guess.size();
  pr.period = static_cast<int>(p);
  auto fail = [&](ProofStatus st, std::string why) {
    pr.status = st;
    pr.reason = std::move(why);
    pr.seconds = seconds_since(t0);
    return pr;
  };
  if (p == 0) return fail(ProofStatus::domain_error, "empty orbit guess");
  for (const I& g : guess)
    if (!V::is_finite(g) || !V::certainly_neg(g))
      return fail(ProofStatus::domain_error, "guess entries must be finite and < 0 (got " + V::str(g) + ")");
  std::vector<I> m(guess);
  for (auto& v : m) v = V::mid(v);
  std::vector<I> X;
  Border<I> B;
  Eigen::MatrixXd C;
  ResetCache<I> cache;
  KrawczykOutcome ko = krawczyk(P, false, m, X, pr.box, B, C, opt, cache, pr.step_calls);
  pr.refinements = ko.refinements;
  pr.iterations = ko.iterations;
  if (!ko.ok) return fail(ProofStatus::not_verified, ko.reason);
  pr.x = X;
  pr.minimal_period = proven_minimal_period(pr.x, pr.period_reason);
  // multiplier over the tight enclosure E (inside the verification box, so the reset-time hulls
  // of the cache still apply); the verification box's multiplier is the fallback. The nonlinear
  // model keeps the verification box's: there X is about twice as wide as E (its radius is twice
  // the enclosure of C G(m)), so the multiplier over E would be about half as wide, for one more
  // validated integration per orbit point (a third of the proof's cost)
  pr.multiplier = B.multiplier;
  if (opt.step.model != StepModel::nonlinear) {
    ParamBox pbox = opt.params;
    const IPRaw<I> base = pbox.any() ? boxed_raw<I>(P, pbox) : ip_raw<I>(P);
    Evaluation<I> ee = evaluate(base, theta_h_slope(P), false, pr.x, opt.step, pr.step_calls, &cache);
    I tight;
    if (ee.ok && V::intersect(ee.multiplier, B.multiplier, tight)) pr.multiplier = tight;
  }
  pr.stability = classify_multiplier(pr.multiplier);
  pr.status = ProofStatus::verified;
  pr.reason = "Krawczyk K(X) in int(X): exactly one zero of the period-" + std::to_string(p) +
              " shooting system in X (a periodic orbit whose period divides " + std::to_string(p) + "); " +
              (pr.minimal_period_proven() ? "minimal period " + std::to_string(p) : "minimal period NOT proven: " + pr.period_reason) +
              "; multiplier " + V::str(pr.multiplier) + " (" + to_string(pr.stability) + ")";
  pr.seconds = seconds_since(t0);
  return pr;
}

template <class I>
KrawczykCheck<I> krawczyk_check(const IPParams& P, bool with_phi, const std::vector<I>& X, const VerifiedStepOptions& so,
                                const ParamBox& params) {
  using V = IV<I>;
  KrawczykCheck<I> out;
  const std::size_t n = X.size();
  if (n < (with_phi ? 2u : 1u)) {
    out.reason = "box has too few components";
    return out;
  }
  ParamBox pbox = params;
  if (with_phi) pbox.phi.reset();
  if (std::string bad = pbox.invalid(); !bad.empty()) {
    out.reason = bad;
    return out;
  }
  try {
    const IPRaw<I> base = pbox.any() ? boxed_raw<I>(P, pbox) : ip_raw<I>(P);
    std::vector<I> m(n), D(n);
    for (std::size_t i = 0; i < n; ++i) {
      m[i] = V::mid(X[i]);
      D[i] = X[i] - m[i];
    }
    ResetCache<I> cache;
    Evaluation<I> em = evaluate(base, theta_h_slope(P), with_phi, m, so, out.step_calls, &cache);
    if (!em.ok) {
      out.status = em.status;
      out.reason = "at the centre: " + em.reason;
      return out;
    }
    Eigen::MatrixXd C;
    if (!preconditioner(em.J, C)) {
      out.reason = "singular midpoint Jacobian";
      return out;
    }
    Evaluation<I> ex = evaluate(base, theta_h_slope(P), with_phi, X, so, out.step_calls, &cache);
    if (!ex.ok) {
      out.status = ex.status;
      out.reason = "over the box: " + ex.reason;
      return out;
    }
    std::vector<I> CG = mul_C(C, em.G), MD = apply_M(C, ex.J, D);
    out.K.resize(n);
    out.inside = true;
    for (std::size_t i = 0; i < n; ++i) {
      out.K[i] = m[i] - CG[i] + MD[i];
      if (!V::interior(out.K[i], X[i])) out.inside = false;
    }
    out.multiplier = ex.multiplier;
    out.status = out.inside ? ProofStatus::verified : ProofStatus::not_verified;
    out.reason = out.inside ? "K(X) in int(X)" : "K(X) not inside int(X)";
  } catch (const std::exception& e) {
    out.status = ProofStatus::domain_error;
    out.reason = std::string("interval evaluation failed: ") + e.what();
  }
  return out;
}

#define FOG_KRAWCZYK_INSTANTIATE(I)                                                                          \
  template BoxJet<I> box_jet<I>(const JetConstants<I>&, const I&, const VerifiedStepOptions&, bool);         \
  template struct PeriodicOrbitProof<I>;                                                                     \
  template PeriodicOrbitProof<I> prove_periodic_orbit<I>(const IPParams&, const std::vector<I>&,             \
                                                         const OrbitOptions&);                               \
  template PeriodDoublingProof<I> prove_period_doubling<I>(const IPParams&, const std::vector<I>&, const I&, \
                                                           const OrbitOptions&);                             \
  template KrawczykCheck<I> krawczyk_check<I>(const IPParams&, bool, const std::vector<I>&,                  \
                                              const VerifiedStepOptions&, const ParamBox&);                  \
  template int proven_minimal_period<I>(const std::vector<I>&, std::string&);                                \
  template Stability classify_multiplier<I>(const I&);
FOG_KRAWCZYK_INSTANTIATE(IntervalD)
FOG_KRAWCZYK_INSTANTIATE(IntervalMP)
#undef FOG_KRAWCZYK_INSTANTIATE

}  // namespace fog::rigorous
