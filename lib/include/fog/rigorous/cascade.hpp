// fog/rigorous/cascade.hpp -- proofs about the period-doubling cascade of the IP step map.
//
//  * prove_period_doubling: Krawczyk on the extended multiple-shooting system
//        G_i = f(x_i; phi) - x_{(i+1) mod p} (i < p),   G_p = prod_i f'(x_i; phi) + 1
//    in the unknowns (x_0..x_{p-1}, phi). Success proves a unique zero in the returned box: a
//    period-p orbit whose multiplier is exactly -1 at a phase phi_k inside the phi interval.
//    Krawczyk success also proves that every Jacobian in the box is nonsingular; since the
//    orbit block A has det A = multiplier - 1 = -2 != 0, the Schur complement
//    s = e - c' A^{-1} b = d(multiplier)/d(phi) along the orbit branch is nonzero: the
//    multiplier crosses -1 transversally. s is also enclosed explicitly (linear Krawczyk with
//    the same preconditioner). Minimal period p is proven by disjoint boxes x_0, x_{p/2}.
//  * prove_periodic_orbit: Krawczyk on G_i at a FIXED phase given as exact text; the multiplier
//    is enclosed over the proven boxes, |multiplier| < 1 proves the orbit attracting. With a
//    parameter box (CascadeKrawczykOptions::params / phi_box) the statements hold for every parameter
//    of the box (the proven x boxes then contain the orbit of every parameter in it).
// Every map evaluation goes through verified_step (first crossing proven for the whole box), and
// derivatives through the generic jet of cascade_point.hpp evaluated on the T enclosure.
// Candidates (orbit points, phases) come in as data; nothing here trusts them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fog/params.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace fog::rigorous {

enum class CascadeStatus { verified, not_verified, domain_error };
std::string to_string(CascadeStatus s);

/// Closed interval [lo, hi] of double end points (exact: the box is exactly this set).
struct ParamBounds {
  double lo = 0, hi = 0;
};
/// A parameter box over (phi, tau_l, tau_r): each set component replaces the exact text value
/// of IPParams by the box [lo, hi]; a proof given a ParamBox holds for every parameter in it.
/// In the fixed-phase Krawczyk driver every boxed parameter enters through a multivariate
/// mean-value form around the box centre (d/dphi, d/dtau_l, d/dtau_r of the jet, enclosed over
/// the whole box by total derivatives that include the reset time's dependence), intersected
/// with the plain interval evaluation.
struct ParamBox {
  std::optional<ParamBounds> phi, tau_l, tau_r;
  bool any() const { return phi || tau_l || tau_r; }
  /// "" if every set component is finite with lo <= hi, else a message naming it.
  std::string invalid() const;
};
/// raw with the set components of b replaced by their boxes (I from the exact double ends).
template <class I>
void apply_param_box(IPRaw<I>& raw, const ParamBox& b) {
  auto put = [](I& x, const std::optional<ParamBounds>& v) {
    if (v) x = IV<I>::from_bounds(v->lo, v->hi);
  };
  put(raw.phi, b.phi);
  put(raw.tau_l, b.tau_l);
  put(raw.tau_r, b.tau_r);
}

struct CascadeKrawczykOptions {
  int max_refine = 30;       ///< bound on (non-rigorous) Newton refinements of the centre
  int max_iterations = 25;   ///< bound on Krawczyk / epsilon-inflation iterations
  double inflation = 1.5;    ///< epsilon-inflation factor
  VerifiedStepOptions step;  ///< options of every verified_step call
  bool phi_box = false;      ///< fixed-phase proofs: use the phase box [phi_lo, phi_hi] instead of P.phi
  double phi_lo = 0, phi_hi = 0;
  ParamBox params;           ///< parameter box (phi, tau_l, tau_r); phi_box, if set, overrides params.phi
  /// The effective parameter box: params, with phi = [phi_lo, phi_hi] when phi_box.
  ParamBox effective_box() const {
    ParamBox b = params;
    if (phi_box) b.phi = ParamBounds{phi_lo, phi_hi};
    return b;
  }
};

/// Jet of the map over a box (w, phi box inside jc), with the first crossing proven.
template <class I>
struct BoxJet {
  CascadeStatus status = CascadeStatus::not_verified;
  std::string reason;
  cascade::StepJet<I> jet;
};
template <class I>
BoxJet<I> box_jet(const cascade::JetConstants<I>& jc, const I& w, const VerifiedStepOptions& opt);

template <class I>
struct PeriodDoublingProof {
  CascadeStatus status = CascadeStatus::not_verified;
  std::string reason;
  int period = 0;
  std::vector<I> x;  ///< proven boxes of the orbit points (unique zero inside, with phi)
  I phi;             ///< enclosure of the period-doubling phase phi_k
  std::vector<I> box;  ///< the verification box X (x..., phi) with K(X) in int(X) (for certificates)
  I slope;           ///< enclosure of d(multiplier)/d(phi) along the orbit branch
  bool transversal = false;     ///< 0 not in slope (and Jacobian nonsingular: Krawczyk)
  bool minimal_period = false;  ///< x_0 and x_{p/2} boxes disjoint (p >= 2), or p == 1
  int refinements = 0, iterations = 0;
  long step_calls = 0;
  double seconds = 0;
};

/// Proves the period-doubling point near the candidate (x_guess, phi_guess) for the parameters P
/// (P.phi is ignored: phi is an unknown).
template <class I>
PeriodDoublingProof<I> prove_period_doubling(const IPParams& P, const std::vector<I>& x_guess, const I& phi_guess,
                                             const CascadeKrawczykOptions& opt = {});

