// proofs/common/check_cascade.hpp -- the ONE re-verification of a prove-cascade certificate (same-code re-run in MPFI)
// (kind "cascade") for check-certificate. The implementation is its own
// translation unit (check_cascade.cpp, compiled into check-certificate only), which keeps the
// cascade checks apart from the certificate.hpp checks of the other kinds.
//
// Everything is re-derived in IntervalMP (MPFI, precision of the caller's ScopedMpPrecision) from
// the certificate's INPUTS (the exact parameter texts, the exact window / chaos phase texts) and
// its STORED boxes; no number the prover computed is trusted:
//   * level k (period p = 2^(k-1)): krawczyk_check<IntervalMP>(P, with_phi = true, box) must give
//     K(box) in int(box): a unique zero (x_0..x_{p-1}, phi) of the extended system (period-p
//     orbit, multiplier -1) in the box. Z = K(box) cap box, then Z <- K(Z) cap Z up to twice (the
//     zero stays in Z: Krawczyk maps any box containing it to a box containing it) is the
//     checker's enclosure; the stored phi must contain Z_phi. Minimal period: Z_0 and
//     Z_{p/2} disjoint. Transversality: the jets over Z give the bordered Jacobian [A b; c' e] of
//     cascade_point.hpp and the Schur complement s = e - c' A^{-1} b = d(multiplier)/dphi along
//     the branch (A y = b is solved in closed form: A is cyclic bidiagonal, y_i = S_i / (Pi - 1)
//     with S_i = sum_m b_{i+m} prod_{l>m} a_{i+l}, Pi = prod a_i ~ -1, so Pi - 1 ~ -2). 0 must
//     not be in s, and the STATED slope must CONTAIN the checker's s (the stated interval is then
//     a proven enclosure; merely intersecting is not enough: the checker's MPFI enclosure over Z
//     is far tighter than the prover's IntervalD one, so containment is the honest test).
//   * window j (period 2^j, exact phase text): krawczyk_check<IntervalMP>(P, false, box) inside;
//     the multiplier re-enclosed over Z = K cap box must be inside (-1, 1) and inside the stated
//     multiplier; minimal period by Z_0, Z_{p/2} disjoint; the exact phase must lie certainly
//     between the stored (verified) phi_{j+1} and phi_j (phi_0 = +inf).
//   * deltas: delta_k = (phi_k - phi_{k-1}) / (phi_{k+1} - phi_k) re-computed in IntervalMP from
//     the stored phi enclosures of VERIFIED levels; the stated interval must contain it.
//   * chaos (2-horseshoe of f^n at an exact phase, cascade.hpp prove_horseshoe): f^n at u1, u2m,
//     u2p, u3 by n verified_step<IntervalMP> from the point, the covering inequalities of the
//     variant, continuity of f^n on [u1, u2m] and [u2p, u3] (sub-boxes whose n-step chains are all
//     verified, bisected on failure), stated images must contain the checker's, and the stated
//     entropy bound must be <= log(2)/n computed with MPFR (rounded down); beyond_last_level
//     (if claimed) is re-checked against the stored phi of that level.
//   * consistency: all_proven must be true and every level / window / chaos entry must claim
//     proven; every failure is reported by name (level k, window j, delta_k, chaos phi=...).
// Unknown keys are ignored (a [NOTE] line says so); check_level_extras() in check_cascade.cpp is
// the place where checks of additional per-level claims (e.g. a "normal_form" coefficient) go.
// Not re-verified: "regions" (classification boxes, outside all_proven; a [NOTE] says so) and
// phi_inf_estimate (an estimate, not a claim).
// Independence: the checker shares the library's verified_step / krawczyk_check / box_jet code
// with the prover but runs it in MPFI instead of IntervalD, with a fresh preconditioner, on the
// stored boxes only; the slope (closed-form Schur complement instead of the prover's linear
// Krawczyk), the horseshoe iteration / continuity cover and the entropy bound are its own code.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fog::proofs::cascade_check {

struct Result {
  int passes = 0, notes = 0;
  std::vector<std::string> failures;  ///< "name: reason", one per failed item
};

/// Checks the whole certificate at the current IntervalMP precision (ScopedMpPrecision of the
/// caller); prints one [PASS] / [FAIL] / [NOTE] line per item; every item is attempted.
Result check_cascade_certificate(const nlohmann::json& j);

}  // namespace fog::proofs::cascade_check
