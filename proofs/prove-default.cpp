// prove-default -- the default theorem: at tau_l = 5, tau_r = 35, phi = -pi/2 (docs/MODEL.md defaults)
// the step map has a period-3 orbit (existence, uniqueness in a box, minimal period 3, stability)
// and is chaotic on a compact invariant set (covering relations, topological entropy >= log of the
// golden ratio). Writes both certificates into --out (default out/certificates).
// Exit 0 only if both are proven.
#include <CLI/CLI.hpp>

#include "common/ip_flags.hpp"
#include "common/proof_runs.hpp"

int main(int argc, char** argv) {
  using namespace fog;
  CLI::App app{"prove-default: period-3 orbit and chaos of the step map at the default parameters"};
  IPParams p;  // defaults: tau_l = 5, tau_r = 35, phi = -pi/2
  proofs::add_ip_flags(app, p);
  std::string out = "out/certificates";
  app.add_option("--out", out, "directory for the certificates")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "prove-default: error: %s\n", e.what());
    return 2;
  }
  return proofs::guarded_main("prove-default", [&]() -> int {
    proofs::check_map_params(p);
    if (out.empty()) throw ParamError("out", "a directory path", "\"\"");
    proofs::PeriodicRun orbit;
    orbit.period = 3;
    orbit.certificate = out + "/periodic-orbit-p3.json";
    int r1 = proofs::run_periodic_orbit(p, orbit);
    std::printf("\n");
    proofs::HorseshoeRun hs;
    hs.certificate = out + "/horseshoe.json";
    int r2 = proofs::run_horseshoe(p, hs);
    std::printf("\n%s period_3_orbit\n%s chaos (entropy bound)\n", proofs::mark(r1 == 0), proofs::mark(r2 == 0));
    std::printf("final verdict: %s\n", (r1 == 0 && r2 == 0) ? "PROVEN (period-3 orbit and chaos)" : "NOT PROVEN");
    return (r1 == 0 && r2 == 0) ? 0 : 1;
  });
}
