// fog/cli_flags.hpp -- command-line flags of the model parameters, shared by the `fog` program
// (apps/fog) and the proof executables (proofs/common/ip_flags.hpp). Header-only, CLI11; no
// fog_explore code (proofs include it).
//
//   fog::flags::add_value_flag(app, "--tau-l", p.tau_l, "...");   // exact Value (decimal, -pi/2, ...)
//   fog::flags::add_ip_flags(app, p, hip_rule_help, clock_help);  // every IP parameter flag
//
// A value given as text is kept exactly (fog::Value): "0.1" is enclosed by rigorous code, never
// rounded here. A value that does not parse is a CLI::ValidationError naming the flag.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "fog/params.hpp"
#include "fog/step_map.hpp"
#include "fog/value.hpp"

namespace fog::flags {

/// Adds a string flag whose text is parsed by set(text); a std::invalid_argument from set (bad
/// number) becomes a CLI::ValidationError naming the flag. Returns the option (type name NUM).
template <class Set>
CLI::Option* add_parsed_flag(CLI::App& app, const std::string& flag, Set set, const std::string& help) {
  std::string name = flag;
  return app
      .add_option_function<std::string>(
          flag,
          [set, name](const std::string& s) {
            try {
              set(s);
            } catch (const std::invalid_argument& e) {
              throw CLI::ValidationError(name, e.what());
            }
          },
          help)
      ->type_name("NUM");
}

/// Adds a flag holding an exact Value (decimal, hex float, or multiple of pi such as -pi/2),
/// default (the current v) shown in --help.
inline CLI::Option* add_value_flag(CLI::App& app, const std::string& flag, Value& v, const std::string& help) {
  return add_parsed_flag(app, flag, [&v](const std::string& s) { v = Value(s); }, help)->default_str(v.text());
}

/// Optional Value flag (no default): set only when given.
inline CLI::Option* add_optional_value_flag(CLI::App& app, const std::string& flag, std::optional<Value>& v,
                                            const std::string& help) {
  return add_parsed_flag(app, flag, [&v](const std::string& s) { v = Value(s); }, help);
}

/// Every IP parameter flag (--g --l --m --theta-reset --f1 --f2 --tau-l --tau-r --phi --hip-rule
/// --theta-h --clock), bound to p (defaults kept). The help of --hip-rule and --clock is the
/// caller's (which readings it uses). Call p.validate() after parsing.
inline void add_ip_flags(CLI::App& app, IPParams& p, const std::string& hip_rule_help, const std::string& clock_help) {
  add_value_flag(app, "--g", p.g, "gravity g, m/s^2, in (0, 1000]");
  add_value_flag(app, "--l", p.l, "leg length l, m, in (0, 100]");
  add_value_flag(app, "--m", p.m, "body mass m, kg, in (0, 1e6] ([reading]: unstated in the paper)");
  add_value_flag(app, "--theta-reset", p.theta_reset, "heel-strike angle theta_reset, rad, in [-1, 0)");
  add_value_flag(app, "--f1", p.f1, "leading-leg torque frequency f1, Hz, in (0, 1000]");
  add_value_flag(app, "--f2", p.f2, "push-off force frequency f2, Hz, in (0, 1000]");
  add_value_flag(app, "--tau-l", p.tau_l, "leading-leg plantar-flexor torque amplitude tau_l, N m, in [0, 1e6]");
  add_value_flag(app, "--tau-r", p.tau_r, "ankle push-off force amplitude tau_r, N, in [0, 1e6]");
  add_value_flag(app, "--phi", p.phi, "phase phi of the leading-leg torque, rad (decimal or e.g. -pi/2)");
  app.add_option_function<std::string>(
         "--hip-rule", [&p](const std::string& s) { p.hip_rule = parse_hip_angle_rule(s); }, hip_rule_help)
      ->default_str(to_string(p.hip_rule))
      ->check(CLI::IsMember({"twice_step", "fixed", "actual_at_strike"}));
  add_value_flag(app, "--theta-h", p.theta_h, "hip angle theta_h, rad, used with --hip-rule fixed, in [0, 1.5]");
  app.add_option_function<std::string>(
         "--clock", [&p](const std::string& s) { p.clock = parse_forcing_clock(s); }, clock_help)
      ->default_str(to_string(p.clock))
      ->check(CLI::IsMember({"per_step", "global"}));
}

/// --model ip|ip-nonlinear: the stance equation of the step map (StepOptions::model).
inline void add_model_flag(CLI::App& app, StepModel& m) {
  app.add_option_function<std::string>(
         "--model", [&m](const std::string& s) { m = parse_step_model(s); },
         "stance equation: ip (small angles, Eq. 11, closed form) or ip-nonlinear (sin theta, Eq. 10, Taylor integration)")
      ->default_str(to_string(m))
      ->check(CLI::IsMember({"ip", "ip-nonlinear"}));
}

/// --stance-model for the biped (whose --model, where there is one, names the biped itself): the
/// stance leg's equation, ip (the paper's small-angle Eq. 15) or ip-nonlinear (sin theta1).
inline void add_stance_model_flag(CLI::App& app, StepModel& m) {
  app.add_option_function<std::string>(
         "--stance-model", [&m](const std::string& s) { m = parse_step_model(s); },
         "biped stance equation: ip (omega1' = (g/l) theta1 + Gamma, Eq. 15 as printed) or ip-nonlinear "
         "((g/l) sin theta1 + Gamma); the swing equation is the printed one in both")
      ->default_str(to_string(m))
      ->check(CLI::IsMember({"ip", "ip-nonlinear"}));
}

}  // namespace fog::flags
