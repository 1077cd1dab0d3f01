// fog simulate -- hybrid time-domain simulation of the IP or biped model (exploration, double).
//
//   fog simulate --model ip --tau-l 2 --tau-r 11 --clock global --theta0 0.1 --omega0 -1 --t-end 20
//   fog simulate --model biped --tau-l 2.3 --tau-r 15.74 --omega2-0 2 --t-end 10 --json
//
// CSV (default): "# key = value" header with every parameter, then t,theta,omega (IP) or
// t,theta1,theta2,omega1,omega2 (biped); heel strikes appear twice (state before and after the
// reset). Events follow as "# event: ..." comment lines, or go to a separate CSV with --events.
// The biped's --omega2-0 is both the swing-leg velocity restored at every heel strike and the
// initial omega2(0) (the paper uses the same value for both).
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "fog/cli_flags.hpp"
#include "fog/simulate.hpp"

namespace fog::cli {
namespace {

struct SimOpts {
  std::string model = "ip";
  std::string method = "integrator";
  BipedParams p;
  double theta0 = 0.1, omega0 = -1.0;
  double theta1_0 = 0.1, theta2_0 = -0.1, omega1_0 = -0.6;
  std::string reset_factor = "hip_angle";
  SimOptions so;
  bool json = false;
  std::string out, events;
};

std::string join_json(const std::vector<double>& v) {
  std::ostringstream o;
  o << "[";
  for (size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << json_number(v[i]);
  o << "]";
  return o.str();
}

std::string row_csv(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + fmt_double(v[i]);
  return s;
}

void emit(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") std::cout << text;
  else write_file_atomic(path, text);
}

int run(SimOpts& oo) {
  SimOpts* o = &oo;
        const bool biped = o->model == "biped";
        o->so.reset_factor = parse_reset_factor(o->reset_factor);
        if (biped) o->p.validate(); else o->p.ip.validate();
        validate(o->so);
        if (biped && o->method == "closed-form")
          throw ParamError("method", "integrator for --model biped (closed-form is IP only)", o->method);
        o->so.stance = o->p.stance;  // --stance-model: the biped's stance leg, or the IP itself
        SimResult r;
        ParamList pl = biped ? param_list(o->p) : param_list(o->p.ip);
        std::vector<std::string> cols;
        if (biped) {
          BipedState<double> x0 = {o->theta1_0, o->theta2_0, o->omega1_0, o->p.omega2_0.approx()};
          r = simulate_biped(o->p, x0, o->so);
          pl.push_back({"theta1_0", fmt_double(x0[0])});
          pl.push_back({"theta2_0", fmt_double(x0[1])});
          pl.push_back({"omega1_0", fmt_double(x0[2])});
          pl.push_back({"omega2_init", fmt_double(x0[3])});
          cols = {"theta1", "theta2", "omega1", "omega2"};
        } else {
          r = o->method == "closed-form" ? simulate_ip_closed_form(o->p.ip, o->theta0, o->omega0, o->so)
                                         : simulate_ip(o->p.ip, o->theta0, o->omega0, o->so);
          if (o->so.stance != StepModel::small_angle) pl.push_back({"stance_model", to_string(o->so.stance)});
          pl.push_back({"theta0", fmt_double(o->theta0)});
          pl.push_back({"omega0", fmt_double(o->omega0)});
          cols = {"theta", "omega"};
        }
        pl.push_back({"method", o->method});
        pl.push_back({"reset_factor", to_string(o->so.reset_factor)});
        pl.push_back({"t_end", fmt_double(o->so.t_end)});
        pl.push_back({"dt", fmt_double(o->so.sample_dt)});
        pl.push_back({"rtol", fmt_double(o->so.rtol)});
        pl.push_back({"atol", fmt_double(o->so.atol)});
        pl.push_back({"max_events", std::to_string(o->so.max_events)});

        std::string ev_header = "t,kind";
        for (auto& c : cols) ev_header += "," + c + "_before";
        for (auto& c : cols) ev_header += "," + c + "_after";
        std::ostringstream ev_csv;
        for (auto& e : r.events) ev_csv << fmt_double(e.t) << "," << e.kind << "," << row_csv(e.before) << "," << row_csv(e.after) << "\n";

        std::ostringstream out;
        if (o->json) {
          out << "{\"model\": \"" << o->model << "\", \"method\": \"" << o->method << "\", \"end\": \"" << to_string(r.end)
              << "\", \"walking_time\": " << json_number(r.walking_time) << ", \"heel_strikes\": " << r.heel_strikes()
              << ", \"t_final\": " << json_number(r.t_final) << ", \"x_final\": " << join_json(r.x_final)
              << ", \"rigorous\": false, \"columns\": [\"t\"";
          for (auto& c : cols) out << ", \"" << c << "\"";
          out << "], \"events\": [";
          for (size_t i = 0; i < r.events.size(); ++i) {
            const auto& e = r.events[i];
            out << (i ? ", " : "") << "{\"t\": " << json_number(e.t) << ", \"kind\": \"" << e.kind
                << "\", \"before\": " << join_json(e.before) << ", \"after\": " << join_json(e.after) << "}";
          }
          out << "], \"t\": " << join_json(r.t) << ", \"x\": [";
          for (size_t i = 0; i < r.x.size(); ++i) out << (i ? ", " : "") << join_json(r.x[i]);
          out << "], \"params\": {";
          for (size_t i = 0; i < pl.size(); ++i) out << (i ? ", " : "") << "\"" << pl[i].first << "\": \"" << pl[i].second << "\"";
          out << "}}\n";
        } else {
          out << csv_param_header("simulate", pl);
          out << "# end = " << to_string(r.end) << "\n# walking_time = " << fmt_double(r.walking_time)
              << "\n# heel_strikes = " << r.heel_strikes() << "\n# t_final = " << fmt_double(r.t_final) << "\n";
          out << "t";
          for (auto& c : cols) out << "," << c;
          out << "\n";
          for (size_t i = 0; i < r.t.size(); ++i) out << fmt_double(r.t[i]) << "," << row_csv(r.x[i]) << "\n";
          if (o->events.empty()) {
            out << "# events: " << ev_header << "\n";
            std::istringstream lines(ev_csv.str());
            for (std::string line; std::getline(lines, line);) out << "# event: " << line << "\n";
          }
        }
        emit(o->out, out.str());
        if (!o->events.empty())
          write_file_atomic(o->events, csv_param_header("simulate events", pl) + ev_header + "\n" + ev_csv.str());
        return 0;
}

Registrar simulate_reg(
    "simulate", "hybrid time-domain simulation (IP or biped) with heel-strike and freeze events; CSV or JSON",
    [](CLI::App& sub) -> Runner {
      auto o = std::make_shared<SimOpts>();
      sub.add_option("--model", o->model, "model: ip (inverted pendulum, Eqs. 19-22) or biped (Eqs. 15-16)")
          ->capture_default_str()
          ->check(CLI::IsMember({"ip", "biped"}));
      add_biped_params(sub, o->p);
      flags::add_stance_model_flag(sub, o->p.stance);
      add_finite(sub, "--theta0", o->theta0, "IP initial angle theta(0), rad");
      add_finite(sub, "--omega0", o->omega0, "IP initial angular velocity omega(0), rad/s");
      add_finite(sub, "--theta1-0", o->theta1_0, "biped initial stance angle theta1(0), rad");
      add_finite(sub, "--theta2-0", o->theta2_0, "biped initial swing angle theta2(0), rad");
      add_finite(sub, "--omega1-0", o->omega1_0, "biped initial stance velocity omega1(0), rad/s");
      add_finite(sub, "--t-end", o->so.t_end, "end time, s, in (0, 1e6]");
      add_finite(sub, "--dt", o->so.sample_dt, "sample spacing, s, in (0, t-end]");
      add_finite(sub, "--rtol", o->so.rtol, "integrator relative tolerance, [1e-15, 1e-2]");
      add_finite(sub, "--atol", o->so.atol, "integrator absolute tolerance, [1e-18, 1e-2]");
      sub.add_option("--max-events", o->so.max_events, "stop after this many heel strikes, >= 1")->capture_default_str();
      sub.add_option("--method", o->method, "integrator (odeint dopri5 + event location) or closed-form (IP only)")
          ->capture_default_str()
          ->check(CLI::IsMember({"integrator", "closed-form"}));
      sub.add_option("--reset-factor", o->reset_factor,
                     "[reading] velocity reset factor: hip_angle (cos theta_h) or strike_angle (cos theta_n, Eq. 38)")
          ->capture_default_str()
          ->check(CLI::IsMember({"hip_angle", "strike_angle"}));
      sub.add_flag("--json", o->json, "print JSON instead of CSV");
      sub.add_option("--out", o->out, "write the output to this file (atomically) instead of stdout");
      sub.add_option("--events", o->events, "write the events as a separate CSV file");
      return [o]() -> int {
        try {
          return run(*o);
        } catch (const SimError& e) {
          throw Failure(e.what());
        }
      };
    });

}  // namespace
}  // namespace fog::cli
