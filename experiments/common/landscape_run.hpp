// experiments/common/landscape_run.hpp -- shared command line and driver of the (tau_l, tau_r)
// landscape experiments (fig06_biped_landscapes, fig08_ip_landscapes): the grid flags, the
// --threads check, one sweep run with its summary line, the walking-time panels of the chosen
// clocks. Header-only (experiments/CMakeLists.txt makes one executable per experiments/*.cpp).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>

#include "run_main.hpp"
#include "fog/bvp.hpp"
#include "fog/params.hpp"
#include "fog/sweep.hpp"
#include "fog/value.hpp"

namespace fog::experiments {

/// --n-tau-l --n-tau-r --tau-l-min --tau-l-max --tau-r-min --tau-r-max, bound to g (defaults kept).
inline void add_landscape_grid_flags(CLI::App& app, LandscapeGrid& g) {
  app.add_option("--n-tau-l", g.n_tau_l, "tau_l values")->capture_default_str();
  app.add_option("--n-tau-r", g.n_tau_r, "tau_r values")->capture_default_str();
  app.add_option("--tau-l-min", g.tau_l_min, "N m")->capture_default_str();
  app.add_option("--tau-l-max", g.tau_l_max, "N m ([reading])")->capture_default_str();
  app.add_option("--tau-r-min", g.tau_r_min, "N")->capture_default_str();
  app.add_option("--tau-r-max", g.tau_r_max, "N ([reading])")->capture_default_str();
}

/// Runs one sweep into path (atomic, checkpointed, resumable; fog::sweep::run_sweep) and prints
/// "<path>: N points (R resumed) in S s on T threads" to stderr. ParamError on a bad thread count.
inline void run_landscape_sweep(sweep::SweepSpec s, const std::string& path, int threads, bool quiet) {
  if (threads < 0 || threads > 4096) throw ParamError("threads", "[0, 4096]", std::to_string(threads));
  s.output = path;
  s.threads = threads;
  s.progress = !quiet;
  sweep::SweepReport r = sweep::run_sweep(s);
  std::fprintf(stderr, "%s: %ld points (%ld resumed) in %.2f s on %d threads\n", path.c_str(), r.total, r.resumed,
               r.seconds, r.threads);
}

/// Panel A: the walking-time sweep for each forcing clock selected by clock ("both", "per_step" or
/// "global"), into <prefix><clock>.csv. Leaves job.p.ip.clock at the last clock run.
inline void run_walking_panels(LandscapeJob& job, const std::string& clock, const std::string& prefix, int threads,
                               bool quiet) {
  for (const char* ck : {"per_step", "global"}) {
    if (clock != "both" && clock != ck) continue;
    job.p.ip.clock = parse_forcing_clock(ck);
    run_landscape_sweep(walking_time_sweep(job), prefix + ck + ".csv", threads, quiet);
  }
}

}  // namespace fog::experiments
