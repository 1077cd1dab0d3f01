// fog/rigorous/krawczyk.hpp -- existence, uniqueness, minimal period and stability of periodic
// orbits of the step map, by the Krawczyk operator on the multiple-shooting system.
//
// Unknowns x = (x_1 .. x_p), F(x)_i = f(x_i) - x_{i+1 mod p}; a zero of F is a period-p orbit
// (period dividing p). DF(x) = diag(f'(x_i)) - P with P the cyclic shift. For a box X with
// midpoint m and ANY real matrix Y (we take a double approximation of DF(m)^{-1}):
//     K(X) = m - Y F(m) + (I - Y DF(X)) (X - m)
// computed in outward-rounded interval arithmetic, where F(m) and DF(X) come from verified_step
// (f enclosed at the point m_i, f' enclosed over the whole box X_i; parameter boxes inside the
// IPConstants are allowed and then the statements hold for every parameter of the box).
//   * K(X) strictly inside X  =>  F has exactly one zero in X (ZeroExists, unique).
//   * K(X) disjoint from X    =>  F has no zero in X (NoZero).
//   * otherwise Unknown. A verified_step failure on some X_i is propagated with its component.
// Minimal period: the orbit points are x_i in E_i (the tight existence box). If for every proper
// divisor q of p some E_i is disjoint from E_{i+q mod p}, then x_{i+q} != x_i, the period does
// not divide q, hence the minimal period is exactly p. (Pairwise disjoint enclosures imply it.)
// Stability: the multiplier (f^p)'(x_1) = prod f'(x_i) is enclosed by prod f'(E_i); attracting
// if the enclosure is inside (-1, 1), repelling if it lies outside [-1, 1], else unknown.
#pragma once

#include <string>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace fog::rigorous {

enum class KrawczykStatus {
  zero_exists_unique,  ///< K(X) strictly inside X
  no_zero,             ///< K(X) cap X empty: no periodic orbit in X
  unknown,             ///< neither (or the iteration bound was reached)
  step_not_verified,   ///< verified_step could not prove a step on some X_i (status not_verified)
  step_freezes,        ///< some X_i freezes (no heel strike): f undefined there
  domain_error,        ///< an interval operation left its domain / singular preconditioner
};
std::string to_string(KrawczykStatus s);

enum class Stability { attracting, repelling, unknown };
std::string to_string(Stability s);

using DMatrix = std::vector<std::vector<double>>;

/// One evaluation of the Krawczyk operator.
template <class I>
struct KrawczykTest {
  KrawczykStatus status = KrawczykStatus::unknown;
  std::string message;
  std::vector<I> K;         ///< K(X) (empty on a step failure)
  DMatrix Y;                ///< preconditioner used
  int failed_component = -1;  ///< 0-based index of the X_i whose step failed
};

/// Evaluates K(X). If Y is null, Y = inverse of the double approximation of DF(mid X).
template <class I>
KrawczykTest<I> krawczyk_test(const IPConstants<I>& c, const std::vector<I>& X, const DMatrix* Y = nullptr,
                              const VerifiedStepOptions& opt = {});

struct KrawczykOptions {
  VerifiedStepOptions step;
  int newton_steps = 8;          ///< non-rigorous point Newton refinement of the guess
  double initial_radius = 1e-9;  ///< epsilon inflation: start radius (relative to max(1, |x_i|))
  double inflate_rel = 0.1;      ///< X <- K(X) widened by this fraction of its width (+ a few ulps)
  int max_inflation = 25;        ///< bound on Krawczyk tests before giving up (status unknown)
  double max_radius = 1e-2;      ///< give up when a box radius exceeds this
  int max_tighten = 40;          ///< bound on tightening tests after the first inclusion
};

template <class I>
struct PeriodicOrbitProof {
  KrawczykStatus status = KrawczykStatus::unknown;
  std::string message;
  int period = 0;                    ///< p (size of the shooting system)
  std::vector<double> guess;         ///< refined (non-rigorous) guess
  std::vector<I> uniqueness_box;     ///< U: K(U) strictly inside U (unique zero in U)
  DMatrix Y_uniqueness;
  std::vector<I> enclosure;          ///< E subset of U: K(E) strictly inside E (the zero lies in E)
  DMatrix Y_enclosure;
  bool enclosure_inside_uniqueness = false;
  int tests = 0;                     ///< Krawczyk evaluations used
  bool minimal_period_proven = false;
  int minimal_period = 0;            ///< p if proven, else 0
  std::string period_reason;
  std::vector<I> df;                 ///< f'(E_i)
  I multiplier;                      ///< prod f'(E_i)
  Stability stability = Stability::unknown;
  double max_width() const;          ///< max width of the enclosure E
};

/// Epsilon inflation around the (untrusted) guess, then Krawczyk tests until K(X) is strictly
/// inside X (bounded), then tightening, minimal period and stability.
template <class I>
PeriodicOrbitProof<I> prove_periodic_orbit(const IPConstants<I>& c, const std::vector<double>& guess,
                                           const KrawczykOptions& opt = {});

/// Tighter enclosure of f(w) for a POINT box w from a verified step vs (interval Newton on the
/// crossing time inside vs.T, then a mean-value form); intersected with vs.f.
template <class I>
I tight_point_image(const IPConstants<I>& c, const I& w, const VerifiedStep<I>& vs);

/// Minimal-period test on enclosures E (see the header comment). Returns p or 0; reason set.
template <class I>
int proven_minimal_period(const std::vector<I>& E, std::string& reason);

/// Stability of a multiplier enclosure.
template <class I>
Stability classify_multiplier(const I& mult);

/// Inverse of diag(d) - P (P the cyclic shift) in double, by Gauss-Jordan with partial pivoting.
/// Returns false if numerically singular.
bool shooting_inverse(const std::vector<double>& d, DMatrix& Y);

}  // namespace fog::rigorous
