// fog/rigorous/verified_step.hpp -- one step of the IP map, proven, for a box of w (and of the
// parameters inside IPConstants<I>).
//
// Method (see verified_step.cpp): the closed-form flow is evaluated in interval arithmetic over
// time cells [t_i, t_{i+1}] x the w box. The time axis is covered from 0 by adaptive cells on
// which omega < 0 is proven; theta - theta_reset is evaluated at cell end points (it is strictly
// decreasing in t wherever omega < 0, so a certain sign change between two end points brackets
// the unique first crossing T(w) for every w in the box); the bracket is contracted by a
// parametric interval Newton operator N(T) = m - g(m, W) / omega(T, W), whose result contains
// T(w) for every w in W. f, T' and f' are then ip_map_jet evaluated on (T enclosure, W).
// A freeze is proven when omega > 0 is certain at some time t* while theta > theta_reset is
// certain on [0, t*] (for every w in the box).
// Enclosure quality: the flow is evaluated with its homogeneous part in exponential form
// (cp e^{kt} + cm e^{-kt}, far less dependency overestimation than a cosh + b sinh), cells use a
// centred form when needed, and for a non-point w box T, f, T', f' are tightened by mean value
// forms around the midpoint (T'', f'' by forward AD, Dual<I>, through ip_map_jet).
// Cost: see docs/RIGOROUS_API.md (~0.25 ms per thin IntervalD step vs ~1 us for fog::step).
#pragma once

#include <string>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/step_model.hpp"
#include "fog/rigorous/interval.hpp"

