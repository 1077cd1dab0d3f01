// fog/rigorous/cascade.hpp -- proofs about the chaotic side of the cascade: horseshoes of f^n
// (positive entropy) and proven freezes of a walk, over exact parameters or parameter boxes.
// Periodic orbits and period-doubling points are proven by the orbit engine (krawczyk.hpp).
// Every map evaluation goes through verified_step (first crossing proven for the whole box).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fog/params.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/krawczyk.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace fog::rigorous {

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
  ProofStatus status = ProofStatus::not_verified;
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
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  int steps = 0;  ///< proven steps before the freezing step (the least over the w pieces; undecided
                  ///< steps are bisected in w, every piece must freeze)
};
FreezeProof prove_freeze(const IPParams& P, const IntervalD* phi_box, double w0, int max_steps = 200,
                         const VerifiedStepOptions& so = {});
/// The same over a parameter box (every (phi, tau_l, tau_r) in the box freezes from w0).
FreezeProof prove_freeze(const IPParams& P, const ParamBox& box, double w0, int max_steps = 200,
                         const VerifiedStepOptions& so = {});


/// The step map over a parameter box: verified steps over (w box) x (box), with the image
/// tightened by the mean-value form in the boxed phi, tau_l, tau_r, theta_reset (with theta_h as
/// the hip rule ties it) around the box centre
///   f(w, p) in f(w, p_c) + sum_k df/dp_k(w, box, T(w, box)) (p_k - p_k,c),
/// intersected with the plain enclosure.
class BoxedStepMap {
 public:
  BoxedStepMap(const IPParams& P, const ParamBox& box, const VerifiedStepOptions& so = {});
  /// verified_step over w x box; vs.f is the tightened image when the step is verified.
  VerifiedStep<IntervalD> step(const IntervalD& w) const;
  /// verified_step_straddle over w x box.
  StraddleStep straddle(const IntervalD& w) const;
  const IPConstants<IntervalD>& constants() const { return c_; }

 private:
  VerifiedStepOptions so_;
  IPConstants<IntervalD> c_, cc_;
  std::vector<cascade::JetConstants<IntervalD>> seeded_;
  std::vector<IntervalD> dpar_;
};

/// The fate of every walk started in a set of w pieces, over a parameter box: each piece is
/// iterated by BoxedStepMap (bisected where a step is not decided) until it is proven to freeze,
/// or, with a window [lo, hi], to LEAVE it (image disjoint from the window; the part of an image
/// outside the window has left, only its intersection with the window is followed). A piece that
/// straddles the freezing boundary (verified_step undecided) is handled by verified_step_straddle:
/// its points freeze, or step into the straddle enclosure, which is followed.
/// Window mode, small-angle flow: the monotone-freeze lemma (freeze_threshold) proves [w_thr, 0)
/// frozen from one verified point freeze; an image inside [w_thr, 0] freezes at the next step
/// (also above the window: it has not left). Pieces whose step is undecided or whose image is
/// wide get their images from the crossing curve (verified_crossing_images, a union of
/// intervals).
/// Proven (status verified): every w of the pieces freezes or leaves within max_steps steps.
struct WalkFate {
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  bool all_freeze = false;  ///< no piece left the window: every w freezes
  int max_steps = 0;        ///< every w freezes or leaves within this many steps
  int min_freeze_steps = 0; ///< the least number of proven steps before a freeze (over the pieces that froze)
  long pieces = 0;          ///< step evaluations used
  long froze = 0, left = 0; ///< pieces closed by a freeze / by leaving
  long left_low = 0, left_high = 0;  ///< window mode: pieces whose image has a part below / above the window
  long absorbed = 0;        ///< window mode: pieces whose image meets an absorbing interval
  double freeze_from = 0;   ///< window mode: < 0 when [freeze_from, 0) is proven frozen in one step
                            ///< (monotone-freeze lemma, freeze_threshold); 0 when not used
};
/// Window mode only: `absorbing` intervals (inside the window) count as already proven with 0
/// steps: a piece whose image lies in them and in proven pieces is proven. The caller states what
/// the absorbing set means (e.g. a proven trapping band: every w of the window freezes, leaves,
/// or enters the band within max_steps steps; with froze == left == 0 every w enters the band).
WalkFate prove_walk_fate(const IPParams& P, const ParamBox& box, const std::vector<std::pair<double, double>>& start,
                         const std::pair<double, double>* window, int max_steps, long max_pieces,
                         const VerifiedStepOptions& so = {},
                         const std::vector<std::pair<double, double>>& absorbing = {});

/// A certified safe-walking band of a period-p orbit: intervals J_0 .. J_{p-1} (exact double
/// ends) with f(J_i) inside J_{i+1 mod p} proven by verified steps over J_i x box (no freeze, f
/// continuous on J_i). Then every speed in their union walks forever and stays in it. Built
/// around the orbit enclosures E_i (J_i contains E_i): J_i = E_i inflated by a radius, grown by
/// the images for a few rounds; the largest radius of the list that succeeds is kept.
struct TrappingBand {
  ProofStatus status = ProofStatus::not_verified;
  std::string reason;
  std::vector<std::pair<double, double>> J;  ///< the band (one interval per orbit point)
  std::vector<IntervalD> image;              ///< enclosures of f(J_i) (inside J_{i+1})
  double radius = 0;                         ///< the inflation radius that succeeded
  long step_calls = 0;
};
/// Inflation radii for prove_trapping_band, largest first: multiples of the orbit enclosure's
/// width (over a parameter box the orbit moves; the band must hold all of it) and absolute radii
/// scaled by `scale` (the speed: fast orbits reach hundreds of rad/s).
std::vector<double> trapping_band_radii(const std::vector<IntervalD>& orbit, double scale);

TrappingBand prove_trapping_band(const IPParams& P, const ParamBox& box, const std::vector<IntervalD>& orbit,
                                 const std::vector<double>& radii = {0.05, 0.02, 0.005, 1e-3, 2e-4, 4e-5},
                                 const VerifiedStepOptions& so = {});

}  // namespace fog::rigorous
