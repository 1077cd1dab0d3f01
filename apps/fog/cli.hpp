// cli.hpp -- subcommand registry and shared flags of the `fog` program.
//
// A subcommand lives in its own cmd_<name>.cpp and registers itself:
//   static fog::cli::Registrar reg("step", "one map step", [](CLI::App& sub) {
//     auto opts = std::make_shared<Opts>();  ... add flags to sub ...
//     return [opts]() -> int { ... run, print, return exit code ... };
//   });
// Errors: throw fog::ParamError (bad parameter value, exit 2), CLI11 errors (bad flags, exit 2),
// fog::cli::Failure (the computation could not be done, exit 1), anything else (exit 3).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fog/io.hpp"
#include "fog/params.hpp"

namespace fog::cli {

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App&)>;

struct CommandSpec {
  std::string name, description;
  Setup setup;
};
std::vector<CommandSpec>& registry();

struct Registrar {
  Registrar(std::string name, std::string description, Setup setup) {
    registry().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

/// A computation that could not be carried out (exit code 1).
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Adds a flag holding an exact Value (decimal or multiple of pi), default shown in --help.
void add_value(CLI::App& app, const std::string& flag, Value& v, const std::string& help);
/// Adds every IP parameter (--g --l --m --theta-reset --f1 --f2 --tau-l --tau-r --phi
/// --hip-rule --theta-h --clock) with the defaults already in `p`.
void add_ip_params(CLI::App& app, IPParams& p);
/// IP flags plus --omega2-0 --swing-angle.
void add_biped_params(CLI::App& app, BipedParams& p);

/// A finite double flag; non-finite input is rejected with the flag named.
CLI::Option* add_finite(CLI::App& app, const std::string& flag, double& x, const std::string& help);

/// JSON helpers: number that is never NaN (throws Failure if it were).
std::string json_number(double x);

}  // namespace fog::cli
