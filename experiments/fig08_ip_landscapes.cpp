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

#include "fog/bvp.hpp"
#include "fog/io.hpp"
#include "fog/rigorous/bvp_verified.hpp"
#include "fog/sweep.hpp"

using namespace fog;

namespace {
/// Adds the verified enclosure columns (fog/rigorous/bvp_verified.hpp) to the IP speed-diff sweep.
void add_verified_columns(sweep::SweepSpec& s, const LandscapeJob& job, const rigorous::VerifiedIPBvpSpec& vs) {
  sweep::Grid2D g;
  g.a1 = {job.grid.tau_l_min, job.grid.tau_l_max, job.grid.n_tau_l};
  g.a2 = {job.grid.tau_r_min, job.grid.tau_r_max, job.grid.n_tau_r};
  auto inner = s.point;
  IPParams p = job.p.ip;
  s.point = [inner, g, p, vs](long i) {
    std::string row = inner(i);
    auto [tl, tr] = g.at(i);
    row.pop_back();
    return row + "," + rigorous::verified_ip_bvp_row(p, vs, tl, tr) + "\n";
  };
  s.columns.pop_back();
  s.columns += "," + rigorous::verified_ip_bvp_columns() + "\n";
  s.comments += "# verified = interval enclosure of the exact closed-form solution (IntervalD, MPFR transcendentals);"
                " verdict verified = omega < 0 on [0, T] proven\n";
}
}  // namespace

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
  app.add_option("--n-tau-l", job.grid.n_tau_l, "tau_l values")->capture_default_str();
  app.add_option("--n-tau-r", job.grid.n_tau_r, "tau_r values")->capture_default_str();
  app.add_option("--tau-l-min", job.grid.tau_l_min, "N m")->capture_default_str();
  app.add_option("--tau-l-max", job.grid.tau_l_max, "N m ([reading])")->capture_default_str();
  app.add_option("--tau-r-min", job.grid.tau_r_min, "N")->capture_default_str();
  app.add_option("--tau-r-max", job.grid.tau_r_max, "N ([reading])")->capture_default_str();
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
  try {
    ::mkdir(out.c_str(), 0755);
    job.p.ip.phi = "-pi/2";
    job.p.ip.theta_reset = "-0.1";
    job.walking.theta0 = 0.1;
    job.walking.reset_factor = parse_reset_factor(rf);
    job.walking.ip_method = parse_ip_sim_method(method);
    if (threads < 0 || threads > 4096) throw ParamError("threads", "[0, 4096]", std::to_string(threads));
    auto run = [&](sweep::SweepSpec s, const std::string& path) {
      s.output = path;
      s.threads = threads;
      s.progress = !quiet;
      sweep::SweepReport r = sweep::run_sweep(s);
      std::fprintf(stderr, "%s: %ld points (%ld resumed) in %.2f s on %d threads\n", path.c_str(), r.total, r.resumed,
                   r.seconds, r.threads);
    };
    for (const char* ck : {"per_step", "global"}) {
      if (clock != "both" && clock != ck) continue;
      job.p.ip.clock = parse_forcing_clock(ck);
      run(walking_time_sweep(job), out + "/fig08A_walking_time_" + ck + ".csv");
    }
    job.p.ip.clock = ForcingClock::per_step;  // the BVP is one stance phase from t = 0: the clock does not enter
    sweep::SweepSpec b = speed_diff_sweep(job);
    rigorous::VerifiedIPBvpSpec vs;  // theta(0) = 0, theta(0.5) = -0.1 as exact decimals
    vs.theta0 = "0";
    vs.theta_T = "-0.1";
    vs.T = "0.5";
    if (!no_verified) add_verified_columns(b, job, vs);
    run(b, out + "/fig08B_speed_diff.csv");
  } catch (const ParamError& e) {
    std::fprintf(stderr, "fig08_ip_landscapes: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fig08_ip_landscapes: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
