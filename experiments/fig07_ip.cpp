// fig07_ip -- Fig. 7 of the paper: the IP walks, slows down and freezes after about 18 s
// (phi = -pi/2, omega0 = -1, tau_l = 2, tau_r = 11, theta0 = -theta_reset = 0.1).
//
//   fig07_ip [--out DIR] [--clock global|per_step] [--reset-factor strike_angle|hip_angle] [--m 70]
//
// Writes DIR/fig07_ip.csv (t, theta, omega of the chosen reading, closed-form flow, heel strikes
// twice), DIR/fig07_ip_events.csv, and DIR/fig07_readings.csv (every reading: clock x reset
// factor, each by the closed form and by the numerical integrator, with the freeze time, the
// number of steps and the walking time = time of the last heel strike). Defaults: the reading
// that reproduces the paper (docs/READINGS.md): global clock, reset factor cos(theta_n) (Eq. 38).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <sys/stat.h>

#include "common/walk_run.hpp"
#include "fog/io.hpp"
#include "fog/simulate.hpp"

using namespace fog;

namespace {
IPParams fig7_params(const std::string& m, ForcingClock clock) {
  IPParams p;
  p.tau_l = "2";
  p.tau_r = "11";
  p.phi = "-pi/2";
  p.theta_reset = "-0.1";
  p.m = Value(m);
  p.clock = clock;
  p.validate();
  return p;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fig. 7: IP walking, slowing and freezing (time series 10-20 s, phase plane 16-20 s)"};
  std::string out = "out", clock = "global", rf = "strike_angle", m = "70";
  double t_end = 25, dt = 0.005;
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--clock", clock, "[reading] forcing clock")->capture_default_str()->check(CLI::IsMember({"global", "per_step"}));
  app.add_option("--reset-factor", rf, "[reading] velocity reset factor")
      ->capture_default_str()
      ->check(CLI::IsMember({"strike_angle", "hip_angle"}));
  app.add_option("--m", m, "body mass, kg ([reading])")->capture_default_str();
  app.add_option("--t-end", t_end, "simulation end, s")->capture_default_str();
  app.add_option("--dt", dt, "sample spacing, s")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  return experiments::run_experiment("fig07_ip", [&] {
    ::mkdir(out.c_str(), 0755);
    const double theta0 = 0.1, omega0 = -1.0;
    SimOptions so;
    so.t_end = t_end;
    so.sample_dt = dt;
    so.reset_factor = parse_reset_factor(rf);
    IPParams p = fig7_params(m, parse_forcing_clock(clock));
    SimResult r = simulate_ip_closed_form(p, theta0, omega0, so);

    ParamList pl = param_list(p);
    pl.push_back({"theta0", fmt_double(theta0)});
    pl.push_back({"omega0", fmt_double(omega0)});
    pl.push_back({"reset_factor", rf});
    pl.push_back({"method", "closed-form"});
    experiments::add_run_summary(pl, t_end, dt, r);
    experiments::write_run_csvs(out, "fig07_ip", pl, r, {"theta", "omega"});

    // every reading, both methods
    std::ostringstream rd;
    ParamList base = param_list(fig7_params(m, ForcingClock::per_step));
    base.push_back({"theta0", fmt_double(theta0)});
    base.push_back({"omega0", fmt_double(omega0)});
    base.push_back({"t_end", fmt_double(t_end)});
    rd << csv_param_header("fig07_ip readings (clock and reset_factor vary per row)", base)
       << "clock,reset_factor,method,end,heel_strikes,walking_time,t_final,last_step_duration\n";
    std::printf("Fig. 7 readings (m = %s kg, t_end = %g s):\n", m.c_str(), t_end);
    for (const char* ck : {"per_step", "global"})
      for (const char* f : {"hip_angle", "strike_angle"})
        for (int meth = 0; meth < 2; ++meth) {
          SimOptions o2 = so;
          o2.store_samples = false;
          o2.reset_factor = parse_reset_factor(f);
          o2.rtol = 1e-12;
          o2.atol = 1e-14;
          IPParams q = fig7_params(m, parse_forcing_clock(ck));
          SimResult s = meth ? simulate_ip(q, theta0, omega0, o2) : simulate_ip_closed_form(q, theta0, omega0, o2);
          double last = 0;
          size_t n = s.events.size();
          std::vector<double> strikes;
          for (auto& e : s.events)
            if (e.kind == "heel_strike") strikes.push_back(e.t);
          if (strikes.size() >= 2) last = strikes.back() - strikes[strikes.size() - 2];
          (void)n;
          rd << ck << "," << f << "," << (meth ? "integrator" : "closed-form") << "," << to_string(s.end) << ","
             << s.heel_strikes() << "," << fmt_double(s.walking_time) << "," << fmt_double(s.t_final) << ","
             << fmt_double(last) << "\n";
          std::printf("  clock=%-8s reset=%-12s %-11s end=%-10s steps=%3d walking_time=%9.5f s t_final=%9.5f s last step %.3f s\n",
                      ck, f, meth ? "integrator" : "closed-form", to_string(s.end).c_str(), s.heel_strikes(),
                      s.walking_time, s.t_final, last);
        }
    write_file_atomic(out + "/fig07_readings.csv", rd.str());
    std::printf("wrote %s/fig07_ip.csv, %s/fig07_ip_events.csv, %s/fig07_readings.csv\n", out.c_str(), out.c_str(), out.c_str());
  });
}
