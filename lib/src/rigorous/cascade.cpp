// Horseshoes of f^n and proven freezes of the IP step map (see fog/rigorous/cascade.hpp).
#include "fog/rigorous/cascade.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fog/io.hpp"

namespace fog::rigorous {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
using cascade::JetConstants;
}  // namespace


HorseshoeProof prove_horseshoe(const IPParams& P, const HorseshoeCandidate& h, int max_pieces,
                               const VerifiedStepOptions& so, const IntervalD* phi_box) {
  ParamBox b;
  if (phi_box) b.phi = ParamBounds{phi_box->lower(), phi_box->upper()};
  return prove_horseshoe(P, h, b, max_pieces, so);
}

HorseshoeProof prove_horseshoe(const IPParams& P, const HorseshoeCandidate& h, const ParamBox& box, int max_pieces,
                               const VerifiedStepOptions& so) {
  using V = IV<IntervalD>;
  auto t0 = std::chrono::steady_clock::now();
  HorseshoeProof pr;
  pr.cand = h;
  auto done = [&](ProofStatus st, std::string why) {
    pr.status = st;
    pr.reason = std::move(why);
    pr.seconds = seconds_since(t0);
    return pr;
  };
  if (!(h.n >= 1 && h.n <= 256)) return done(ProofStatus::not_verified, "n must be in 1..256");
  if (!(h.u1 < h.u2m && h.u2m < h.u2p && h.u2p < h.u3 && h.u3 < 0))
    return done(ProofStatus::not_verified, "need u1 < u2m < u2p < u3 < 0");
  if (std::string bad = box.invalid(); !bad.empty()) return done(ProofStatus::not_verified, bad);
  try {
    IPRaw<IntervalD> rawh = boxed_raw<IntervalD>(P, box);
    IPConstants<IntervalD> c = ip_constants(rawh);
    // f^n over a box, every step proven; false (with reason) if a step is not verified
    std::string why;
    auto iterate_box = [&](IntervalD box, IntervalD& out) {
      for (int j = 0; j < h.n; ++j) {
        if (!V::certainly_neg(box)) {
          why = "iterate " + std::to_string(j) + " box " + V::str(box) + " not certainly < 0";
          return false;
        }
        VerifiedStep<IntervalD> vs = verified_step(c, box, so);
        ++pr.step_calls;
        if (vs.status != VStatus::verified) {
          why = "iterate " + std::to_string(j) + " from " + V::str(box) + ": " + to_string(vs.status) + ": " + vs.reason;
          return false;
        }
        box = vs.f;
      }
      out = box;
      return true;
    };
    if (!iterate_box(IntervalD(h.u1), pr.Fu1) || !iterate_box(IntervalD(h.u2m), pr.Fu2m) ||
        !iterate_box(IntervalD(h.u2p), pr.Fu2p) || !iterate_box(IntervalD(h.u3), pr.Fu3))
      return done(ProofStatus::not_verified, "point images: " + why);
    const IntervalD U1(h.u1), U3(h.u3);
    bool cover = h.high ? (V::certainly_gt(pr.Fu1, U3) && V::certainly_gt(pr.Fu3, U3) && V::certainly_lt(pr.Fu2m, U1) &&
                           V::certainly_lt(pr.Fu2p, U1))
                        : (V::certainly_lt(pr.Fu1, U1) && V::certainly_lt(pr.Fu3, U1) && V::certainly_gt(pr.Fu2m, U3) &&
                           V::certainly_gt(pr.Fu2p, U3));
    if (!cover)
      return done(ProofStatus::not_verified, "covering inequalities not proven: f^n(u1) " + V::str(pr.Fu1) + ", f^n(u2m) " +
                                                   V::str(pr.Fu2m) + ", f^n(u2p) " + V::str(pr.Fu2p) + ", f^n(u3) " +
                                                   V::str(pr.Fu3));
    // continuity of f^n on I1 and I2: adaptive pieces, every iterate of every piece verified
    for (auto [a, b] : {std::pair<double, double>{h.u1, h.u2m}, std::pair<double, double>{h.u2p, h.u3}}) {
      std::vector<std::pair<double, double>> stack;
      const int n0 = 16;
      for (int i = n0 - 1; i >= 0; --i) {
        double lo = (i == 0) ? a : a + (b - a) * i / n0, hi = (i == n0 - 1) ? b : a + (b - a) * (i + 1) / n0;
        stack.push_back({lo, hi});
      }
      while (!stack.empty()) {
        auto [lo, hi] = stack.back();
        stack.pop_back();
        if (++pr.pieces > max_pieces)
          return done(ProofStatus::not_verified, "continuity: piece limit " + std::to_string(max_pieces) + " reached (" + why + ")");
        IntervalD out;
        if (iterate_box(IntervalD(lo, hi), out)) continue;
        double mid = 0.5 * (lo + hi);
        if (!(mid > lo && mid < hi)) return done(ProofStatus::not_verified, "continuity: cannot split further: " + why);
        stack.push_back({mid, hi});
        stack.push_back({lo, mid});
      }
    }
  } catch (const std::exception& e) {
    return done(ProofStatus::domain_error, std::string("interval evaluation failed: ") + e.what());
  }
  // log(2) = 0.693147180559945309417...; the double 0x1.62e42fefa39efp-1 = 0.693147180559945286... is below it
  const double ln2_lo = 0x1.62e42fefa39efp-1;
  pr.entropy_lower = rounded_arith_rn_eft().div_down(ln2_lo, static_cast<double>(h.n));
  return done(ProofStatus::verified, "2-horseshoe of f^" + std::to_string(h.n) + ": h_top >= log(2)/" + std::to_string(h.n));
}

