// fog/rigorous/certificate.hpp -- machine-checkable proof certificates (JSON).
//
// A certificate records everything needed to re-check a proof from scratch without the search:
// the exact parameter text (fog::Value), the boxes as hex floats ("%a", exact), the claims and a
// verdict per sub-check, plus provenance (schema version, tool version, git hash, compiler,
// arithmetic and precision). proofs/check-certificate re-verifies the claims with IntervalMP
// (MPFI, 128 bits), a different arithmetic from the IntervalD prover.
//
// Kinds (field "kind"):
//   "periodic_orbit": boxes.uniqueness / boxes.enclosure (lists of [lo, hi] hex pairs),
//       boxes.Y_uniqueness / boxes.Y_enclosure (Krawczyk preconditioners, hex),
//       claims {period, minimal_period, unique_in_box, stability}, results {multiplier}.
//   "covering": intervals (list of [lo, hi] hex), claims {edges (k x k 0/1), log_entropy_lower
//       (hex), spectral {m, n, c_num, c_den}, exact_periods, periods [{n, loop [1-based]}]}.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "fog/params.hpp"
#include "fog/rigorous/covering.hpp"
#include "fog/rigorous/krawczyk.hpp"

namespace fog::rigorous {

constexpr int kCertificateSchemaVersion = 1;
constexpr const char* kToolVersion = "fog-toolkit 0.1.0";

/// `git rev-parse HEAD` in the working directory at run time, or "unknown".
std::string git_hash();

/// Provenance header: schema_version, kind, tool, git_hash, compiler (__VERSION__), arithmetic,
/// precision_bits, created_utc.
nlohmann::json certificate_header(const std::string& kind, const std::string& arithmetic, unsigned precision_bits);

/// Every IP parameter as its exact text (Values) or enum name.
nlohmann::json params_to_json(const IPParams& p);
/// Inverse of params_to_json; validates (throws ParamError / std::invalid_argument).
IPParams params_from_json(const nlohmann::json& j);

nlohmann::json box_to_json(double lo, double hi);
std::pair<double, double> box_from_json(const nlohmann::json& j);  ///< throws on malformed input
nlohmann::json matrix_to_json(const DMatrix& Y);
DMatrix matrix_from_json(const nlohmann::json& j);
nlohmann::json int_matrix_to_json(const IntMatrix& A);
IntMatrix int_matrix_from_json(const nlohmann::json& j);

/// Certificate of a periodic-orbit proof made in IntervalD.
nlohmann::json periodic_orbit_certificate(const IPParams& p, const PeriodicOrbitProof<IntervalD>& r);
/// Certificate of a covering proof (claimed = the graph whose coverings are asserted).
nlohmann::json covering_certificate(const IPParams& p, const CoveringResult& r, const IntMatrix& claimed);

/// Writes pretty-printed JSON atomically (fog::AtomicFile); creates missing parent directories.
void write_certificate(const std::string& path, const nlohmann::json& j);
/// Reads and parses; throws std::runtime_error with the path on failure.
nlohmann::json read_certificate(const std::string& path);

}  // namespace fog::rigorous
