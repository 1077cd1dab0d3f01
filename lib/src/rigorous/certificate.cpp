// certificate.cpp -- JSON certificates of the proofs (see fog/rigorous/certificate.hpp).
#include "fog/rigorous/certificate.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fog/io.hpp"

namespace fog::rigorous {

using nlohmann::json;

std::string git_hash() {
  FILE* f = popen("git rev-parse HEAD 2>/dev/null", "r");
  if (!f) return "unknown";
  char buf[128] = {0};
  std::string s;
  if (std::fgets(buf, sizeof buf, f)) s = buf;
  int rc = pclose(f);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  if (rc != 0 || s.size() != 40) return "unknown";
  return s;
}

json certificate_header(const std::string& kind, const std::string& arithmetic, unsigned precision_bits) {
  json j;
  j["schema_version"] = kCertificateSchemaVersion;
  j["kind"] = kind;
  j["tool"] = kToolVersion;
  j["git_hash"] = git_hash();
#if defined(__clang__)
  j["compiler"] = std::string("clang ") + __VERSION__;
#elif defined(__GNUC__)
  j["compiler"] = std::string("gcc ") + __VERSION__;
#elif defined(__VERSION__)
  j["compiler"] = std::string(__VERSION__);
#else
  j["compiler"] = "unknown";
#endif
  j["arithmetic"] = arithmetic;
  j["precision_bits"] = precision_bits;
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  j["created_utc"] = buf;
  return j;
}

json params_to_json(const IPParams& p) {
  json j;
  j["model"] = "inverted_pendulum";
  j["g"] = p.g.text();
  j["l"] = p.l.text();
  j["m"] = p.m.text();
  j["theta_reset"] = p.theta_reset.text();
  j["f1"] = p.f1.text();
  j["f2"] = p.f2.text();
  j["tau_l"] = p.tau_l.text();
  j["tau_r"] = p.tau_r.text();
  j["phi"] = p.phi.text();
  j["hip_rule"] = to_string(p.hip_rule);
  j["theta_h"] = p.theta_h.text();
  j["clock"] = to_string(p.clock);
  return j;
}

IPParams params_from_json(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("params: not an object");
  if (j.value("model", std::string()) != "inverted_pendulum")
    throw std::invalid_argument("params: model must be inverted_pendulum");
  IPParams p;
  auto get = [&](const char* k) -> std::string {
    if (!j.contains(k) || !j[k].is_string()) throw std::invalid_argument(std::string("params: missing string ") + k);
    return j[k].get<std::string>();
  };
  p.g = Value(get("g"));
  p.l = Value(get("l"));
  p.m = Value(get("m"));
  p.theta_reset = Value(get("theta_reset"));
  p.f1 = Value(get("f1"));
  p.f2 = Value(get("f2"));
  p.tau_l = Value(get("tau_l"));
  p.tau_r = Value(get("tau_r"));
  p.phi = Value(get("phi"));
  p.hip_rule = parse_hip_angle_rule(get("hip_rule"));
  p.theta_h = Value(get("theta_h"));
  p.clock = parse_forcing_clock(get("clock"));
  p.validate();
  return p;
}

json box_to_json(double lo, double hi) { return json::array({hex(lo), hex(hi)}); }

std::pair<double, double> box_from_json(const json& j) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_string() || !j[1].is_string())
    throw std::invalid_argument("box: expected [\"lo\", \"hi\"] hex strings");
  double lo = parse_hex(j[0].get<std::string>()), hi = parse_hex(j[1].get<std::string>());
  if (!(lo <= hi)) throw std::invalid_argument("box: lo > hi");
  return {lo, hi};
}

json int_matrix_to_json(const IntMatrix& A) { return json(A); }

IntMatrix int_matrix_from_json(const json& j) {
  if (!j.is_array()) throw std::invalid_argument("edges: not an array");
  IntMatrix A;
  for (auto& row : j) {
    if (!row.is_array()) throw std::invalid_argument("edges: rows must be arrays");
    std::vector<int> r;
    for (auto& v : row) {
      if (!v.is_number_integer()) throw std::invalid_argument("edges: entries must be integers");
      r.push_back(v.get<int>());
    }
    A.push_back(r);
  }
  check_transition_matrix(A);
  return A;
}

namespace {
json boxes_json(const std::vector<IntervalD>& X) {
  json a = json::array();
  for (auto& x : X) a.push_back(box_to_json(x.lower(), x.upper()));
  return a;
}
}  // namespace