FreezeProof prove_freeze(const IPParams& P, const IntervalD* phi_box, double w0, int max_steps,
                         const VerifiedStepOptions& so) {
  ParamBox b;
  if (phi_box) b.phi = ParamBounds{phi_box->lower(), phi_box->upper()};
  return prove_freeze(P, b, w0, max_steps, so);
}

FreezeProof prove_freeze(const IPParams& P, const ParamBox& box, double w0, int max_steps, const VerifiedStepOptions& so) {
  // The walk from the point w0 over the box, without a window: every piece must freeze. Undecided
  // steps (a box straddling the freezing boundary, common over a parameter box) are bisected in w.
  FreezeProof fr;
  const std::vector<std::pair<double, double>> start{{w0, w0}};
  WalkFate wf = prove_walk_fate(P, box, start, nullptr, max_steps, 96, so);
  fr.status = wf.status;
  if (wf.status != ProofStatus::verified) {
    fr.reason = wf.reason;
    return fr;
  }
  fr.steps = wf.min_freeze_steps;
  fr.reason = "the walk from w0 freezes for the whole box: at least " + std::to_string(wf.min_freeze_steps) +
              " proven steps, a freeze (omega reaches 0 before heel strike) at step <= " + std::to_string(wf.max_steps) +
              " (" + std::to_string(wf.pieces) + " w pieces)";
  return fr;
}

BoxedStepMap::BoxedStepMap(const IPParams& P, const ParamBox& box, const VerifiedStepOptions& so) : so_(so) {
  using V = IV<IntervalD>;
  if (std::string bad = box.invalid(); !bad.empty()) throw std::invalid_argument(bad);
  IPRaw<IntervalD> raw = boxed_raw<IntervalD>(P, box);
  c_ = ip_constants(raw);
  IPRaw<IntervalD> rawc = raw;
  if (box.phi) {
    rawc.phi = V::mid(raw.phi);
    seeded_.emplace_back(raw);
    dpar_.push_back(raw.phi - rawc.phi);
  }
  if (box.tau_l) {
    rawc.tau_l = V::mid(raw.tau_l);
    seeded_.push_back(cascade::param_seeded(raw, cascade::Seed::tau_l));
    dpar_.push_back(raw.tau_l - rawc.tau_l);
  }
  if (box.tau_r) {
    rawc.tau_r = V::mid(raw.tau_r);
    seeded_.push_back(cascade::param_seeded(raw, cascade::Seed::tau_r));
    dpar_.push_back(raw.tau_r - rawc.tau_r);
  }
  if (box.theta_reset) {
    // the step length: the initial angle, the crossing level and (twice_step) theta_h move together
    const bool tied = P.hip_rule != HipAngleRule::fixed;
    rawc.theta_reset = V::mid(raw.theta_reset);
    if (tied) rawc.theta_h = IntervalD(-(rawc.theta_reset + rawc.theta_reset));
    seeded_.push_back(cascade::param_seeded(raw, cascade::Seed::theta_reset, tied ? -2 : 0));
    dpar_.push_back(raw.theta_reset - rawc.theta_reset);
  }
  cc_ = ip_constants(rawc);
}

