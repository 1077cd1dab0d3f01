// fog/params.hpp -- validated parameter sets of the inverted pendulum (IP) and biped models.
//
// Defaults and readings follow docs/MODEL.md. Every reading where the paper is ambiguous
// is a named enum, never a buried constant.
#pragma once

#include <string>

#include "fog/step_model.hpp"
#include "fog/value.hpp"

namespace fog {

/// How the forcing clock behaves across heel strikes (docs/MODEL.md, "Time-domain simulation").
enum class ForcingClock {
  per_step,  ///< restarts at t = 0 at every heel strike (the step map's clock; default)
  global,    ///< t runs on across steps
};

/// How the hip angle theta_h (push-off geometry and reset factor cos theta_h) is chosen.
enum class HipAngleRule {
  twice_step,     ///< theta_h = 2 |theta_reset| (isosceles triangle; default)
  fixed,          ///< theta_h = the value given explicitly (--theta-h)
  actual_at_strike,  ///< biped only: the actual angle between the legs at heel strike (reset factor);
                     ///< push-off geometry still uses 2 |theta_reset|
};

/// Biped swing-leg angle convention (docs/MODEL.md, "Biped model").
enum class SwingAngle {
  inertial,  ///< theta2 w.r.t. the vertical, Eqs. (15)-(16) as printed; heel strike theta1 + theta2 = 0 (default)
  relative,  ///< theta2 relative to the stance leg: inertial swing angle = theta1 + theta2;
             ///< heel strike 2 theta1 + theta2 = 0, and the swing equation acts on theta1 + theta2
};

std::string to_string(ForcingClock c);
std::string to_string(HipAngleRule r);
std::string to_string(SwingAngle s);
ForcingClock parse_forcing_clock(const std::string& s);
HipAngleRule parse_hip_angle_rule(const std::string& s);
SwingAngle parse_swing_angle(const std::string& s);

/// Parameters of the forced inverted pendulum, Eqs. (19)-(22). All values are exact `Value`s.
struct IPParams {
  Value g = "9.8";            ///< gravity, m/s^2
  Value l = "0.6";            ///< leg length, m
  Value m = "70";             ///< body mass, kg ([reading]: not stated in the paper)
  Value theta_reset = "-0.1"; ///< stance angle at heel strike, rad (< 0)
  Value f1 = "1";             ///< leading-leg torque frequency, Hz
  Value f2 = "1";             ///< push-off force frequency, Hz
  Value tau_l = "5";          ///< premature plantar-flexor torque amplitude, N m (>= 0)
  Value tau_r = "35";         ///< ankle push-off force amplitude, N (>= 0)
  Value phi = "-pi/2";        ///< phase of the leading-leg torque, rad
  HipAngleRule hip_rule = HipAngleRule::twice_step;
  Value theta_h = "0.2";      ///< used only with HipAngleRule::fixed
  ForcingClock clock = ForcingClock::per_step;

  /// Throws ParamError naming the first invalid parameter and its allowed range.
  void validate() const;
  /// theta_h as a double, according to hip_rule (actual_at_strike falls back to twice_step).
  double theta_h_approx() const;
};

/// Parameters of the simplified biped, Eqs. (15)-(16), on top of the stance-leg (IP) parameters.
struct BipedParams {
  IPParams ip;                     ///< stance leg: g, l, m, forcing, theta_reset (push-off geometry)
  Value omega2_0 = "1";            ///< swing-leg angular velocity restored at every heel strike, rad/s
  SwingAngle swing = SwingAngle::inertial;
  /// Stance equation: small_angle = the paper's omega1' = (g/l) theta1 + Gamma (Eq. 15 as
  /// printed); nonlinear = (g/l) sin(theta1) + Gamma (the IP's Eq. 10; the swing equation stays
  /// as printed).
  StepModel stance = StepModel::small_angle;
  void validate() const;
};

}  // namespace fog
