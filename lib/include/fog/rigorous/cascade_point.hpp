// fog/rigorous/cascade_point.hpp -- scalar-generic pieces of the period-doubling cascade.
//
// Everything here is a template over the scalar S and runs unchanged in double, mpfr_float
// (exploration / candidate refinement: NOT rigorous) and in interval arithmetic (IntervalD,
// IntervalMP: then every result is an enclosure, PROVIDED the reset time passed in is an
// enclosure of the true first-crossing time over the whole input box; the rigorous driver in
// cascade.hpp proves that separately).
//
// The period-doubling point of a period-p orbit (p = 2^(k-1)) is a zero of the extended
// multiple-shooting system in the unknowns X = (x_0 .. x_{p-1}, phi):
//     G_i(X) = f(x_i; phi) - x_{(i+1) mod p},   i = 0 .. p-1
//     G_p(X) = prod_i f'(x_i; phi) + 1
// Its Jacobian needs f, f_x, f_phi, f', f'_x, f'_phi at each x_i. They are TOTAL derivatives
// (the reset time T(w, phi) moves with w and phi): with dT/dq = -(dtheta/dq)/omega(T), the
// closed-form jet ip_map_jet evaluated on Dual numbers seeded in q (= w or phi) and in
// T = T0 + (dT/dq) eps gives them exactly.
#pragma once

#include <cstddef>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/scalar.hpp"