VerifiedStep<IntervalD> BoxedStepMap::step(const IntervalD& w) const {
  using V = IV<IntervalD>;
  VerifiedStep<IntervalD> vs = verified_step(c_, w, so_);
  if (vs.status != VStatus::verified || seeded_.empty()) return vs;
  try {
    VerifiedStep<IntervalD> vc = verified_step(cc_, w, so_);
    if (vc.status != VStatus::verified) return vs;
    // Mean value form in the parameters q: T(w, q) in T(w, q_c) + T_q (q - q_c) and likewise f,
    // with T_q, f_q enclosed over W x box at T. The plain box step's T is loose here (the phase
    // enters the homogeneous part, which grows like e^{kT}, and cancels only in exact
    // arithmetic), and f_q evaluated over a loose T is loose again; so T is tightened by its own
    // mean value form first and f_q is evaluated over the tightened T (stable jet formulas).
    IntervalD T = vs.T, out;
    for (int pass = 0; pass < 2; ++pass) {
      IntervalD Tn = vc.T, img = vc.f;
      for (std::size_t k = 0; k < seeded_.size(); ++k) {
        const cascade::StepJet<IntervalD> j = cascade::step_jet_stable(seeded_[k], w, T);
        Tn += j.T_phi * dpar_[k];
        img += j.fphi * dpar_[k];
      }
      if (V::intersect(vs.f, img, out)) vs.f = out;
      if (V::intersect(T, Tn, out)) T = out;
    }
    vs.T = T;
  } catch (const std::exception&) {
    // the plain enclosure stands
  }
  return vs;
}

StraddleStep BoxedStepMap::straddle(const IntervalD& w) const { return verified_step_straddle(c_, w, so_); }

