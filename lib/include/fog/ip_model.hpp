// fog/ip_model.hpp -- the forced inverted pendulum, Eqs. (19)-(22), and its closed-form flow.
//
// Generic over the scalar type S (double, Dual<S>, Boost.Interval, MPFI, mpfr_float): every
// operation goes through Math<S>, and nothing here branches on an S value, so the same code
// yields a point value in double and an enclosure in interval arithmetic.
//
//   theta'  = omega
//   omega'  = k^2 theta + A (sin(W1 t + phi) + 1) - B (sin(W2 t) + 1)
//   k^2 = g/l,  A = tau_l/(m l^2),  B = tau_r sin(theta_h)/(m l),  W_i = 2 pi f_i.
//
// Closed form (docs/MODEL.md), with the forcing clock offset t0 (0 for the step map's clock):
//   p(t)     = -c/k^2 - A/(k^2+W1^2) sin(W1 (t0+t) + phi) + B/(k^2+W2^2) sin(W2 (t0+t)),  c = A - B
//   theta(t) = a cosh(k t) + b sinh(k t) + p(t),  a = theta0 - p(0),  b = (omega0 - p'(0))/k
//   omega(t) = k (a sinh(k t) + b cosh(k t)) + p'(t)
#pragma once

#include <array>

#include "fog/params.hpp"
#include "fog/scalar.hpp"

