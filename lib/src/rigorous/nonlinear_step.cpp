// Verified step of the nonlinear IP map: see fog/rigorous/nonlinear_step.hpp.
//
// Proof obligations (for every w in W and every parameter of the boxes in c):
//  (a) omega < 0 on [0, t_b]: every integrator step [t_k, t_{k+1}] covering [0, t_b] has a range
//      enclosure of omega (Taylor polynomial with Lagrange remainder, mean-value form, a-priori
//      enclosure) with upper bound < 0.
//  (b) theta - theta_reset > 0 at t_k (end of the previous step) and < 0 at t_{k+1}: with (a)
//      theta is strictly decreasing, so there is exactly one root T(w) in (t_k, t_{k+1}) and none
//      before: T(w) is the first crossing.
//  (c) Parametric interval Newton on the step polynomial: N(S) = m - G(m) / Omega(S), G(m) an
//      enclosure of theta(t_k + m) - theta_reset over W, Omega(S) of omega over t_k + S and W
//      (certainly < 0): T(w) - t_k stays in S under S <- N(S) intersect S.
//  (d) At T: omega(T), the variational column (theta_w, omega_w) and omega'(T) = F_2(T, x(T))
//      are evaluated on S; T' = -theta_w / omega, f = cos(theta_h) omega, f' = cos(theta_h)
//      (omega_w + omega' T') (implicit function theorem).
//  (e) A box W: the mean value forms of T and f around the midpoint wm, whose trajectory is the
//      centre of the integrator's set (no second integration).
// Freeze: theta > theta_reset certain on every step range up to t*, omega(t*) > 0 certain,
// omega < 0 proven on [0, t_a].
#include "fog/rigorous/nonlinear_step.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fog/io.hpp"
#include "fog/rigorous/taylor_ode.hpp"

