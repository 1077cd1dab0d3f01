// fig05_biped -- Fig. 5 of the paper: the biped takes a few steps of changing length and freezes
// (tau_l = 2.3, tau_r = 15.74, phi = -pi/2; theta1(0) = 0.1, theta2(0) = -0.1, omega1(0) = -0.6,
// omega2(0) = omega2^0 = 2).
//
//   fig05_biped [--out DIR] [--swing-angle inertial|relative] [--hip-rule twice_step|actual_at_strike]
//               [--clock per_step|global] [--reset-factor hip_angle|strike_angle]
//
// Writes DIR/fig05_biped.csv (t, theta1, theta2, omega1, omega2 of the chosen reading; heel
// strikes twice), DIR/fig05_biped_events.csv, and DIR/fig05_readings.csv (all 16 readings:
// end, freeze time, number of steps, walking time, step lengths |theta1| at the strikes).
// Defaults: Eqs. (15)-(16) as printed (inertial, twice_step, per_step, hip_angle), which already
// shows the paper's behaviour (docs/READINGS.md).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <sys/stat.h>

#include "common/walk_run.hpp"
#include "fog/cli_flags.hpp"
#include "fog/io.hpp"
#include "fog/simulate.hpp"

using namespace fog;

namespace {
StepModel g_stance = StepModel::small_angle;  // --stance-model

BipedParams fig5_params(SwingAngle sw, HipAngleRule hr, ForcingClock ck) {
  BipedParams p;
  p.ip.tau_l = "2.3";
  p.ip.tau_r = "15.74";
  p.ip.phi = "-pi/2";
  p.ip.theta_reset = "-0.1";
  p.ip.hip_rule = hr;
  p.ip.clock = ck;
  p.omega2_0 = "2";
  p.swing = sw;
  p.stance = g_stance;
  p.validate();
  return p;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fig. 5: biped walking with changing step length, then freezing"};
  std::string out = "out", swing = "inertial", hip = "twice_step", clock = "per_step", rf = "hip_angle";
  double t_end = 12, dt = 0.005;
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--swing-angle", swing, "[reading]")->capture_default_str()->check(CLI::IsMember({"inertial", "relative"}));
  app.add_option("--hip-rule", hip, "[reading]")->capture_default_str()->check(CLI::IsMember({"twice_step", "actual_at_strike"}));
  app.add_option("--clock", clock, "[reading]")->capture_default_str()->check(CLI::IsMember({"per_step", "global"}));
  app.add_option("--reset-factor", rf, "[reading]")->capture_default_str()->check(CLI::IsMember({"hip_angle", "strike_angle"}));
  app.add_option("--t-end", t_end, "simulation end, s")->capture_default_str();
  app.add_option("--dt", dt, "sample spacing, s")->capture_default_str();
  flags::add_stance_model_flag(app, g_stance);
  CLI11_PARSE(app, argc, argv);
  return experiments::run_experiment("fig05_biped", [&] {
    ::mkdir(out.c_str(), 0755);
    const BipedState<double> x0 = {0.1, -0.1, -0.6, 2.0};
    SimOptions so;
    so.t_end = t_end;
    so.sample_dt = dt;
    so.reset_factor = parse_reset_factor(rf);
    BipedParams p = fig5_params(parse_swing_angle(swing), parse_hip_angle_rule(hip), parse_forcing_clock(clock));
    SimResult r = simulate_biped(p, x0, so);

    ParamList pl = param_list(p);
    const char* xn[4] = {"theta1_0", "theta2_0", "omega1_0", "omega2_init"};
    for (int i = 0; i < 4; ++i) pl.push_back({xn[i], fmt_double(x0[i])});
    pl.push_back({"reset_factor", rf});
    pl.push_back({"method", "integrator (dopri5 dense output + RKF78 event location)"});
    pl.push_back({"rtol", fmt_double(so.rtol)});
    pl.push_back({"atol", fmt_double(so.atol)});
    experiments::add_run_summary(pl, t_end, dt, r);
    experiments::write_run_csvs(out, "fig05_biped", pl, r, {"theta1", "theta2", "omega1", "omega2"});

    std::ostringstream rd;
    ParamList base = param_list(fig5_params(SwingAngle::inertial, HipAngleRule::twice_step, ForcingClock::per_step));
    for (int i = 0; i < 4; ++i) base.push_back({xn[i], fmt_double(x0[i])});
    base.push_back({"t_end", fmt_double(t_end)});
    rd << csv_param_header("fig05_biped readings (swing_angle, hip_rule, clock, reset_factor vary per row)", base)
       << "swing_angle,hip_rule,clock,reset_factor,end,heel_strikes,walking_time,t_final,step_lengths\n";
    std::printf("Fig. 5 readings (t_end = %g s); step length = |theta1| at each heel strike:\n", t_end);
    for (const char* sw : {"inertial", "relative"})
      for (const char* hr : {"twice_step", "actual_at_strike"})
        for (const char* ck : {"per_step", "global"})
          for (const char* f : {"hip_angle", "strike_angle"}) {
            SimOptions o2 = so;
            o2.store_samples = false;
            o2.reset_factor = parse_reset_factor(f);
            BipedParams q = fig5_params(parse_swing_angle(sw), parse_hip_angle_rule(hr), parse_forcing_clock(ck));
            SimResult s = simulate_biped(q, x0, o2);
            std::string steps;
            for (auto& e : s.events)
              if (e.kind == "heel_strike") {
                char b[32];
                std::snprintf(b, sizeof b, "%s%.3f", steps.empty() ? "" : " ", std::fabs(e.before[0]));
                steps += b;
              }
            rd << sw << "," << hr << "," << ck << "," << f << "," << to_string(s.end) << "," << s.heel_strikes() << ","
               << fmt_double(s.walking_time) << "," << fmt_double(s.t_final) << "," << steps << "\n";
            std::printf("  %-8s %-16s %-8s %-12s end=%-10s steps=%2d walking_time=%7.3f t_final=%7.3f | %s\n", sw, hr, ck, f,
                        to_string(s.end).c_str(), s.heel_strikes(), s.walking_time, s.t_final, steps.c_str());
          }
    write_file_atomic(out + "/fig05_readings.csv", rd.str());
    std::printf("wrote %s/fig05_biped.csv, %s/fig05_biped_events.csv, %s/fig05_readings.csv\n", out.c_str(), out.c_str(), out.c_str());
  });
}
