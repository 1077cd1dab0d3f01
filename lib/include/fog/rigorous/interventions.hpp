// fog/rigorous/interventions.hpp -- the paper's interventions (cadence cueing, step length,
// swaying, push-off training) as theorems of the step map: the basin boundary between fast
// walking and freezing / slow walking, the certified safe-walking band, and "no slow walking"
// (every speed slower than the boundary freezes) over a parameter box.
//
// Everything is proven with the one engine: the orbit engine (krawczyk.hpp) for the fixed
// points, prove_trapping_band for the band and prove_walk_fate (window mode, cascade.hpp) for the
// fates, every step by verified_step over (w box) x (parameter box). Candidates (the fixed
// points) come from an untrusted double scan of the map (fog::step) at the box centre.
//
// The basin-boundary theorem (BasinBoundary::status verified), for every parameter p of the box:
//   (B1) fixed points: w_f(p) in `fast` (unique in its Krawczyk box, attracting) and w*(p) in
//        `boundary` (unique in its box), with f'(U x box) > 1 on a neighbourhood U of `boundary`
//        (so w* is repelling and f is increasing on U);
//   (B2) the safe band J (a proven trapping interval, f(J) inside J, every step verified: no
//        freeze) contains `fast`: every speed in J walks forever and stays in J;
//   (B3) fast side: every w in [w_lo, w*(p)) enters J without freezing (then walks forever):
//        w in [w_lo, U.lo] by prove_walk_fate (window [w_lo, U.lo], J absorbing, no exit, no
//        freeze); w in [U.lo, w*) because f(w) - w* <= lambda (w - w*) with lambda = min f'(U) > 1
//        (the distance to w* grows geometrically, so the walk leaves U below U.lo, at f(v) >=
//        f(U.lo) >= w_lo since f is increasing on U);
//   (B4) slow side: every w in (w*(p), w_hi] freezes or stays slower than w* forever (never
//        reaches J): for w in (w*, U.hi] f(w) in (w*, f(U.hi)]; every piece of [U.hi, w_hi]
//        freezes or its image (verified_step, or verified_step_straddle at the freezing boundary)
//        lies in (boundary.hi, 0); images above w_hi freeze at once because w_hi itself is proven
//        to freeze in one step and, the small-angle flow being affine and increasing in w
//        (theta(t, w) = theta(t, 0) + w sinh(kt)/k, omega(t, w) = omega(t, 0) + w cosh(kt)), every
//        w in [w_hi, 0) then freezes in one step too.
// "No slow walking" (no_slow_walking), two forms:
//   with a basin boundary: in addition every w in (w*(p), w_hi] freezes: prove_walk_fate over the
//     window [U.hi, w_hi] with no image below it (left_low == 0), images above it freezing as in
//     (B4), and (w*, U.hi] entering the window by the same expansion;
//   without one (past the fold where w* and the low-speed orbits vanish): every w in
//     [w_lo, w_hi] freezes or enters J: prove_walk_fate over [w_lo, w_hi] with J absorbing,
//     no image below w_lo, images above w_hi freezing as in (B4).
// Either way no orbit slower than the fast band survives except the boundary itself: no
// slow-walking attractor, no Cantor set of never-freezing low speeds, only freezing.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fog/params.hpp"
#include "fog/rigorous/cascade.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/krawczyk.hpp"

