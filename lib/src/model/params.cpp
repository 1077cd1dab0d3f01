#include "fog/params.hpp"

#include <cmath>
#include <limits>

namespace fog {

std::string to_string(ForcingClock c) { return c == ForcingClock::per_step ? "per_step" : "global"; }
std::string to_string(HipAngleRule r) {
  switch (r) {
    case HipAngleRule::twice_step: return "twice_step";
    case HipAngleRule::fixed: return "fixed";
    case HipAngleRule::actual_at_strike: return "actual_at_strike";
  }
  return "?";
}
std::string to_string(SwingAngle s) { return s == SwingAngle::inertial ? "inertial" : "relative"; }

ForcingClock parse_forcing_clock(const std::string& s) {
  if (s == "per_step") return ForcingClock::per_step;
  if (s == "global") return ForcingClock::global;
  throw ParamError("clock", "one of {per_step, global}", s);
}
HipAngleRule parse_hip_angle_rule(const std::string& s) {
  if (s == "twice_step") return HipAngleRule::twice_step;
  if (s == "fixed") return HipAngleRule::fixed;
  if (s == "actual_at_strike") return HipAngleRule::actual_at_strike;
  throw ParamError("hip-rule", "one of {twice_step, fixed, actual_at_strike}", s);
}
SwingAngle parse_swing_angle(const std::string& s) {
  if (s == "inertial") return SwingAngle::inertial;
  if (s == "relative") return SwingAngle::relative;
  throw ParamError("swing-angle", "one of {inertial, relative}", s);
}

namespace {
void check(const char* name, const Value& v, double lo, bool lo_open, double hi, bool hi_open,
           const std::string& allowed) {
  // decided on the exact number the text denotes (Value::compare), not on its rounded double
  double x = v.approx();
  int cl = v.compare(lo), ch = v.compare(hi);
  bool ok = std::isfinite(x) && (lo_open ? cl > 0 : cl >= 0) && (hi_open ? ch < 0 : ch <= 0);
  if (!ok) throw ParamError(name, allowed, v.text());
}
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

void IPParams::validate() const {
  check("g", g, 0, true, 1e3, false, "(0, 1000] m/s^2");
  check("l", l, 0, true, 100, false, "(0, 100] m");
  check("m", m, 0, true, 1e6, false, "(0, 1e6] kg");
  check("theta-reset", theta_reset, -1.0, false, 0, true, "[-1, 0) rad");
  check("f1", f1, 0, true, 1e3, false, "(0, 1000] Hz");
  check("f2", f2, 0, true, 1e3, false, "(0, 1000] Hz");
  check("tau-l", tau_l, 0, false, 1e6, false, "[0, 1e6] N m");
  check("tau-r", tau_r, 0, false, 1e6, false, "[0, 1e6] N");
  check("phi", phi, -1e3, false, 1e3, false, "[-1000, 1000] rad");
  if (hip_rule == HipAngleRule::fixed) check("theta-h", theta_h, 0, false, 1.5, false, "[0, 1.5] rad");
  (void)inf;
}

double IPParams::theta_h_approx() const {
  if (hip_rule == HipAngleRule::fixed) return theta_h.approx();
  return 2.0 * std::fabs(theta_reset.approx());
}

void BipedParams::validate() const {
  ip.validate();
  check("omega2-0", omega2_0, -100, false, 100, false, "[-100, 100] rad/s");
}

}  // namespace fog
