// fog -- command-line front end of the freezing-of-gait toolkit. `fog --help` lists subcommands.
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "fog/cli_flags.hpp"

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
  flags::add_value_flag(app, flag, v, help);
}

void add_ip_params(CLI::App& app, IPParams& p) {
  flags::add_ip_flags(app, p, "theta_h rule: twice_step (2|theta_reset|), fixed (--theta-h), actual_at_strike (biped)",
                      "forcing clock: per_step (restart at heel strike; the map's) or global");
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
  return flags::add_parsed_flag(app, flag, [&x](const std::string& s) { x = Value(s).approx(); }, help)
      ->default_str(fmt_double(x));
}

std::string json_number(double x) {
  if (!std::isfinite(x)) throw Failure("internal error: non-finite number in output");
  return fmt_double(x);
}

}  // namespace fog::cli

int main(int argc, char** argv) {
  using namespace fog::cli;
  CLI::App app{"fog: freezing-of-gait model toolkit (forced inverted pendulum and biped).\n"
               "Parameters default to docs/MODEL.md; every subcommand has --help."};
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