namespace fog {

/// The raw physical parameters as scalars of type S. Interval users may replace any entry by
/// a parameter box (e.g. tau_l = [4.99, 5.01]) before building IPConstants.
template <class S>
struct IPRaw {
  S g, l, m, theta_reset, theta_h, f1, f2, tau_l, tau_r, phi;
};

/// Convert validated parameters to scalars of type S (enclosures for interval types).
template <class S>
IPRaw<S> ip_raw(const IPParams& p) {
  using M = Math<S>;
  IPRaw<S> r;
  r.g = M::from_value(p.g);
  r.l = M::from_value(p.l);
  r.m = M::from_value(p.m);
  r.theta_reset = M::from_value(p.theta_reset);
  r.theta_h = (p.hip_rule == HipAngleRule::fixed) ? M::from_value(p.theta_h)
                                                  : S(-(r.theta_reset + r.theta_reset));
  r.f1 = M::from_value(p.f1);
  r.f2 = M::from_value(p.f2);
  r.tau_l = M::from_value(p.tau_l);
  r.tau_r = M::from_value(p.tau_r);
  r.phi = M::from_value(p.phi);
  return r;
}

/// Derived constants of the IP, computed once per parameter set.
template <class S>
struct IPConstants {
  S k, k2;          ///< k = sqrt(g/l), k2 = g/l
  S A, B, c;        ///< forcing amplitudes (rad/s^2), c = A - B
  S W1, W2, phi;    ///< angular frequencies and phase
  S D1, D2;         ///< k^2 + W1^2, k^2 + W2^2
  S theta_reset;    ///< heel-strike angle (< 0)
  S theta_h, cos_th, sin_th;
};

template <class S>
IPConstants<S> ip_constants(const IPRaw<S>& r) {
  using M = Math<S>;
  IPConstants<S> c;
  c.k2 = r.g / r.l;
  c.k = M::sqrt(c.k2);
  c.theta_h = r.theta_h;
  M::sincos(r.theta_h, c.sin_th, c.cos_th);
  c.A = r.tau_l / (r.m * r.l * r.l);
  c.B = r.tau_r * c.sin_th / (r.m * r.l);
#ifdef FOG_FAULT_FORCING_SIGN  // deliberate prover fault for the checker tests (CMake FOG_FAULT; checker/README.md)
  if (FOG_FAULT_IS("forcing_sign")) c.B = -c.B;
#endif
  c.c = c.A - c.B;
  S two_pi = M::pi() * M::from_int(2);
  c.W1 = two_pi * r.f1;
  c.W2 = two_pi * r.f2;
  c.phi = r.phi;
  c.D1 = c.k2 + c.W1 * c.W1;
  c.D2 = c.k2 + c.W2 * c.W2;
  c.theta_reset = r.theta_reset;
  return c;
}

template <class S>
IPConstants<S> ip_constants(const IPParams& p) {
  return ip_constants(ip_raw<S>(p));
}

// ---- field maps: the ONE place that lists the fields of IPRaw / IPConstants ----
// Every conversion between scalar types (double -> Dual, interval -> Taylor jet, dual -> value
// part, ...) goes through these, so a field added to either struct cannot silently stay unset in
// a hand-kept copy: the static_asserts fail until the map is extended.
static_assert(sizeof(IPRaw<double>) == 10 * sizeof(double), "IPRaw gained a field: extend map_raw");
static_assert(sizeof(IPConstants<double>) == 14 * sizeof(double), "IPConstants gained a field: extend map_constants");

/// IPRaw<T> with every field fn(field) (fn: const S& -> T).
template <class S, class Fn>
auto map_raw(const IPRaw<S>& r, Fn fn) -> IPRaw<decltype(fn(r.g))> {
  return {fn(r.g),  fn(r.l),  fn(r.m),     fn(r.theta_reset), fn(r.theta_h),
          fn(r.f1), fn(r.f2), fn(r.tau_l), fn(r.tau_r),       fn(r.phi)};
}

/// IPConstants<T> with every field fn(field).
template <class S, class Fn>
auto map_constants(const IPConstants<S>& c, Fn fn) -> IPConstants<decltype(fn(c.k))> {
  return {fn(c.k),   fn(c.k2),  fn(c.A),  fn(c.B),           fn(c.c),       fn(c.W1),     fn(c.W2),
          fn(c.phi), fn(c.D1),  fn(c.D2), fn(c.theta_reset), fn(c.theta_h), fn(c.cos_th), fn(c.sin_th)};
}

/// The same parameters as constants of a richer scalar T (Dual<S>, Taylor<S, N>, ...): T(x).
template <class T, class S>
IPRaw<T> lift_raw(const IPRaw<S>& r) {
  return map_raw(r, [](const S& x) { return T(x); });
}
template <class T, class S>
IPConstants<T> lift_constants(const IPConstants<S>& c) {
  return map_constants(c, [](const S& x) { return T(x); });
}

/// Value of the forcing Gamma(t) = A (sin(W1 t + phi) + 1) - B (sin(W2 t) + 1) at clock time t.
/// The same from s1 = sin(W1 t + phi), s2 = sin(W2 t) (for callers that march the rotations).
template <class S>
S ip_forcing_from(const IPConstants<S>& c, const S& s1, const S& s2) {
  const S one = Math<S>::from_int(1);
  return c.A * (s1 + one) - c.B * (s2 + one);
}
template <class S>
S ip_forcing(const IPConstants<S>& c, const S& t) {
  using M = Math<S>;
  return ip_forcing_from(c, M::sin(c.W1 * t + c.phi), M::sin(c.W2 * t));
}

/// Particular solution p and its derivatives at clock time tau = t0 + t.
template <class S>
struct Particular {
  S p, dp, ddp;                 ///< p, p', p''
  S s1, c1, s2, c2;             ///< sin/cos(W1 tau + phi), sin/cos(W2 tau)
};

/// The coefficients of the particular solution, per parameter set:
///   p = p_c - a1 s1 + b2 s2,  p' = -a1 W1 c1 + b2 W2 c2,  p'' = a1 W1^2 s1 - b2 W2^2 s2,
///   p_c = -c / k^2,  a1 = A / (k^2 + W1^2),  b2 = B / (k^2 + W2^2).
template <class S>
struct ParticularCoeffs {
  S p_c, a1, b2, a1W1, b2W2, a1W1W1, b2W2W2;
};
template <class S>
ParticularCoeffs<S> particular_coeffs(const IPConstants<S>& c) {
  ParticularCoeffs<S> k;
  k.p_c = -c.c / c.k2;
  k.a1 = c.A / c.D1;
  k.b2 = c.B / c.D2;
  k.a1W1 = k.a1 * c.W1;
  k.b2W2 = k.b2 * c.W2;
  k.a1W1W1 = k.a1W1 * c.W1;
  k.b2W2W2 = k.b2W2 * c.W2;
  return k;
}

/// The particular solution from given sin/cos(W1 tau + phi) = (s1, c1), sin/cos(W2 tau) = (s2, c2)
/// (for callers that march the rotations incrementally; ip_particular evaluates them).
template <class S>
Particular<S> ip_particular_sc(const ParticularCoeffs<S>& k, const S& s1, const S& c1, const S& s2, const S& c2) {
  Particular<S> q;
  q.s1 = s1;
  q.c1 = c1;
  q.s2 = s2;
  q.c2 = c2;
  q.p = k.p_c - k.a1 * s1 + k.b2 * s2;
  q.dp = k.b2W2 * c2 - k.a1W1 * c1;
  q.ddp = k.a1W1W1 * s1 - k.b2W2W2 * s2;
  return q;
}

template <class S>
Particular<S> ip_particular(const IPConstants<S>& c, const S& tau) {
  using M = Math<S>;
  S s1, c1, s2, c2;
  M::sincos(c.W1 * tau + c.phi, s1, c1);
  M::sincos(c.W2 * tau, s2, c2);
  return ip_particular_sc(particular_coeffs(c), s1, c1, s2, c2);
}

/// State of the flow at time t after the start of a segment.
template <class S>
struct FlowState {
  S theta, omega, alpha;  ///< angle, angular velocity, angular acceleration omega'
  S ch, sh;               ///< cosh(k t), sinh(k t) (reused by derivative formulas)
  S dp, ddp;              ///< p'(t0 + t), p''(t0 + t) of the particular solution
};

/// The closed-form flow of one segment from (theta0, omega0) at clock time t0.
template <class S>
struct IPFlow {
  IPConstants<S> c;
  S theta0, omega0, t0;
  S a, b;  ///< homogeneous coefficients: theta_hom = a cosh(kt) + b sinh(kt)
  S u, v;  ///< the same in exponential form: theta_hom = u e^{kt} + v e^{-kt}, u = (a+b)/2, v = (a-b)/2
  Particular<S> p0;
  ParticularCoeffs<S> pk;  ///< particular_coeffs(c), once per flow

