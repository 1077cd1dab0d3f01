// Krawczyk proofs of period-doubling points and periodic orbits of the IP step map
// (see fog/rigorous/cascade.hpp).
#include "fog/rigorous/cascade.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

namespace fog::rigorous {

std::string to_string(CascadeStatus s) {
  switch (s) {
    case CascadeStatus::verified: return "verified";
    case CascadeStatus::not_verified: return "not_verified";
    case CascadeStatus::domain_error: return "domain_error";
  }
  return "?";
}

std::string ParamBox::invalid() const {
  auto bad = [](const std::optional<ParamBounds>& v) {
    return v && !(std::isfinite(v->lo) && std::isfinite(v->hi) && v->lo <= v->hi);
  };
  if (bad(phi)) return "phi box: need finite lo <= hi";
  if (bad(tau_l)) return "tau_l box: need finite lo <= hi";
  if (bad(tau_r)) return "tau_r box: need finite lo <= hi";
  return "";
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
  CascadeStatus status = CascadeStatus::not_verified;
  std::string reason;
  std::vector<I> G;
  Border<I> J;
  I multiplier;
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
  I tau_l, tau_r;  ///< the amplitude boxes the hull was proven for (a query must lie inside)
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
  cascade::StableState<I> sT = cascade::stable_state(c, w, T);
  if (!V::certainly_neg(sT.omega)) return false;
  I dg = sT.omega;
  for (int it = 0; it < 40; ++it) {
    I m = V::mid(T);
    I gm = cascade::stable_state(c, w, m).theta - c.theta_reset;
    I N = m - gm / dg, Tn;
    if (!V::intersect(N, T, Tn)) return false;  // cannot happen for a valid hull
    bool stalled = !(V::width(Tn) < 0.5 * V::width(T));
    T = Tn;
    if (stalled && it > 1) break;
    cascade::StableState<I> s2 = cascade::stable_state(c, w, T);
    if (V::certainly_neg(s2.omega)) dg = s2.omega;
  }
  return true;
}

/// Centred form in T: jet(T*) in jet(T_m) + d jet/dT([T]) ([T] - T_m), d/dT by a dual number.
template <class I>
StepJet<I> centred_jet(const JetConstants<I>& jc, const JetConstants<Dual<I>>& jc2, const I& w, const I& T) {
  using V = IV<I>;
  using D = Dual<I>;
  I Tm = V::mid(T);
  StepJet<I> j0 = cascade::step_jet_stable(jc, w, Tm);
  StepJet<D> jt = cascade::step_jet_stable(jc2, D(w), D(T, I(1)));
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

/// JetConstants whose "phi" dual slot (cphi) is seeded in tau_l (which == 1) or tau_r (which == 2)
/// instead: step_jet's fphi / dphi / T_phi are then the total derivatives in that amplitude.
template <class I>
JetConstants<I> amplitude_seeded(const IPRaw<I>& raw, int which) {
  JetConstants<I> jc(raw);
  IPRaw<Dual<I>> d = cascade::lift_raw(raw, false);
  if (which == 1) d.tau_l = Dual<I>(raw.tau_l, I(1));
  else d.tau_r = Dual<I>(raw.tau_r, I(1));
  jc.cphi = ip_constants(d);
  return jc;
}
template <class I>
JetConstants<Dual<I>> amplitude_seeded2(const IPRaw<I>& raw, int which) {
  using D = Dual<I>;
  IPRaw<D> r2 = cascade::lift_raw(raw, false);
  JetConstants<D> jc(r2);
  IPRaw<Dual<D>> d = cascade::lift_raw(r2, false);
  if (which == 1) d.tau_l = Dual<D>(r2.tau_l, D(I(1)));
  else d.tau_r = Dual<D>(r2.tau_r, D(I(1)));
  jc.cphi = ip_constants(d);
  return jc;
}

/// Jet over the box w (phi box inside jc) for orbit point i, using / filling the hull cache.
template <class I>
BoxJet<I> cached_jet(const IPRaw<I>& base, bool with_phi, const JetConstants<I>& jc, const JetConstants<Dual<I>>& jc2,
                     const I& w, const I& phibox,
                     std::size_t i, ResetCache<I>* cache, const VerifiedStepOptions& so, long& calls) {
  using V = IV<I>;
  if (cache) {
    if (cache->e.size() <= i) cache->e.resize(i + 1);
    HullEntry<I>& h = cache->e[i];
    bool inside = h.valid && V::subset(w, h.x) && V::subset(phibox, h.phi) && V::subset(base.tau_l, h.tau_l) &&
                  V::subset(base.tau_r, h.tau_r);
    if (!inside) {
      HullEntry<I> nh;
      const I R = V::from_bounds(-cache->rho, cache->rho);
      nh.x = w + R;
      nh.phi = with_phi ? phibox + R : phibox;
      nh.tau_l = base.tau_l;
      nh.tau_r = base.tau_r;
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
        out.jet = centred_jet(jc, jc2, w, T);
        out.status = CascadeStatus::verified;
        return out;
      }
    }
  }
  ++calls;
  return box_jet(jc, w, so);
}

/// Evaluates G and the Jacobian over the box X (x boxes, and phi box if with_phi), for every
/// parameter in the box pbox (if given; with_phi: X's phase replaces pbox->phi).
template <class I>
Evaluation<I> evaluate(const IPParams& P, bool with_phi, const std::vector<I>& X, const VerifiedStepOptions& so,
                       long& calls, ResetCache<I>* cache = nullptr, const ParamBox* pbox = nullptr) {
  Evaluation<I> ev;
  const std::size_t p = X.size() - (with_phi ? 1 : 0);
  try {
    IPRaw<I> raw = ip_raw<I>(P);
    if (pbox) apply_param_box(raw, *pbox);
    if (with_phi) raw.phi = X[p];
    JetConstants<I> jc(raw);
    JetConstants<Dual<I>> jc2(cascade::lift_raw(raw, false));
    std::vector<I> x(X.begin(), X.begin() + static_cast<long>(p));
    std::vector<StepJet<I>> jets(p);
    for (std::size_t i = 0; i < p; ++i) {
      BoxJet<I> bj = cached_jet(raw, with_phi, jc, jc2, x[i], raw.phi, i, cache, so, calls);
      if (bj.status != CascadeStatus::verified) {
        ev.status = bj.status;
        ev.reason = "step from orbit point " + std::to_string(i) + " " + IV<I>::str(x[i]) + ": " + bj.reason;
        return ev;
      }
      jets[i] = bj.jet;
    }
    if (!with_phi) {
      // Fixed-phase proofs over boxes: mean-value forms in x and in the phase box tighten
      // f and f' (the naive box evaluation loses the correlation between w and T(w)).
      //   f'(X, Phi) in f'(m, pc) + d f'/dphi(m, Phi) (Phi - pc) + f''(X, Phi) (X - m), same for f.
      // Amplitude boxes (tau_l, tau_r) likewise: + sum_k d/dtau_k (m, box) (tau_k - tau_k centre), the
      // derivatives from constants seeded in tau_k (amplitude_seeded), the centre jet at all
      // boxed parameters' midpoints (multivariate mean value theorem).
      using VV = IV<I>;
      const bool phibox = !VV::is_point(raw.phi);
      const bool tbox[2] = {!VV::is_point(raw.tau_l), !VV::is_point(raw.tau_r)};
      const bool parbox = phibox || tbox[0] || tbox[1];
      IPRaw<I> rawc = raw;
      rawc.phi = VV::mid(raw.phi);
      rawc.tau_l = VV::mid(raw.tau_l);
      rawc.tau_r = VV::mid(raw.tau_r);
      JetConstants<I> jcc(rawc);
      JetConstants<Dual<I>> jcc2(cascade::lift_raw(rawc, false));
      std::vector<JetConstants<I>> jct;
      std::vector<JetConstants<Dual<I>>> jct2;
      std::vector<I> dtau;
      for (int k = 0; k < 2; ++k)
        if (tbox[k]) {
          jct.push_back(amplitude_seeded(raw, k + 1));
          jct2.push_back(amplitude_seeded2(raw, k + 1));
          dtau.push_back(k == 0 ? raw.tau_l - rawc.tau_l : raw.tau_r - rawc.tau_r);
        }
      for (std::size_t i = 0; i < p; ++i) {
        const bool xbox = !VV::is_point(x[i]);
        if (!xbox && !parbox) continue;
        I xm = VV::mid(x[i]);
        StepJet<I> jm = jets[i];
        if (xbox) {
          BoxJet<I> b = cached_jet(raw, with_phi, jc, jc2, xm, raw.phi, i, cache, so, calls);
          if (b.status != CascadeStatus::verified) continue;
          jm = b.jet;
        }
        I dm = jm.d, fm = jm.f, tmp;
        if (parbox) {
          BoxJet<I> b = cached_jet(rawc, with_phi, jcc, jcc2, xm, rawc.phi, i, cache, so, calls);
          bool ok = b.status == CascadeStatus::verified;
          I mvd = b.jet.d, mvf = b.jet.f;
          if (ok && phibox) {
            I dphi = raw.phi - rawc.phi;
            mvd += jm.dphi * dphi;
            mvf += jm.fphi * dphi;
          }
          for (std::size_t k = 0; ok && k < jct.size(); ++k) {
            BoxJet<I> t = cached_jet(raw, with_phi, jct[k], jct2[k], xm, raw.phi, i, cache, so, calls);
            ok = t.status == CascadeStatus::verified;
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
    ev.status = CascadeStatus::verified;
  } catch (const std::exception& e) {
    ev.status = CascadeStatus::domain_error;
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

/// Generic Krawczyk driver: refines the centre m, then inflates a box around it until
/// K(X) lies in the interior of X. On success X holds K(X) intersected with X and B the
/// interval Jacobian over the last (larger) box.
template <class I>
KrawczykOutcome krawczyk(const IPParams& P, bool with_phi, std::vector<I>& m, std::vector<I>& X, std::vector<I>& Xv,
                         Border<I>& Bx, Eigen::MatrixXd& C, const CascadeKrawczykOptions& opt, long& calls) {
  using V = IV<I>;
  KrawczykOutcome out;
  const std::size_t n = m.size();
  const double ulp = std::ldexp(1.0, -static_cast<int>(precision_of<I>()));
  ResetCache<I> cache;
  const ParamBox pbox = opt.effective_box();
  const ParamBox* pf = pbox.any() ? &pbox : nullptr;
  if (std::string bad = pbox.invalid(); !bad.empty()) {
    out.reason = bad;
    return out;
  }
  Evaluation<I> em;
  // ---- centre refinement (non-rigorous: any centre is fine for the proof) ----
  double prev_rel = 1e300;
  for (int it = 0;; ++it) {
    em = evaluate(P, with_phi, m, opt.step, calls, &cache, pf);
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
    for (std::size_t i = 0; i < n; ++i) {
      rel = std::max(rel, std::fabs(mid_d(d[i])) / std::max(1.0, mag_d(m[i])));
      m[i] = V::mid(m[i] - d[i]);
    }
    out.refinements = it + 1;
    // stop at the rounding level, or when the Newton correction stops shrinking (it is then
    // dominated by the width of G(m), e.g. over a parameter box)
    bool stalled = it >= 2 && rel > 0.25 * prev_rel;
    prev_rel = rel;
    if (rel < 16 * ulp || stalled) {
      em = evaluate(P, with_phi, m, opt.step, calls, &cache, pf);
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
    Evaluation<I> ex = evaluate(P, with_phi, X, opt.step, calls, &cache, pf);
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
BoxJet<I> box_jet(const JetConstants<I>& jc, const I& w, const VerifiedStepOptions& opt) {
  BoxJet<I> out;
  VerifiedStep<I> vs = verified_step(jc.c, w, opt);
  if (vs.status != VStatus::verified) {
    out.status = (vs.status == VStatus::domain_error) ? CascadeStatus::domain_error : CascadeStatus::not_verified;
    out.reason = "verified_step " + to_string(vs.status) + ": " + vs.reason;
    return out;
  }
  try {
    out.jet = cascade::step_jet(jc, w, vs.T);
    out.status = CascadeStatus::verified;
  } catch (const std::exception& e) {
    out.status = CascadeStatus::domain_error;
    out.reason = std::string("jet evaluation: ") + e.what();
  }
  return out;
}

template <class I>
PeriodDoublingProof<I> prove_period_doubling(const IPParams& P, const std::vector<I>& x_guess, const I& phi_guess,
                                             const CascadeKrawczykOptions& opt) {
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
  KrawczykOutcome ko = krawczyk(P, true, m, X, pr.box, B, C, opt, pr.step_calls);
  pr.refinements = ko.refinements;
  pr.iterations = ko.iterations;
  if (!ko.ok) {
    pr.reason = ko.reason;
    pr.seconds = seconds_since(t0);
    return pr;
  }
  pr.x.assign(X.begin(), X.begin() + static_cast<long>(p));
  pr.phi = X[p];
  pr.minimal_period = (p == 1) || V::certainly_lt(X[0], X[p / 2]) || V::certainly_gt(X[0], X[p / 2]);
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
  pr.status = CascadeStatus::verified;
  pr.reason = "Krawczyk K(X) in int(X): unique zero of the extended system; multiplier = -1 at phi in " +
              V::str(pr.phi) + (pr.transversal ? "; transversal crossing proven" : "; slope not enclosed") +
              (pr.minimal_period ? "" : "; minimal period NOT proven");
  pr.seconds = seconds_since(t0);
  return pr;
}

template <class I>
CascadeOrbitProof<I> prove_periodic_orbit(const IPParams& P, const std::vector<I>& x_guess, const CascadeKrawczykOptions& opt) {
  using V = IV<I>;
  auto t0 = std::chrono::steady_clock::now();
  CascadeOrbitProof<I> pr;
  const std::size_t p = x_guess.size();
  pr.period = static_cast<int>(p);
  if (p == 0) {
    pr.reason = "empty orbit guess";
    return pr;
  }
  std::vector<I> m(x_guess);
  for (auto& v : m) v = V::mid(v);
  std::vector<I> X;
  Border<I> B;
  Eigen::MatrixXd C;
  KrawczykOutcome ko = krawczyk(P, false, m, X, pr.box, B, C, opt, pr.step_calls);
  pr.refinements = ko.refinements;
  pr.iterations = ko.iterations;
  if (!ko.ok) {
    pr.reason = ko.reason;
    pr.seconds = seconds_since(t0);
    return pr;
  }
  pr.x = X;
  pr.minimal_period = (p == 1) || V::certainly_lt(X[0], X[p / 2]) || V::certainly_gt(X[0], X[p / 2]);
  pr.multiplier = B.multiplier;  // over the verification box, which contains the proven boxes
  pr.attracting = V::certainly_lt(Math<I>::abs(pr.multiplier), I(1));
  pr.status = CascadeStatus::verified;
  pr.reason = std::string("Krawczyk K(X) in int(X): unique period-") + std::to_string(p) + " orbit in the boxes; multiplier " +
              V::str(pr.multiplier) + (pr.attracting ? " (attracting)" : " (|multiplier| < 1 not proven)");
  pr.seconds = seconds_since(t0);
  return pr;
}

template <class I>
KrawczykCheck<I> krawczyk_check(const IPParams& P, bool with_phi, const std::vector<I>& X, const VerifiedStepOptions& so) {
  using V = IV<I>;
  KrawczykCheck<I> out;
  const std::size_t n = X.size();
  if (n < (with_phi ? 2u : 1u)) {
    out.reason = "box has too few components";
    return out;
  }
  try {
    std::vector<I> m(n), D(n);
    for (std::size_t i = 0; i < n; ++i) {
      m[i] = V::mid(X[i]);
      D[i] = X[i] - m[i];
    }
    ResetCache<I> cache;
    Evaluation<I> em = evaluate(P, with_phi, m, so, out.step_calls, &cache);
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
    Evaluation<I> ex = evaluate(P, with_phi, X, so, out.step_calls, &cache);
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
    out.status = out.inside ? CascadeStatus::verified : CascadeStatus::not_verified;
    out.reason = out.inside ? "K(X) in int(X)" : "K(X) not inside int(X)";
  } catch (const std::exception& e) {
    out.status = CascadeStatus::domain_error;
    out.reason = std::string("interval evaluation failed: ") + e.what();
  }
  return out;
}

HorseshoeProof prove_horseshoe(const IPParams& P, const HorseshoeCandidate& h, int max_pieces,
                               const VerifiedStepOptions& so, const IntervalD* phi_box) {
  ParamBox b;
  if (phi_box) b.phi = ParamBounds{phi_box->lower(), phi_box->upper()};
  return prove_horseshoe(P, h, b, max_pieces, so);
}

HorseshoeProof prove_horseshoe(const IPParams& P, const HorseshoeCandidate& h, const ParamBox& box, int max_pieces,
                               const VerifiedStepOptions& so) {
  using V = IV<IntervalD>;
  auto t0 = std::chrono::steady_clock::now();
  HorseshoeProof pr;
  pr.cand = h;
  auto done = [&](CascadeStatus st, std::string why) {
    pr.status = st;
    pr.reason = std::move(why);
    pr.seconds = seconds_since(t0);
    return pr;
  };
  if (!(h.n >= 1 && h.n <= 256)) return done(CascadeStatus::not_verified, "n must be in 1..256");
  if (!(h.u1 < h.u2m && h.u2m < h.u2p && h.u2p < h.u3 && h.u3 < 0))
    return done(CascadeStatus::not_verified, "need u1 < u2m < u2p < u3 < 0");
  if (std::string bad = box.invalid(); !bad.empty()) return done(CascadeStatus::not_verified, bad);
  try {
    IPRaw<IntervalD> rawh = ip_raw<IntervalD>(P);
    apply_param_box(rawh, box);
    IPConstants<IntervalD> c = ip_constants(rawh);
    // f^n over a box, every step proven; false (with reason) if a step is not verified
    std::string why;
    auto iterate_box = [&](IntervalD box, IntervalD& out) {
      for (int j = 0; j < h.n; ++j) {
        if (!V::certainly_neg(box)) {
          why = "iterate " + std::to_string(j) + " box " + V::str(box) + " not certainly < 0";
          return false;
        }
        VerifiedStep<IntervalD> vs = verified_step(c, box, so);
        ++pr.step_calls;
        if (vs.status != VStatus::verified) {
          why = "iterate " + std::to_string(j) + " from " + V::str(box) + ": " + to_string(vs.status) + ": " + vs.reason;
          return false;
        }
        box = vs.f;
      }
      out = box;
      return true;
    };
    if (!iterate_box(IntervalD(h.u1), pr.Fu1) || !iterate_box(IntervalD(h.u2m), pr.Fu2m) ||
        !iterate_box(IntervalD(h.u2p), pr.Fu2p) || !iterate_box(IntervalD(h.u3), pr.Fu3))
      return done(CascadeStatus::not_verified, "point images: " + why);
    const IntervalD U1(h.u1), U3(h.u3);
    bool cover = h.high ? (V::certainly_gt(pr.Fu1, U3) && V::certainly_gt(pr.Fu3, U3) && V::certainly_lt(pr.Fu2m, U1) &&
                           V::certainly_lt(pr.Fu2p, U1))
                        : (V::certainly_lt(pr.Fu1, U1) && V::certainly_lt(pr.Fu3, U1) && V::certainly_gt(pr.Fu2m, U3) &&
                           V::certainly_gt(pr.Fu2p, U3));
    if (!cover)
      return done(CascadeStatus::not_verified, "covering inequalities not proven: f^n(u1) " + V::str(pr.Fu1) + ", f^n(u2m) " +
                                                   V::str(pr.Fu2m) + ", f^n(u2p) " + V::str(pr.Fu2p) + ", f^n(u3) " +
                                                   V::str(pr.Fu3));
    // continuity of f^n on I1 and I2: adaptive pieces, every iterate of every piece verified
    for (auto [a, b] : {std::pair<double, double>{h.u1, h.u2m}, std::pair<double, double>{h.u2p, h.u3}}) {
      std::vector<std::pair<double, double>> stack;
      const int n0 = 16;
      for (int i = n0 - 1; i >= 0; --i) {
        double lo = (i == 0) ? a : a + (b - a) * i / n0, hi = (i == n0 - 1) ? b : a + (b - a) * (i + 1) / n0;
        stack.push_back({lo, hi});
      }
      while (!stack.empty()) {
        auto [lo, hi] = stack.back();
        stack.pop_back();
        if (++pr.pieces > max_pieces)
          return done(CascadeStatus::not_verified, "continuity: piece limit " + std::to_string(max_pieces) + " reached (" + why + ")");
        IntervalD out;
        if (iterate_box(IntervalD(lo, hi), out)) continue;
        double mid = 0.5 * (lo + hi);
        if (!(mid > lo && mid < hi)) return done(CascadeStatus::not_verified, "continuity: cannot split further: " + why);
        stack.push_back({mid, hi});
        stack.push_back({lo, mid});
      }
    }
  } catch (const std::exception& e) {
    return done(CascadeStatus::domain_error, std::string("interval evaluation failed: ") + e.what());
  }
  // log(2) = 0.693147180559945309417...; the double 0x1.62e42fefa39efp-1 = 0.693147180559945286... is below it
  const double ln2_lo = 0x1.62e42fefa39efp-1;
  pr.entropy_lower = rounded_arith_rn_eft().div_down(ln2_lo, static_cast<double>(h.n));
  return done(CascadeStatus::verified, "2-horseshoe of f^" + std::to_string(h.n) + ": h_top >= log(2)/" + std::to_string(h.n));
}

FreezeProof prove_freeze(const IPParams& P, const IntervalD* phi_box, double w0, int max_steps,
                         const VerifiedStepOptions& so) {
  ParamBox b;
  if (phi_box) b.phi = ParamBounds{phi_box->lower(), phi_box->upper()};
  return prove_freeze(P, b, w0, max_steps, so);
}

FreezeProof prove_freeze(const IPParams& P, const ParamBox& box, double w0, int max_steps, const VerifiedStepOptions& so) {
  using V = IV<IntervalD>;
  FreezeProof fr;
  if (std::string bad = box.invalid(); !bad.empty()) {
    fr.reason = bad;
    return fr;
  }
  // Work list of (w box, steps taken): a piece whose step is undecided (e.g. it straddles the
  // freezing boundary, which over a parameter box is common) is bisected in w; the claim holds
  // when every piece is proven to freeze. Bounded by max_pieces step evaluations in all.
  const int max_pieces = 96;
  try {
    IPRaw<IntervalD> raw = ip_raw<IntervalD>(P);
    apply_param_box(raw, box);
    IPConstants<IntervalD> c = ip_constants(raw);
    // Image of a piece, tightened over the parameter box by the mean-value form
    //   f(w, p) in f(w, p_c) + sum_k df/dp_k(w, box, T(w, box)) (p_k - p_k,c)
    // (p_c = midpoint of the boxed parameters; df/dp_k from constants seeded in p_k).
    IPRaw<IntervalD> rawc = raw;
    std::vector<JetConstants<IntervalD>> seeded;
    std::vector<IntervalD> dpar;
    if (box.phi) {
      rawc.phi = V::mid(raw.phi);
      seeded.emplace_back(raw);
      dpar.push_back(raw.phi - rawc.phi);
    }
    if (box.tau_l) {
      rawc.tau_l = V::mid(raw.tau_l);
      seeded.push_back(amplitude_seeded(raw, 1));
      dpar.push_back(raw.tau_l - rawc.tau_l);
    }
    if (box.tau_r) {
      rawc.tau_r = V::mid(raw.tau_r);
      seeded.push_back(amplitude_seeded(raw, 2));
      dpar.push_back(raw.tau_r - rawc.tau_r);
    }
    IPConstants<IntervalD> cc = ip_constants(rawc);
    auto tight_image = [&](const IntervalD& wb, const VerifiedStep<IntervalD>& vs) {
      if (seeded.empty()) return vs.f;
      try {
        VerifiedStep<IntervalD> vc = verified_step(cc, wb, so);
        if (vc.status != VStatus::verified) return vs.f;
        IntervalD img = vc.f, out;
        for (std::size_t k = 0; k < seeded.size(); ++k) img += cascade::step_jet(seeded[k], wb, vs.T).fphi * dpar[k];
        return V::intersect(vs.f, img, out) ? out : vs.f;
      } catch (const std::exception&) {
        return vs.f;
      }
    };
    std::vector<std::pair<IntervalD, int>> work{{IntervalD(w0), 0}};
    int pieces = 0, min_steps = max_steps, max_freeze = 0;
    while (!work.empty()) {
      auto [wb, j] = work.back();
      work.pop_back();
      if (j >= max_steps) {
        fr.reason = "no freeze within " + std::to_string(max_steps) + " steps";
        return fr;
      }
      if (!V::certainly_neg(wb)) {
        fr.reason = "iterate " + std::to_string(j) + " not certainly < 0";
        return fr;
      }
      if (++pieces > max_pieces) {
        fr.reason = "piece limit reached";
        return fr;
      }
      VerifiedStep<IntervalD> vs = verified_step(c, wb, so);
      if (vs.status == VStatus::freezes) {
        min_steps = std::min(min_steps, j);
        max_freeze = std::max(max_freeze, j + 1);
        continue;
      }
      if (vs.status == VStatus::verified) {
        work.push_back({tight_image(wb, vs), j + 1});
        continue;
      }
      double lo = wb.lower(), hi = wb.upper(), mid = 0.5 * lo + 0.5 * hi;
      if (lo == hi || !(mid > lo && mid < hi) || hi - lo < 1e-12) {
        fr.reason = "step " + std::to_string(j + 1) + ": " + to_string(vs.status) + ": " + vs.reason;
        return fr;
      }
      work.push_back({IntervalD(mid, hi), j});
      work.push_back({IntervalD(lo, mid), j});
    }
    fr.status = CascadeStatus::verified;
    fr.steps = min_steps;
    fr.reason = "the walk from w0 freezes for the whole box: at least " + std::to_string(min_steps) +
                " proven steps, a freeze (omega reaches 0 before heel strike) at step <= " + std::to_string(max_freeze) +
                " (" + std::to_string(pieces) + " w pieces)";
  } catch (const std::exception& e) {
    fr.status = CascadeStatus::domain_error;
    fr.reason = e.what();
  }
  return fr;
}

#define FOG_CASCADE_INSTANTIATE(I)                                                                       \
  template BoxJet<I> box_jet<I>(const JetConstants<I>&, const I&, const VerifiedStepOptions&);         \
  template PeriodDoublingProof<I> prove_period_doubling<I>(const IPParams&, const std::vector<I>&,    \
                                                           const I&, const CascadeKrawczykOptions&);         \
  template CascadeOrbitProof<I> prove_periodic_orbit<I>(const IPParams&, const std::vector<I>&,      \
                                                         const CascadeKrawczykOptions&);                     \
  template KrawczykCheck<I> krawczyk_check<I>(const IPParams&, bool, const std::vector<I>&,            \
                                              const VerifiedStepOptions&);
FOG_CASCADE_INSTANTIATE(IntervalD)
FOG_CASCADE_INSTANTIATE(IntervalMP)
#undef FOG_CASCADE_INSTANTIATE

}  // namespace fog::rigorous
