// fig13_curves -- Figs. 13A-D: curves of f(x) = x in (parameter, x) planes, coloured by
// stability |f'(x)| < 1, traced by pseudo-arclength continuation with fold and flip detection.
// [reading] The paper's panels: A (tau_l, w), B (tau_r, w), C low speed, D high speed; here C and
// D are the (tau_l, w) plane restricted to the low-speed (-0.6..-0.3) and high-speed
// (-1.6..-0.6) windows. Plus the period-3 curves f^3(x) = x in (tau_l, w) (companion of Fig. 14).
// Writes <out-dir>/fig13{a,b,c,d}_curves.csv, ..._events.csv, fig13p3_*.csv; plot: paper/plot_fig13.py.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "fog/dynamics_runs.hpp"
#include "fog/io.hpp"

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
  std::vector<Panel> panels = {{"fig13a", 1, dyn::Param::tau_l, 0, 8, -1.6, -0.05, base},
                               {"fig13b", 1, dyn::Param::tau_r, 20, 60, -1.6, -0.05, base},
                               {"fig13c", 1, dyn::Param::tau_l, 0, 8, -0.6, -0.3, base},
                               {"fig13d", 1, dyn::Param::tau_l, 0, 8, -1.6, -0.6, base},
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
