// fig13_curves -- Figs. 13A-D: curves of f(x) = x in (parameter, x) planes, coloured by
// stability |f'(x)| < 1, traced by pseudo-arclength continuation with fold and flip detection.
// [reading] The paper's panels: A (tau_l, w), B (tau_r, w), C low speed, D high speed, where C and
// D show "the effect of tau_l and tau_r" at low and high speed (Sec. 4.4): here C and D are
// separate continuations in tau_l in the low-speed (-0.6..-0.3) and high-speed (-1.6..-0.6)
// windows, each for tau_r = 30, 35 and 40 N (files fig13c_tr30_*, fig13c_*, fig13c_tr40_*, ...).
// A and D run to tau_l = 16 N m and B from tau_r = 0, so that the folds where the walking fixed
// points vanish (paper: "for high values of tau_l", "at a sufficiently low value of tau_r") lie
// inside the panels. Plus the period-3 curves f^3(x) = x in (tau_l, w) (companion of Fig. 14).
// Also the freezing region of each panel: the w (= x) intervals, per parameter value, from which
// one of the n steps of f^n freezes (f^n undefined there), edges bisected to 1e-7 rad/s by the
// double step map (exploration, not proven; the rigorous boundary is prove-step's).
// Writes <out-dir>/fig13{a,b,c,d}_curves.csv, ..._events.csv, ..._freeze.csv, fig13p3_*.csv;
// plot: paper/plot_fig13.py.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "fog/dynamics_runs.hpp"
#include "fog/io.hpp"
#include "fog/step_map.hpp"

namespace {

// true when the walk from w freezes within n steps (f^n undefined at w)
bool freezes_within(const fog::IPConstants<double>& c, double w, int n) {
  return fog::iterate(c, w, n).end == fog::OrbitEnd::freeze;
}

// CSV of the freezing intervals [w_lo, w_hi] of x in [x_min, x_max] at q_steps parameter values
std::string freeze_csv(const fog::IPParams& base, fog::dyn::Param q, int n, double q_min, double q_max, double x_min,
                       double x_max, const std::string& command) {
  const int q_steps = 321, w_steps = 800;
  fog::ParamList pl = fog::param_list(base);
  for (auto& kv : pl)
    if (kv.first == fog::dyn::to_string(q)) kv.second = "swept";
  pl.push_back({"param", fog::dyn::to_string(q)});
  pl.push_back({"n", std::to_string(n)});
  pl.push_back({"q_min", fog::fmt_double(q_min)});
  pl.push_back({"q_max", fog::fmt_double(q_max)});
  pl.push_back({"q_steps", std::to_string(q_steps)});
  pl.push_back({"x_min", fog::fmt_double(x_min)});
  pl.push_back({"x_max", fog::fmt_double(x_max)});
  pl.push_back({"w_steps", std::to_string(w_steps)});
  pl.push_back({"meaning", "rows: x intervals [w_lo, w_hi] from which a step of f^n freezes (double step map, edges bisected to 1e-7)"});
  std::string out = fog::csv_param_header(command, pl) + fog::dyn::to_string(q) + ",w_lo,w_hi\n";
  for (int i = 0; i < q_steps; ++i) {
    double qv = q_min + (q_max - q_min) * i / (q_steps - 1);
    fog::IPParams p = base;
    fog::dyn::set_param(p, q, qv);
    fog::IPConstants<double> c = fog::ip_constants<double>(p);
    auto wat = [&](int j) { return x_min + (x_max - x_min) * j / (w_steps - 1); };
    auto edge = [&](double a, double b) {  // fz(a) != fz(b): bisect
      bool fa = freezes_within(c, a, n);
      while (b - a > 1e-7) {
        double m = 0.5 * (a + b);
        (freezes_within(c, m, n) == fa ? a : b) = m;
      }
      return 0.5 * (a + b);
    };
    bool prev = freezes_within(c, wat(0), n);
    double start = x_min;
    for (int j = 1; j < w_steps; ++j) {
      bool cur = freezes_within(c, wat(j), n);
      if (cur != prev) {
        double e = edge(wat(j - 1), wat(j));
        if (cur) start = e;
        else out += fog::fmt_double(qv) + "," + fog::fmt_double(start) + "," + fog::fmt_double(e) + "\n";
        prev = cur;
      }
    }
    if (prev) out += fog::fmt_double(qv) + "," + fog::fmt_double(start) + "," + fog::fmt_double(x_max) + "\n";
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fog;
  CLI::App app{"Figs. 13A-D: continuation curves of f(x) = x"};
  std::string out_dir = ".";
  app.add_option("--out-dir", out_dir, "directory for the CSV files")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  IPParams base;  // tau_l = 5, tau_r = 35
  base.phi = "-1.57";
  struct Panel {
    const char* name;
    int n;
    dyn::Param q;
    double q_min, q_max, x_min, x_max;
    IPParams p;
  };
  IPParams p14 = base;
  p14.phi = "-pi/2";
  IPParams tr30 = base, tr40 = base;
  tr30.tau_r = "30";
  tr40.tau_r = "40";
  std::vector<Panel> panels = {{"fig13a", 1, dyn::Param::tau_l, 0, 16, -1.6, -0.05, base},
                               {"fig13b", 1, dyn::Param::tau_r, 0, 60, -1.6, -0.05, base},
                               {"fig13c", 1, dyn::Param::tau_l, 0, 8, -0.6, -0.3, base},
                               {"fig13c_tr30", 1, dyn::Param::tau_l, 0, 8, -0.6, -0.3, tr30},
                               {"fig13c_tr40", 1, dyn::Param::tau_l, 0, 8, -0.6, -0.3, tr40},
                               {"fig13d", 1, dyn::Param::tau_l, 0, 16, -1.6, -0.6, base},
                               {"fig13d_tr30", 1, dyn::Param::tau_l, 0, 16, -1.6, -0.6, tr30},
                               {"fig13d_tr40", 1, dyn::Param::tau_l, 0, 16, -1.6, -0.6, tr40},
                               {"fig13p3", 3, dyn::Param::tau_l, 0, 8, -0.6, -0.3, p14}};
  try {
    for (const Panel& pn : panels) {
      dyn::ContinuationOptions o;
      o.n = pn.n;
      o.q = pn.q;
      o.q_min = pn.q_min;
      o.q_max = pn.q_max;
      o.x_min = pn.x_min;
      o.x_max = pn.x_max;
      o.seed_q = 17;
      o.seed_x = 400;
      o.ds_max = 0.005;
      o.ds = 0.005;
      std::string curves, events;
      dyn::ContinuationResult r;
      dyn::continuation_csv(pn.p, o, std::string("fig13_curves ") + pn.name, curves, events, &r);
      write_file_atomic(out_dir + "/" + pn.name + "_curves.csv", curves);
      write_file_atomic(out_dir + "/" + pn.name + "_events.csv", events);
      write_file_atomic(out_dir + "/" + pn.name + "_freeze.csv",
                        freeze_csv(pn.p, pn.q, pn.n, pn.q_min, pn.q_max, pn.x_min, pn.x_max,
                                   std::string("fig13_curves ") + pn.name + " freezing region"));
      long folds = 0, flips = 0;
      for (auto& c : r.curves)
        for (auto& e : c.events) folds += e.type == dyn::EventType::fold, flips += e.type == dyn::EventType::flip;
      std::fprintf(stderr, "%s: %zu curves, %ld folds, %ld flips (%ld seeds)\n", pn.name, r.curves.size(), folds, flips,
                   r.seeds);
    }
  } catch (const ParamError& e) {
    std::fprintf(stderr, "fig13_curves: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fig13_curves: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
