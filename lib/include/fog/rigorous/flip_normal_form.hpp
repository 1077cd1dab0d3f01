// fog/rigorous/flip_normal_form.hpp -- the second (normal-form) non-degeneracy condition of a
// period doubling of the IP step map, proven in interval arithmetic.
//
// At a flip point x* of g = f^p (g(x*) = x*, g'(x*) = -1) write g(x* + y) = x* - y + a y^2 + b y^3
// + O(y^4), a = g''(x*)/2, b = g'''(x*)/6. The flip is non-degenerate iff
//     c = a^2 + b != 0      (Kuznetsov, Elements of Applied Bifurcation Theory, Sec. 4.4, Thm 4.3)
// because g(g(x* + y)) = x* + y - 2 c y^3 + O(y^4); equivalently the Schwarzian
// S g = g'''/g' - (3/2)(g''/g')^2 = -6 c != 0 at x*. Sign convention (derived from g o g above):
// c > 0: x* is weakly attracting at the critical phase and the period-2p orbit born in the flip
// is ATTRACTING and exists on the side where the period-p orbit is unstable (supercritical);
// c < 0: the born period-2p orbit is repelling and coexists with the attracting period-p orbit
// (subcritical).
//
// Method. One step w -> f(w) with reset time T(w) defined implicitly by
// theta(T(w); w) = theta_reset. With the incoming jet w(eps) = w_0 + w_1 eps + ... (Taylor<S, N>)
// and T(eps) = T_0 + T_1 eps + ..., the eps^k coefficient of theta(T(eps); w(eps)) - theta_reset
// is omega(T_0; w_0) T_k + (terms in T_0..T_{k-1}, w_0..w_k), so
//     T_k = -[theta(T_0 + ... + T_{k-1} eps^{k-1}; w(eps))]_k / omega(T_0; w_0),
// and then f(eps) = omega(T(eps); w(eps)) cos(theta_h) (ip_map_jet's map), flow in the
// cancellation-free form cascade::stable_state. step_taylor does this for any scalar S (double /
// mpfr_float: a point with its exact reset time T_0; intervals: w_0 a box, T_0 an enclosure of
// T(w) over the box, then every coefficient encloses the true one at every point of the box).
// flip_normal_form takes the boxes of a proven flip point (e.g. the Krawczyk box of
// prove_period_doubling); for each step it encloses the Taylor coefficients f_1..f_N of f at x_i*
// by step_taylor on the jet X_i + eps (T_0 from verified_step on the box X_i) and composes them
// with the jet of f^i at x_0* by the chain rule (compose below). Feeding the interval jet of f^i
// into step_taylor instead would be correct too but useless: its linear coefficient w_1 enters
// both terms of f_1 = cos_th [(d omega/dw) w_1 + alpha T_1], T_1 = -(d theta/dw) w_1 / omega, which
// nearly cancel; the interval dependency then widens the enclosure by ~ cosh(kT)/|f'| per step
// (measured: c no longer excludes 0 from k = 4 on).
// The constant part of each step's image is intersected with the next box (x_{i+1}* lies in both).
#pragma once

#include <string>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/params.hpp"
#include "fog/rigorous/cascade.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/verified_step.hpp"
#include "fog/taylor.hpp"

namespace fog::cascade {

/// Jet of one step: reset time T(eps), image f(eps) and omega(T_0; w_0) (the divisor).
template <class S, int N>
struct StepTaylor {
  Taylor<S, N> T, f;
  S omega;
};

/// One step of the map on the jet w (coefficients c[k] = w^(k)/k!) given T0 = the reset time at
/// w[0] (point arithmetic) or an enclosure of T(w) over the box w[0] (interval arithmetic).
template <class S, int N>
StepTaylor<S, N> step_taylor(const IPConstants<Taylor<S, N>>& c, const Taylor<S, N>& w, const S& T0) {
  using TS = Taylor<S, N>;
  StepTaylor<S, N> out;
  TS T(T0);
  FlowState<TS> s = stable_state(c, w, T);
  out.omega = s.omega[0];
  for (int k = 1; k <= N; ++k) {
    // T_k .. T_N are 0 here, and T_k enters coefficient k only through omega(T_0) T_k
    T[k] = -s.theta[k] / out.omega;
    s = stable_state(c, w, T);
  }
  out.T = T;
  out.f = s.omega * c.cos_th;
  return out;
}

/// Series composition F(h(eps) - h_0) (Horner in jets; y = h - h_0 has no constant term), i.e. the
/// jet of F o h when F holds the Taylor coefficients of a map at the point h_0.
template <class S, int N>
Taylor<S, N> compose(const Taylor<S, N>& F, const Taylor<S, N>& h) {
  Taylor<S, N> y = h;
  y[0] = S(0);
  Taylor<S, N> r(F[N]);
  for (int k = N - 1; k >= 0; --k) r = r * y + Taylor<S, N>(F[k]);
  return r;
}

}  // namespace fog::cascade

namespace fog::rigorous {

template <class I>
struct FlipNormalForm {
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  int period = 0;
  I g1, g2, g3;      ///< enclosures of g'(x*), g''(x*), g'''(x*), g = f^p (g1 must contain -1)
  I a, b, c;         ///< a = g''/2, b = g'''/6, c = a^2 + b
  I schwarzian;      ///< -6 c (the Schwarzian derivative of g at x*, where g'(x*) = -1)
  bool computed = false;       ///< the enclosures above were computed (all p steps proven)
  bool nondegenerate = false;  ///< 0 not in c
  bool supercritical = false;  ///< c > 0 proven (attracting period-2p orbit born)
  bool subcritical = false;    ///< c < 0 proven
  long step_calls = 0;
  double seconds = 0;
};

/// Normal-form coefficient of the flip point of g = f^p contained in the boxes x (x_0..x_{p-1})
/// and the phase box phi: encloses g', g'', g''' at x_0* and c for EVERY orbit (x*, phi*) with
/// x_i* in x[i], f(x_i*) = x_{i+1 mod p}*, phi* in phi (parameters other than phi from P).
/// status verified iff the enclosure of c excludes 0 (the flip is non-degenerate);
/// not_verified when 0 is in c, g' does not contain -1, a step cannot be proven, or f(x_i) misses
/// x_{i+1}; domain_error when the interval evaluation fails.
template <class I>
FlipNormalForm<I> flip_normal_form(const IPParams& P, const std::vector<I>& x, const I& phi,
                                   const VerifiedStepOptions& so = {});

extern template FlipNormalForm<IntervalD> flip_normal_form<IntervalD>(const IPParams&, const std::vector<IntervalD>&,
                                                                      const IntervalD&, const VerifiedStepOptions&);
extern template FlipNormalForm<IntervalMP> flip_normal_form<IntervalMP>(const IPParams&,
                                                                        const std::vector<IntervalMP>&,
                                                                        const IntervalMP&,
                                                                        const VerifiedStepOptions&);

}  // namespace fog::rigorous