namespace fog::rigorous {

enum class VStatus { verified, not_verified, freezes, domain_error };
std::string to_string(VStatus s);

struct VerifiedStepOptions {
  /// The stance equation: small_angle (closed-form flow, this file's method) or nonlinear
  /// (sin theta: verified_step dispatches to nonlinear_step, the validated Taylor integrator of
  /// nonlinear_step.hpp, with t_max and max_subdivisions as its horizon and step bound). Every
  /// caller of verified_step (orbit engine, coverings, prove-step) thereby selects the flow.
  StepModel model = StepModel::small_angle;
  int max_subdivisions = 4000;  ///< bound on the number of time cells evaluated (all kinds)
  double t_max = 30;            ///< search horizon, s
  double h_initial = 1.0 / 64;  ///< first time-cell width, s (cells are dyadic: exact doubles)
  double h_max = 1.0 / 16;      ///< largest time-cell width, s
  double h_min = 0x1p-40;       ///< smallest time-cell width before giving up, s
  int max_newton = 60;          ///< bound on interval Newton iterations for T
};

template <class I>
struct VerifiedStep {
  VStatus status = VStatus::not_verified;
  std::string reason;  ///< what was proven, or what could not be proven and a hint (split w...)
  I T;                 ///< enclosure of the unique first crossing time T(w) (status verified)
  I f;                 ///< enclosure of f(w) = omega(T) cos(theta_h) over the whole box
  I df_dw;             ///< enclosure of f'(w)
  I dT_dw;             ///< enclosure of T'(w)
  I t_freeze_bound;    ///< status freezes: a time window [t_a, t*] containing, for every w, the
                       ///< first zero of omega; omega < 0 and theta > theta_reset on [0, t_a],
                       ///< theta > theta_reset on [t_a, t*], omega(t*) > 0
  int cells = 0;              ///< time cells evaluated
  int newton_iterations = 0;  ///< interval Newton iterations used for T
  /// The nonlinear step (status verified): an enclosure of f at the box's midpoint mid(w) (the
  /// trajectory of mid(w) is the centre of the validated integrator's set, so the box's one
  /// integration proves it too); has_f_mid false where not computed.
  I f_mid;
  bool has_f_mid = false;
};

/// Proves one step of the map for every w in the box `w` (which must satisfy w < 0 with
/// certainty, else status domain_error) and every parameter in the boxes inside `c`.
/// Never throws for a bad box: DomainError inside the evaluation becomes status domain_error.
template <class I>
VerifiedStep<I> verified_step(const IPConstants<I>& c, const I& w, const VerifiedStepOptions& opt = {});

extern template VerifiedStep<IntervalD> verified_step<IntervalD>(const IPConstants<IntervalD>&, const IntervalD&,
                                                                 const VerifiedStepOptions&);
extern template VerifiedStep<IntervalMP> verified_step<IntervalMP>(const IPConstants<IntervalMP>&,
                                                                   const IntervalMP&, const VerifiedStepOptions&);

/// A step over a w box that straddles the freezing boundary (where verified_step cannot decide:
/// near the boundary the pendulum almost stops above theta_reset, and the points on one side stop
/// (freeze) while the others linger and cross later). Proves, for every w in W, that w freezes or
/// steps with f(w) in `f`, and that every w > w_freeze freezes.
/// Method: the flow is affine in w at fixed t: omega(t, w) = omega(t, 0) + w cosh(kt), so
/// omega(t, w) < 0 iff w < phi(t) = -omega(t, 0) / cosh(kt). Time cells over [0, t_end] x W'(t),
/// W'(t) = [W.lo, w_freeze(t)], where w_freeze(t) is the least upper bound of phi over the cells
/// so far on which omega < 0 is not proven: a point above it had omega > 0 on such a cell, so it
/// froze (omega reached 0 before theta reached theta_reset) or had stepped earlier; W'(t) holds
/// every point with omega < 0 on [0, t]. A stepping point (omega < 0 up to its first crossing T)
/// crosses in a cell where theta - theta_reset is not proven > 0 over W', with omega in that
/// cell's enclosure: f collects cos(theta_h) times their hull (clipped to <= 0). At t_end theta <
/// theta_reset is proven over W'(t_end), so every stepping point has crossed by then.
struct StraddleStep {
  VStatus status = VStatus::not_verified;  ///< verified: the claim above holds; else the reason
  std::string reason;
  double w_freeze = 0;  ///< every w > w_freeze of the box freezes
  bool all_freeze = false;  ///< w_freeze < W.lo: the whole box freezes
  IntervalD f{0};       ///< f(w) of every stepping w of the box (if !all_freeze)
  IntervalD T{0};       ///< its crossing time
  int cells = 0;
};
StraddleStep verified_step_straddle(const IPConstants<IntervalD>& c, const IntervalD& w,
                                    const VerifiedStepOptions& opt = {});

namespace step_detail {

/// The box logic shared by every verified step (closed form, validated integrator): `core(x)`
/// proves one step for a box x. For a non-point box w that is not verified, the two end points
/// are tried as point boxes and the reason says when they are proven to behave differently; for
/// a verified box, T and f are tightened by the mean value forms T(wm) + T'(W)(W - wm),
/// f(wm) + f'(W)(W - wm) (a second core step at the midpoint), and `refine(r, pm, W - wm)` may
/// tighten further (pm: the midpoint step). `mean_value = false`: the core already applies the
/// mean value forms itself (the validated integrator carries the midpoint's trajectory inside the
/// box's set), no second core step.
template <class I, class Core, class Refine>
VerifiedStep<I> box_step(const Core& core, const I& w, const Refine& refine, bool mean_value = true) {
  using V = IV<I>;
  VerifiedStep<I> r = core(w);
  if (r.status == VStatus::not_verified && !V::is_point(w)) {
    VerifiedStep<I> lo = core(V::lower_point(w)), hi = core(V::upper_point(w));
    r.cells += lo.cells + hi.cells;
    auto decided = [](VStatus st) { return st == VStatus::verified || st == VStatus::freezes; };
    if (decided(lo.status) && decided(hi.status) && lo.status != hi.status)
      r.reason = "the w box straddles the freezing boundary (proven: w = " + hex(V::lo_d(w)) + " " +
                 (lo.status == VStatus::verified ? "steps" : "freezes") + ", w = " + hex(V::hi_d(w)) + " " +
                 (hi.status == VStatus::verified ? "steps" : "freezes") + "): split w. Detail: " + r.reason;
    return r;
  }
  if (r.status != VStatus::verified || V::is_point(w) || !mean_value) return r;
  I wm = V::mid(w);
  VerifiedStep<I> pm = core(wm);
  if (pm.status != VStatus::verified) return r;
  I dw = w - wm, tmp;
  if (V::intersect(r.T, pm.T + r.dT_dw * dw, tmp)) r.T = tmp;
  refine(r, pm, dw);
  // the mean value forms with the refined derivative enclosures (refine tightens T', f')
  if (V::intersect(r.T, pm.T + r.dT_dw * dw, tmp)) r.T = tmp;
  if (V::intersect(r.f, pm.f + r.df_dw * dw, tmp)) r.f = tmp;
  r.cells += pm.cells;
  r.newton_iterations += pm.newton_iterations;
  return r;
}

/// `body()` with a DomainError / multiprecision interval error turned into status domain_error.
template <class I, class Body>
VerifiedStep<I> guarded(const Body& body) {
  try {
    return body();
  } catch (const DomainError& e) {
    VerifiedStep<I> r;
    r.status = VStatus::domain_error;
    r.reason = std::string("domain error in the interval evaluation: ") + e.what();
    return r;
  } catch (const boost::multiprecision::interval_error& e) {
    VerifiedStep<I> r;
    r.status = VStatus::domain_error;
    r.reason = std::string("domain error in the multiprecision evaluation: ") + e.what();
    return r;
  }
}

}  // namespace step_detail

/// Enclosure of the freezing boundary: given w_lo < w_hi < 0 (doubles) at which point-box
/// verified steps prove different outcomes (a step at one end, a freeze at the other), bisects
/// to [a, b] with b - a <= tol (or until max_probes / an undecided midpoint) such that the
/// outcome is PROVEN at both a and b and differs: the boundary between verified steps and
/// verified freezes lies in [a, b]. Status verified with the bracket, else not_verified + reason.
struct FreezingBoundary {
  VStatus status = VStatus::not_verified;
  std::string reason;
  double a = 0, b = 0;          ///< bracket of the boundary (a < b)
  VStatus status_a{}, status_b{};  ///< outcomes proven at a and b (verified / freezes)
  int probes = 0;
};
FreezingBoundary verify_freezing_boundary(const IPConstants<IntervalD>& c, double w_lo, double w_hi,
                                          double tol = 1e-10, int max_probes = 80,
                                          const VerifiedStepOptions& opt = {});

/// Monotone-freeze lemma (small-angle flow; docs/MODEL.md, "Freezing"): theta(t; w) and
/// omega(t; w) are increasing in the initial speed w for every t > 0 (their w-coefficients are
/// sinh(kt)/k > 0 and cosh(kt) > 0). So if w freezes (omega reaches 0 at t* while theta >
/// theta_reset on [0, t*]) then every slower w' in (w, 0) freezes too (theta(t; w') >= theta(t; w)
/// > theta_reset on [0, t*] and omega(t*; w') > 0). One verified freeze at a point w_freeze over
/// the parameter box in `c` thus proves the whole interval [w_freeze, 0) frozen, for every
/// parameter of the box. This searches the least such point in [w_lo, w_hi] by bisection on
/// verified point steps (a point counts only when verified_step proves its freeze; undecided
/// points count as not frozen, which keeps the claim sound). Status verified: w_freeze is proven;
/// not_verified: not even w_hi is proven to freeze (or the flow is not the small-angle one).
struct FreezeThreshold {
  VStatus status = VStatus::not_verified;
  std::string reason;
  double w_freeze = 0;  ///< every w in [w_freeze, 0) freezes in its first step
  double w_below = 0;   ///< the largest probed point below it that is NOT proven to freeze
  int probes = 0;
};
FreezeThreshold freeze_threshold(const IPConstants<IntervalD>& c, double w_lo, double w_hi, double tol = 1e-7,
                                 int max_probes = 60, const VerifiedStepOptions& opt = {});

/// Step images along the crossing curve, without the exponential sensitivity of the flow in w.
/// The flow is affine in w: theta(t; w) = theta(t; 0) + w sinh(kt)/k, omega(t; w) = omega(t; 0)
/// + w cosh(kt). So the one speed that crosses theta_reset at time t > 0 is
///   w_c(t)   = p'(0) + k (theta_reset - p(t)) / sinh(kt) - k a coth(kt),   a = -theta_reset - p(0),
/// and it crosses with
///   Omega(t) = p'(t) + k coth(kt) (theta_reset - p(t)) - k a / sinh(kt),
/// smooth functions of t and of the parameters (no e^{kt} factor). A stepping w (first crossing
/// T, omega < 0 on [0, T]) has w = w_c(T) and f(w) = cos(theta_h) Omega(T) <= 0. For t >= t_end,
/// w_c(t) lies in the tail enclosure p'(0) - k a [1, coth(k t_end)] + k P [-1, 1] / sinh(k t_end)
/// (P >= |theta_reset - p(t)| for all t), which also holds the one speed whose theta stays bounded
/// (u = 0, the only way to neither freeze nor step). Method: t_end is doubled until the tail
/// misses X; [0, t_end] is covered by dyadic time cells, each discarded when theta > theta_reset
/// is proven on it for every w in X, or w_c(cell) misses X, or Omega(cell) > 0 (a first crossing
/// from above has omega <= 0); a kept cell is bisected until Omega(cell) is narrower than f_tol
/// (or h_min), then its image cos(theta_h) [Omega.lo, min(Omega.hi, 0)] is recorded.
/// Proven (status verified): every w of X freezes in its first step, or steps with f(w) in the
/// union of `f` (merged, sorted). Empty `f`: every w of X freezes.
struct CrossingImages {
  VStatus status = VStatus::not_verified;
  std::string reason;
  std::vector<IntervalD> f;  ///< disjoint, increasing
  double t_end = 0;
  int cells = 0;
};
CrossingImages verified_crossing_images(const IPConstants<IntervalD>& c, const IntervalD& X, double f_tol = 2e-3,
                                        const VerifiedStepOptions& opt = {});

}  // namespace fog::rigorous
