// Horseshoes of f^n and proven freezes of the IP step map (see fog/rigorous/cascade.hpp).
#include "fog/rigorous/cascade.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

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
  using V = IV<IntervalD>;
  FreezeProof fr;
  if (std::string bad = box.invalid(); !bad.empty()) {
    fr.reason = bad;
    return fr;
  }
  // Work list of (w box, steps taken): a piece whose step is undecided (e.g. it straddles the
  // freezing boundary, which over a parameter box is common) is bisected in w; the claim holds
  // when every piece is proven to freeze. Bounded by max_pieces step evaluations in all.
  const int max_pieces = 96;
  try {
    IPRaw<IntervalD> raw = boxed_raw<IntervalD>(P, box);
    IPConstants<IntervalD> c = ip_constants(raw);
    // Image of a piece, tightened over the parameter box by the mean-value form
    //   f(w, p) in f(w, p_c) + sum_k df/dp_k(w, box, T(w, box)) (p_k - p_k,c)
    // (p_c = midpoint of the boxed parameters; df/dp_k from constants seeded in p_k).
    IPRaw<IntervalD> rawc = raw;
    std::vector<JetConstants<IntervalD>> seeded;
    std::vector<IntervalD> dpar;
    if (box.phi) {
      rawc.phi = V::mid(raw.phi);
      seeded.emplace_back(raw);
      dpar.push_back(raw.phi - rawc.phi);
    }
    if (box.tau_l) {
      rawc.tau_l = V::mid(raw.tau_l);
      seeded.push_back(cascade::amplitude_seeded(raw, 1));
      dpar.push_back(raw.tau_l - rawc.tau_l);
    }
    if (box.tau_r) {
      rawc.tau_r = V::mid(raw.tau_r);
      seeded.push_back(cascade::amplitude_seeded(raw, 2));
      dpar.push_back(raw.tau_r - rawc.tau_r);
    }
    IPConstants<IntervalD> cc = ip_constants(rawc);
    auto tight_image = [&](const IntervalD& wb, const VerifiedStep<IntervalD>& vs) {
      if (seeded.empty()) return vs.f;
      try {
        VerifiedStep<IntervalD> vc = verified_step(cc, wb, so);
        if (vc.status != VStatus::verified) return vs.f;
        IntervalD img = vc.f, out;
        for (std::size_t k = 0; k < seeded.size(); ++k) img += cascade::step_jet(seeded[k], wb, vs.T).fphi * dpar[k];
        return V::intersect(vs.f, img, out) ? out : vs.f;
      } catch (const std::exception&) {
        return vs.f;
      }
    };
    std::vector<std::pair<IntervalD, int>> work{{IntervalD(w0), 0}};
    int pieces = 0, min_steps = max_steps, max_freeze = 0;
    while (!work.empty()) {
      auto [wb, j] = work.back();
      work.pop_back();
      if (j >= max_steps) {
        fr.reason = "no freeze within " + std::to_string(max_steps) + " steps";
        return fr;
      }
      if (!V::certainly_neg(wb)) {
        fr.reason = "iterate " + std::to_string(j) + " not certainly < 0";
        return fr;
      }
      if (++pieces > max_pieces) {
        fr.reason = "piece limit reached";
        return fr;
      }
      VerifiedStep<IntervalD> vs = verified_step(c, wb, so);
      if (vs.status == VStatus::freezes) {
        min_steps = std::min(min_steps, j);
        max_freeze = std::max(max_freeze, j + 1);
        continue;
      }
      if (vs.status == VStatus::verified) {
        work.push_back({tight_image(wb, vs), j + 1});
        continue;
      }
      double lo = wb.lower(), hi = wb.upper(), mid = 0.5 * lo + 0.5 * hi;
      if (lo == hi || !(mid > lo && mid < hi) || hi - lo < 1e-12) {
        fr.reason = "step " + std::to_string(j + 1) + ": " + to_string(vs.status) + ": " + vs.reason;
        return fr;
      }
      work.push_back({IntervalD(mid, hi), j});
      work.push_back({IntervalD(lo, mid), j});
    }
    fr.status = ProofStatus::verified;
    fr.steps = min_steps;
    fr.reason = "the walk from w0 freezes for the whole box: at least " + std::to_string(min_steps) +
                " proven steps, a freeze (omega reaches 0 before heel strike) at step <= " + std::to_string(max_freeze) +
                " (" + std::to_string(pieces) + " w pieces)";
  } catch (const std::exception& e) {
    fr.status = ProofStatus::domain_error;
    fr.reason = e.what();
  }
  return fr;
}

}  // namespace fog::rigorous
