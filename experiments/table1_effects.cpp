// table1_effects -- Table 1 as computed statements: for each parameter and range of the paper's
// Table 1 (tau_l [0, 5] Fig. 10; phi [-6.28, -1.28] Fig. 11; tau_r [30, 55] Fig. 12A;
// |theta_reset| [0.05, 0.15] Fig. 12B), what raising it does to the periodic orbits in the
// low-speed window, the freezing boundary and the attractor from w0, derived from the data.
// Writes <out-dir>/table1_data.csv and table1_statements.txt (also printed).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "fog/dynamics_runs.hpp"
#include "fog/io.hpp"

int main(int argc, char** argv) {
  using namespace fog;
  CLI::App app{"Table 1: computed effects of raising each parameter"};
  dyn::Table1Config cfg = dyn::Table1Config::paper();
  std::string out_dir = ".";
  int threads = 0;
  app.add_option("--out-dir", out_dir, "directory for the outputs")->capture_default_str();
  app.add_option("--samples", cfg.samples, "parameter values per row")->capture_default_str();
  app.add_option("--threads", threads, "threads (0 = all cores)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::string data, st;
    dyn::table1(cfg, "table1_effects", data, st, threads);
    write_file_atomic(out_dir + "/table1_data.csv", data);
    write_file_atomic(out_dir + "/table1_statements.txt", st);
    std::cout << st;
  } catch (const ParamError& e) {
    std::fprintf(stderr, "table1_effects: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "table1_effects: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
