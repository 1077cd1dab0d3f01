// fog-check -- the independent certificate checker (FLINT/Arb ball arithmetic, its own model,
// step map, Krawczyk, covering, cascade and region checks; no code shared with the provers).
//
//   fog-check CERTIFICATE [CERTIFICATE...] [--precision BITS]
//
// Dispatch on the certificate's kind (schema 1 and 2): step (prove-step; schema 1 has no kind
// but "program": "prove-step"), periodic_orbit, covering, cascade (or "fog.cascade_certificate"),
// regions (a prove-regions CSV, or a JSON with kind "regions").
// Every stated claim is re-proven or reported as "not confirmed: <check> <box>: <reason>".
// Exit: 0 every claim of every certificate confirmed; 1 something not confirmed; 2 malformed
// input (unreadable file, invalid JSON, a missing or malformed field: the message names it).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report.hpp"

namespace {

using namespace fogcheck;

int check_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  Report r;
  auto t0 = std::chrono::steady_clock::now();
  std::printf("== fog-check %s\n", path.c_str());
  size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] != '{') {
    check_regions_csv(text, path, r);
  } else {
    json j;
    try {
      j = json::parse(text);
    } catch (const std::exception& e) {
      throw BadInput(path + ": invalid JSON: " + e.what());
    }
    if (!j.is_object()) throw BadInput(path + ": the certificate must be a JSON object");
    const long schema = int_field(j, "schema_version", "certificate", 1, 2);
    std::string kind;
    if (j.contains("kind")) kind = str_field(j, "kind", "certificate");
    else if (j.contains("program") && j["program"] == "prove-step") kind = "step";
    else throw BadInput("certificate.kind: missing");
    if (schema == 2)
      for (const char* k : {"tool", "checks"})
        if (!j.contains(k)) throw BadInput(std::string("certificate.") + k + ": missing (schema 2 header)");
    std::printf("kind: %s (schema %ld)\n", kind.c_str(), schema);
    if (kind == "step") check_step(j, r);
    else if (kind == "periodic_orbit") check_periodic_orbit(j, r);
    else if (kind == "covering") check_covering(j, r);
    else if (kind == "cascade" || kind == "fog.cascade_certificate") check_cascade(j, r);
    else if (kind == "regions") check_regions_json(j, r);
    else throw BadInput("certificate.kind: unknown kind \"" + kind + "\"");
  }
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.ok())
    std::printf("CONFIRMED: %s: every claim re-proven by fog-check (Arb, %ld bits; %d checks, %.2f s)\n", path.c_str(),
                static_cast<long>(prec()), r.passed(), sec);
  else
    std::printf("NOT CONFIRMED: %s: %d check(s) not confirmed, %d confirmed (%.2f s)\n", path.c_str(), r.failed(), r.passed(), sec);
  return r.ok() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fog-check: the INDEPENDENT certificate checker (FLINT/Arb ball arithmetic, its own model and\n"
               "algorithms; shares no code with the provers). Re-proves every claim of prove-step, prove-periodic-orbit,\n"
               "prove-horseshoe, prove-default, prove-cascade and prove-regions certificates.\n"
               "Exit 0: everything confirmed; 1: something not confirmed; 2: malformed input."};
  std::vector<std::string> files;
  long bits = 128;
  app.add_option("certificates", files, "certificate files (JSON; prove-regions CSV)")->required();
  app.add_option("--precision", bits, "Arb working precision in bits, 64..1024")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fog-check: error: %s\n", e.what());
    return 2;
  }
  if (bits < 64 || bits > 1024) {
    std::fprintf(stderr, "fog-check: error: --precision: %ld out of [64, 1024]\n", bits);
    return 2;
  }
  prec() = bits;
  int rc = 0;
  for (const auto& f : files) {
    int one;
    try {
      one = check_file(f);
    } catch (const BadInput& e) {
      std::fprintf(stderr, "fog-check: error: %s\n", e.what());
      std::printf("MALFORMED: %s: %s\n", f.c_str(), e.what());
      one = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fog-check: error: %s: %s\n", f.c_str(), e.what());
      std::printf("MALFORMED: %s: %s\n", f.c_str(), e.what());
      one = 2;
    }
    if (one > rc) rc = one;
  }
  flint_cleanup();
  return rc;
}