  IPFlow(const IPConstants<S>& cst, const S& th0, const S& om0, const S& clock0)
      : IPFlow(cst, th0, om0, clock0, ip_particular(cst, clock0)) {}
  /// The same with the particular solution at the start given (ip_particular(cst, clock0)), for
  /// callers that keep it per parameter set.
  IPFlow(const IPConstants<S>& cst, const S& th0, const S& om0, const S& clock0, const Particular<S>& p_start)
      : c(cst), theta0(th0), omega0(om0), t0(clock0), p0(p_start), pk(particular_coeffs(cst)) {
    a = theta0 - p0.p;
    b = (omega0 - p0.dp) / c.k;
    const S two = Math<S>::from_int(2);
    u = (a + b) / two;
    v = (a - b) / two;
  }

  FlowState<S> at(const S& t) const {
    using M = Math<S>;
    FlowState<S> s;
    M::sinhcosh(c.k * t, s.sh, s.ch);
    Particular<S> q = particular_at(t0 + t);
    S hom = a * s.ch + b * s.sh;           // homogeneous part of theta
    S dhom = c.k * (a * s.sh + b * s.ch);  // its derivative
    s.theta = hom + q.p;
    s.omega = dhom + q.dp;
    s.alpha = c.k2 * hom + q.ddp;
    s.dp = q.dp;
    s.ddp = q.ddp;
    return s;
  }

