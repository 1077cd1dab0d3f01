// fog/rigorous/krawczyk.hpp -- THE orbit engine: Krawczyk proofs of periodic orbits and of
// period-doubling points of the IP step map on the multiple-shooting system, with optional
// parameter boxes. prove-periodic-orbit, prove-default, prove-cascade and prove-regions all
// prove their orbits here; there is no second driver.
//
// Unknowns X = (x_0 .. x_{p-1}) [, phi], residual
//     G_i(X) = f(x_i; phi) - x_{(i+1) mod p},   i = 0 .. p-1
//     G_p(X) = prod_i f'(x_i; phi) + 1              (only for period-doubling points: phi unknown)
// For a box X with centre m and any real matrix C (a double approximation of DG(m)^{-1}):
//     K(X) = m - C G(m) + (Id - C DG(X)) (X - m)
// in outward-rounded interval arithmetic, every map value and derivative enclosed over the box
// with the first crossing proven (verified_step). K(X) inside int(X) proves a unique zero of G
// in X, contained in K(X) cap X (Krawczyk 1969, Moore 1977). A zero of G_0..G_{p-1} is a
// periodic orbit whose period DIVIDES p.
//
// Minimal period (proven_minimal_period): for every proper divisor q of p some enclosure E_i
// must be disjoint from E_{i+q mod p}; then x_{i+q} != x_i, so the minimal period is no proper
// divisor of p, hence p. (Checking only x_0 against x_{p/2} is NOT enough unless p is a power of
// two: a period-2 orbit passed as a 6-point guess would pass it.)
// Stability: the multiplier prod f'(x_i) is enclosed over the tight enclosure E; attracting if the
// enclosure lies in (-1, 1), repelling if it lies outside [-1, 1], else unknown.
// Parameter boxes (ParamBox over phi, tau_l, tau_r): every statement then holds for every
// parameter in the box; each boxed parameter enters through a mean-value form around the box
// centre (total derivatives including the reset time's dependence), intersected with the plain
// interval evaluation.
// Reset times: per orbit point one verified_step over a hull box proves, for every (w, phi) in
// the hull, a unique first crossing in T_hull; sub-boxes then get their reset-time enclosure by a
// parametric interval Newton contraction of T_hull (a few closed-form evaluations).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/params.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace fog::rigorous {

/// Outcome of a rigorous routine: proven, not proven (with the reason), or the evaluation left
/// its domain.
enum class ProofStatus { verified, not_verified, domain_error };
std::string to_string(ProofStatus s);

enum class Stability { attracting, repelling, unknown };
std::string to_string(Stability s);

/// Closed interval [lo, hi] of double end points (exact: the box is exactly this set).
struct ParamBounds {
  double lo = 0, hi = 0;
};
/// A parameter box: each set component replaces the exact text value of IPParams by the box
/// [lo, hi]; a proof given a ParamBox holds for every parameter in it. phi, tau_l and tau_r enter
/// the orbit engine through mean-value forms (tight); the others by plain interval evaluation.
struct ParamBox {
  std::optional<ParamBounds> g, l, m, theta_reset, f1, f2, tau_l, tau_r, phi;
  bool any() const { return g || l || m || theta_reset || f1 || f2 || tau_l || tau_r || phi; }
  /// "" if every set component is finite with lo <= hi, else a message naming it.
  std::string invalid() const;
};
/// ip_raw<I>(P) with the set components of b replaced by their boxes (I from the exact double
/// ends); with the twice_step hip rule theta_h = -2 theta_reset follows a theta_reset box.
template <class I>
IPRaw<I> boxed_raw(const IPParams& P, const ParamBox& b) {
  IPRaw<I> raw = ip_raw<I>(P);
  auto put = [](I& x, const std::optional<ParamBounds>& v) {
    if (v) x = IV<I>::from_bounds(v->lo, v->hi);
  };
  put(raw.g, b.g);
  put(raw.l, b.l);
  put(raw.m, b.m);
  put(raw.f1, b.f1);
  put(raw.f2, b.f2);
  put(raw.tau_l, b.tau_l);
  put(raw.tau_r, b.tau_r);
  put(raw.phi, b.phi);
  if (b.theta_reset) {
    put(raw.theta_reset, b.theta_reset);
    if (P.hip_rule != HipAngleRule::fixed) raw.theta_h = I(-(raw.theta_reset + raw.theta_reset));
  }
  return raw;
}

struct OrbitOptions {
  int max_refine = 30;       ///< bound on (non-rigorous) Newton refinements of the centre
  int max_iterations = 25;   ///< bound on Krawczyk / epsilon-inflation iterations
  double inflation = 1.5;    ///< epsilon-inflation factor
  VerifiedStepOptions step;  ///< options of every verified_step call
  ParamBox params;           ///< parameter box; for period-doubling points params.phi is ignored
};

/// Jet of the map over a box (w, parameter boxes inside jc), with the first crossing proven.
template <class I>
struct BoxJet {
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  cascade::StepJet<I> jet;
  I f_mid;                 ///< f at mid(w), where the step proves it alongside (VerifiedStep::f_mid)
  bool has_f_mid = false;
};
/// need_phi false: the phase derivatives (fphi, dphi, T_phi) are left 0, and for the nonlinear
/// model also f'' (dx): its step is then the plain (theta, omega) integration with the
/// variational equation in w only (T, f, dT/dw, f'), not the phase-augmented field.
template <class I>
BoxJet<I> box_jet(const cascade::JetConstants<I>& jc, const I& w, const VerifiedStepOptions& opt, bool need_phi = true);

