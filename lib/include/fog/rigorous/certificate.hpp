// fog/rigorous/certificate.hpp -- machine-checkable proof certificates (JSON), ONE schema for
// every prove-* executable.
//
// Schema version 2. Every certificate is one JSON object with
//   schema_version  2
//   kind            "step" | "periodic_orbit" | "covering" | "cascade" | "regions" | "cantor" | "basin_boundary"
//   tool, git_hash, compiler, arithmetic, precision_bits, created_utc   (certificate_header)
//   inputs          {"params": every IP parameter as its exact text (params_to_json), and the
//                    kind's own inputs (parameter boxes, guesses, w box...)}; numbers that are
//                    intervals are [lo, hi] pairs of hex floats ("%a": exact)
//   checks          {check name: "proven" | "not_proven" | ...}: a verdict per named sub-check
//   verdict         the overall verdict ("proven" / "not_proven"; step: verified / freezes / ...)
// and the payload of its kind:
//   "step":           w_enclosure [lo, hi], enclosures {T, f, df_dw, dT_dw} or {t_freeze_window}
//   "periodic_orbit": boxes.uniqueness (verification box X, K(X) strictly inside X) and
//                     boxes.enclosure (E = K(X) cap X), claims {period, minimal_period,
//                     unique_in_box, stability}, results {multiplier}
//   "covering":       intervals, claims {edges (k x k 0/1), log_entropy_lower (hex), spectral
//                     {m, n, c_num, c_den}, exact_periods, periods [{n, loop [1-based]}]}
//   "cascade":        levels, windows, deltas, chaos, regions (prove-cascade)
//   "regions":        the certified parameter tiling (prove-regions)
//   "cantor":         pieces [[lo, hi, status, round, F_lo, F_hi, D_lo, D_hi]], claims {components,
//                     expansion_n, expansion_lambda, dimension, kappa, log_entropy, ...} (prove-cantor;
//                     fog/rigorous/cantor.hpp)
//   "basin_boundary": results [basin_boundary_json per parameter box: fast_orbit, band, boundary,
//                     expansion {U, f, df_dw}, fast_fate, slow_fate, no_slow_walking, checks], witness
//                     (prove-interventions; fog/rigorous/interventions.hpp). Not yet re-checked by
//                     check-certificate / fog-check.
// Re-verification: fog-check (independent implementation) and check-certificate (same-code re-run
// in MPFI) dispatch on `kind`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "fog/params.hpp"
#include "fog/rigorous/covering.hpp"
#include "fog/rigorous/krawczyk.hpp"

namespace fog::rigorous {

constexpr int kCertificateSchemaVersion = 2;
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
nlohmann::json int_matrix_to_json(const IntMatrix& A);
IntMatrix int_matrix_from_json(const nlohmann::json& j);

/// Certificate of a periodic-orbit proof made in IntervalD.
nlohmann::json periodic_orbit_certificate(const IPParams& p, const PeriodicOrbitProof<IntervalD>& r,
                                          const std::vector<double>& guess);
/// Certificate of a covering proof (claimed = the graph whose coverings are asserted).
nlohmann::json covering_certificate(const IPParams& p, const CoveringResult& r, const IntMatrix& claimed);

/// Writes pretty-printed JSON atomically (fog::AtomicFile); creates missing parent directories.
void write_certificate(const std::string& path, const nlohmann::json& j);
/// Reads and parses; throws std::runtime_error with the path on failure.
nlohmann::json read_certificate(const std::string& path);

}  // namespace fog::rigorous