template <class I>
struct CascadeOrbitProof {
  CascadeStatus status = CascadeStatus::not_verified;
  std::string reason;
  int period = 0;
  std::vector<I> x;   ///< proven boxes of the orbit points
  std::vector<I> box;  ///< the verification box X with K(X) in int(X) (for certificates)
  I multiplier;       ///< enclosure of prod f'(x_i) over the boxes
  bool attracting = false;      ///< |multiplier| < 1 proven
  bool minimal_period = false;  ///< x_0 and x_{p/2} disjoint (p >= 2), or p == 1
  int refinements = 0, iterations = 0;
  long step_calls = 0;
  double seconds = 0;
};

/// Proves a period-p orbit of the map at the exact phase P.phi near the candidate points.
template <class I>
CascadeOrbitProof<I> prove_periodic_orbit(const IPParams& P, const std::vector<I>& x_guess,
                                           const CascadeKrawczykOptions& opt = {});

/// Independent re-check of a stored verification box X (x..., phi if with_phi): evaluates the
/// Krawczyk operator with centre mid(X) and a fresh preconditioner. inside == true proves a
/// unique zero in X, contained in K (for with_phi == false the phase is the exact P.phi).
template <class I>
struct KrawczykCheck {
  CascadeStatus status = CascadeStatus::not_verified;
  std::string reason;
  std::vector<I> K;
  bool inside = false;
  I multiplier;  ///< prod f'(x_i) over the x boxes of X
  long step_calls = 0;
};
template <class I>
KrawczykCheck<I> krawczyk_check(const IPParams& P, bool with_phi, const std::vector<I>& X,
                                const VerifiedStepOptions& so = {});

/// Positive topological entropy by a 2-horseshoe of f^n (covering relations), IntervalD:
///   I1 = [u1, u2m], I2 = [u2p, u3] (u1 < u2m < u2p < u3, disjoint), f^n continuous on both
///   (every step of every piece proven by verified_step: no freeze), and
///   variant "low":  f^n(u1) < u1, f^n(u3) < u1, f^n(u2m) > u3, f^n(u2p) > u3, or
///   variant "high": f^n(u1) > u3, f^n(u3) > u3, f^n(u2m) < u1, f^n(u2p) < u1.
/// By the intermediate value theorem f^n(I_j) contains [u1, u3], which contains I1 and I2, so
/// f^n is semiconjugate on a compact invariant set to the full 2-shift and
/// h_top(f) >= log(2)/n (on the compact f-invariant set of orbits staying in the verified domain).
struct HorseshoeCandidate {
  int n = 0;
  bool high = false;  ///< variant "high" (else "low")
  double u1 = 0, u2m = 0, u2p = 0, u3 = 0;
};
struct HorseshoeProof {
  CascadeStatus status = CascadeStatus::not_verified;
  std::string reason;
  HorseshoeCandidate cand;
  IntervalD Fu1{0}, Fu2m{0}, Fu2p{0}, Fu3{0};  ///< enclosures of f^n at the four points
  int pieces = 0;          ///< sub-boxes used for the continuity proof
  long step_calls = 0;
  double entropy_lower = 0;  ///< log(2)/n rounded down
  double seconds = 0;
};
/// P.phi is the exact phase. max_pieces bounds the continuity subdivision.
/// With phi_box, the proof holds for every phase in the box (P.phi ignored).
HorseshoeProof prove_horseshoe(const IPParams& P, const HorseshoeCandidate& h, int max_pieces = 4096,
                               const VerifiedStepOptions& so = {}, const IntervalD* phi_box = nullptr);
/// The same over a parameter box: the proof holds for every (phi, tau_l, tau_r) in the box.
HorseshoeProof prove_horseshoe(const IPParams& P, const HorseshoeCandidate& h, const ParamBox& box, int max_pieces,
                               const VerifiedStepOptions& so = {});

/// The walk from w0 freezes: the first max_steps iterates are proven steps until verified_step
/// proves a freeze, for every phase in phi_box (or the exact P.phi when null).
struct FreezeProof {
  CascadeStatus status = CascadeStatus::not_verified;
  std::string reason;
  int steps = 0;  ///< proven steps before the freezing step (the least over the w pieces; undecided
                  ///< steps are bisected in w, every piece must freeze)
};
FreezeProof prove_freeze(const IPParams& P, const IntervalD* phi_box, double w0, int max_steps = 200,
                         const VerifiedStepOptions& so = {});
/// The same over a parameter box (every (phi, tau_l, tau_r) in the box freezes from w0).
FreezeProof prove_freeze(const IPParams& P, const ParamBox& box, double w0, int max_steps = 200,
                         const VerifiedStepOptions& so = {});

#define FOG_CASCADE_EXTERN(I)                                                                                   \
  extern template BoxJet<I> box_jet<I>(const cascade::JetConstants<I>&, const I&, const VerifiedStepOptions&); \
  extern template PeriodDoublingProof<I> prove_period_doubling<I>(const IPParams&, const std::vector<I>&,    \
                                                                  const I&, const CascadeKrawczykOptions&);         \
  extern template CascadeOrbitProof<I> prove_periodic_orbit<I>(const IPParams&, const std::vector<I>&,      \
                                                                const CascadeKrawczykOptions&);                     \
  extern template KrawczykCheck<I> krawczyk_check<I>(const IPParams&, bool, const std::vector<I>&,            \
                                                     const VerifiedStepOptions&);
FOG_CASCADE_EXTERN(IntervalD)
FOG_CASCADE_EXTERN(IntervalMP)
#undef FOG_CASCADE_EXTERN

}  // namespace fog::rigorous