namespace fog::rigorous {

namespace {

constexpr int kOrder = 20;

/// The integration up to the first crossing of theta_reset, or a freeze, for a field on a state
/// whose components 0 and 1 are (theta, omega), from the set c0 + E r, r in R. At the proven
/// crossing `finish(st, S, Sc, r)` fills the enclosures of r from the integrator step st, S (the
/// crossing time of every point of the set minus st.t0) and Sc (the centre's, nullptr for a thin
/// set); it returns "" or why it failed (then not_verified).
template <class I, int n, int dirs, class Field, class Finish>
VerifiedStep<I> integrate_to_crossing(const Field& field, const IPConstants<I>& c, const ode::Vec<I, n>& c0,
                                      const std::array<ode::Vec<I, n>, dirs>& E, const ode::Vec<I, dirs>& R,
                                      const NonlinearStepOptions& opt, const Finish& finish) {
  using V = IV<I>;
  using namespace ode;
  VerifiedStep<I> r;
  bool thin = true;
  for (const I& x : R) thin = thin && V::is_point(x);
  OdeSet<I, n, dirs> set = initial_set<I, n, dirs>(0.0, c0, E, R);
  TaylorOdeOptions to;
  to.h_max = opt.h_max;
  to.tol = opt.tol;
  OdeStep<I, n, dirs, kOrder> st;
  bool walking = true;  // omega < 0 proven on [0, set.t]
  double t_a = 0;
  double h_req = opt.h_max;
  for (int k = 0; k < opt.max_steps; ++k) {
    if (set.t > opt.t_max) break;
    const OdeSet<I, n, dirs> before = set;
    std::string why;
    if (taylor_step<kOrder>(field, set, h_req, to, st, why) != OdeStatus::ok) {
      r.status = VStatus::not_verified;
      r.reason = "validated integration failed: " + why;
      return r;
    }
    ++r.cells;
    h_req = opt.h_max;
    const Vec<I, n> rng = st.state(V::from_bounds(0, st.h));
    const I g_end = set.x[0] - c.theta_reset;
    if (walking && V::certainly_neg(rng[1])) {
      if (V::certainly_pos(g_end)) continue;
      if (!V::certainly_neg(g_end)) {
        // the crossing may lie at the step's end: redo the step shorter (once it is certainly
        // before or after, the next step brackets it)
        if (st.h > 0x1p-28) {
          set = before;
          h_req = std::ldexp(std::floor(std::ldexp(0.5 * st.h, 30)), -30);
          --r.cells;
          continue;
        }
        r.status = VStatus::not_verified;
        r.reason = "theta - theta_reset not of certain sign at the end of a step of 2^-28 s at t = " +
                   fmt_double(set.t) + ": w box too wide";
        return r;
      }
      // (b) holds on [t0, t0 + h]: contract S by parametric interval Newton, N(S) = m - G(m) /
      // Omega(S) with G(m) = theta_at(m) - theta_reset and Omega the set's omega over S (it holds
      // every trajectory of the box); false: empty intersection (inconsistent enclosures)
      auto newton = [&](I& S, const auto& theta_at) {
        for (int it = 0; it < opt.max_newton; ++it) {
          const I m = V::mid(S);
          const I Om = st.state(S)[1];
          if (!V::certainly_neg(Om)) break;
          I N = m - (theta_at(m) - c.theta_reset) / Om, S1;
          ++r.newton_iterations;
          if (!V::intersect(N, S, S1)) return false;
          const bool progress = V::width(S1) < 0.9 * V::width(S);
          S = S1;
          if (!progress) break;
        }
        return true;
      };
      I S = V::from_bounds(0, st.h);
      if (!newton(S, [&](const I& m) { return st.state(m)[0]; })) {
        r.status = VStatus::not_verified;
        r.reason = "interval Newton for T gave an empty intersection (inconsistent enclosures)";
        return r;
      }
      I Sc = S;
      if (!thin && !newton(Sc, [&](const I& m) { return st.centre(m)[0]; })) {
        r.status = VStatus::not_verified;
        r.reason = "interval Newton for the centre's crossing gave an empty intersection (inconsistent enclosures)";
        return r;
      }
      if (std::string why = finish(st, S, thin ? nullptr : &Sc, r); !why.empty()) {
        r.status = VStatus::not_verified;
        r.reason = why;
        return r;
      }
      r.status = VStatus::verified;
      r.reason = "omega < 0 proven on [0, " + fmt_double(st.t0 + st.h) + "] s (" + std::to_string(r.cells) +
                 " validated Taylor steps of order " + std::to_string(kOrder) + "); theta - theta_reset > 0 at " +
                 fmt_double(st.t0) + " s and < 0 at " + fmt_double(st.t0 + st.h) + " s";
      return r;
    }
    // omega < 0 not proven on this step: first retry shorter steps (the range enclosure over a
    // long step is coarse where omega comes close to 0), then only a freeze can still be proven
    if (walking && st.h > 0x1p-20) {
      set = before;
      h_req = std::ldexp(std::floor(std::ldexp(0.5 * st.h, 30)), -30);
      --r.cells;
      continue;
    }
    if (walking) {
      walking = false;
      t_a = st.t0;
    }
    if (!V::certainly_pos(rng[0] - c.theta_reset)) {
      r.status = VStatus::not_verified;
      r.reason = "omega < 0 not proven on the step [" + fmt_double(st.t0) + ", " + fmt_double(st.t0 + st.h) +
                 "] s where theta > theta_reset is not proven either (near the freezing boundary? split w)";
      return r;
    }
    if (V::certainly_pos(set.x[1])) {
      r.status = VStatus::freezes;
      r.t_freeze_bound = V::from_bounds(t_a, set.t);
      r.reason = "omega < 0 and theta > theta_reset proven on [0, " + fmt_double(t_a) +
                 "] s, theta > theta_reset on [0, " + fmt_double(set.t) + "] s and omega > 0 at " +
                 fmt_double(set.t) + " s";
      return r;
    }
  }
  r.status = VStatus::not_verified;
  r.reason = "neither a crossing nor a freeze proven within t_max = " + fmt_double(opt.t_max) + " s / " +
             std::to_string(opt.max_steps) + " steps";
  return r;
}

template <class I>
bool bad_w(const I& w, VerifiedStep<I>& r) {
  using V = IV<I>;
  if (V::certainly_neg(w) && V::is_finite(w)) return false;
  r.status = VStatus::domain_error;
  r.reason = "w must be finite and certainly < 0 (walking forward), got " + V::str(w);
  return true;
}

/// The step of (theta, omega) with the variational column in w.
template <class I>
VerifiedStep<I> core(const IPConstants<I>& c, const I& w, const NonlinearStepOptions& opt) {
  using V = IV<I>;
  using namespace ode;
  VerifiedStep<I> bad;
  if (bad_w(w, bad)) return bad;
  const IPVectorField<I> field{c, opt.field == IPFieldKind::linear};
  const I wm = V::mid(w);
  const Vec<I, 2> c0{-c.theta_reset, wm};
  const std::array<Vec<I, 2>, 1> E{Vec<I, 2>{I(0), I(1)}};
  const Vec<I, 1> R{w - wm};
  auto finish = [&](const OdeStep<I, 2, 1, kOrder>& st, const I& S, const I* Sc, VerifiedStep<I>& r) -> std::string {
    const I tT = V::make_point(st.t0) + S;
    const Vec<I, 2> xT = st.state(S);
    const auto JT = st.jacobian(S)[0];
    std::array<I, 2> dx;
    field(tT, xT, dx);
    r.T = tT;
    r.f = xT[1] * c.cos_th;
    r.dT_dw = -JT[0] / xT[1];
    r.df_dw = c.cos_th * (JT[1] + dx[1] * r.dT_dw);
    r.f_mid = r.f;  // a thin set: the box is its midpoint
    r.has_f_mid = true;
    if (Sc) {
      // (e) mean value forms T(wm) + T'(W)(W - wm), f(wm) + f'(W)(W - wm): the centre of the set
      // is the trajectory of the midpoint wm, which crosses in this step too (it is a point of
      // the box), at Sc (interval Newton on the centre's polynomial)
      const I dw = w - wm, Tm = V::make_point(st.t0) + *Sc, fm = st.centre(*Sc)[1] * c.cos_th;
      I tmp;
      if (V::intersect(r.T, Tm + r.dT_dw * dw, tmp)) r.T = tmp;
      if (V::intersect(r.f, fm + r.df_dw * dw, tmp)) r.f = tmp;
      r.f_mid = fm;
    }
    return "";
  };
  return integrate_to_crossing<I, 2, 1>(field, c, c0, E, R, opt, finish);
}

/// Eq. (10) with the phase as a state variable and the first variational equations in w and phi:
/// z = (theta, omega, phi, theta_w, omega_w, theta_phi, omega_phi), phi' = 0,
/// theta_q' = omega_q, omega_q' = (g/l) cos(theta) theta_q + [q = phi] A cos(W1 t + phi).
/// The integrator's own variational equation of THIS field in the directions (w, phi) then gives
/// the second derivatives (theta_ww, omega_ww, theta_wphi, ...): no new integrator code.
template <class I>
struct PhaseAugmentedField {
  IPVectorField<I> base;
  template <class S>
  void operator()(const S& t, const std::array<S, 7>& z, std::array<S, 7>& dz) const {
    using M = Math<S>;
    const auto& c = base.c;
    dz[0] = z[1];
    dz[1] = base.accel(t, z[0], z[2]);
    dz[2] = M::from_int(0);
    const S gp = base.linear ? M::from_int(1) : M::cos(z[0]);
    dz[3] = z[4];
    dz[4] = z[3] * gp * c.k2;
    dz[5] = z[6];
    dz[6] = z[5] * gp * c.k2 + M::cos(t * c.W1 + z[2]) * c.A;
  }
};

/// The step with the phase derivatives and the derivatives of f' (the cascade's StepJet).
template <class I>
VerifiedStep<I> jet_core(const IPConstants<I>& c, const I& w, const NonlinearStepOptions& opt, cascade::StepJet<I>& jet) {
  using V = IV<I>;
  using D = Dual<I>;
  using namespace ode;
  VerifiedStep<I> bad;
  if (bad_w(w, bad)) return bad;
  if (!V::is_finite(c.phi)) {
    bad.status = VStatus::domain_error;
    bad.reason = "phi must be finite, got " + V::str(c.phi);
    return bad;
  }
  const PhaseAugmentedField<I> field{IPVectorField<I>{c, opt.field == IPFieldKind::linear}};
  const I wm = V::mid(w), pm = V::mid(c.phi), zero(0), one(1);
  const Vec<I, 7> c0{-c.theta_reset, wm, pm, zero, one, zero, zero};
  const std::array<Vec<I, 7>, 2> E{Vec<I, 7>{zero, one, zero, zero, zero, zero, zero},
                                   Vec<I, 7>{zero, zero, one, zero, zero, zero, zero}};
  const Vec<I, 2> R{w - wm, c.phi - pm};
  auto tight = [](const I& a, const I& b) {
    I o;
    return V::intersect(a, b, o) ? o : a;
  };
  // f' = cos_th (omega_w - theta'' theta_w / omega) at t = T(w, phi): the value, and (Dual) its
  // total derivative in q with every input moving along q at the crossing: z_q + z' T_q, t = T + T_q eps
  auto fprime = [&](const I& t, const Vec<I, 7>& z, const Vec<I, 7>& zq, const I& Tq) {
    std::array<D, 7> Z;
    for (std::size_t i = 0; i < 7; ++i) Z[i] = D(z[i], zq[i]);
    const D a = field.base.accel(D(t, Tq), Z[0], Z[2]);
    return D(c.cos_th) * (Z[4] - a * Z[3] / Z[1]);
  };
  auto finish = [&](const OdeStep<I, 7, 2, kOrder>& st, const I& S, const I* Sc, VerifiedStep<I>& r) -> std::string {
    const I tT = V::make_point(st.t0) + S;
    const Vec<I, 7> z = st.state(S);
    const auto J = st.jacobian(S);
    std::array<I, 7> dz;
    field(tT, z, dz);
    const I om = z[1];
    const I thw = tight(z[3], J[0][0]), omw = tight(z[4], J[0][1]), thp = tight(z[5], J[1][0]),
            omp = tight(z[6], J[1][1]);
    jet.T = tT;
    jet.T_x = -thw / om;
    jet.T_phi = -thp / om;
    jet.f = c.cos_th * om;
    jet.fx = c.cos_th * (omw + dz[1] * jet.T_x);
    jet.fphi = c.cos_th * (omp + dz[1] * jet.T_phi);
    const I Tq[2] = {jet.T_x, jet.T_phi};
    D h[2];
    for (std::size_t q = 0; q < 2; ++q) {
      Vec<I, 7> zq;
      for (std::size_t i = 0; i < 7; ++i) zq[i] = J[q][i] + dz[i] * Tq[q];
      h[q] = fprime(tT, z, zq, Tq[q]);
    }
    jet.d = tight(tight(jet.fx, h[0].v), h[1].v);
    jet.fx = jet.d;
    jet.dx = h[0].d;
    jet.dphi = h[1].d;
    if (Sc) {
      // mean value forms around the centre (wm, pm), whose trajectory (with its first
      // derivatives: components 3..6) is the centre of the set and crosses at Sc
      const Vec<I, 7> zc = st.centre(*Sc);
      const I Tm = V::make_point(st.t0) + *Sc, dw = w - wm, dp = c.phi - pm;
      Vec<I, 7> none;
      none.fill(zero);
      jet.T = tight(jet.T, Tm + jet.T_x * dw + jet.T_phi * dp);
      jet.f = tight(jet.f, c.cos_th * zc[1] + jet.fx * dw + jet.fphi * dp);
      jet.d = tight(jet.d, fprime(Tm, zc, none, zero).v + jet.dx * dw + jet.dphi * dp);
      jet.fx = jet.d;
    }
    r.T = jet.T;
    r.f = jet.f;
    r.df_dw = jet.d;
    r.dT_dw = jet.T_x;
    return "";
  };
  return integrate_to_crossing<I, 7, 2>(field, c, c0, E, R, opt, finish);
}


}  // namespace

template <class I>
VerifiedStep<I> nonlinear_step(const IPConstants<I>& c, const I& w, const NonlinearStepOptions& opt) {
  return step_detail::guarded<I>([&] {
    return step_detail::box_step<I>([&](const I& x) { return core(c, x, opt); }, w,
                                    [](VerifiedStep<I>&, const VerifiedStep<I>&, const I&) {},
                                    /*mean_value=*/false);  // core does it from the centre's trajectory
  });
}

template VerifiedStep<IntervalD> nonlinear_step<IntervalD>(const IPConstants<IntervalD>&, const IntervalD&,
                                                            const NonlinearStepOptions&);

template <class I>
NonlinearJet<I> nonlinear_step_jet(const IPConstants<I>& c, const I& w, const NonlinearStepOptions& opt) {
  NonlinearJet<I> out;
  out.step = step_detail::guarded<I>([&] { return jet_core(c, w, opt, out.jet); });
  return out;
}

template NonlinearJet<IntervalD> nonlinear_step_jet<IntervalD>(const IPConstants<IntervalD>&, const IntervalD&,
                                                                const NonlinearStepOptions&);

}  // namespace fog::rigorous
