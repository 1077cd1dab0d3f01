// fog bifurcation / merge-shards / maps / fixed-points / period3-region / table1 --
// the one-dimensional dynamics of the IP step map (Figs. 9-14, Table 1). Exploration code in
// double precision (not rigorous). Long sweeps are multi-threaded, deterministic, shardable
// (--shard i/N + merge-shards), checkpointed and resumable (fog/sweep.hpp).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "fog/cli_flags.hpp"
#include "fog/dynamics_runs.hpp"
#include "fog/sweep.hpp"
#include "diag_flags.hpp"
#include "sweep_flags.hpp"

namespace fog::cli {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Failure("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void emit(const std::string& path, const std::string& text) {
  if (path == "-" || path.empty())
    std::cout << text;
  else
    write_file_atomic(path, text);
}

// ---- bifurcation ----------------------------------------------------------------------------
struct BifOpts {
  dyn::BifurcationConfig cfg;
  SweepFlags sf;
  std::string regions;
};

Registrar bif_reg(
    "bifurcation",
    "orbit diagram of the map over one parameter (Fig. 9 defaults): attractor points, period, freezing, Lyapunov",
    [](CLI::App& sub) -> Runner {
      auto o = std::make_shared<BifOpts>();
      add_ip_params(sub, o->cfg.base);
      sub.add_option("--param", o->cfg.axis, "sweep axis: tau_l, tau_r, phi, theta_reset, g, l, m, f1, f2 or w0")
          ->capture_default_str();
      add_finite(sub, "--from", o->cfg.from, "first axis value (e.g. -2pi)");
      add_finite(sub, "--to", o->cfg.to, "last axis value");
      sub.add_option("--steps", o->cfg.steps, "number of axis values, in [1, 1e8]")->capture_default_str();
      add_diag_flags(sub, o->cfg.diag);
      flags::add_model_flag(sub, o->cfg.diag.step.model);  // ip-nonlinear: every step by fog::step (the tabulated stepper dispatches)
      add_sweep_flags(sub, o->sf);
      sub.add_option("--regions", o->regions,
                     "also write the regime runs (periodic / chaotic / freezing intervals) to this CSV "
                     "(needs --out FILE, unsharded)");
      return [o]() -> int {
        std::string axis = o->cfg.axis;
        std::replace(axis.begin(), axis.end(), '-', '_');
        o->cfg.axis = axis;
        sweep::SweepSpec s = dyn::bifurcation_spec(o->cfg, "bifurcation");
        apply_sweep_flags(o->sf, s);
        if (!o->regions.empty() && (s.output == "-" || s.shard.count > 1))
          throw ParamError("regions", "only with --out FILE and no --shard", o->regions);
        sweep::SweepReport rep = sweep::run_sweep(s);
        if (!o->sf.quiet)
          std::fprintf(stderr, "bifurcation: %ld values (%ld resumed), %d threads, %.3f s wall\n", rep.total, rep.resumed,
                       rep.threads, rep.seconds);
        if (!o->regions.empty()) {
          auto runs = dyn::regime_runs_from_csv(read_text(s.output));
          write_file_atomic(o->regions, s.comments + dyn::regime_runs_csv(runs, axis));
          if (!o->sf.quiet) std::fprintf(stderr, "%s", dyn::regime_summary(runs, axis).c_str());
        }
        return 0;
      };
    });

// ---- merge-shards ---------------------------------------------------------------------------
struct MergeOpts {
  std::vector<std::string> inputs;
  std::string out = "-";
};
Registrar merge_reg("merge-shards", "join the shard CSVs of a sweep (any order) into the whole run's CSV",
                    [](CLI::App& sub) -> Runner {
                      auto o = std::make_shared<MergeOpts>();
                      sub.add_option("inputs", o->inputs, "shard files")->required();
                      sub.add_option("-o,--out", o->out, "output path ('-' = stdout)")->capture_default_str();
                      return [o]() -> int {
                        try {
                          sweep::merge_shards(o->inputs, o->out);
                        } catch (const std::runtime_error& e) {
                          throw Failure(e.what());
                        }
                        return 0;
                      };
                    });

// ---- maps -----------------------------------------------------------------------------------
struct MapsOpts {
  dyn::MapsConfig cfg;
  std::string values;
  std::string out = "-", crossings;
  int threads = 0;
};
Registrar maps_reg("maps", "f, f^2, f^3 on a w grid (freezing marked) and their diagonal crossings (Figs. 10-12)",
                   [](CLI::App& sub) -> Runner {
                     auto o = std::make_shared<MapsOpts>();
                     add_ip_params(sub, o->cfg.base);
                     sub.add_option("--family", o->cfg.family, "parameter varied between panels (e.g. tau_l)");
                     sub.add_option("--values", o->values, "comma-separated values of --family (e.g. 0,1,2,3,4,5)");
                     add_finite(sub, "--w-from", o->cfg.w_from, "first w, rad/s, < 0");
                     add_finite(sub, "--w-to", o->cfg.w_to, "last w, rad/s, < 0");
                     sub.add_option("--w-steps", o->cfg.w_steps, "grid points in w, in [2, 1e7]")->capture_default_str();
                     sub.add_option("--max-n", o->cfg.max_n, "highest iterate f^n, in [1, 16]")->capture_default_str();
                     sub.add_option("-o,--out", o->out, "map CSV ('-' = stdout)")->capture_default_str();
                     sub.add_option("--crossings", o->crossings, "also write the diagonal crossings CSV here");
                     sub.add_option("--threads", o->threads, "threads (0 = all cores)")->capture_default_str();
                     flags::add_model_flag(sub, o->cfg.step.model);
                     return [o]() -> int {
                       if (!o->values.empty()) {
                         std::stringstream ss(o->values);
                         std::string item;
                         while (std::getline(ss, item, ',')) {
                           try {
                             o->cfg.values.push_back(Value(item).approx());
                           } catch (const std::invalid_argument&) {
                             throw ParamError("values", "comma-separated numbers", o->values);
                           }
                         }
                       }
                       if (!o->cfg.family.empty()) std::replace(o->cfg.family.begin(), o->cfg.family.end(), '-', '_');
                       if (o->threads < 0) throw ParamError("threads", ">= 0", std::to_string(o->threads));
                       emit(o->out, dyn::maps_csv(o->cfg, "maps", o->threads));
                       if (!o->crossings.empty()) emit(o->crossings, dyn::crossings_csv(o->cfg, "maps", o->threads));
                       return 0;
                     };
                   });

// ---- fixed-points ---------------------------------------------------------------------------
struct FpOpts {
  IPParams p;
  dyn::ContinuationOptions c;
  std::string param = "tau_l";
  std::string out = "-", events;
};
Registrar fp_reg("fixed-points",
                 "curves of f^n(x) = x in the (parameter, x) plane by pseudo-arclength continuation, with folds, "
                 "flips and stability (Fig. 13)",
                 [](CLI::App& sub) -> Runner {
                   auto o = std::make_shared<FpOpts>();
                   o->p.phi = "-1.57";
                   add_ip_params(sub, o->p);
                   sub.add_option("--param", o->param, "continuation parameter")->capture_default_str();
                   sub.add_option("-n,--n", o->c.n, "iterate order n of f^n(x) = x, in [1, 64]")->capture_default_str();
                   add_finite(sub, "--q-min", o->c.q_min, "parameter lower bound");
                   add_finite(sub, "--q-max", o->c.q_max, "parameter upper bound");
                   add_finite(sub, "--x-min", o->c.x_min, "velocity lower bound, rad/s");
                   add_finite(sub, "--x-max", o->c.x_max, "velocity upper bound, rad/s, < 0");
                   sub.add_option("--seed-q", o->c.seed_q, "parameter values sampled for seeds")->capture_default_str();
                   sub.add_option("--seed-x", o->c.seed_x, "x grid points per seed value")->capture_default_str();
                   add_finite(sub, "--ds-max", o->c.ds_max, "largest continuation step (box-scaled)");
                   sub.add_option("-o,--out", o->out, "curves CSV ('-' = stdout)")->capture_default_str();
                   sub.add_option("--events", o->events, "also write folds/flips/ends CSV here");
                   flags::add_model_flag(sub, o->c.step.model);
                   return [o]() -> int {
                     o->c.q = dyn::parse_param(o->param);
                     if (o->c.ds > o->c.ds_max) o->c.ds = o->c.ds_max;
                     std::string curves, events;
                     dyn::ContinuationResult r;
                     dyn::continuation_csv(o->p, o->c, "fixed-points", curves, events, &r);
                     emit(o->out, curves);
                     if (!o->events.empty()) emit(o->events, events);
                     std::fprintf(stderr, "fixed-points: %zu curves from %ld seeds (%ld already on a curve)\n",
                                  r.curves.size(), r.seeds, r.seeds_on_curves);
                     return 0;
                   };
                 });

// ---- period3-region -------------------------------------------------------------------------
struct P3Opts {
  dyn::Period3Config cfg;
  SweepFlags sf;
};
Registrar p3_reg("period3-region",
                 "period-3 orbits and their stability over the (tau_l, tau_r) plane (Fig. 14)",
                 [](CLI::App& sub) -> Runner {
                   auto o = std::make_shared<P3Opts>();
                   o->cfg.diag.w0 = o->cfg.w0;
                   add_ip_params(sub, o->cfg.base);
                   add_finite(sub, "--tl-from", o->cfg.tau_l.from, "tau_l axis start, N m");
                   add_finite(sub, "--tl-to", o->cfg.tau_l.to, "tau_l axis end, N m");
                   sub.add_option("--tl-steps", o->cfg.tau_l.steps, "tau_l axis points")->capture_default_str();
                   add_finite(sub, "--tr-from", o->cfg.tau_r.from, "tau_r axis start, N");
                   add_finite(sub, "--tr-to", o->cfg.tau_r.to, "tau_r axis end, N");
                   sub.add_option("--tr-steps", o->cfg.tau_r.steps, "tau_r axis points")->capture_default_str();
                   add_finite(sub, "--w0", o->cfg.w0, "initial velocity of the attractor test, rad/s");
                   add_finite(sub, "--w-from", o->cfg.w_from, "f^3(x) = x sampled from this w");
                   add_finite(sub, "--w-to", o->cfg.w_to, "... to this w (< 0)");
                   sub.add_option("--w-steps", o->cfg.w_steps, "w grid points")->capture_default_str();
                   add_sweep_flags(sub, o->sf);
                   flags::add_model_flag(sub, o->cfg.diag.step.model);
                   return [o]() -> int {
                     if (o->cfg.tau_l.steps < 1 || o->cfg.tau_l.steps > 100000)
                       throw ParamError("tl-steps", "[1, 100000]", std::to_string(o->cfg.tau_l.steps));
                     if (o->cfg.tau_r.steps < 1 || o->cfg.tau_r.steps > 100000)
                       throw ParamError("tr-steps", "[1, 100000]", std::to_string(o->cfg.tau_r.steps));
                     sweep::SweepSpec s = dyn::period3_spec(o->cfg, "period3-region");
                     apply_sweep_flags(o->sf, s);
                     sweep::run_sweep(s);
                     return 0;
                   };
                 });

// ---- table1 ---------------------------------------------------------------------------------
struct T1Opts {
  dyn::Table1Config cfg = dyn::Table1Config::paper();
  std::string out = "-", statements = "-";
  int threads = 0;
};
Registrar t1_reg("table1",
                 "Table 1 as computed statements: effect of raising tau_l, phi, tau_r, |theta_reset| on the periodic "
                 "orbits and freezing",
                 [](CLI::App& sub) -> Runner {
                   auto o = std::make_shared<T1Opts>();
                   sub.add_option("--samples", o->cfg.samples, "parameter values per row")->capture_default_str();
                   add_finite(sub, "--low-from", o->cfg.low_from, "low-speed window start, rad/s");
                   add_finite(sub, "--low-to", o->cfg.low_to, "low-speed window end, rad/s");
                   sub.add_option("--w-steps", o->cfg.w_steps, "w grid points")->capture_default_str();
                   add_finite(sub, "--w0", o->cfg.diag.w0, "initial velocity of the attractor test, rad/s");
                   sub.add_option("-o,--out", o->out, "data CSV ('-' = stdout)")->capture_default_str();
                   sub.add_option("--statements", o->statements, "statements text file ('-' = stdout)")
                       ->capture_default_str();
                   sub.add_option("--threads", o->threads, "threads (0 = all cores)")->capture_default_str();
                   return [o]() -> int {
                     std::string data, st;
                     dyn::table1(o->cfg, "table1", data, st, o->threads);
                     emit(o->out, data);
                     emit(o->statements, st);
                     return 0;
                   };
                 });

}  // namespace
}  // namespace fog::cli