json periodic_orbit_certificate(const IPParams& p, const PeriodicOrbitProof<IntervalD>& r,
                                const std::vector<double>& guess) {
  json j = certificate_header("periodic_orbit", "IntervalD (binary64, outward rounding; MPFR transcendentals)", 53);
  j["inputs"] = {{"params", params_to_json(p)}, {"guess", json::array()}};
  for (double g : guess) j["inputs"]["guess"].push_back(hex(g));
  const bool proven = r.status == ProofStatus::verified;
  j["claims"] = {{"period", r.period},
                 {"minimal_period", r.minimal_period_proven() ? r.minimal_period : 0},
                 {"unique_in_box", proven},
                 {"stability", to_string(r.stability)}};
  // uniqueness: the verification box X (K(X) strictly inside X); enclosure: E = K(X) cap X
  j["boxes"] = {{"uniqueness", boxes_json(r.box)}, {"enclosure", boxes_json(r.x)}};
  json res;
  if (proven) {
    res["multiplier"] = box_to_json(r.multiplier.lower(), r.multiplier.upper());
    res["multiplier_text"] = "[" + fmt_double(r.multiplier.lower()) + ", " + fmt_double(r.multiplier.upper()) + "]";
  }
  res["max_enclosure_width"] = proven ? fmt_double(r.max_width()) : "";
  res["step_calls"] = r.step_calls;
  res["message"] = r.reason;
  res["period_reason"] = r.period_reason;
  j["results"] = res;
  j["checks"] = {{"krawczyk_uniqueness_box", proven ? "proven" : to_string(r.status)},
                 {"enclosure_inside_uniqueness", proven ? "proven" : "not_proven"},
                 {"minimal_period", r.minimal_period_proven() ? "proven" : "not_proven"},
                 {"stability", r.stability == Stability::unknown ? "unknown" : "proven"}};
  j["verdict"] = (proven && r.minimal_period_proven()) ? "proven" : "not_proven";
  return j;
}

json covering_certificate(const IPParams& p, const CoveringResult& r, const IntMatrix& claimed) {
  json j = certificate_header("covering", "IntervalD (binary64, outward rounding; MPFR transcendentals)", 53);
  j["inputs"] = {{"params", params_to_json(p)}};
  json iv = json::array(), info = json::array();
  for (auto& s : r.intervals) {
    iv.push_back(box_to_json(s.lo, s.hi));
    info.push_back({{"continuous", s.continuous},
                    {"pieces", s.pieces},
                    {"f_lo", box_to_json(s.f_lo_lo, s.f_lo_hi)},
                    {"f_hi", box_to_json(s.f_hi_lo, s.f_hi_hi)},
                    {"reason", s.continuity_reason}});
  }
  j["intervals"] = iv;
  json periods = json::array();
  for (auto& pc : r.periods) {
    if (!pc.exists || pc.example_loop.empty() || pc.example_loop[0] < '1' || pc.example_loop[0] > '9') continue;
    json loop = json::array();
    std::istringstream is(pc.example_loop);
    std::string tok;
    while (is >> tok)
      if (tok != "->") loop.push_back(std::stoi(tok));
    if (!loop.empty()) loop.erase(loop.size() - 1);  // drop the repeated start
    periods.push_back({{"n", pc.n}, {"loop", loop}, {"orbit_count_lower_bound", pc.orbit_count}});
  }
  j["claims"] = {{"edges", int_matrix_to_json(claimed)},
                 {"log_entropy_lower", hex(r.spectral.log_rho_lower)},
                 {"log_entropy_lower_text", fmt_double(r.spectral.log_rho_lower)},
                 {"spectral", {{"m", r.spectral.power_m}, {"n", r.spectral.power_n}, {"s", r.spectral.power_s}, {"c_num", r.spectral.c_num},
                               {"c_den", r.spectral.c_den}}},
                 {"exact_periods", r.exact_periods},
                 {"periods", periods}};
  j["results"] = {{"interval_info", info},
                  {"proven_edges", int_matrix_to_json(r.A)},
                  {"rho_lower", fmt_double(r.spectral.rho_lower)},
                  {"rho_upper", r.spectral.has_upper ? fmt_double(r.spectral.rho_upper) : ""},
                  {"endpoint_reason", r.endpoint_reason},
                  {"claims_reason", r.claims_reason}};
  bool cont = true;
  for (auto& s : r.intervals) cont = cont && s.continuous && s.endpoints_ok;
  j["checks"] = {{"continuity", cont ? "proven" : "not_proven"},
                 {"coverings", r.claims_proven ? "proven" : "not_proven"},
                 {"endpoint_condition", r.endpoint_condition ? "proven" : "not_proven"},
                 {"entropy_bound", r.entropy_proven ? "proven" : "not_proven"},
                 {"periods", r.exact_periods ? "proven (minimal periods)"
                                             : (r.loops_valid ? "proven (periods divide n)" : "not_proven")}};
  j["verdict"] = (cont && r.claims_proven && r.entropy_proven) ? "proven" : "not_proven";
  return j;
}

void write_certificate(const std::string& path, const json& j) {
  // create parent directories (mkdir -p)
  for (size_t pos = path.find('/', 1); pos != std::string::npos; pos = path.find('/', pos + 1)) {
    std::string dir = path.substr(0, pos);
    if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
      throw std::runtime_error("cannot create directory " + dir);
  }
  AtomicFile f(path);
  f.stream() << j.dump(2) << "\n";
  f.commit();
}

json read_certificate(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open certificate " + path);
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error("certificate " + path + ": invalid JSON: " + e.what());
  }
}

}  // namespace fog::rigorous