WalkFate prove_walk_fate(const IPParams& P, const ParamBox& box, const std::vector<std::pair<double, double>>& start,
                         const std::pair<double, double>* window, int max_steps, long max_pieces,
                         const VerifiedStepOptions& so, const std::vector<std::pair<double, double>>& absorbing) {
  using V = IV<IntervalD>;
  WalkFate wf;
  auto fail = [&](std::string why) {
    wf.status = ProofStatus::not_verified;
    wf.reason = std::move(why);
    return wf;
  };
  if (window && !(window->first < window->second && window->second < 0)) return fail("the window must be lo < hi < 0");
  if (!window && !absorbing.empty()) return fail("absorbing intervals need a window");
  for (const auto& a : absorbing)
    if (window && !(window->first <= a.first && a.first <= a.second && a.second <= window->second))
      return fail("an absorbing interval must lie inside the window");
  try {
    const BoxedStepMap map(P, box, so);
    struct Piece {
      IntervalD w;
      int steps;
      double w_start;  ///< width when the piece was created (its growth since is bounded)
    };
    auto left_window = [&](const IntervalD& x) { return window && (x.lower() > window->second || x.upper() < window->first); };
    if (window) {
      // Window mode: the window is tiled by pieces X (exact double ends, bisected as needed). Each
      // piece gets, once, an enclosure of its image: the verified step's f(X), or, for a piece
      // whose step is undecided (it straddles the freezing boundary), verified_step_straddle's
      // enclosure of the speeds its stepping points reach. X is proven when all of it freezes, or
      // when the part of its image inside the window is covered by pieces already proven: then
      // every point of X freezes or leaves within 1 + their steps (image parts outside the window
      // have left it, on either side). Pieces are
      // re-examined with their cached images until none more can be proven; then the blocking
      // ones (undecided, or expanding images) are bisected. No trajectory is followed twice.
      const double wlo = window->first, whi = window->second;
      // The monotone-freeze lemma: one verified freeze at w_thr proves [w_thr, 0) frozen (for every
      // parameter of the box): that part of the window is one proven piece, and every image
      // inside [w_thr, 0] freezes at the next step (it has not left, even above the window).
      double thr = 0;
      bool have_thr = false;
      if (so.model == StepModel::small_angle) {
        const FreezeThreshold ft = freeze_threshold(map.constants(), wlo, whi, 1e-7, 60, so);
        if (ft.status == VStatus::verified) {
          thr = ft.w_freeze;
          have_thr = true;
          wf.freeze_from = thr;
        }
      }
      struct Pend {
        double lo, hi;
        bool froze = false, has_img = false, undecided = false, curve = false;
        IntervalD img{0};             ///< hull of the images
        std::vector<IntervalD> imgs;  ///< the images (every stepping point lands in their union)
        std::string why;
      };
      long curve_cells = 0;
      auto evaluate = [&](double lo, double hi) {
        Pend x;
        x.lo = lo;
        x.hi = hi;
        const IntervalD X(lo, hi);
        const VerifiedStep<IntervalD> vs = map.step(X);
        if (vs.status == VStatus::freezes) {
          x.froze = true;
          return x;
        }
        // near the freezing boundary the step's image is wide (|f'| unbounded) or the step is
        // undecided: the crossing curve encloses the images without the e^{kt} growth in w
        const bool wide = vs.status == VStatus::verified && V::width(vs.f) > 1.5 * (hi - lo) && V::width(vs.f) > 1e-3;
        if (vs.status != VStatus::verified || wide) {
          const bool afford = curve_cells < std::max(20000L, 40 * max_pieces);  // the crossing curve's budget (cells)
          const CrossingImages ci = so.model == StepModel::small_angle && afford
                                        ? verified_crossing_images(map.constants(), X, 2e-3, so)
                                        : CrossingImages{};
          curve_cells += ci.cells;
          if (ci.status == VStatus::verified) {
            x.curve = true;
            if (ci.f.empty()) {
              x.froze = true;
              return x;
            }
            for (const IntervalD& y : ci.f) {
              IntervalD z = y;
              if (vs.status == VStatus::verified && !V::intersect(y, vs.f, z)) continue;
              x.imgs.push_back(z);
            }
            if (x.imgs.empty()) {  // cannot happen (a verified step has an image): keep the plain one
              x.imgs.push_back(vs.f);
            }
            x.has_img = true;
            x.img = x.imgs.front();
            for (const IntervalD& y : x.imgs) x.img = V::hull(x.img, y);
            return x;
          }
        }
        if (vs.status == VStatus::verified) {
          x.has_img = true;
          x.img = vs.f;
          x.imgs = {vs.f};
          return x;
        }
        const StraddleStep ss = hi - lo < 1e-4 ? map.straddle(X) : StraddleStep{};
        if (ss.status == VStatus::verified) {
          if (ss.all_freeze) x.froze = true;
          else {
            x.has_img = true;
            x.img = ss.f;
            x.imgs = {ss.f};
          }
          return x;
        }
        x.undecided = true;
        x.why = vs.reason;
        return x;
      };
      std::map<double, std::pair<double, int>> proven;  // lo -> (hi, steps); disjoint interiors
      for (const auto& a : absorbing) proven[a.first] = {a.second, 0};
      auto meets_absorbing = [&](const IntervalD& y) {
        for (const auto& a : absorbing)
          if (!(y.upper() < a.first || y.lower() > a.second)) return true;
        return false;
      };
      // the lemma's piece [thr, whi] (proven keys must have disjoint interiors: not over an
      // absorbing interval; then the lemma still decides images inside [thr, 0] below)
      if (have_thr && thr < whi) {
        const double a = std::max(thr, wlo);
        bool overlaps = false;
        for (const auto& ab : absorbing) overlaps = overlaps || !(ab.second <= a || ab.first >= whi);
        if (!overlaps) proven[a] = {whi, 1};
      }
      auto steps_covering = [&](double a, double b) -> int {  // -1 if [a, b] is not covered
        auto it = proven.upper_bound(a);
        if (it == proven.begin()) return -1;
        --it;
        if (it->second.first < a) return -1;
        int st = it->second.second;
        double reach = it->second.first;
        while (reach < b) {
          ++it;
          if (it == proven.end() || it->first != reach) return -1;
          st = std::max(st, it->second.second);
          reach = it->second.first;
        }
        return st;
      };
      std::vector<Pend> pend;
      auto add = [&](double lo, double hi) {
        if (++wf.pieces > max_pieces) return false;
        pend.push_back(evaluate(lo, hi));
        return true;
      };
      for (const auto& [lo0, hi0] : start) {
        double lo = lo0, hi = hi0;
        if (have_thr && lo >= thr) {
          ++wf.froze;
          wf.max_steps = std::max(wf.max_steps, 1);
          continue;
        }
        if (have_thr && hi > thr) hi = thr;
        if (!add(lo, hi)) return fail("piece limit " + std::to_string(max_pieces) + " reached");
      }
      int stalls = 0;
      while (!pend.empty()) {
        bool progress = false;
        std::vector<Pend> next;
        for (Pend& x : pend) {
          int st = -1;
          if (x.froze) {
            st = 1;
            ++wf.froze;
          } else if (x.has_img) {
            int worst = 0;
            bool left = false, low = false, high = false, lemma_froze = false, abs_hit = false;
            for (const IntervalD& y : x.imgs) {
              if (have_thr && y.lower() >= thr && y.upper() <= 0) {  // freezes at the next step (lemma)
                worst = std::max(worst, 1);
                lemma_froze = true;
                continue;
              }
              const bool above_freezes = have_thr && thr <= whi;  // above the window: inside [thr, 0]
              if (meets_absorbing(y)) abs_hit = true;
              if (y.lower() > whi || y.upper() < wlo) {
                if (y.upper() < wlo || !above_freezes || y.upper() > 0) left = true;
                if (y.upper() < wlo) low = true;
                else if (!above_freezes || y.upper() > 0) high = true;
                else lemma_froze = true;  // above the window, inside [thr, 0]: freezes next step
                worst = std::max(worst, y.upper() < wlo || !above_freezes ? 0 : 1);
                continue;
              }
              const int c = steps_covering(std::max(y.lower(), wlo), std::min(y.upper(), whi));
              if (c < 0) {
                worst = -1;
                break;
              }
              worst = std::max(worst, c);
              if (y.lower() < wlo) left = low = true;
              if (y.upper() > whi && !above_freezes) left = high = true;
              if (y.upper() > whi && above_freezes) lemma_froze = true;
            }
            if (worst >= 0) {
              st = 1 + worst;
              // counted per piece: a freeze by the lemma is a freeze (callers that claim "no
              // freeze", e.g. the interventions' fast side, test froze == 0)
              if (lemma_froze) ++wf.froze;
              if (left) ++wf.left;
              if (low) ++wf.left_low;
              if (high) ++wf.left_high;
              if (abs_hit) ++wf.absorbed;
            }
          }
          if (st >= 0) {
            if (st > max_steps) return fail("a piece needs more than " + std::to_string(max_steps) + " steps");
            proven[x.lo] = {x.hi, st};
            wf.max_steps = std::max(wf.max_steps, st);
            progress = true;
          } else {
            next.push_back(std::move(x));
          }
        }
        pend.swap(next);
        if (pend.empty()) break;
        if (progress) {
          stalls = 0;
          continue;
        }
        // stalled: bisect the blocking pieces (undecided steps, expanding images), else all
        if (++stalls > 48) return fail("no progress after 48 bisection rounds (an invariant set in the window?)");
        std::vector<Pend> old;
        old.swap(pend);
        // undecided pieces first (they block every image reaching them), then expanding images
        bool any_undecided = false;
        for (const Pend& x : old) any_undecided = any_undecided || x.undecided;
        // (a piece imaged along the crossing curve is not split below 2e-5: its image width comes
        // from the lingering near the freezing boundary, not from the piece's width)
        // A piece whose image meets its own interior blocks too (it can only be proven after a
        // split): past a fold the map drifts slowly (f(w) ~ w), so an image no wider than its
        // piece can still cover the piece itself.
        auto blocking = [&](const Pend& x) {
          if (any_undecided) return x.undecided;
          if (x.curve && x.hi - x.lo < 2e-5) return false;
          if (V::width(x.img) > 1.5 * (x.hi - x.lo)) return true;
          for (const IntervalD& y : x.imgs)
            if (y.lower() < x.hi && y.upper() > x.lo) return true;
          return false;
        };
        bool any_blocking = false;
        for (const Pend& x : old) any_blocking = any_blocking || blocking(x);
        if (!any_blocking && !any_undecided) {
          bool splittable = false;
          for (const Pend& x : old) splittable = splittable || !(x.curve && x.hi - x.lo < 2e-5);
          if (!splittable) return fail("the images near the freezing boundary map back into it (over this parameter box)");
        }
        for (Pend& x : old) {
          if ((any_blocking && !blocking(x)) || (!any_blocking && x.curve && x.hi - x.lo < 2e-5)) {
            pend.push_back(std::move(x));
            continue;
          }
          const double mid = 0.5 * x.lo + 0.5 * x.hi;
          if (!(mid > x.lo && mid < x.hi) || x.hi - x.lo < 1e-12)
            return fail("cannot split [" + hex(x.lo) + ", " + hex(x.hi) + "] further" + (x.why.empty() ? "" : ": " + x.why));
          if (!add(x.lo, mid) || !add(mid, x.hi)) return fail("piece limit " + std::to_string(max_pieces) + " reached");
        }
      }
      wf.min_freeze_steps = 0;
      wf.all_freeze = wf.left == 0;
      wf.status = ProofStatus::verified;
      wf.reason = std::string(wf.all_freeze ? "every w of the window freezes" : "every w of the window freezes or leaves it") +
                  " within " + std::to_string(wf.max_steps) + " steps (" + std::to_string(wf.pieces) + " pieces: " +
                  std::to_string(wf.froze) + " froze, " + std::to_string(wf.left) + " left)";
      return wf;
    }
    std::vector<Piece> work;
    for (auto it = start.rbegin(); it != start.rend(); ++it) {
      if (!(it->first <= it->second)) return fail("a start piece has lo > hi");
      work.push_back({IntervalD(it->first, it->second), 0, it->second - it->first});
    }
    wf.min_freeze_steps = max_steps;
    while (!work.empty()) {
      Piece pc = work.back();
      work.pop_back();
      if (pc.steps >= max_steps)
        return fail("no freeze" + std::string(window ? " or exit from the window" : "") + " within " +
                    std::to_string(max_steps) + " steps (from " + V::str(pc.w) + ")");
      if (!V::certainly_neg(pc.w)) return fail("iterate " + std::to_string(pc.steps) + " " + V::str(pc.w) + " not certainly < 0");
      if (++wf.pieces > max_pieces) return fail("piece limit " + std::to_string(max_pieces) + " reached");
      const VerifiedStep<IntervalD> vs = map.step(pc.w);
      if (vs.status == VStatus::freezes) {
        ++wf.froze;
        wf.min_freeze_steps = std::min(wf.min_freeze_steps, pc.steps);
        wf.max_steps = std::max(wf.max_steps, pc.steps + 1);
        continue;
      }
      if (vs.status == VStatus::verified) {
        IntervalD y = vs.f;
        if (left_window(y)) {
          ++wf.left;
          wf.max_steps = std::max(wf.max_steps, pc.steps + 1);
          continue;
        }
        if (window) y = V::from_bounds(std::max(y.lower(), window->first), std::min(y.upper(), window->second));
        // an expanding image (near the freezing boundary f' is unbounded) is not followed as one
        // box: the piece is bisected, so that its parts freeze / leave separately
        const double wx = V::width(pc.w), wy = V::width(y);
        const double mid = 0.5 * pc.w.lower() + 0.5 * pc.w.upper();
        if (wy > 1e-3 && (wy > 1.5 * wx || wy > 4 * pc.w_start) && mid > pc.w.lower() && mid < pc.w.upper()) {
          work.push_back({IntervalD(mid, pc.w.upper()), pc.steps, pc.w.upper() - mid});
          work.push_back({IntervalD(pc.w.lower(), mid), pc.steps, mid - pc.w.lower()});
          continue;
        }
        work.push_back({y, pc.steps + 1, pc.w_start});
        continue;
      }
      // undecided: a piece straddling the freezing boundary: its points freeze, or step into the
      // straddle enclosure, which is followed
      const double lo = pc.w.lower(), hi = pc.w.upper(), mid = 0.5 * lo + 0.5 * hi;
      if (hi - lo < 1e-5 * std::max(1.0, -lo)) {
        const StraddleStep ss = map.straddle(pc.w);
        if (ss.status == VStatus::verified) {
          ++wf.froze;
          wf.min_freeze_steps = std::min(wf.min_freeze_steps, pc.steps);
          wf.max_steps = std::max(wf.max_steps, pc.steps + 1);
          if (!ss.all_freeze) work.push_back({ss.f, pc.steps + 1, V::width(ss.f)});
          continue;
        }
      }
      if (lo == hi || !(mid > lo && mid < hi) || hi - lo < 1e-12 * std::max(1.0, -lo))
        return fail("step " + std::to_string(pc.steps + 1) + ": " + to_string(vs.status) + ": " + vs.reason);
      work.push_back({IntervalD(mid, hi), pc.steps, hi - mid});
      work.push_back({IntervalD(lo, mid), pc.steps, mid - lo});
    }
    wf.all_freeze = wf.left == 0;
    wf.status = ProofStatus::verified;
    wf.reason = std::string(wf.all_freeze ? "every w freezes" : "every w freezes or leaves the window") + " within " +
                std::to_string(wf.max_steps) + " steps (" + std::to_string(wf.pieces) + " pieces: " +
                std::to_string(wf.froze) + " froze, " + std::to_string(wf.left) + " left)";
  } catch (const std::exception& e) {
    wf.status = ProofStatus::domain_error;
    wf.reason = e.what();
  }
  return wf;
}

