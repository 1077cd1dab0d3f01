// fog bvp / speed-diff / walking-time -- the boundary value problem of Remark 3 (Figs. 6B, 8B) and the
// (tau_l, tau_r) landscapes of Figs. 6 and 8. Exploration code in double precision, except
// `fog bvp --model ip --verified`, which adds the interval enclosure (fog/rigorous/bvp_verified.hpp).
// Sweeps are multi-threaded, deterministic, shardable (--shard i/N, join with `fog merge-shards`),
// checkpointed and resumable (fog/sweep.hpp).
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "fog/bvp.hpp"
#include "fog/landscape_verified.hpp"
#include "fog/rigorous/bvp_verified.hpp"
#include "fog/sweep.hpp"
#include "sweep_flags.hpp"

namespace fog::cli {
namespace {

void add_model_flag(CLI::App& sub, std::string& model) {
  sub.add_option("--model", model, "ip (inverted pendulum, Eqs. 19-22) or biped (Eqs. 15-16)")
      ->capture_default_str()
      ->check(CLI::IsMember({"ip", "biped"}));
}

/// Boundary data as exact Values (the verified solver encloses the number typed, not its double).
struct BoundaryValues {
  Value T = "0.5", theta0 = "0", theta_T = "-0.1";
  rigorous::VerifiedIPBvpSpec verified_spec() const {
    rigorous::VerifiedIPBvpSpec v;
    v.T = T;
    v.theta0 = theta0;
    v.theta_T = theta_T;
    return v;
  }
};

void add_bvp_flags(CLI::App& sub, BoundaryValues& bv, BipedBvpSpec& b, HybridOptions& h) {
  add_value(sub, "--T", bv.T, "second boundary time T, s, in (0, 100] (biped: (0, 20])");
  add_value(sub, "--theta0", bv.theta0, "theta(0) (biped: theta1(0)), rad");
  add_value(sub, "--theta-T", bv.theta_T, "theta(T) (biped: theta1(T)), rad; IP: >= theta_reset");
  add_finite(sub, "--theta2-0", b.theta2_0, "biped: swing angle theta2(0), rad, in [-1.5, 1.5]");
  add_finite(sub, "--omega2-init", b.omega2_0,
             "biped: swing velocity omega2(0), rad/s (an initial guess with --solve-omega2)");
  sub.add_flag("--solve-omega2", b.solve_omega2, "biped: omega2(0) unknown too, with theta2(T) = --theta2-T");
  add_finite(sub, "--theta2-T", b.theta2_T, "biped: theta2(T) with --solve-omega2, rad");
  add_finite(sub, "--omega1-guess", b.omega1_guess,
             "biped: initial guess of omega1(0), rad/s (default: the IP closed form, the no-strike solution)")
      ->default_str("IP closed form");
  add_finite(sub, "--w-min", b.w_lo, "biped: lower end of the omega1(0) scan fallback, rad/s");
  add_finite(sub, "--w-max", b.w_hi, "biped: upper end of the omega1(0) scan fallback, rad/s");
  add_finite(sub, "--rk-step", h.h, "biped: RK4 step of the hybrid shooting integrator, s, in [1e-5, 0.05]");
  sub.add_option("--max-strikes", h.max_strikes, "biped: bound on heel strikes inside [0, T], in [0, 10000]")
      ->capture_default_str();
}

/// Copy the shared boundary data into both specs.
void sync_specs(const BoundaryValues& bv, IPBvpSpec& ip, BipedBvpSpec& b) {
  ip.T = bv.T.approx();
  ip.theta0 = bv.theta0.approx();
  ip.theta_T = bv.theta_T.approx();
  b.T = ip.T;
  b.theta1_0 = ip.theta0;
  b.theta1_T = ip.theta_T;
}

void add_grid_flags(CLI::App& sub, LandscapeGrid& g) {
  add_finite(sub, "--tau-l-min", g.tau_l_min, "smallest tau_l, N m, >= 0");
  add_finite(sub, "--tau-l-max", g.tau_l_max, "largest tau_l, N m, <= 1e6 ([reading]: the paper gives no range)");
  sub.add_option("--n-tau-l", g.n_tau_l, "number of tau_l values, in [1, 100000]")->capture_default_str();
  add_finite(sub, "--tau-r-min", g.tau_r_min, "smallest tau_r, N, >= 0");
  add_finite(sub, "--tau-r-max", g.tau_r_max, "largest tau_r, N, <= 1e6 ([reading]: the paper gives no range)");
  sub.add_option("--n-tau-r", g.n_tau_r, "number of tau_r values, in [1, 100000]")->capture_default_str();
}

std::string params_json(const ParamList& pl) {
  std::ostringstream o;
  o << "{";
  bool first = true;
  for (auto& kv : pl) {
    o << (first ? "" : ", ") << "\"" << kv.first << "\": \"" << kv.second << "\"";
    first = false;
  }
  o << "}";
  return o.str();
}

std::string iv_json(const rigorous::IntervalD& x) {
  return "[" + json_number(x.lower()) + ", " + json_number(x.upper()) + "]";
}

struct BvpOpts {
  std::string model = "ip";
  BoundaryValues bv;
  BipedParams p;
  IPBvpSpec ip;
  BipedBvpSpec b;
  HybridOptions h;
  bool json = false, verified = false;
};

Registrar bvp_reg("bvp",
                  "boundary value problem theta(0) = theta0, theta(T) = theta_T (Remark 3): omega(0), omega(T) and "
                  "the speed difference |omega(0)| - |omega(T)|",
                  [](CLI::App& sub) -> Runner {
  auto o = std::make_shared<BvpOpts>();
  add_model_flag(sub, o->model);
  add_biped_params(sub, o->p);
  add_bvp_flags(sub, o->bv, o->b, o->h);
  sub.add_flag("--verified", o->verified,
               "IP only: also the interval enclosure of the exact solution (outward rounding, MPFR) and a proof "
               "that omega < 0 on [0, T]");
  sub.add_flag("--json", o->json, "print a JSON object instead of text");
  return [o]() -> int {
    LandscapeModel model = parse_landscape_model(o->model);
    sync_specs(o->bv, o->ip, o->b);
    std::ostringstream out;
    if (model == LandscapeModel::ip) {
      o->p.ip.validate();
      auto c = ip_constants<double>(o->p.ip);
      IPBvpResult r = solve_ip_bvp(c, o->ip);
      if (r.status != BvpStatus::converged && r.status != BvpStatus::strike_inside)
        throw Failure("IP BVP: " + to_string(r.status) + ": " + r.reason);
      rigorous::VerifiedIPBvp v;
      if (o->verified) {
        v = rigorous::verified_ip_bvp(o->p.ip, o->bv.verified_spec());
        if (v.status == rigorous::BvpVerdict::domain_error)
          throw Failure("IP BVP verification: domain_error: " + v.reason);
      }
      if (o->json) {
        out << "{\"model\": \"ip\", \"status\": \"" << to_string(r.status) << "\", \"omega0\": "
            << json_number(r.omega0) << ", \"omegaT\": " << json_number(r.omegaT)
            << ", \"speed_diff\": " << json_number(r.speed_diff) << ", \"T\": " << json_number(o->ip.T)
            << ", \"residual\": " << json_number(r.residual) << ", \"iterations\": " << r.iterations
            << ", \"monotone\": " << (r.monotone ? "true" : "false");
        if (r.status == BvpStatus::strike_inside) out << ", \"warning\": \"" << r.reason << "\"";
        if (o->verified)
          out << ", \"verified\": {\"status\": \"" << rigorous::to_string(v.status) << "\", \"reason\": \""
              << v.reason << "\", \"omega0\": " << iv_json(v.omega0) << ", \"omegaT\": " << iv_json(v.omegaT)
              << ", \"speed_diff\": " << iv_json(v.speed_diff) << "}";
        out << ", \"rigorous\": " << (o->verified && v.status == rigorous::BvpVerdict::verified ? "true" : "false")
            << ", \"params\": " << params_json(param_list(o->p.ip)) << "}\n";
      } else {
        out << "IP BVP (" << to_string(r.status) << "): theta(0) = " << fmt_double(o->ip.theta0)
            << ", theta(" << fmt_double(o->ip.T) << ") = " << fmt_double(o->ip.theta_T) << "\n"
            << "omega(0)   = " << fmt_double(r.omega0) << " rad/s\n"
            << "omega(T)   = " << fmt_double(r.omegaT) << " rad/s\n"
            << "speed_diff = " << fmt_double(r.speed_diff) << " rad/s  (|omega(0)| - |omega(T)|)\n"
            << "monotone   = " << (r.monotone ? "yes (omega < 0 on [0, T], sampled)" : "no") << "\n";
        if (r.status == BvpStatus::strike_inside) out << "warning: " << r.reason << "\n";
        if (o->verified)
          out << "verified: " << rigorous::to_string(v.status) << " (" << v.reason << ")\n"
              << "  omega(0)   in [" << fmt_double(v.omega0.lower()) << ", " << fmt_double(v.omega0.upper()) << "]\n"
              << "  omega(T)   in [" << fmt_double(v.omegaT.lower()) << ", " << fmt_double(v.omegaT.upper()) << "]\n"
              << "  speed_diff in [" << fmt_double(v.speed_diff.lower()) << ", " << fmt_double(v.speed_diff.upper())
              << "]\n";
      }
      std::cout << out.str();
      return r.status == BvpStatus::converged ? 0 : 1;
    }
    if (o->verified) throw ParamError("verified", "only with --model ip", "biped");
    o->p.validate();
    BipedBvpResult r = solve_biped_bvp(o->p, o->b, NewtonOptions{}, o->h);
    if (r.status != BvpStatus::converged) throw Failure("biped BVP: " + to_string(r.status) + ": " + r.reason);
    if (o->json) {
      out << "{\"model\": \"biped\", \"status\": \"converged\", \"omega0\": " << json_number(r.omega1_0)
          << ", \"omega2_0\": " << json_number(r.omega2_0) << ", \"omegaT\": " << json_number(r.xT[2])
          << ", \"speed_diff\": " << json_number(r.speed_diff) << ", \"T\": " << json_number(o->b.T)
          << ", \"state_T\": [" << json_number(r.xT[0]) << ", " << json_number(r.xT[1]) << ", "
          << json_number(r.xT[2]) << ", " << json_number(r.xT[3]) << "], \"strike_times\": [";
      for (size_t i = 0; i < r.strike_times.size(); ++i) out << (i ? ", " : "") << json_number(r.strike_times[i]);
      out << "], \"residual\": " << json_number(r.residual) << ", \"iterations\": " << r.iterations
          << ", \"method\": \"" << r.method << "\", \"rigorous\": false, \"params\": " << params_json(param_list(o->p))
          << "}\n";
    } else {
      out << "biped BVP (converged, " << r.method << ", " << r.iterations << " iterations): theta1(0) = "
          << fmt_double(o->b.theta1_0) << ", theta1(" << fmt_double(o->b.T) << ") = " << fmt_double(o->b.theta1_T)
          << "\n"
          << "omega1(0)  = " << fmt_double(r.omega1_0) << " rad/s  (omega2(0) = " << fmt_double(r.omega2_0) << ")\n"
          << "omega1(T)  = " << fmt_double(r.xT[2]) << " rad/s" << (r.strike_times.empty() ? "" : " (after the reset)")
          << "\n"
          << "speed_diff = " << fmt_double(r.speed_diff) << " rad/s  (|omega1(0)| - |omega1(T)|)\n"
          << "heel strikes in (0, T]: " << r.strike_times.size();
      for (double t : r.strike_times) out << " " << fmt_double(t);
      out << "\n";
    }
    std::cout << out.str();
    return 0;
  };
});

struct GridOpts {
  std::string model = "ip";
  BoundaryValues bv;
  LandscapeJob job;
  SweepFlags sf;
  std::string x0;  // biped initial state "theta1,theta2,omega1,omega2"
  std::string method = "closed_form";
  std::string reset_factor = "hip_angle";
  bool verified = false;
};

Registrar speed_diff_reg("speed-diff",
                         "grid of the BVP speed difference over (tau_l, tau_r) (Figs. 6B, 8B); CSV",
                         [](CLI::App& sub) -> Runner {
  auto o = std::make_shared<GridOpts>();
  add_model_flag(sub, o->model);
  add_biped_params(sub, o->job.p);
  add_bvp_flags(sub, o->bv, o->job.biped_bvp, o->job.hybrid);
  add_grid_flags(sub, o->job.grid);
  sub.add_flag("--verified", o->verified, "IP only: add the interval enclosure columns (verdict, bounds)");
  add_sweep_flags(sub, o->sf);
  return [o]() -> int {
    o->job.model = parse_landscape_model(o->model);
    sync_specs(o->bv, o->job.ip_bvp, o->job.biped_bvp);
    if (o->verified && o->job.model != LandscapeModel::ip) throw ParamError("verified", "only with --model ip", "biped");
    sweep::SweepSpec s = speed_diff_sweep(o->job);
    if (o->verified) add_verified_columns(s, o->job, o->bv.verified_spec());
    apply_sweep_flags(o->sf, s);
    sweep::run_sweep(s);
    return 0;
  };
});

Registrar walking_time_reg("walking-time",
                           "grid of the walking time before freezing in a window over (tau_l, tau_r) (Figs. 6A, 8A); "
                           "CSV",
                           [](CLI::App& sub) -> Runner {
  auto o = std::make_shared<GridOpts>();
  add_model_flag(sub, o->model);
  add_biped_params(sub, o->job.p);
  add_grid_flags(sub, o->job.grid);
  add_finite(sub, "--window", o->job.walking.window, "simulation window, s, in (0, 1000]");
  add_finite(sub, "--theta0", o->job.walking.theta0, "IP: initial angle, rad");
  add_finite(sub, "--omega0", o->job.walking.omega0, "IP: initial angular velocity, rad/s");
  sub.add_option("--x0", o->x0, "biped: initial state theta1,theta2,omega1,omega2 (default 0.1,-0.1,-0.6,1)");
  sub.add_option("--method", o->method, "IP simulation: closed_form (exact flow) or integrator (odeint)")
      ->capture_default_str()
      ->check(CLI::IsMember({"closed_form", "integrator"}));
  sub.add_option("--reset-factor", o->reset_factor,
                 "[reading] velocity reset factor: hip_angle (cos theta_h) or strike_angle (cos of the stance angle, "
                 "Eq. 38 as printed)")
      ->capture_default_str()
      ->check(CLI::IsMember({"hip_angle", "strike_angle"}));
  add_sweep_flags(sub, o->sf);
  return [o]() -> int {
    o->job.model = parse_landscape_model(o->model);
    o->job.walking.ip_method = parse_ip_sim_method(o->method);
    o->job.walking.reset_factor = parse_reset_factor(o->reset_factor);
    if (!o->x0.empty()) {
      std::stringstream ss(o->x0);
      std::string item;
      int k = 0;
      while (std::getline(ss, item, ',')) {
        if (k >= 4) throw ParamError("x0", "four comma-separated finite numbers", o->x0);
        double v;
        try {
          v = Value(item).approx();
        } catch (const std::invalid_argument&) {
          throw ParamError("x0", "four comma-separated finite numbers", o->x0);
        }
        if (!std::isfinite(v) || std::fabs(v) > 100) throw ParamError("x0", "four numbers in [-100, 100]", o->x0);
        o->job.walking.x0[k++] = v;
      }
      if (k != 4) throw ParamError("x0", "four comma-separated finite numbers", o->x0);
    }
    if (!std::isfinite(o->job.walking.theta0) || std::fabs(o->job.walking.theta0) > 1.5)
      throw ParamError("theta0", "[-1.5, 1.5] rad", fmt_double(o->job.walking.theta0));
    if (!std::isfinite(o->job.walking.omega0) || std::fabs(o->job.walking.omega0) > 100)
      throw ParamError("omega0", "[-100, 100] rad/s", fmt_double(o->job.walking.omega0));
    sweep::SweepSpec s = walking_time_sweep(o->job);
    apply_sweep_flags(o->sf, s);
    sweep::run_sweep(s);
    return 0;
  };
});

}  // namespace
}  // namespace fog::cli