  /// The same state (the same real function of t) with the homogeneous part in exponential form
  /// u E + v / E, E = e^{kt}. Along a walking step the growing amplitude u is small while a and b
  /// are not (a cosh(kt) and b sinh(kt) both ~ 15 while theta ~ 0.1), so this form avoids their
  /// cancellation: ~2 digits in double, and in interval arithmetic over a time interval the
  /// dependency overestimation ~ (|a| + |b|) / |a + b| of enclosing the two terms independently.
  /// e^{-kt} is enclosed as 1 / [e^{kt}] (a monotone function: exact range from one exp).
  FlowState<S> at_exp(const S& t) const {
    const S E = Math<S>::exp(c.k * t);
    const S Ei = Math<S>::from_int(1) / E;
    return from_exp(t, E, Ei, particular_at(t0 + t));
  }

  /// The particular solution at clock time tau (with the flow's coefficients).
  Particular<S> particular_at(const S& tau) const {
    S s1, c1, s2, c2;
    Math<S>::sincos(c.W1 * tau + c.phi, s1, c1);
    Math<S>::sincos(c.W2 * tau, s2, c2);
    return ip_particular_sc(pk, s1, c1, s2, c2);
  }

  /// at_exp from given enclosures E of e^{kt}, Ei of e^{-kt} and q of the particular solution at
  /// t0 + t (for callers that march these incrementally).
  FlowState<S> from_exp(const S& /*t*/, const S& E, const S& Ei, const Particular<S>& q) const {
    FlowState<S> s;
    const S two = Math<S>::from_int(2);
    const S uE = u * E, vEi = v * Ei;
    s.ch = (E + Ei) / two;
    s.sh = (E - Ei) / two;
    const S hom = uE + vEi, dhom = c.k * (uE - vEi);
    s.theta = hom + q.p;
    s.omega = dhom + q.dp;
    s.alpha = c.k2 * hom + q.ddp;
    s.dp = q.dp;
    s.ddp = q.ddp;
    return s;
  }

