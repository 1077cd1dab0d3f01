// fog/rigorous/covering.hpp -- covering relations of the 1D step map, a rigorous lower bound of
// the topological entropy, and the periodic orbits the covering graph forces.
//
// Mathematics (what a "proven" CoveringResult means; all arithmetic outward rounded):
//  * Intervals I_1..I_k = [a_i, b_i] with exact double endpoints, sorted, with pairwise disjoint
//    interiors (b_i <= a_{i+1}).
//  * Continuity: verified_step has status `verified` on every piece of a finite subdivision of
//    each I_i. `verified` means omega < 0 on [0, T(w)] and a unique transversal crossing
//    theta(T(w)) = theta_reset for every w of the piece, so T and f are C^1 there (implicit
//    function theorem), and f is continuous on the closed interval I_i (union of closed pieces).
//  * Covering I_i => I_j (f(I_i) contains I_j): enclosures F(a_i), F(b_i) of f at the end points
//    with  hi F(a_i) <= a_j  and  lo F(b_i) >= b_j,  or the same with a_i, b_i swapped;
//    the intermediate value theorem then gives [a_j, b_j] inside f([a_i, b_i]).
//  * Transition matrix A (0/1): A_ij = 1 iff I_i => I_j was proven. Claimed edges that were not
//    proven make the result "not proven".
//  * Loops: a closed walk I_{s0} => I_{s1} => ... => I_{s(n-1)} => I_{s0} gives a point x in I_{s0}
//    with f^m(x) in I_{s m} and f^n(x) = x (nested compact preimages; standard covering lemma for
//    continuous interval maps). Its minimal period DIVIDES n. If moreover the "endpoint condition"
//    holds -- every end point e shared by two intervals has an enclosure of f(e) disjoint from the
//    union of all I_i -- then no point whose orbit stays in the union ever hits a shared end point,
//    the itinerary of such a point is unique, and a primitive itinerary (not a power of a shorter
//    word) of length n forces minimal period exactly n. The number of distinct periodic orbits of
//    minimal period n is then >= L_n = (1/n) sum_{d | n} mu(n/d) tr(A^d) (number of primitive
//    necklaces of the subshift), computed exactly with big integers.
//  * Entropy: with the endpoint condition, the sets I_i cap Lambda (Lambda = points whose whole
//    forward orbit stays in the union, compact, f-invariant) are pairwise disjoint compact sets, the
//    itinerary map Lambda -> Sigma_A is continuous and onto (covering lemma), so f|Lambda is an
//    extension of the subshift of finite type Sigma_A and h_top(f|Lambda) >= log rho(A).
//  * rho(A) lower bound: for a nonnegative matrix B and a nonnegative nonzero vector v with
//    B v >= c v componentwise, rho(B) >= c (subinvariance). We take B = A^n, v = (A^m + .. + A^(m+s-1)) 1 in exact
//    integers, c = min over v_i > 0 of (B v)_i / v_i (exact rational), so rho(A) >= c^(1/n) and
//    log rho(A) >= log(c) / n, evaluated with MPFR rounding downwards. The upper bound
//    rho(A) <= max_i (A v)_i / v_i needs v > 0 (Collatz-Wielandt) and is only reported then.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace fog::rigorous {

using IntMatrix = std::vector<std::vector<int>>;

// ---------------------------------------------------------------- exact graph part (no intervals)

/// Rigorous bounds of the spectral radius of a nonnegative integer matrix.
struct SpectralBound {
  bool positive = false;     ///< a lower bound > 0 was found (false: rho(A) may be 0, e.g. acyclic graph)
  double rho_lower = 0;      ///< rho(A) >= rho_lower (double rounded down)
  double log_rho_lower = 0;  ///< log rho(A) >= log_rho_lower (rounded down); meaningful if positive
  bool has_upper = false;    ///< an upper bound was proven (needs a positive test vector)
  double rho_upper = 0;      ///< rho(A) <= rho_upper (rounded up)
  int power_m = 0, power_n = 0, power_s = 1;  ///< v = (A^m + ... + A^(m+s-1)) 1, B = A^n
  std::string c_num, c_den;  ///< the exact rational c with A^n v >= c v: rho >= c^(1/n)
  std::string reason;        ///< how the bound was obtained / why none
};
SpectralBound spectral_radius_bounds(const IntMatrix& A, int max_m = 80);

/// Periods forced by the covering graph.
struct PeriodClaim {
  int n = 0;
  bool exists = false;        ///< a closed walk of length n with a primitive word exists
  std::string orbit_count;    ///< exact lower bound of the number of orbits of minimal period n
                              ///< (valid only with the endpoint condition), decimal
  std::string example_loop;   ///< e.g. "1 -> 2 -> 2 -> 1" (1-based interval indices)
};
/// For n = 1..n_max: primitive-necklace counts L_n (exact) and an example loop.
std::vector<PeriodClaim> implied_periods(const IntMatrix& A, int n_max);

/// Checks that A is square with 0/1 entries (throws std::invalid_argument otherwise).
void check_transition_matrix(const IntMatrix& A);

// ---------------------------------------------------------------- interval part

struct CoveringOptions {
  VerifiedStepOptions step;        ///< options of every verified_step call
  int max_pieces_per_interval = 512;  ///< subdivision bound of the continuity proof
};

/// One interval of the covering system.
struct CoverInterval {
  double lo = 0, hi = 0;            ///< exact double end points, lo < hi
  bool continuous = false;          ///< f proven continuous on [lo, hi]
  int pieces = 0;                   ///< number of verified pieces used
  std::string continuity_reason;    ///< failure reason (empty if continuous)
  double f_lo_lo = 0, f_lo_hi = 0;  ///< enclosure of f(lo) (conservative doubles)
  double f_hi_lo = 0, f_hi_hi = 0;  ///< enclosure of f(hi)
  bool endpoints_ok = false;        ///< both end-point enclosures exist (verified steps)
};

struct CoveringResult {
  std::vector<CoverInterval> intervals;
  IntMatrix A;                      ///< proven coverings, A[i][j] = 1 iff f(I_i) contains I_j
  bool disjoint_interiors = false;  ///< sorted with b_i <= a_{i+1}
  bool endpoint_condition = false;  ///< f(shared end point) misses the union (see header comment)
  std::string endpoint_reason;
  bool claims_proven = false;       ///< every claimed edge proven (if no claim: A nonzero)
  std::string claims_reason;
  SpectralBound spectral;           ///< bounds of rho(A)
  bool entropy_proven = false;      ///< h_top(f|Lambda) >= spectral.log_rho_lower is proven
  std::vector<PeriodClaim> periods; ///< implied periods 1..n_max
  bool loops_valid = false;         ///< every interval continuous and every claimed edge proven:
                                    ///< each listed loop forces a fixed point of f^n (period | n)
  bool exact_periods = false;       ///< additionally the endpoint condition: periods are minimal
};

/// Proves continuity on each interval and every covering relation it can, builds A, bounds the
/// entropy and lists implied periods 1..n_max. `claimed` (optional, k x k 0/1) is the set of
/// coverings that must hold for `claims_proven`.
template <class I>
CoveringResult prove_coverings(const IPConstants<I>& c, const std::vector<std::pair<double, double>>& intervals,
                               const IntMatrix& claimed = {}, const CoveringOptions& opt = {}, int n_max = 12);

/// "1 -> 2, 2 -> 1, 2 -> 2" (1-based) for printing.
std::string edges_to_string(const IntMatrix& A);

}  // namespace fog::rigorous