/// A proven period-p orbit at fixed parameters (or for every parameter of a box).
template <class I>
struct PeriodicOrbitProof {
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;          ///< what was proven, or exactly what could not be
  int period = 0;              ///< p, the size of the shooting system
  std::vector<I> box;          ///< verification box X: K(X) in int(X), the orbit is unique in X
  std::vector<I> x;            ///< tight enclosure E = K(X) cap X of the orbit points
  int minimal_period = 0;      ///< p if proven (every proper divisor excluded), else 0
  std::string period_reason;   ///< which enclosures exclude which divisor, or which cannot
  I multiplier;                ///< enclosure of (f^p)'(x_0) = prod f'(x_i) over E
  Stability stability = Stability::unknown;
  int refinements = 0, iterations = 0;
  long step_calls = 0;         ///< verified_step calls
  double seconds = 0;
  bool minimal_period_proven() const { return minimal_period == period && period > 0; }
  bool attracting() const { return stability == Stability::attracting; }
  double max_width() const;    ///< largest width of E
};

/// Proves a period-p orbit (p = guess size) near the untrusted guess at the exact parameters P
/// (or every parameter of opt.params).
template <class I>
PeriodicOrbitProof<I> prove_periodic_orbit(const IPParams& P, const std::vector<I>& guess, const OrbitOptions& opt = {});

/// A proven period-doubling point: a period-p orbit whose multiplier is exactly -1 at a phase phi_k.
/// Krawczyk success also proves every Jacobian in the box nonsingular; since the orbit block A has
/// det A = multiplier - 1 = -2 != 0, the Schur complement s = e - c' A^{-1} b = d(multiplier)/d(phi)
/// along the orbit branch is nonzero: the multiplier crosses -1 transversally. s is enclosed
/// explicitly too (linear Krawczyk with the same preconditioner).
template <class I>
struct PeriodDoublingProof {
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  int period = 0;
  std::vector<I> x;            ///< proven boxes of the orbit points (unique zero inside, with phi)
  I phi;                       ///< enclosure of the period-doubling phase phi_k
  std::vector<I> box;          ///< the verification box X (x..., phi) with K(X) in int(X)
  I slope;                     ///< enclosure of d(multiplier)/d(phi) along the orbit branch
  bool transversal = false;    ///< 0 not in slope
  int minimal_period = 0;      ///< p if proven, else 0
  std::string period_reason;
  int refinements = 0, iterations = 0;
  long step_calls = 0;
  double seconds = 0;
  bool minimal_period_proven() const { return minimal_period == period && period > 0; }
};

/// Proves the period-doubling point near the candidate (x_guess, phi_guess) for the parameters P
/// (P.phi and opt.params.phi are ignored: phi is an unknown).
template <class I>
PeriodDoublingProof<I> prove_period_doubling(const IPParams& P, const std::vector<I>& x_guess, const I& phi_guess,
                                             const OrbitOptions& opt = {});

/// Re-check of a stored verification box X (x..., phi if with_phi): evaluates the Krawczyk
/// operator with centre mid(X) and a fresh preconditioner. inside == true proves a unique zero in
/// X, contained in K (for with_phi == false the phase is the exact P.phi).
template <class I>
struct KrawczykCheck {
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  std::vector<I> K;
  bool inside = false;
  I multiplier;  ///< prod f'(x_i) over the x boxes of X
  long step_calls = 0;
};
template <class I>
KrawczykCheck<I> krawczyk_check(const IPParams& P, bool with_phi, const std::vector<I>& X,
                                const VerifiedStepOptions& so = {}, const ParamBox& params = {});

/// Minimal-period test on enclosures E of the orbit points (see the file comment): returns p if
/// every proper divisor of p is excluded, else 0; reason says which enclosures prove it or which
/// divisor cannot be excluded.
template <class I>
int proven_minimal_period(const std::vector<I>& E, std::string& reason);

/// Stability of a multiplier enclosure.
template <class I>
Stability classify_multiplier(const I& mult);

#define FOG_KRAWCZYK_EXTERN(I)                                                                                    \
  extern template BoxJet<I> box_jet<I>(const cascade::JetConstants<I>&, const I&, const VerifiedStepOptions&, bool); \
  extern template struct PeriodicOrbitProof<I>;                                                                  \
  extern template PeriodicOrbitProof<I> prove_periodic_orbit<I>(const IPParams&, const std::vector<I>&,          \
                                                                const OrbitOptions&);                            \
  extern template PeriodDoublingProof<I> prove_period_doubling<I>(const IPParams&, const std::vector<I>&,        \
                                                                  const I&, const OrbitOptions&);                \
  extern template KrawczykCheck<I> krawczyk_check<I>(const IPParams&, bool, const std::vector<I>&,              \
                                                     const VerifiedStepOptions&, const ParamBox&);               \
  extern template int proven_minimal_period<I>(const std::vector<I>&, std::string&);                            \
  extern template Stability classify_multiplier<I>(const I&);
FOG_KRAWCZYK_EXTERN(IntervalD)
FOG_KRAWCZYK_EXTERN(IntervalMP)
#undef FOG_KRAWCZYK_EXTERN

}  // namespace fog::rigorous