  // ---- partial derivatives of (theta, omega) at time t ----
  /// d/d omega0: (sinh(kt)/k, cosh(kt)).
  static void d_omega0(const IPConstants<S>& c, const FlowState<S>& s, S& dtheta, S& domega) {
    dtheta = s.sh / c.k;
    domega = s.ch;
  }
  /// d/d theta0: (cosh(kt), k sinh(kt)).
  static void d_theta0(const IPConstants<S>& c, const FlowState<S>& s, S& dtheta, S& domega) {
    dtheta = s.ch;
    domega = c.k * s.sh;
  }
  /// d/dA, d/dB, d/dphi at fixed k, W, theta0, omega0 (the forcing enters only through p).
  void d_forcing(const S& t, const FlowState<S>& s, S& th_A, S& om_A, S& th_B, S& om_B, S& th_phi,
                 S& om_phi) const {
    Particular<S> q = particular_at(t0 + t);
    S one = Math<S>::from_int(1);
    auto combine = [&](const S& P0, const S& dP0, const S& Pt, const S& dPt, S& th, S& om) {
      th = -P0 * s.ch - dP0 * s.sh / c.k + Pt;
      om = -P0 * c.k * s.sh - dP0 * s.ch + dPt;
    };
    combine(-one / c.k2 - p0.s1 / c.D1, -c.W1 * p0.c1 / c.D1, -one / c.k2 - q.s1 / c.D1,
            -c.W1 * q.c1 / c.D1, th_A, om_A);
    combine(one / c.k2 + p0.s2 / c.D2, c.W2 * p0.c2 / c.D2, one / c.k2 + q.s2 / c.D2,
            c.W2 * q.c2 / c.D2, th_B, om_B);
    combine(-c.A * p0.c1 / c.D1, c.A * c.W1 * p0.s1 / c.D1, -c.A * q.c1 / c.D1,
            c.A * c.W1 * q.s1 / c.D1, th_phi, om_phi);
  }
};

/// The step map's implicit-function quantities at a known reset time T (generic; in interval
/// arithmetic with an enclosure of T these are enclosures):
///   f(w)   = omega(T) cos(theta_h)
///   T'(w)  = -(dtheta/dw)/omega(T) = -sinh(kT)/(k omega(T))
///   f'(w)  = cos(theta_h) [cosh(kT) + alpha(T) T'(w)]
template <class S>
struct MapJet {
  S T, f, dT_dw, df_dw;
  FlowState<S> at_T;
};

template <class S>
MapJet<S> ip_map_jet(const IPConstants<S>& c, const S& w, const S& T) {
  IPFlow<S> fl(c, -c.theta_reset, w, Math<S>::from_int(0));
  MapJet<S> j;
  j.T = T;
  j.at_T = fl.at(T);
  j.f = j.at_T.omega * c.cos_th;
  j.dT_dw = -j.at_T.sh / (c.k * j.at_T.omega);
  j.df_dw = c.cos_th * (j.at_T.ch + j.at_T.alpha * j.dT_dw);
  return j;
}

/// The IP boundary value problem theta(0) = theta0, theta(T) = theta_T in closed form (the flow is
/// affine in omega0 with slope dtheta/domega0 = sinh(kT)/k):
///   omega0 = (theta_T - theta(T; omega0 = 0)) k / sinh(kT).
/// Closed-form solution, generic in S (double, intervals): omega0, omega(T), |omega0| - |omega(T)|.
template <class S>
struct IPBvpClosed {
  S omega0, omegaT, speed_diff, sinh_kT;
};

template <class S>
IPBvpClosed<S> ip_bvp_closed_form(const IPConstants<S>& c, const S& theta0, const S& theta_T, const S& T) {
  using M = Math<S>;
  S zero = M::from_int(0);
  IPFlow<S> free_flow(c, theta0, zero, zero);  // omega0 = 0
  FlowState<S> s = free_flow.at(T);
  S dth, dom;
  IPFlow<S>::d_omega0(c, s, dth, dom);  // (sinh(kT)/k, cosh(kT)): the flow is affine in omega0
  IPBvpClosed<S> r;
  r.sinh_kT = s.sh;
  r.omega0 = (theta_T - s.theta) / dth;
  r.omegaT = s.omega + r.omega0 * dom;
  r.speed_diff = M::abs(r.omega0) - M::abs(r.omegaT);
  return r;
}

/// The vector field of the IP on the state (theta, omega) for a numerical integrator, with or
/// without the small-angle approximation (the nonlinear IP of Eq. (10): (g/l) sin(theta)),, time-dependent through the forcing
/// (clock restarted at each step). `linear` = the small-angle field (g/l) theta of the closed
/// form, for checking the integrator against it.
template <class I>
struct IPVectorField {
  IPConstants<I> c;
  bool linear = false;
  template <class S>
  void operator()(const S& t, const std::array<S, 2>& x, std::array<S, 2>& dx) const {
    dx[0] = x[1];
    dx[1] = accel(t, x[0], c.phi);
  }
  /// theta'' at (t, theta) for the phase phi: the constant c.phi, or a state variable of type S
  /// (the phase-augmented field of the rigorous cascade, nonlinear_step.cpp).
  template <class S, class P>
  S accel(const S& t, const S& theta, const P& phi) const {
    using M = Math<S>;
    const S s1 = M::sin(t * c.W1 + phi);
    const S s2 = M::sin(t * c.W2);
    const S g = linear ? theta : M::sin(theta);
    // A (s1 + 1) - B (s2 + 1) = A s1 - B s2 + (A - B)
    return g * c.k2 + s1 * c.A - s2 * c.B + c.c;
  }
};

}  // namespace fog