namespace fog::rigorous {

/// The four interventions of the paper (issue part 4).
enum class Intervention {
  cadence,      ///< cadence cueing: the forcing frequency f1 = f2, Hz
  step_length,  ///< step length: theta_reset, rad (theta_h tied to it by the hip rule)
  sway,         ///< swaying: the initial speed w0, rad/s (not a parameter: the basin boundary)
  push_off,     ///< push-off training: tau_r, N
};
std::string to_string(Intervention i);
/// "cadence" | "step-length" | "sway" | "push-off"; throws ParamError("intervention", ...).
Intervention parse_intervention(const std::string& s);
/// The swept parameter's name in CSV headers ("f1=f2", "theta_reset", "w0", "tau_r").
std::string intervention_param(Intervention i);

/// P with the intervention parameter set to the exact value v (cadence: f1 = f2 = v). Throws
/// ParamError for sway (the initial speed is not a parameter) and for step_length with the
/// fixed hip rule (theta_h would not follow the step). Validates the result.
IPParams apply_intervention(const IPParams& P, Intervention i, const Value& v);
/// The parameter box of the intervention parameter over [lo, hi] (cadence: f1 and f2 both over
/// [lo, hi], independently: a superset of f1 = f2, so a proof over it holds for f1 = f2).
ParamBox intervention_box(Intervention i, double lo, double hi);

/// An untrusted fixed point of the double map: f(w) = w, slope f'(w).
struct FixedPointGuess {
  double w = 0, slope = 0;
};
/// Sign changes of f(w) - w on a grid of n cells over [lo, hi] (double map at c, fog::step),
/// refined by bisection; steps that freeze are skipped. Untrusted: guesses only.
std::vector<FixedPointGuess> scan_fixed_points(const IPConstants<double>& c, double lo, double hi, int n);

struct BasinOptions {
  double w_lo = -3;        ///< fastest speed of the claims, rad/s
  double w_hi = -0.02;     ///< slowest speed of the claims, rad/s (< 0)
  int scan_cells = 3000;   ///< grid of the untrusted fixed-point scan over [w_lo, w_hi]
  bool fast_side = true;   ///< prove (B3) (the costliest part)
  bool slow_side = true;   ///< prove (B4)
  bool slow_freeze = true; ///< try "no slow walking" (every slower speed freezes)
  int fate_steps = 5000;   ///< step bound of the walk-fate proofs
  long fate_pieces = 400000;
  VerifiedStepOptions step;
};

struct BasinBoundary {
  ProofStatus status = ProofStatus::not_verified;  ///< verified: (B1)-(B4) (those asked for) proven
  std::string reason;
  double w_lo = 0, w_hi = 0;
  // (B1), (B2)
  bool fast_proven = false;
  PeriodicOrbitProof<IntervalD> fast;      ///< the attracting fast fixed point
  TrappingBand band;                       ///< the safe band J around it
  bool boundary_proven = false;
  PeriodicOrbitProof<IntervalD> boundary;  ///< the repelling fixed point w* (the basin boundary)
  std::pair<double, double> U{0, 0};       ///< neighbourhood of w* with f' > 1
  IntervalD dfU{0};                        ///< enclosure of f' over U x box
  IntervalD fU{0};                         ///< enclosure of f over U x box
  // (B3), (B4)
  bool fast_side = false;
  WalkFate fast_fate;                      ///< [w_lo, U.lo] enters J
  bool slow_side = false;
  long slow_pieces = 0;
  bool w_hi_freezes = false;               ///< the point w_hi freezes in one step (every box parameter)
  bool no_slow_walking = false;            ///< see the file comment (both forms)
  WalkFate slow_fate;
  std::string slow_freeze_reason;
  long step_calls = 0;
  double seconds = 0;
  double band_width() const { return band.J.empty() ? 0 : band.J[0].second - band.J[0].first; }
};
/// Proves the basin-boundary theorem (see the file comment) for every parameter of `box` (P's
/// exact values for the components not in the box). Small-angle model only (status not_verified
/// with the reason for the nonlinear one). Never throws for a bad box: the status says it.
BasinBoundary prove_basin_boundary(const IPParams& P, const ParamBox& box, const BasinOptions& opt = {});

/// A low-speed periodic orbit proven at P inside [w_from, w_to] (a speed that never freezes and
/// never reaches the fast band: the minimality witness of an intervention threshold). Candidates:
/// the double fixed points of the window, then attracting orbits of periods 1..max_period seen by
/// iterating the double map from a grid; proven by the orbit engine (minimal period, stability
/// reported). Attracting orbits are preferred (slow walking that a walker settles on).
struct LowSpeedOrbit {
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  PeriodicOrbitProof<IntervalD> orbit;
};
LowSpeedOrbit prove_low_speed_orbit(const IPParams& P, double w_from, double w_to, int max_period = 12,
                                    const VerifiedStepOptions& so = {});

}  // namespace fog::rigorous

#include <nlohmann/json.hpp>

namespace fog::rigorous {
/// One proven (or failed) basin-boundary result as certificate JSON (kind "basin_boundary",
/// fog/rigorous/certificate.hpp dialect: intervals as [lo, hi] hex pairs): box, fast orbit
/// (uniqueness box and enclosure, multiplier), band J and f(J), boundary (uniqueness box,
/// enclosure), U with f(U) and f'(U), the fate statistics, and checks {fast_orbit, band,
/// boundary, expansion, fast_side, slow_side, no_slow_walking}.
nlohmann::json basin_boundary_json(const BasinBoundary& r, const ParamBox& box);
}  // namespace fog::rigorous
