// fog interventions -- the paper's interventions as maps a clinician can read: the certified
// safe-walking band, the basin boundary and "no slow walking" as the intervention parameter varies
// (cadence cueing f1 = f2, step length theta_reset, push-off training tau_r), or the proven fate of
// each initial speed (swaying). Rigorous columns come from fog/rigorous/interventions.hpp (interval
// arithmetic, a status per row); explore_* columns are double-precision exploration (fog::dyn).
// A sharded, checkpointed, multi-threaded sweep (fog/sweep.hpp).
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>

#include "cli.hpp"
#include "fog/clinical.hpp"
#include "fog/rigorous/interventions.hpp"
#include "sweep_flags.hpp"

namespace fog::cli {
namespace {

namespace R = fog::rigorous;

struct IntOpts {
  IPParams base;
  std::string intervention;
  sweep::Axis axis{0, 0, 0};
  double w_lo = -3, w_hi = -0.02;
  bool fast_side = false;
  int census = 200, census_steps = 2000;
  long fate_pieces = 20000;
  SweepFlags sf;
};

std::string num(double x) { return std::isfinite(x) ? fmt_double(x) : ""; }
std::string pr(bool b) { return b ? "proven" : "not_proven"; }
std::string clean(std::string s) {
  for (char& ch : s)
    if (ch == ',' || ch == '"' || ch == '\n') ch = ';';
  if (s.size() > 200) s = s.substr(0, 197) + "...";
  return s;
}

// Default axes (issue part 4): cadence 0.6..1.6 Hz, step length -0.15..-0.05 rad, push-off 25..60 N,
// sway w0 -1.2..-0.2 rad/s.
sweep::Axis default_axis(R::Intervention i) {
  switch (i) {
    case R::Intervention::cadence: return {0.6, 1.6, 21};
    case R::Intervention::step_length: return {-0.15, -0.05, 21};
    case R::Intervention::push_off: return {25, 60, 36};
    case R::Intervention::sway: return {-1.2, -0.2, 101};
  }
  return {};
}

Registrar reg(
    "interventions",
    "cadence cueing (f1 = f2), step length (theta_reset), swaying (initial speed), push-off training (tau_r): the "
    "proven safe-walking band, basin boundary and 'no slow walking' as the intervention varies; CSV",
    [](CLI::App& sub) -> Runner {
      auto o = std::make_shared<IntOpts>();
      add_ip_params(sub, o->base);
      sub.add_option("--intervention", o->intervention,
                     "cadence (f1 = f2, Hz; default 0.6..1.6), step-length (theta_reset, rad, theta_h tied by --hip-rule "
                     "twice_step; default -0.15..-0.05), sway (initial speed w0, rad/s; default -1.2..-0.2), push-off "
                     "(tau_r, N; default 25..60)")
          ->required()
          ->check(CLI::IsMember({"cadence", "step-length", "sway", "push-off"}));
      add_finite(sub, "--from", o->axis.from, "first value of the intervention parameter (default per intervention)");
      add_finite(sub, "--to", o->axis.to, "last value (default per intervention)");
      sub.add_option("--steps", o->axis.steps, "number of values, in [1, 100000] (default per intervention)");
      add_finite(sub, "--w-lo", o->w_lo, "fastest speed of the proofs, rad/s, < w-hi");
      add_finite(sub, "--w-hi", o->w_hi, "slowest speed of the proofs, rad/s, in (w-lo, 0)");
      sub.add_flag("--fast-side", o->fast_side,
                   "also prove per row that every speed between w-lo and the boundary enters the band (slow where f' "
                   "is near 1 at the fast orbit)");
      sub.add_option("--fate-pieces", o->fate_pieces,
                     "piece limit of each fate proof (no slow walking, fast side), in [100, 1e7]; a row past it is "
                     "not_proven with the reason")
          ->capture_default_str();
      sub.add_option("--census", o->census, "exploration: initial speeds of the double census per row, in [1, 100000]")
          ->capture_default_str();
      sub.add_option("--census-steps", o->census_steps, "exploration: steps per census walker, in [1, 1e6]")
          ->capture_default_str();
      add_sweep_flags(sub, o->sf);
      return [o, &sub]() -> int {
        const R::Intervention iv = R::parse_intervention(o->intervention);
        sweep::Axis ax = default_axis(iv);
        if (sub.count("--from")) ax.from = o->axis.from;
        if (sub.count("--to")) ax.to = o->axis.to;
        if (sub.count("--steps")) ax.steps = o->axis.steps;
        if (ax.steps < 1 || ax.steps > 100000) throw ParamError("steps", "[1, 100000]", std::to_string(ax.steps));
        if (!(o->w_lo < o->w_hi)) throw ParamError("w-lo", "< w-hi", fmt_double(o->w_lo));
        if (!(o->w_hi < 0)) throw ParamError("w-hi", "in (w-lo, 0)", fmt_double(o->w_hi));
        if (o->census < 1 || o->census > 100000) throw ParamError("census", "[1, 100000]", std::to_string(o->census));
        if (o->census_steps < 1 || o->census_steps > 1000000)
          throw ParamError("census-steps", "[1, 1e6]", std::to_string(o->census_steps));
        o->base.validate();
        if (o->base.clock != ForcingClock::per_step)
          throw ParamError("clock", "per_step (the step map restarts the forcing clock at every heel strike)",
                           to_string(o->base.clock));
        const std::string pname = R::intervention_param(iv);
        if (iv == R::Intervention::sway) {
          for (double x : {ax.from, ax.to})
            if (!(x < 0)) throw ParamError("from/to", "initial speeds w0 < 0 (rad/s)", fmt_double(x));
        } else {
          for (double x : {ax.from, ax.to}) {
            try {
              R::apply_intervention(o->base, iv, Value::from_double(x));
            } catch (const ParamError& e) {
              if (e.name() == "hip-rule") throw;
              std::string w = e.what();
              const auto pos = w.find("allowed ");
              throw ParamError("from/to", pname + " in " + (pos == std::string::npos ? w : w.substr(pos + 8)),
                               fmt_double(x));
            }
          }
        }
        R::BasinOptions bo;
        bo.w_lo = o->w_lo;
        bo.w_hi = o->w_hi;
        if (o->fate_pieces < 100 || o->fate_pieces > 10000000)
          throw ParamError("fate-pieces", "[100, 1e7]", std::to_string(o->fate_pieces));
        bo.fast_side = o->fast_side || iv == R::Intervention::sway;  // sway: the fast side is the claim
        bo.fate_pieces = o->fate_pieces;
        bo.slow_side = true;
        bo.slow_freeze = iv != R::Intervention::sway;

        ParamList pl = param_list(o->base);
        for (auto& kv : pl)
          if ((iv == R::Intervention::cadence && (kv.first == "f1" || kv.first == "f2")) ||
              (iv == R::Intervention::step_length && (kv.first == "theta_reset" || kv.first == "theta_h")) ||
              (iv == R::Intervention::push_off && kv.first == "tau_r"))
            kv.second = iv == R::Intervention::step_length && kv.first == "theta_h" ? "swept (hip rule)" : "swept";
        pl.push_back({"intervention", R::to_string(iv)});
        pl.push_back({"parameter", pname});
        pl.push_back({"from", fmt_double(ax.from)});
        pl.push_back({"to", fmt_double(ax.to)});
        pl.push_back({"steps", std::to_string(ax.steps)});
        pl.push_back({"w_lo", fmt_double(o->w_lo)});
        pl.push_back({"w_hi", fmt_double(o->w_hi)});
        pl.push_back({"fast_side", bo.fast_side ? "proven per row" : "not asked"});
        pl.push_back({"fate_pieces", std::to_string(o->fate_pieces)});
        pl.push_back({"census", std::to_string(o->census)});
        pl.push_back({"census_steps", std::to_string(o->census_steps)});
        pl.push_back({"rigorous", "band_*, boundary_*, no_slow_walking, status: interval proofs "
                                  "(fog/rigorous/interventions.hpp) at the row's exact decimal value"});
        pl.push_back({"exploration", "explore_*: double-precision map, not proven"});

        sweep::SweepSpec s;
        s.n_points = ax.steps;
        s.label = "interventions";
        s.comments = csv_param_header("interventions", pl);
        const IPParams base = o->base;
        const int census = o->census, census_steps = o->census_steps;
        if (iv == R::Intervention::sway) {
          // one theorem at the base parameters classifies every initial speed
          auto theorem = std::make_shared<R::BasinBoundary>();
          auto once = std::make_shared<std::once_flag>();
          s.columns = "index,w0,proven_fate,boundary_lo,boundary_hi,band_lo,band_hi,status,explore_fate,explore_steps\n";
          s.point = [=](long i) {
            std::call_once(*once, [&] { *theorem = R::prove_basin_boundary(base, R::ParamBox{}, bo); });
            const R::BasinBoundary& t = *theorem;
            const double w0 = ax.at(i);
            std::string fate = "undecided";
            const bool ok = t.status == R::ProofStatus::verified && t.boundary_proven;
            if (ok && !t.band.J.empty()) {
              const auto J = t.band.J[0];
              if (w0 >= J.first && w0 <= J.second) fate = "safe_band";
              else if (t.fast_side && w0 >= t.w_lo && w0 < t.boundary.x[0].lower()) fate = "enters_band";
              else if (t.slow_side && w0 > t.boundary.x[0].upper() && w0 <= t.w_hi) fate = "freezes_or_stays_slow";
            }
            // exploration: the double walk from w0
            const IPConstants<double> c = ip_constants<double>(base);
            const Orbit orb = iterate(c, w0, census_steps);
            std::string efate = orb.end == OrbitEnd::freeze ? "freeze" : "walks";
            if (orb.end != OrbitEnd::freeze && ok && !t.band.J.empty()) {
              const double wl = orb.w.back();
              efate = wl >= t.band.J[0].first && wl <= t.band.J[0].second ? "fast" : "slow";
            }
            return std::to_string(i) + "," + fmt_double(w0) + "," + fate + "," +
                   (ok ? num(t.boundary.x[0].lower()) + "," + num(t.boundary.x[0].upper()) : ",") + "," +
                   (t.band.J.empty() ? "," : num(t.band.J[0].first) + "," + num(t.band.J[0].second)) + "," +
                   to_string(t.status) + "," + efate + "," + std::to_string(orb.w.size() - 1) + "\n";
          };
        } else {
          s.columns = "index," + pname +
                      ",fast_lo,fast_hi,band_lo,band_hi,band_width,band_status,boundary_lo,boundary_hi,boundary_status,"
                      "fast_side,slow_side,no_slow_walking,status,step_calls,reason,explore_frozen,explore_fast,"
                      "explore_slow,explore_mean_freeze_steps\n";
          s.point = [=](long i) {
            const double x = ax.at(i);
            const IPParams p = R::apply_intervention(base, iv, Value::from_double(x));
            const R::BasinBoundary r = R::prove_basin_boundary(p, R::ParamBox{}, bo);
            std::string row = std::to_string(i) + "," + fmt_double(x) + ",";
            row += r.fast_proven ? num(r.fast.x[0].lower()) + "," + num(r.fast.x[0].upper()) + "," : ",,";
            const bool band = r.band.status == R::ProofStatus::verified;
            row += band ? num(r.band.J[0].first) + "," + num(r.band.J[0].second) + "," + num(r.band_width()) + ","
                        : ",,,";
            row += pr(band) + ",";
            row += r.boundary_proven ? num(r.boundary.x[0].lower()) + "," + num(r.boundary.x[0].upper()) + "," : ",,";
            row += pr(r.boundary_proven) + "," + (bo.fast_side ? pr(r.fast_side) : "not_asked") + "," + pr(r.slow_side) +
                   "," + pr(r.no_slow_walking) + "," + to_string(r.status) + "," + std::to_string(r.step_calls) + "," +
                   clean(r.reason + (r.slow_freeze_reason.empty() ? "" : "; " + r.slow_freeze_reason)) + ",";
            // exploration: census of the speeds slower than the (double) fast orbit
            const IPConstants<double> c = ip_constants<double>(p);
            const double fast_below = r.boundary_proven ? r.boundary.x[0].lower() : (band ? r.band.J[0].second : o->w_lo);
            const double lo = r.boundary_proven ? r.boundary.x[0].upper() : fast_below;
            const dyn::SpeedCensus sc = dyn::speed_census(c, lo, o->w_hi, census, census_steps, fast_below);
            row += std::to_string(sc.frozen) + "," + std::to_string(sc.fast) + "," + std::to_string(sc.slow) + "," +
                   num(sc.mean_freeze_steps) + "\n";
            return row;
          };
        }
        apply_sweep_flags(o->sf, s);
        sweep::SweepReport rep = sweep::run_sweep(s);
        if (!o->sf.quiet)
          std::fprintf(stderr, "interventions: %ld values (%ld resumed), %d threads, %.3f s wall\n", rep.total,
                       rep.resumed, rep.threads, rep.seconds);
        return 0;
      };
    });

}  // namespace
}  // namespace fog::cli