std::vector<double> trapping_band_radii(const std::vector<IntervalD>& x, double scale) {
  double wmax = 0;
  for (const IntervalD& v : x) wmax = std::max(wmax, IV<IntervalD>::width(v));
  std::vector<double> r{4 * wmax, wmax, 0.25 * wmax, 0.05 * scale, 0.01 * scale, 2e-3 * scale, 4e-4 * scale, 8e-5 * scale};
  std::sort(r.begin(), r.end(), [](double a, double b) { return a > b; });
  r.erase(std::remove_if(r.begin(), r.end(), [&](double v) { return !(v > 0) || v > 0.25 * scale + 8 * wmax; }), r.end());
  return r;
}

namespace {
// The images f(J_i) over the box, each as the hull of the images of 8 pieces of J_i (over a
// parameter box the orbit moves by about (1 - f') of its spread per step, so one wide evaluation,
// overestimating f' J, would not fit inside J; pieces keep the overestimation small). Empty, with
// the reason in `why`, if a J_i is not certainly < 0 or a step is not verified.
std::vector<IntervalD> image_of(const std::vector<IntervalD>& J, const BoxedStepMap& map, long& calls, std::string& why) {
  using V = IV<IntervalD>;
  std::vector<IntervalD> F(J.size());
  for (std::size_t i = 0; i < J.size(); ++i) {
    if (!V::certainly_neg(J[i])) {
      why = "band " + V::str(J[i]) + " not certainly < 0";
      return {};
    }
    const int npieces = 8;
    const double jl = J[i].lower(), jh = J[i].upper();
    for (int k = 0; k < npieces; ++k) {
      const double a = k == 0 ? jl : jl + (jh - jl) * k / npieces, b = k == npieces - 1 ? jh : jl + (jh - jl) * (k + 1) / npieces;
      const VerifiedStep<IntervalD> vs = map.step(IntervalD(a, b));
      ++calls;
      if (vs.status != VStatus::verified) {
        why = "step from band piece [" + hex(a) + ", " + hex(b) + "]: " + to_string(vs.status) + ": " + vs.reason;
        return {};
      }
      F[i] = k == 0 ? vs.f : V::hull(F[i], vs.f);
    }
  }
  return F;
}
}  // namespace

