// fig14_period3 -- Fig. 14: period-3 orbits and the stable period-3 region in the (tau_l, tau_r)
// plane (phi = -pi/2, omega0 = -0.4, theta_reset = -0.1). Per grid point: least-period-3 roots of
// f^3(x) = x on a w grid and how many are stable (|(f^3)'| < 1), period-1 roots, and the
// attractor reached from w0 = -0.4. Sharded/checkpointed like every sweep (fog/sweep.hpp).
// Writes <out-dir>/fig14_period3.csv; plot: paper/plot_fig14.py.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "fog/dynamics_runs.hpp"
#include "fog/io.hpp"

int main(int argc, char** argv) {
  using namespace fog;
  CLI::App app{"Fig. 14: stable period-3 region in the (tau_l, tau_r) plane"};
  dyn::Period3Config cfg;
  cfg.base.phi = "-pi/2";
  cfg.w_steps = 500;
  std::string out_dir = ".", shard = "0/1", checkpoint;
  int threads = 0;
  bool quiet = false;
  app.add_option("--out-dir", out_dir, "directory for the CSV file")->capture_default_str();
  app.add_option("--tl-steps", cfg.tau_l.steps, "tau_l grid points over [0, 8]")->capture_default_str();
  app.add_option("--tr-steps", cfg.tau_r.steps, "tau_r grid points over [20, 60]")->capture_default_str();
  app.add_option("--threads", threads, "threads (0 = all cores)")->capture_default_str();
  app.add_option("--shard", shard, "compute shard i/N only")->capture_default_str();
  app.add_option("--checkpoint", checkpoint, "checkpoint path (default <csv>.ckpt)");
  app.add_flag("-q,--quiet", quiet, "no progress");
  CLI11_PARSE(app, argc, argv);
  try {
    sweep::SweepSpec s = dyn::period3_spec(cfg, "fig14_period3");
    s.shard = sweep::parse_shard(shard);
    s.threads = threads;
    s.checkpoint = checkpoint;
    s.progress = !quiet;
    s.output = out_dir + "/fig14_period3" + (s.shard.count > 1 ? ".shard" + std::to_string(s.shard.index) : "") + ".csv";
    sweep::SweepReport rep = sweep::run_sweep(s);
    std::fprintf(stderr, "fig14: %ld grid points in %.2f s wall -> %s\n", rep.total, rep.seconds, s.output.c_str());
  } catch (const ParamError& e) {
    std::fprintf(stderr, "fig14_period3: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fig14_period3: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
