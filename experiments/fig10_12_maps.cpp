// fig10_12_maps -- Figs. 10, 11, 12A, 12B: f, f^2, f^3 against the diagonal for the paper's
// parameter families, the freezing set marked (the map is undefined there), and the points where
// f^n crosses the diagonal listed. Writes <out-dir>/fig{10,11,12a,12b}_maps.csv and
// ..._crossings.csv; plot: paper/plot_maps.py. Exploration (double precision), not rigorous.
//   Fig. 10:  tau_l = 0..5,          tau_r = 35, phi = -1.57, theta_reset = -0.1
//   Fig. 11:  phi = -6.28..-1.28,    tau_r = 35, tau_l = 5,   theta_reset = -0.1 (Table 1's range)
//   Fig. 12A: tau_r = 30..55,        tau_l = 5,  phi = -1.57, theta_reset = -0.1
//   Fig. 12B: |theta_reset| = 0.05..0.15, tau_r = 35, phi = -1.57, tau_l = 0.5
#include <CLI/CLI.hpp>
#include <cstdio>

#include "fog/dynamics_runs.hpp"
#include "fog/io.hpp"

int main(int argc, char** argv) {
  using namespace fog;
  CLI::App app{"Figs. 10-12B: maps f, f^2, f^3 and their diagonal crossings"};
  std::string out_dir = ".";
  int threads = 0;
  long w_steps = 901;
  double w_from = -0.7, w_to = -0.25;
  app.add_option("--out-dir", out_dir, "directory for the CSV files")->capture_default_str();
  app.add_option("--threads", threads, "threads (0 = all cores)")->capture_default_str();
  app.add_option("--w-steps", w_steps, "w grid points")->capture_default_str();
  app.add_option("--w-from", w_from, "first w, rad/s")->capture_default_str();
  app.add_option("--w-to", w_to, "last w, rad/s")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  struct Fig {
    const char* name;
    const char* family;
    std::vector<double> values;
    IPParams base;
  };
  IPParams f10;
  f10.phi = "-1.57";
  IPParams f11;  // tau_l = 5, tau_r = 35
  IPParams f12b = f10;
  f12b.tau_l = "0.5";
  std::vector<Fig> figs = {{"fig10", "tau_l", {0, 1, 2, 3, 4, 5}, f10},
                           {"fig11", "phi", {-6.28, -5.28, -4.28, -3.28, -2.28, -1.28}, f11},
                           {"fig12a", "tau_r", {30, 35, 40, 45, 50, 55}, f10},
                           {"fig12b", "theta_reset", {-0.05, -0.07, -0.09, -0.11, -0.13, -0.15}, f12b}};
  try {
    for (const Fig& f : figs) {
      dyn::MapsConfig cfg;
      cfg.base = f.base;
      cfg.family = f.family;
      cfg.values = f.values;
      cfg.w_from = w_from;
      cfg.w_to = w_to;
      cfg.w_steps = w_steps;
      std::string cmd = std::string("fig10_12_maps ") + f.name;
      write_file_atomic(out_dir + "/" + f.name + "_maps.csv", dyn::maps_csv(cfg, cmd, threads));
      write_file_atomic(out_dir + "/" + f.name + "_crossings.csv", dyn::crossings_csv(cfg, cmd, threads));
      std::fprintf(stderr, "%s: %s_maps.csv, %s_crossings.csv\n", f.name, f.name, f.name);
    }
  } catch (const ParamError& e) {
    std::fprintf(stderr, "fig10_12_maps: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fig10_12_maps: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
