// Rigorous normal-form coefficient of a flip (period doubling) of the IP step map
// (see fog/rigorous/flip_normal_form.hpp).
#include "fog/rigorous/flip_normal_form.hpp"

#include <chrono>
#include <exception>

namespace fog::rigorous {

namespace {

/// Enclosure of a^2 (>= 0 even when a straddles 0).
template <class I>
I square(const I& a) {
  using V = IV<I>;
  I s = a * a;
  if (!V::possibly_zero(a)) return s;
  I out;
  if (V::intersect(s, V::from_bounds(0, V::hi_d(s)), out)) return out;
  return s;
}

}  // namespace

template <class I>
FlipNormalForm<I> flip_normal_form(const IPParams& P, const std::vector<I>& x, const I& phi,
                                   const VerifiedStepOptions& so) {
  using V = IV<I>;
  constexpr int N = 3;
  using TI = Taylor<I, N>;
  auto t0 = std::chrono::steady_clock::now();
  FlipNormalForm<I> nf;
  const std::size_t p = x.size();
  nf.period = static_cast<int>(p);
  auto finish = [&](ProofStatus st, std::string why) {
    nf.status = st;
    nf.reason = std::move(why);
    nf.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return nf;
  };
  if (p == 0) return finish(ProofStatus::not_verified, "empty orbit");
  if (so.model != StepModel::small_angle)
    return finish(ProofStatus::not_verified,
                  "not claimed for the nonlinear model: the normal form uses the closed-form Taylor jets of the "
                  "small-angle step (the validated integrator provides the jet up to second order only)");
  try {
    IPRaw<I> raw = ip_raw<I>(P);
    raw.phi = phi;
    const IPConstants<I> c = ip_constants(raw);
    const IPConstants<TI> ct = ip_constants(fog::lift_raw<TI>(raw));
    TI w = TI::variable(x[0]);  // the jet of the identity at x_0*
    for (std::size_t i = 0; i < p; ++i) {
      // T(w) over the box w[0] (which contains x_i*), first crossing proven
      VerifiedStep<I> vs = verified_step(c, w[0], so);
      ++nf.step_calls;
      if (vs.status != VStatus::verified)
        return finish(vs.status == VStatus::domain_error ? ProofStatus::domain_error : ProofStatus::not_verified,
                      "step " + std::to_string(i) + " from " + V::str(w[0]) + ": verified_step " +
                          to_string(vs.status) + ": " + vs.reason);
      // Taylor coefficients of f at x_i* (enclosed over the box), then the chain rule
      cascade::StepTaylor<I, N> st = cascade::step_taylor(ct, TI::variable(w[0]), vs.T);
      if (!V::certainly_neg(st.omega))
        return finish(ProofStatus::not_verified,
                      "step " + std::to_string(i) + ": omega(T) < 0 not certain: " + V::str(st.omega));
      TI f = cascade::compose(st.f, w);
      // x_{i+1}* = f(x_i*) lies in f's constant part, in verified_step's f and in the next box
      I tmp;
      if (!V::intersect(f[0], vs.f, tmp))
        return finish(ProofStatus::not_verified, "step " + std::to_string(i) + ": jet and verified_step images disjoint");
      f[0] = tmp;
      const I& next = x[(i + 1) % p];
      if (!V::intersect(f[0], next, tmp))
        return finish(ProofStatus::not_verified, "f(x_" + std::to_string(i) + ") = " + V::str(f[0]) +
                                                       " misses the box of x_" + std::to_string((i + 1) % p) +
                                                       ": the boxes do not contain an orbit");
      f[0] = tmp;
      w = f;
    }
    nf.g1 = w[1];
    nf.a = w[2];
    nf.b = w[3];
    nf.g2 = nf.a * I(2);
    nf.g3 = nf.b * I(6);
    nf.c = square(nf.a) + nf.b;
#ifdef FOG_FAULT_NF_SIGN  // deliberate prover fault for the checker tests (CMake FOG_FAULT): sign of c
    if (FOG_FAULT_IS("nf_sign")) nf.c = -nf.c;
#endif
    nf.schwarzian = -(nf.c * I(6));
    nf.computed = true;
    nf.nondegenerate = !V::possibly_zero(nf.c);
    nf.supercritical = V::certainly_pos(nf.c);
    nf.subcritical = V::certainly_neg(nf.c);
    if (!V::contains(nf.g1, -1.0))
      return finish(ProofStatus::not_verified,
                    "g' = " + V::str(nf.g1) + " does not contain -1: the boxes do not enclose a flip point");
    if (!nf.nondegenerate)
      return finish(ProofStatus::not_verified, "0 in c = " + V::str(nf.c) + " (degeneracy not excluded)");
    return finish(ProofStatus::verified, std::string("c = a^2 + b in ") + V::str(nf.c) + " excludes 0: " +
                                               (nf.supercritical ? "supercritical" : "subcritical") + " flip");
  } catch (const std::exception& e) {
    return finish(ProofStatus::domain_error, std::string("interval evaluation failed: ") + e.what());
  }
}

template FlipNormalForm<IntervalD> flip_normal_form<IntervalD>(const IPParams&, const std::vector<IntervalD>&,
                                                               const IntervalD&, const VerifiedStepOptions&);
template FlipNormalForm<IntervalMP> flip_normal_form<IntervalMP>(const IPParams&, const std::vector<IntervalMP>&,
                                                                 const IntervalMP&, const VerifiedStepOptions&);

}  // namespace fog::rigorous