namespace fog::cascade {

/// Lift raw parameters to dual numbers; when `seed_phi` the phase carries derivative 1.
template <class S>
IPRaw<Dual<S>> lift_raw(const IPRaw<S>& r, bool seed_phi) {
  IPRaw<Dual<S>> d = fog::lift_raw<Dual<S>>(r);
  if (seed_phi) d.phi = Dual<S>(r.phi, Math<S>::from_int(1));
  return d;
}

/// Constants of one parameter point (or box) in the two dual flavours needed by step_jet.
template <class S>
struct JetConstants {
  IPConstants<S> c;                ///< plain constants (residuals, reset time)
  IPConstants<Dual<S>> cw, cphi;   ///< duals: derivative in w only / in phi
  explicit JetConstants(const IPRaw<S>& raw)
      : c(ip_constants(raw)),
        cw(ip_constants(lift_raw(raw, false))),
        cphi(ip_constants(lift_raw(raw, true))) {}
};

/// The parameter a seeded JetConstants carries in its "phi" dual slot (cphi).
enum class Seed { phi, tau_l, tau_r, theta_reset };

/// JetConstants whose "phi" dual slot (cphi) is seeded in `which` instead of the phase: step_jet's
/// fphi / dphi / T_phi are then the total derivatives in that parameter. A theta_reset seed moves
/// the initial angle -theta_reset and the crossing level theta_reset, and theta_h with slope
/// `theta_h_slope` = d theta_h / d theta_reset: -2 under the twice_step hip rule (theta_h =
/// -2 theta_reset), 0 under the fixed rule. The slope must match how the raw theta_h was made,
/// or the derivative is that of another model.
template <class S>
JetConstants<S> param_seeded(const IPRaw<S>& raw, Seed which, int theta_h_slope = 0) {
  JetConstants<S> jc(raw);
  if (which == Seed::phi) return jc;
  IPRaw<Dual<S>> d = lift_raw(raw, false);
  const S one = Math<S>::from_int(1);
  switch (which) {
    case Seed::tau_l: d.tau_l = Dual<S>(raw.tau_l, one); break;
    case Seed::tau_r: d.tau_r = Dual<S>(raw.tau_r, one); break;
    case Seed::theta_reset:
      d.theta_reset = Dual<S>(raw.theta_reset, one);
      d.theta_h = Dual<S>(raw.theta_h, Math<S>::from_int(theta_h_slope));
      break;
    case Seed::phi: break;
  }
  jc.cphi = ip_constants(d);
  return jc;
}

/// The state of the step starting at w (theta0 = -theta_reset, clock 0) at time t, in the
/// cancellation-free exponential form IPFlow::at_exp.
template <class S>
FlowState<S> stable_state(const IPConstants<S>& c, const S& w, const S& t) {
  return IPFlow<S>(c, -c.theta_reset, w, Math<S>::from_int(0)).at_exp(t);
}

/// f, T', f' at a known reset time T from the stable state; f' in the form
///   f' = cos_th (k^2 b + k p'(T) cosh(kT) - p''(T) sinh(kT)) / (k omega(T))
/// (equal to cos_th [cosh(kT) + alpha(T) T'(w)] because cosh^2 - sinh^2 = 1, without its
/// cancellation).
template <class S>
void stable_map_jet(const IPConstants<S>& c, const S& w, const S& T, S& f, S& dT_dw, S& df_dw, S& theta, S& omega) {
  IPFlow<S> fl(c, -c.theta_reset, w, Math<S>::from_int(0));
  FlowState<S> s = fl.at_exp(T);
  f = s.omega * c.cos_th;
  S kom = c.k * s.omega;
  dT_dw = -s.sh / kom;
  df_dw = c.cos_th * (c.k2 * fl.b + c.k * s.dp * s.ch - s.ddp * s.sh) / kom;
  theta = s.theta;
  omega = s.omega;
}

/// One step with all total first derivatives and the derivatives of the multiplier f'.
template <class S>
struct StepJet {
  S T, f, fx, fphi;   ///< reset time, f(w), df/dw, df/dphi
  S d, dx, dphi;      ///< f'(w), d f'/dw, d f'/dphi
  S T_x, T_phi;       ///< dT/dw, dT/dphi
};

/// Jet of the step map at (w, phi) given the reset time T (a point, or an enclosure over the
/// box in interval arithmetic).
template <class S>
StepJet<S> step_jet(const JetConstants<S>& jc, const S& w, const S& T) {
  using D = Dual<S>;
  const S zero = Math<S>::from_int(0), one = Math<S>::from_int(1);
  // partial derivatives of theta at fixed time T
  IPFlow<D> fw(jc.cw, -jc.cw.theta_reset, D(w, one), D(zero));
  FlowState<D> sw = fw.at(D(T));
  IPFlow<D> fp(jc.cphi, -jc.cphi.theta_reset, D(w), D(zero));
  FlowState<D> sp = fp.at(D(T));
  StepJet<S> j;
  j.T = T;
  j.T_x = -sw.theta.d / sw.omega.v;
  j.T_phi = -(sp.theta.d - jc.cphi.theta_reset.d) / sp.omega.v;  // g = theta(T) - theta_reset
  MapJet<D> jx = ip_map_jet(jc.cw, D(w, one), D(T, j.T_x));
  MapJet<D> jp = ip_map_jet(jc.cphi, D(w), D(T, j.T_phi));
  j.f = jx.f.v;
  j.fx = jx.f.d;
  j.fphi = jp.f.d;
  j.d = jx.df_dw.v;
  j.dx = jx.df_dw.d;
  j.dphi = jp.df_dw.d;
  return j;
}

/// Same jet from the stable formulas (preferred in interval arithmetic). With need_phi false the
/// phase derivatives (fphi, dphi, T_phi) are not computed and left 0 (half the cost).
template <class S>
StepJet<S> step_jet_stable(const JetConstants<S>& jc, const S& w, const S& T, bool need_phi = true) {
  using D = Dual<S>;
  const S one = Math<S>::from_int(1);
  D f, dT, df, th, om;
  StepJet<S> j;
  j.T = T;
  // partial derivatives of theta at fixed T, then total derivatives with T = T0 + T_q eps
  stable_map_jet(jc.cw, D(w, one), D(T), f, dT, df, th, om);
  j.T_x = -th.d / om.v;
  stable_map_jet(jc.cw, D(w, one), D(T, j.T_x), f, dT, df, th, om);
  j.f = f.v;
  j.fx = f.d;
  j.d = df.v;
  j.dx = df.d;
  if (!need_phi) {
    j.T_phi = j.fphi = j.dphi = Math<S>::from_int(0);
    return j;
  }
  stable_map_jet(jc.cphi, D(w), D(T), f, dT, df, th, om);
  j.T_phi = -(th.d - jc.cphi.theta_reset.d) / om.v;  // g = theta(T) - theta_reset (seeded in theta_reset: d = 1)
  stable_map_jet(jc.cphi, D(w), D(T, j.T_phi), f, dT, df, th, om);
  j.fphi = f.d;
  j.dphi = df.d;
  return j;
}

/// theta(T) - theta_reset and omega(T) for the step starting at w (residual of the reset time).
template <class S>
void reset_residual(const IPConstants<S>& c, const S& w, const S& T, S& g, S& omega) {
  IPFlow<S> fl(c, -c.theta_reset, w, Math<S>::from_int(0));
  FlowState<S> s = fl.at(T);
  g = s.theta - c.theta_reset;
  omega = s.omega;
}

/// Residual G(X) and the sparse Jacobian of the extended system, from the jets at x_0..x_{p-1}.
///   J = [ A  b ]   A_ii = fx_i, A_{i,i+1 mod p} = -1, b_i = fphi_i
///       [ c' e ]   c_i = dx_i prod_{j != i} d_j,   e = sum_i dphi_i prod_{j != i} d_j
/// (prefix/suffix products: no division by a possibly tiny d_j).
template <class S>
struct ExtendedSystem {
  std::vector<S> G;        ///< size p + 1
  std::vector<S> a, b, c;  ///< size p each (A diagonal, last column, last row)
  S e;                     ///< corner entry dG_p/dphi
  S multiplier;            ///< prod_i f'(x_i)
};

template <class S>
ExtendedSystem<S> extended_system(const std::vector<S>& x, const std::vector<StepJet<S>>& jets) {
  const std::size_t p = x.size();
  ExtendedSystem<S> E;
  E.G.resize(p + 1);
  E.a.resize(p);
  E.b.resize(p);
  E.c.resize(p);
  const S one = Math<S>::from_int(1);
  std::vector<S> pre(p + 1), suf(p + 1);
  pre[0] = one;
  for (std::size_t i = 0; i < p; ++i) pre[i + 1] = pre[i] * jets[i].d;
  suf[p] = one;
  for (std::size_t i = p; i-- > 0;) suf[i] = suf[i + 1] * jets[i].d;
  E.e = Math<S>::from_int(0);
  for (std::size_t i = 0; i < p; ++i) {
    E.G[i] = jets[i].f - x[(i + 1) % p];
    E.a[i] = jets[i].fx;
    E.b[i] = jets[i].fphi;
    S others = pre[i] * suf[i + 1];
    E.c[i] = jets[i].dx * others;
    E.e = E.e + jets[i].dphi * others;
  }
  E.multiplier = pre[p];
  E.G[p] = pre[p] + one;
  return E;
}

/// Dense (p+1)x(p+1) Jacobian (row-major) of the extended system, for point arithmetic.
template <class S>
std::vector<S> dense_jacobian(const ExtendedSystem<S>& E) {
  const std::size_t p = E.a.size(), n = p + 1;
  std::vector<S> J(n * n, Math<S>::from_int(0));
  for (std::size_t i = 0; i < p; ++i) {
    J[i * n + i] = J[i * n + i] + E.a[i];
    J[i * n + (i + 1) % p] = J[i * n + (i + 1) % p] - Math<S>::from_int(1);
    J[i * n + p] = E.b[i];
    J[p * n + i] = E.c[i];
  }
  J[p * n + p] = E.e;
  return J;
}

/// Solve J y = r by Gaussian elimination with partial pivoting (point arithmetic only).
/// Returns false when a pivot is exactly zero.
template <class S, class Abs>
bool dense_solve(std::vector<S> J, std::vector<S> r, std::vector<S>& y, Abs abs_fn) {
  const std::size_t n = r.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t piv = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (abs_fn(J[i * n + k]) > abs_fn(J[piv * n + k])) piv = i;
    if (abs_fn(J[piv * n + k]) == 0) return false;
    if (piv != k) {
      for (std::size_t j = 0; j < n; ++j) std::swap(J[k * n + j], J[piv * n + j]);
      std::swap(r[k], r[piv]);
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      S l = J[i * n + k] / J[k * n + k];
      if (l == 0) continue;
      for (std::size_t j = k; j < n; ++j) J[i * n + j] = J[i * n + j] - l * J[k * n + j];
      r[i] = r[i] - l * r[k];
    }
  }
  y.assign(n, Math<S>::from_int(0));
  for (std::size_t k = n; k-- > 0;) {
    S s = r[k];
    for (std::size_t j = k + 1; j < n; ++j) s = s - J[k * n + j] * y[j];
    y[k] = s / J[k * n + k];
  }
  return true;
}

}  // namespace fog::cascade
