// fig06_biped_landscapes -- Fig. 6 of the paper for the biped over (tau_l, tau_r):
//   (A) walking time before freezing in a 10 s window from theta1(0) = 0.1, theta2(0) = -0.1,
//       omega1(0) = -0.6, omega2(0) = 1, phi = -pi/2 (fog::simulate_biped), for BOTH forcing clocks;
//   (B) the hybrid-shooting BVP speed difference |omega1(0)| - |omega1(0.5)| with theta1(0) = 0,
//       theta1(0.5) = -0.1, theta2(0) = -0.1, omega2(0) = 1 (omega1(0.5) after the reset if a heel
//       strike falls inside the window).
//
//   fig06_biped_landscapes [--out DIR] [--n-tau-l 121] [--n-tau-r 161] [--threads 0] [--clock both]
//                          [--tau-l-max 30] [--tau-r-max 80] [--swing-angle inertial] [--rk-step 1e-3]
//
// Writes DIR/fig06A_walking_time_<clock>.csv and DIR/fig06B_speed_diff.csv (atomic, checkpointed,
// resumable). [reading] tau ranges as for Fig. 8 (fog::LandscapeGrid). Plot: paper/plot_fig06.py.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sys/stat.h>

#include "common/landscape_run.hpp"
#include "fog/bvp.hpp"
#include "fog/cli_flags.hpp"
#include "fog/io.hpp"
#include "fog/sweep.hpp"

using namespace fog;

int main(int argc, char** argv) {
  CLI::App app{"Fig. 6: biped walking time (A) and BVP speed difference (B) over (tau_l, tau_r)"};
  std::string out = "out", clock = "both", rf = "hip_angle", swing = "inertial";
  LandscapeJob job;
  job.model = LandscapeModel::biped;
  job.grid.n_tau_l = 121;
  job.grid.n_tau_r = 161;
  int threads = 0;
  bool quiet = false;
  app.add_option("--out", out, "output directory")->capture_default_str();
  experiments::add_landscape_grid_flags(app, job.grid);
  app.add_option("--rk-step", job.hybrid.h, "RK4 step of the hybrid shooting, s")->capture_default_str();
  app.add_option("--threads", threads, "worker threads (0 = all cores)")->capture_default_str();
  app.add_option("--clock", clock, "forcing clock of panel A (panel B: per_step; a strike inside [0, 0.5] is rare)")
      ->capture_default_str()
      ->check(CLI::IsMember({"both", "per_step", "global"}));
  app.add_option("--reset-factor", rf, "[reading] velocity reset factor of panel A")
      ->capture_default_str()
      ->check(CLI::IsMember({"hip_angle", "strike_angle"}));
  app.add_option("--swing-angle", swing, "[reading] swing angle convention")
      ->capture_default_str()
      ->check(CLI::IsMember({"inertial", "relative"}));
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  flags::add_stance_model_flag(app, job.p.stance);
  CLI11_PARSE(app, argc, argv);
  return experiments::run_experiment("fig06_biped_landscapes", [&] {
    ::mkdir(out.c_str(), 0755);
    job.p.ip.phi = "-pi/2";
    job.p.ip.theta_reset = "-0.1";
    job.p.omega2_0 = "1";
    job.p.swing = parse_swing_angle(swing);
    job.walking.x0 = {0.1, -0.1, -0.6, 1.0};
    job.walking.reset_factor = parse_reset_factor(rf);
    experiments::run_walking_panels(job, clock, out + "/fig06A_walking_time_", threads, quiet);
    job.p.ip.clock = ForcingClock::per_step;
    experiments::run_landscape_sweep(speed_diff_sweep(job), out + "/fig06B_speed_diff.csv", threads, quiet);
  });
}
