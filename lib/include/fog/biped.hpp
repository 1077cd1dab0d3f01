// fog/biped.hpp -- the simplified biped of Eqs. (15)-(16): vector field, heel-strike surface, reset.
//
// State x = (theta1, theta2, omega1, omega2); massless swing leg (m2 -> 0), small angles:
//   theta1' = omega1,  theta2' = omega2
//   omega1' = (g/l) theta1 + Gamma(t)                     (the IP stance equation; with
//             stance = StepModel::nonlinear (g/l) sin(theta1) + Gamma(t), as the IP's Eq. 10)
//   omega2' = -(g - l omega1^2) psi / l                   psi = swing angle w.r.t. the vertical
//   heel strike: g_reset(x) = 0 with theta1 < 0, reached from g_reset > 0
//   Delta(x) = (-theta1, -theta2, omega1 cos(theta_h), omega2^0)
// SwingAngle::inertial (default, as printed): psi = theta2, g_reset = theta1 + theta2.
// SwingAngle::relative: theta2 is measured from the stance leg, psi = theta1 + theta2 and the
//   legs are symmetric about the vertical at heel strike: g_reset = theta1 + psi = 2 theta1 + theta2.
// HipAngleRule::actual_at_strike: the reset factor uses the actual angle between the legs at
//   heel strike, |theta1 - psi| (push-off geometry keeps 2 |theta_reset|).
// Generic over the scalar type like the IP model (Math<S> only, no branches on S values).
#pragma once

#include <array>

#include "fog/ip_model.hpp"

namespace fog {

template <class S>
using BipedState = std::array<S, 4>;  ///< (theta1, theta2, omega1, omega2)

template <class S>
struct BipedConstants {
  IPConstants<S> ip;
  S g, l;
  S omega2_0;
  SwingAngle swing = SwingAngle::inertial;
  HipAngleRule hip_rule = HipAngleRule::twice_step;
  StepModel stance = StepModel::small_angle;
};

template <class S>
BipedConstants<S> biped_constants(const BipedParams& p) {
  BipedConstants<S> c;
  IPRaw<S> raw = ip_raw<S>(p.ip);
  c.ip = ip_constants(raw);
  c.g = raw.g;
  c.l = raw.l;
  c.omega2_0 = Math<S>::from_value(p.omega2_0);
  c.swing = p.swing;
  c.hip_rule = p.ip.hip_rule;
  c.stance = p.stance;
  return c;
}

static_assert(sizeof(BipedConstants<double>) == sizeof(IPConstants<double>) + 3 * sizeof(double) + 4 * sizeof(int),
              "BipedConstants gained a field: extend map_biped_constants");

/// BipedConstants<T> with every scalar field fn(field) (the one place listing the fields).
template <class S, class Fn>
auto map_biped_constants(const BipedConstants<S>& c, Fn fn) -> BipedConstants<decltype(fn(c.g))> {
  BipedConstants<decltype(fn(c.g))> d;
  d.ip = map_constants(c.ip, fn);
  d.g = fn(c.g);
  d.l = fn(c.l);
  d.omega2_0 = fn(c.omega2_0);
  d.swing = c.swing;
  d.hip_rule = c.hip_rule;
  d.stance = c.stance;
  return d;
}

/// Swing-leg angle w.r.t. the vertical.
template <class S>
S biped_swing_inertial(const BipedConstants<S>& c, const BipedState<S>& x) {
  return c.swing == SwingAngle::inertial ? x[1] : S(x[0] + x[1]);
}

/// Vector field with the forcing value Gamma = Gamma(t) given (callers that march the forcing).
template <class S>
BipedState<S> biped_field_forced(const BipedConstants<S>& c, const S& Gamma, const BipedState<S>& x) {
  S psi = biped_swing_inertial(c, x);
  S psi_dd = -(c.g - c.l * x[2] * x[2]) * psi / c.l;
  S om1_d = c.ip.k2 * (c.stance == StepModel::nonlinear ? Math<S>::sin(x[0]) : x[0]) + Gamma;
  BipedState<S> d;
  d[0] = x[2];
  d[1] = x[3];
  d[2] = om1_d;
  // inertial: theta2'' = psi''; relative: theta2 = psi - theta1, so theta2'' = psi'' - theta1''
  d[3] = c.swing == SwingAngle::inertial ? psi_dd : S(psi_dd - om1_d);
  return d;
}

/// Vector field at clock time t (t measured on the forcing clock).
template <class S>
BipedState<S> biped_field(const BipedConstants<S>& c, const S& t, const BipedState<S>& x) {
  return biped_field_forced(c, ip_forcing(c.ip, t), x);
}

/// Heel-strike function g_reset: a heel strike is a crossing from > 0 to <= 0 with theta1 < 0.
template <class S>
S biped_reset_function(const BipedConstants<S>& c, const BipedState<S>& x) {
  return x[0] + biped_swing_inertial(c, x);
}

/// Reset map Delta at heel strike.
template <class S>
BipedState<S> biped_reset(const BipedConstants<S>& c, const BipedState<S>& x) {
  using M = Math<S>;
  S cos_h = c.ip.cos_th;
  if (c.hip_rule == HipAngleRule::actual_at_strike) {
    S psi = biped_swing_inertial(c, x);
    cos_h = M::cos(M::abs(x[0] - psi));
  }
  BipedState<S> y;
  y[0] = -x[0];
  y[1] = -x[1];
  y[2] = x[2] * cos_h;
  y[3] = c.omega2_0;
  return y;
}

}  // namespace fog
