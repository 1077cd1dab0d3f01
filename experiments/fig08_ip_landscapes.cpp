// fig08_ip_landscapes -- Fig. 8 of the paper for the inverted pendulum over (tau_l, tau_r):
//   (A) walking time before freezing in a 10 s window (theta_reset = -0.1, phi = -pi/2), from the
//       hybrid simulation (fog::simulate_ip_closed_form by default), for BOTH forcing clocks;
//   (B) the BVP speed difference |omega(0)| - |omega(0.5)| with theta(0) = 0, theta(0.5) = -0.1 (Remark 3).
//
//   fig08_ip_landscapes [--out DIR] [--n-tau-l 121] [--n-tau-r 161] [--threads 0] [--clock both]
//                       [--tau-l-max 30] [--tau-r-max 80] [--omega0 -1] [--reset-factor hip_angle]
//
// Panel B also carries the verified enclosure of every solution (verdict, omega0 and speed-difference
// bounds; --no-verified drops it).
// Writes DIR/fig08A_walking_time_<clock>.csv and DIR/fig08B_speed_diff.csv (atomic, checkpointed,
// resumable; every parameter in the '#' header). [reading] The tau ranges are not in the paper:
// tau_l 0..30 N m, tau_r 0..80 N (see fog::LandscapeGrid); the initial state of panel A is not
// either: theta0 = -theta_reset = 0.1, omega0 = -1 (Fig. 7's). Plot: paper/plot_fig08.py.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sys/stat.h>

#include "common/landscape_run.hpp"
#include "fog/bvp.hpp"
#include "fog/io.hpp"
#include "fog/landscape_verified.hpp"
#include "fog/rigorous/bvp_verified.hpp"
#include "fog/sweep.hpp"

using namespace fog;

int main(int argc, char** argv) {
  CLI::App app{"Fig. 8: IP walking time (A) and BVP speed difference (B) over (tau_l, tau_r)"};
  std::string out = "out", clock = "both", rf = "hip_angle", method = "closed_form";
  LandscapeJob job;
  job.model = LandscapeModel::ip;
  job.grid.n_tau_l = 121;
  job.grid.n_tau_r = 161;
  int threads = 0;
  bool quiet = false, no_verified = false;
  app.add_option("--out", out, "output directory")->capture_default_str();
  experiments::add_landscape_grid_flags(app, job.grid);
  app.add_option("--omega0", job.walking.omega0, "panel A initial velocity, rad/s ([reading])")->capture_default_str();
  app.add_option("--threads", threads, "worker threads (0 = all cores)")->capture_default_str();
  app.add_option("--clock", clock, "forcing clock of panel A")
      ->capture_default_str()
      ->check(CLI::IsMember({"both", "per_step", "global"}));
  app.add_option("--reset-factor", rf, "[reading] velocity reset factor")
      ->capture_default_str()
      ->check(CLI::IsMember({"hip_angle", "strike_angle"}));
  app.add_option("--method", method, "panel A simulation")
      ->capture_default_str()
      ->check(CLI::IsMember({"closed_form", "integrator"}));
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  app.add_flag("--no-verified", no_verified, "panel B without the interval enclosure columns (faster)");
  CLI11_PARSE(app, argc, argv);
  return experiments::run_experiment("fig08_ip_landscapes", [&] {
    ::mkdir(out.c_str(), 0755);
    job.p.ip.phi = "-pi/2";
    job.p.ip.theta_reset = "-0.1";
    job.walking.theta0 = 0.1;
    job.walking.reset_factor = parse_reset_factor(rf);
    job.walking.ip_method = parse_ip_sim_method(method);
    experiments::run_walking_panels(job, clock, out + "/fig08A_walking_time_", threads, quiet);
    job.p.ip.clock = ForcingClock::per_step;  // the BVP is one stance phase from t = 0: the clock does not enter
    sweep::SweepSpec b = speed_diff_sweep(job);
    rigorous::VerifiedIPBvpSpec vs;  // theta(0) = 0, theta(0.5) = -0.1 as exact decimals
    vs.theta0 = "0";
    vs.theta_T = "-0.1";
    vs.T = "0.5";
    if (!no_verified) add_verified_columns(b, job, vs);
    experiments::run_landscape_sweep(b, out + "/fig08B_speed_diff.csv", threads, quiet);
  });
}
