// fog -- command-line front end of the freezing-of-gait toolkit. `fog --help` lists subcommands.
#include <cstdio>
#include <iostream>

#include "cli.hpp"

namespace fog::cli {

std::vector<CommandSpec>& registry() {
  static std::vector<CommandSpec> r;
  return r;
}

namespace {
struct Reader {
  Value* v;
};
}  // namespace

void add_value(CLI::App& app, const std::string& flag, Value& v, const std::string& help) {
  std::string name = flag;
  app.add_option_function<std::string>(
         flag,
         [&v, name](const std::string& s) {
           try {
             v = Value(s);
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError(name, e.what());
           }
         },
         help)
      ->default_str(v.text())
      ->type_name("NUM");
}

void add_ip_params(CLI::App& app, IPParams& p) {
  add_value(app, "--g", p.g, "gravity g, m/s^2, in (0, 1000]");
  add_value(app, "--l", p.l, "leg length l, m, in (0, 100]");
  add_value(app, "--m", p.m, "body mass m, kg, in (0, 1e6] ([reading]: unstated in the paper)");
  add_value(app, "--theta-reset", p.theta_reset, "heel-strike angle theta_reset, rad, in [-1, 0)");
  add_value(app, "--f1", p.f1, "leading-leg torque frequency f1, Hz, in (0, 1000]");
  add_value(app, "--f2", p.f2, "push-off force frequency f2, Hz, in (0, 1000]");
  add_value(app, "--tau-l", p.tau_l, "leading-leg plantar-flexor torque amplitude tau_l, N m, in [0, 1e6]");
  add_value(app, "--tau-r", p.tau_r, "ankle push-off force amplitude tau_r, N, in [0, 1e6]");
  add_value(app, "--phi", p.phi, "phase phi of the leading-leg torque, rad (decimal or e.g. -pi/2)");
  app.add_option_function<std::string>(
         "--hip-rule", [&p](const std::string& s) { p.hip_rule = parse_hip_angle_rule(s); },
         "theta_h rule: twice_step (2|theta_reset|), fixed (--theta-h), actual_at_strike (biped)")
      ->default_str(to_string(p.hip_rule))
      ->check(CLI::IsMember({"twice_step", "fixed", "actual_at_strike"}));
  add_value(app, "--theta-h", p.theta_h, "hip angle theta_h, rad, used with --hip-rule fixed, in [0, 1.5]");
  app.add_option_function<std::string>(
         "--clock", [&p](const std::string& s) { p.clock = parse_forcing_clock(s); },
         "forcing clock: per_step (restart at heel strike; the map's) or global")
      ->default_str(to_string(p.clock))
      ->check(CLI::IsMember({"per_step", "global"}));
}

void add_biped_params(CLI::App& app, BipedParams& p) {
  add_ip_params(app, p.ip);
  add_value(app, "--omega2-0", p.omega2_0, "swing-leg angular velocity restored at heel strike, rad/s");
  app.add_option_function<std::string>(
         "--swing-angle", [&p](const std::string& s) { p.swing = parse_swing_angle(s); },
         "swing angle convention: inertial (Eqs. 15-16 as printed) or relative")
      ->default_str(to_string(p.swing))
      ->check(CLI::IsMember({"inertial", "relative"}));
}

CLI::Option* add_finite(CLI::App& app, const std::string& flag, double& x, const std::string& help) {
  std::string name = flag;
  return app.add_option_function<std::string>(
                flag,
                [&x, name](const std::string& s) {
                  try {
                    x = Value(s).approx();
                  } catch (const std::invalid_argument& e) {
                    throw CLI::ValidationError(name, e.what());
                  }
                },
                help)
      ->default_str(fmt_double(x))
      ->type_name("NUM");
}

std::string json_number(double x) {
  if (!std::isfinite(x)) throw Failure("internal error: non-finite number in output");
  return fmt_double(x);
}

}  // namespace fog::cli

int main(int argc, char** argv) {
  using namespace fog::cli;
  CLI::App app{"fog: freezing-of-gait model toolkit (forced inverted pendulum and biped).\n"
               "Parameters default to ../shared/MODEL.md; every subcommand has --help."};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, Runner>> subs;
  for (auto& spec : registry()) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    subs.emplace_back(sub, spec.setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fog: error: %s\n", e.what());
    return 2;
  } catch (const fog::ParamError& e) {
    std::fprintf(stderr, "fog: error: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fog: error: %s\n", e.what());
    return 2;
  }
  try {
    for (auto& [sub, run] : subs)
      if (sub->parsed()) return run();
  } catch (const fog::ParamError& e) {
    std::fprintf(stderr, "fog: error: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fog: error: %s\n", e.what());
    return 2;
  } catch (const Failure& e) {
    std::fprintf(stderr, "fog: failed: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fog: internal error: %s\n", e.what());
    return 3;
  }
  return 2;
}