TrappingBand prove_trapping_band(const IPParams& P, const ParamBox& box, const std::vector<IntervalD>& orbit,
                                 const std::vector<double>& radii, const VerifiedStepOptions& so) {
  using V = IV<IntervalD>;
  TrappingBand tb;
  const std::size_t p = orbit.size();
  if (p == 0) {
    tb.reason = "empty orbit";
    return tb;
  }
  try {
    const BoxedStepMap map(P, box, so);
    std::string last;
    for (double r : radii) {
      if (!(r > 0)) continue;
      std::vector<IntervalD> J(p), F(p);
      for (std::size_t i = 0; i < p; ++i) J[i] = IntervalD(orbit[i].lower() - r, orbit[i].upper() + r);
      bool ok = false;
      for (int round = 0; round < 8 && !ok; ++round) {
        F = image_of(J, map, tb.step_calls, last);
        if (F.size() != p) break;
        ok = true;
        for (std::size_t i = 0; i < p; ++i) {
          IntervalD& nxt = J[(i + 1) % p];
          if (!(F[i].lower() >= nxt.lower() && F[i].upper() <= nxt.upper())) {
            ok = false;
            // grow the target by the image (plus a margin) for the next round
            const double m = 0.125 * V::width(F[i]);
            nxt = IntervalD(std::min(nxt.lower(), F[i].lower() - m), std::max(nxt.upper(), F[i].upper() + m));
          }
        }
        if (!ok) last = "images not inside the band after " + std::to_string(round + 1) + " rounds";
      }
      if (ok) {
        // Slack for re-checking: where an image ends within 2% of J's width of J's end (the proof
        // holds, but a re-check in another arithmetic, or over sub-boxes, would need finer
        // pieces), J is widened there by 2% of its width and the images are re-proven; the
        // widened band is kept only if it is proven too.
        const double kSlack = 0.02;
        std::vector<IntervalD> J2 = J;
        bool widen = false;
        for (std::size_t i = 0; i < p; ++i) {
          const std::size_t n = (i + 1) % p;
          const double wj = V::width(J[n]), lo = J2[n].lower(), hi = J2[n].upper();
          const bool at_lo = F[i].lower() - J[n].lower() < kSlack * wj, at_hi = J[n].upper() - F[i].upper() < kSlack * wj;
          if (at_lo || at_hi) {
            widen = true;
            J2[n] = IntervalD(at_lo ? lo - kSlack * wj : lo, at_hi ? hi + kSlack * wj : hi);
          }
        }
        if (widen) {
          std::vector<IntervalD> F2 = image_of(J2, map, tb.step_calls, last);
          bool fits = F2.size() == p;
          for (std::size_t i = 0; i < p && fits; ++i) {
            const IntervalD& nxt = J2[(i + 1) % p];
            fits = F2[i].lower() >= nxt.lower() && F2[i].upper() <= nxt.upper();
          }
          if (fits) {
            J = J2;
            F = F2;
          }
        }
        tb.status = ProofStatus::verified;
        tb.radius = r;
        tb.image = F;
        tb.J.clear();
        for (const IntervalD& j : J) tb.J.push_back({j.lower(), j.upper()});
        tb.reason = "f(J_i) inside J_{i+1} for every parameter of the box (radius " + fmt_double(r) + ")";
        return tb;
      }
    }
    tb.reason = "no trapping band: " + last;
  } catch (const std::exception& e) {
    tb.status = ProofStatus::domain_error;
    tb.reason = e.what();
  }
  return tb;
}

}  // namespace fog::rigorous
