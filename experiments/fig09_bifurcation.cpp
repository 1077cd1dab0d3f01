// fig09_bifurcation -- Fig. 9: orbit diagram of the IP map over phi in [-2 pi, 0]
// (w0 = -0.433, tau_l = 5, tau_r = 35, 500 iterations, last 50 kept), with period, freezing,
// Lyapunov exponent and regime per phi, and the regime runs (walking / chaotic / freezing).
// Writes <out-dir>/fig09_bifurcation.csv and fig09_regions.csv; plot: paper/plot_fig09.py.
// Same computation as `fog bifurcation` (fog/dynamics_runs.hpp); exploration, not rigorous.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "fog/dynamics_runs.hpp"
#include "fog/io.hpp"

int main(int argc, char** argv) {
  using namespace fog;
  CLI::App app{"Fig. 9: bifurcation diagram over phi (paper defaults baked in)"};
  dyn::BifurcationConfig cfg;  // defaults = Fig. 9
  std::string out_dir = ".", shard = "0/1", checkpoint;
  int threads = 0;
  bool quiet = false;
  app.add_option("--out-dir", out_dir, "directory for the CSV files")->capture_default_str();
  app.add_option("--steps", cfg.steps, "number of phi values")->capture_default_str();
  app.add_option("--threads", threads, "threads (0 = all cores)")->capture_default_str();
  app.add_option("--shard", shard, "compute shard i/N only (merge with `fog merge-shards`)")->capture_default_str();
  app.add_option("--checkpoint", checkpoint, "checkpoint path (default <csv>.ckpt)");
  app.add_flag("-q,--quiet", quiet, "no progress");
  CLI11_PARSE(app, argc, argv);
  try {
    sweep::SweepSpec s = dyn::bifurcation_spec(cfg, "fig09_bifurcation");
    s.shard = sweep::parse_shard(shard);
    s.threads = threads;
    s.checkpoint = checkpoint;
    s.progress = !quiet;
    std::string csv = out_dir + "/fig09_bifurcation" + (s.shard.count > 1 ? ".shard" + std::to_string(s.shard.index) : "") + ".csv";
    s.output = csv;
    sweep::SweepReport rep = sweep::run_sweep(s);
    std::fprintf(stderr, "fig09: %ld phi values in %.3f s wall on %d threads -> %s\n", rep.total, rep.seconds, rep.threads,
                 csv.c_str());
    if (s.shard.count == 1) {
      std::ifstream in(csv);
      std::stringstream ss;
      ss << in.rdbuf();
      auto runs = dyn::regime_runs_from_csv(ss.str());
      write_file_atomic(out_dir + "/fig09_regions.csv", s.comments + dyn::regime_runs_csv(runs, "phi"));
      std::fprintf(stderr, "%s", dyn::regime_summary(runs, "phi").c_str());
    }
  } catch (const ParamError& e) {
    std::fprintf(stderr, "fig09_bifurcation: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fig09_bifurcation: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
