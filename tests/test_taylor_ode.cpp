// Tests of the validated Taylor integrator (fog/rigorous/taylor_ode.hpp) and of the verified step
// of the nonlinear IP built on it (fog/rigorous/nonlinear_step.hpp). Independent references:
//  * the harmonic oscillator x'' = -x, whose flow is the rotation by t (exact, enclosed with the
//    library's MPFR-rounded sin/cos of IntervalD, no integrator involved);
//  * the closed-form verified step (verified_step.hpp) for the small-angle field: the integrator
//    run on the LINEAR field must agree with it;
//  * for the nonlinear field, a classical fourth-order Runge-Kutta integration written in this
//    file at 133-bit MPFR point precision (fixed step 2^-14 s, the crossing found by Newton on a
//    partial RK4 step, f' by central differences), with the field written out from docs/MODEL.md
//    (not the library's IPVectorField nor ip_constants).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "common/mp_math.hpp"
#include "fog/io.hpp"
#include "fog/rigorous/krawczyk.hpp"
#include "fog/rigorous/nonlinear_step.hpp"
#include "fog/rigorous/taylor_ode.hpp"
#include "fog/rigorous/verified_step.hpp"
#include "fog/step_map.hpp"

namespace {

namespace fr = fog::rigorous;
namespace ode = fog::rigorous::ode;
using fr::IntervalD;
using fr::VStatus;
using VD = fr::IV<IntervalD>;

// ---------------------------------------------------------------- a second field: x'' = -x

struct Oscillator {
  template <class S>
  void operator()(const S& /*t*/, const std::array<S, 2>& x, std::array<S, 2>& dx) const {
    dx[0] = x[1];
    dx[1] = -x[0];
  }
};

double dist(const IntervalD& x, double v) {  // 0 if v in x
  return std::max({0.0, x.lower() - v, v - x.upper()});
}

TEST(TaylorOde, HarmonicOscillatorEnclosesTheRotationWithoutWrapping) {
  // x0 in (1, 0) + [-d, d]^2: x(t) = R(t) x0, D x(t) = R(t). A box rotated by 45 degrees has a
  // hull of width 2 d sqrt(2); the mean-value form c + J r must stay at that (a direct interval
  // Taylor image would grow at every step: the wrapping effect).
  const double d = 1e-6;
  const ode::Vec<IntervalD, 2> c0{IntervalD(1), IntervalD(0)};
  const std::array<ode::Vec<IntervalD, 2>, 2> E{ode::Vec<IntervalD, 2>{IntervalD(1), IntervalD(0)},
                                                 ode::Vec<IntervalD, 2>{IntervalD(0), IntervalD(1)}};
  const ode::Vec<IntervalD, 2> R{VD::from_bounds(-d, d), VD::from_bounds(-d, d)};
  auto set = ode::initial_set<IntervalD, 2, 2>(0.0, c0, E, R);
  ode::OdeStep<IntervalD, 2, 2, 16> st;
  ode::TaylorOdeOptions opt;
  int steps = 0;
  while (set.t < 10) {
    std::string why;
    ASSERT_EQ(ode::taylor_step<16>(Oscillator{}, set, 0.25, opt, st, why), ode::OdeStatus::ok) << why;
    ++steps;
    IntervalD s, c;
    fr::sincos(VD::make_point(set.t), s, c);  // exact rotation, rigorously enclosed
    // centre (1, 0) -> (cos t, -sin t)
    IntervalD tmp;
    EXPECT_TRUE(VD::intersect(set.c[0], c, tmp)) << "t = " << set.t;
    EXPECT_TRUE(VD::intersect(set.c[1], -s, tmp)) << "t = " << set.t;
    EXPECT_LT(VD::width(set.c[0]), 3e-11);  // measured 1.4e-11 at t = 10 (the centre itself is an interval vector: its rounding wraps, see taylor_ode.hpp)
    // Jacobian columns: (cos t, -sin t), (sin t, cos t)
    EXPECT_TRUE(VD::intersect(set.J[0][0], c, tmp));
    EXPECT_TRUE(VD::intersect(set.J[0][1], -s, tmp));
    EXPECT_TRUE(VD::intersect(set.J[1][0], s, tmp));
    EXPECT_TRUE(VD::intersect(set.J[1][1], c, tmp));
    // set width: the exact hull of the rotated box is 2 d (|cos t| + |sin t|) <= 2 d sqrt(2)
    const double hull = 2 * d * (std::fabs(std::cos(set.t)) + std::fabs(std::sin(set.t)));
    EXPECT_LT(VD::width(set.x[0]), hull * (1 + 1e-6) + 2 * VD::width(set.c[0])) << "t = " << set.t;
    EXPECT_LT(VD::width(set.x[1]), 2 * d * std::sqrt(2.0) * (1 + 1e-6) + 2 * VD::width(set.c[1])) << "t = " << set.t;
    // the range over the step contains the exact trajectory of the centre at the step's midpoint
    const double tm = st.t0 + 0.5 * st.h;
    const auto xm = st.state(VD::from_bounds(0, st.h));
    EXPECT_LE(dist(xm[0], std::cos(tm)), 1e-15);
  }
  EXPECT_GT(steps, 10);  // several steps, so the propagation (not one polynomial) is tested
}

TEST(TaylorOde, TapeAndJetRecursionGiveTheSameCoefficients) {
  // two evaluation methods of the same coefficients: one tape sweep vs N evaluations on jets
  const auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  const fog::IPVectorField<IntervalD> F{c, false};
  using D = fog::Dual<IntervalD>;
  const std::array<D, 2> x0{D(VD::from_bounds(0.0999, 0.1)), D(IntervalD(-0.42), IntervalD(1))};
  const D t0(VD::from_bounds(0.25, 0.375));
  const auto a = fog::taylor_coefficients<12, 2>(F, t0, x0);
  const auto b = fog::taylor_coefficients_by_jets<12, 2>(F, t0, x0);
  IntervalD tmp;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k <= 12; ++k) {
      const D& p = a[size_t(i)][size_t(k)];
      const D& q = b[size_t(i)][size_t(k)];
      EXPECT_TRUE(VD::intersect(p.v, q.v, tmp) && VD::intersect(p.d, q.d, tmp)) << i << " " << k;
      EXPECT_LE(VD::width(p.v), 2 * VD::width(q.v) + 1e-300) << i << " " << k;
    }
  // and in double, against the hand-computed second derivative of omega:
  // omega'' = k^2 cos(theta) omega + A W1 cos(W1 t + phi) - B W2 cos(W2 t)
  const auto cd = fog::ip_constants<double>(fog::IPParams{});
  const auto co = fog::taylor_coefficients<4, 2>(fog::IPVectorField<double>{cd, false}, 0.3, {0.05, -0.4});
  const double om2 = cd.k2 * std::cos(0.05) * -0.4 + cd.A * cd.W1 * std::cos(cd.W1 * 0.3 + cd.phi) -
                     cd.B * cd.W2 * std::cos(cd.W2 * 0.3);
  EXPECT_NEAR(co[1][2] * 2, om2, 1e-13);
  EXPECT_NEAR(co[0][3] * 6, om2, 1e-13);
}

// ---------------------------------------------------------------- the linear field vs the closed form

TEST(NonlinearStep, LinearFieldAgreesWithTheClosedFormStep) {
  const auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  fr::NonlinearStepOptions o;
  o.field = fr::IPFieldKind::linear;
  for (double w : {-0.6, -0.5, -0.42, -0.38, -0.3, -0.2}) {
    for (double width : {0.0, 1e-6}) {
      const IntervalD W = VD::from_bounds(w, w + width);
      const auto cf = fr::verified_step<IntervalD>(c, W);
      const auto ig = fr::nonlinear_step<IntervalD>(c, W, o);
      SCOPED_TRACE("w = " + std::to_string(w) + " width " + std::to_string(width) + ": " + ig.reason);
      ASSERT_EQ(ig.status, cf.status);
      if (cf.status != VStatus::verified) continue;
      IntervalD tmp;
      // both enclose the same true values: they must meet, and the integrator's enclosures are
      // at most 4x wider than the closed form's (+ 1e-15 for point boxes); on a box f' and T'
      // at most 40x (the closed form tightens them by a second-order mean-value form with f'',
      // T''; the integrator does not: measured 26-33x at width 1e-6)
      for (auto [a, b, name, factor] :
           {std::tuple{ig.T, cf.T, "T", 4.0}, std::tuple{ig.f, cf.f, "f", 4.0},
            std::tuple{ig.df_dw, cf.df_dw, "f'", width > 0 ? 40.0 : 4.0},
            std::tuple{ig.dT_dw, cf.dT_dw, "T'", width > 0 ? 40.0 : 4.0}}) {
        EXPECT_TRUE(VD::intersect(a, b, tmp)) << name << ": " << VD::str(a) << " vs " << VD::str(b);
        EXPECT_LE(VD::width(a), factor * VD::width(b) + 1e-15) << name;
      }
    }
  }
}

// ---------------------------------------------------------------- independent reference: RK4 in MPFR

using mp = fog::test::MpFixed<40>;  // ~133 bits

struct RefField {
  mp k2, A, B, W, phi;
  RefField() : RefField(-fog::Math<mp>::pi() / 2) {}
  explicit RefField(const mp& phase) {
    using M = fog::Math<mp>;
    const mp g("9.8"), l("0.6"), m("70"), tau_l("5"), tau_r("35");
    k2 = g / l;
    A = tau_l / (m * l * l);
    B = tau_r * boost::multiprecision::sin(mp("0.2")) / (m * l);  // theta_h = 2 |theta_reset|
    W = 2 * M::pi();
    phi = phase;
  }
  void rhs(const mp& t, const mp& th, const mp& om, mp& dth, mp& dom) const {
    dth = om;
    dom = k2 * boost::multiprecision::sin(th) + A * (boost::multiprecision::sin(W * t + phi) + 1) -
          B * (boost::multiprecision::sin(W * t) + 1);
  }
  void rk4(const mp& t, mp& th, mp& om, const mp& h) const {
    mp a1, b1, a2, b2, a3, b3, a4, b4;
    rhs(t, th, om, a1, b1);
    rhs(t + h / 2, th + h / 2 * a1, om + h / 2 * b1, a2, b2);
    rhs(t + h / 2, th + h / 2 * a2, om + h / 2 * b2, a3, b3);
    rhs(t + h, th + h * a3, om + h * b3, a4, b4);
    th += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    om += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
  }
  /// First crossing of theta = -0.1 from (0.1, w): (T, omega(T)); frozen = omega >= 0 first.
  struct Out {
    bool frozen = false;
    mp T, omegaT;
  };
  /// The same, memoised (the tests ask for the same points several times).
  Out step(const mp& w, int log2_steps = 14) const {
    static std::map<std::pair<std::string, int>, Out> memo;
    const auto key = std::make_pair(w.str(0, std::ios_base::scientific) + " " + phi.str(0, std::ios_base::scientific), log2_steps);
    auto it = memo.find(key);
    if (it == memo.end()) it = memo.emplace(key, integrate(w, log2_steps)).first;
    return it->second;
  }
  Out integrate(const mp& w, int log2_steps) const {
    const mp h = mp(1) / mp(1 << log2_steps), reset("-0.1");
    mp t = 0, th("0.1"), om = w;
    Out o;
    for (int n = 0; n < (4 << log2_steps); ++n) {
      mp th1 = th, om1 = om;
      rk4(t, th1, om1, h);
      if (om1 >= 0) {
        o.frozen = true;
        return o;
      }
      if (th1 < reset) {
        mp s = h * (th - reset) / (th - th1);  // Newton on a partial RK4 step from t
        for (int it = 0; it < 20; ++it) {
          mp a = th, b = om;
          rk4(t, a, b, s);
          s -= (a - reset) / b;
        }
        mp a = th, b = om;
        rk4(t, a, b, s);
        o.T = t + s;
        o.omegaT = b;
        return o;
      }
      th = th1;
      om = om1;
      t += h;
    }
    return o;
  }
};

TEST(NonlinearStep, EnclosuresContainAnIndependentHighPrecisionIntegration) {
  const auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  const RefField ref;
  const mp cos_th = boost::multiprecision::cos(mp("0.2"));
  // the reference's own accuracy: RK4's error drops 16x per halving; halving 2^-13 -> 2^-14
  // changes T by 4.4e-16 (measured), so the error at 2^-14 is ~3e-17
  {
    const auto a = ref.step(mp("-0.42"), 13), b = ref.step(mp("-0.42"), 14);
    ASSERT_LT(std::fabs(static_cast<double>(a.T - b.T)), 1e-15);
  }
  for (double w : {-0.6, -0.5, -0.45, -0.42}) {
    const auto r = fr::nonlinear_step<IntervalD>(c, IntervalD(w));
    SCOPED_TRACE("w = " + std::to_string(w) + ": " + r.reason);
    ASSERT_EQ(r.status, VStatus::verified);
    const auto o = ref.step(mp(w));
    ASSERT_FALSE(o.frozen);
    const double T = static_cast<double>(o.T), f = static_cast<double>(o.omegaT * cos_th);
    const mp dw("1e-7");
    const auto op = ref.step(mp(w) + dw), om = ref.step(mp(w) - dw);
    const double df = static_cast<double>((op.omegaT - om.omegaT) * cos_th / (2 * dw));
    const double dT = static_cast<double>((op.T - om.T) / (2 * dw));
    // reference errors: RK4 ~3e-17 (above), the central differences ~1e-11 (O(dw^2); 7e-10 at
    // dw = 1e-6 near w = -0.42, where f''' is large: w = -0.38 already freezes)
    EXPECT_LE(dist(r.T, T), 1e-16) << VD::str(r.T) << " vs " << T;
    EXPECT_LE(dist(r.f, f), 1e-16) << VD::str(r.f) << " vs " << f;
    EXPECT_LE(dist(r.df_dw, df), 1e-10) << VD::str(r.df_dw) << " vs " << df;
    EXPECT_LE(dist(r.dT_dw, dT), 1e-10) << VD::str(r.dT_dw) << " vs " << dT;
    EXPECT_LT(VD::width(r.T), 1e-13);
    EXPECT_LT(VD::width(r.f), 1e-13);
    EXPECT_LT(VD::width(r.df_dw), 1e-10);
    // the nonlinear step differs from the small-angle one by far more than the enclosure widths
    const auto lin = fr::verified_step<IntervalD>(c, IntervalD(w));
    EXPECT_GT(std::fabs(VD::mid(lin.T).lower() - VD::mid(r.T).lower()), 1e-5);
  }
  // a box: the mean-value forms keep T and f ~ |T'| d and |f'| d wide; sampled points inside
  {
    const double w0 = -0.42, d = 1e-6;
    const auto r = fr::nonlinear_step<IntervalD>(c, VD::from_bounds(w0, w0 + d));
    ASSERT_EQ(r.status, VStatus::verified) << r.reason;
    for (double s : {0.0, 0.5, 1.0}) {
      const auto o = ref.step(mp(w0) + mp(d) * mp(s));
      EXPECT_LE(dist(r.T, static_cast<double>(o.T)), 1e-16);
      EXPECT_LE(dist(r.f, static_cast<double>(o.omegaT * cos_th)), 1e-16);
    }
    EXPECT_LT(VD::width(r.f), 1.5 * d * std::fabs(VD::mid(r.df_dw).lower()) + 1e-13);
  }
}

// The box step also proves f at the box's midpoint (VerifiedStep::f_mid: the centre of the
// integrator's set is the midpoint's trajectory), and the nonlinear period-3 proof at the defaults
// builds its Krawczyk operator from those alone: one validated integration per orbit point (3 step
// calls; before, 12 jets of the phase-augmented field, 81 ms). Both against the RK4 reference.
TEST(NonlinearStep, MidpointEnclosureAndThePeriod3ProofFromOneIntegrationPerPoint) {
  const auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  const RefField ref;
  const mp cos_th = boost::multiprecision::cos(mp("0.2"));
  const IntervalD W = VD::from_bounds(-0.42, -0.42 + 1e-9);
  const auto r = fr::nonlinear_step<IntervalD>(c, W);
  ASSERT_EQ(r.status, VStatus::verified) << r.reason;
  ASSERT_TRUE(r.has_f_mid);
  const double wm = VD::mid(W).lower();
  const auto o = ref.step(mp(wm));
  EXPECT_LE(dist(r.f_mid, static_cast<double>(o.omegaT * cos_th)), 1e-16) << VD::str(r.f_mid);
  EXPECT_LT(VD::width(r.f_mid), 1e-13);
  EXPECT_LT(VD::width(r.f_mid), 0.01 * VD::width(r.f));  // the box's image is ~1e-9 wide

  fr::OrbitOptions ko;
  ko.step.model = fog::StepModel::nonlinear;
  const std::vector<IntervalD> guess = {IntervalD(-0.4266452), IntervalD(-0.4056109), IntervalD(-0.3842557)};
  const auto pr = fr::prove_periodic_orbit<IntervalD>(fog::IPParams{}, guess, ko);
  ASSERT_EQ(pr.status, fr::ProofStatus::verified) << pr.reason;
  EXPECT_TRUE(pr.minimal_period_proven());
  EXPECT_EQ(pr.step_calls, 3);
  // the reference map sends each enclosure's midpoint into the next enclosure (up to the
  // enclosure's own width times |f'| and the reference's error)
  mp mult(1);
  for (std::size_t i = 0; i < 3; ++i) {
    const double xi = VD::mid(pr.x[i]).lower();
    const auto oi = ref.step(mp(xi));
    ASSERT_FALSE(oi.frozen);
    const double fi = static_cast<double>(oi.omegaT * cos_th);
    EXPECT_LE(dist(pr.x[(i + 1) % 3], fi), 2 * VD::width(pr.x[i]) + 1e-15) << i;
    const mp dw("1e-7");
    const auto op = ref.step(mp(xi) + dw), om = ref.step(mp(xi) - dw);
    mult *= (op.omegaT - om.omegaT) * cos_th / (2 * dw);
  }
  // the multiplier: the reference's product of central differences (error ~1e-11 each)
  EXPECT_LE(dist(pr.multiplier, static_cast<double>(mult)), 1e-10) << VD::str(pr.multiplier) << " vs " << static_cast<double>(mult);
  EXPECT_LT(VD::width(pr.multiplier), 1e-7);
  EXPECT_EQ(pr.stability, fr::Stability::attracting);
}

TEST(NonlinearStep, FreezesWhereTheReferenceFreezesAndRejectsBadBoxes) {
  const auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  const RefField ref;
  for (double w : {-0.38, -0.3, -0.2, -0.05}) {
    ASSERT_TRUE(ref.step(mp(w)).frozen) << w;
    const auto r = fr::nonlinear_step<IntervalD>(c, IntervalD(w));
    EXPECT_EQ(r.status, VStatus::freezes) << w << ": " << r.reason;
    EXPECT_GT(r.t_freeze_bound.upper(), 0.0);
  }
  const auto bad = fr::nonlinear_step<IntervalD>(c, VD::from_bounds(-0.1, 0.1));
  EXPECT_EQ(bad.status, VStatus::domain_error);
  EXPECT_NE(bad.reason.find("certainly < 0"), std::string::npos) << bad.reason;
  // a box across the freezing boundary of the nonlinear map is not verified, and says why
  const auto wide = fr::nonlinear_step<IntervalD>(c, VD::from_bounds(-0.42, -0.3));
  EXPECT_EQ(wide.status, VStatus::not_verified) << wide.reason;
  EXPECT_NE(wide.reason.find("straddles the freezing boundary"), std::string::npos) << wide.reason;
}

TEST(NonlinearStep, FreezingBoundaryOfTheNonlinearMap) {
  // verify_freezing_boundary with the model selector: a proven bracket [a, b] between a verified
  // step and a verified freeze of the nonlinear map; the RK4 reference agrees at both ends
  const auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  fr::VerifiedStepOptions so;
  so.model = fog::StepModel::nonlinear;
  const auto fb = fr::verify_freezing_boundary(c, -0.42, -0.38, 1e-9, 80, so);
  ASSERT_EQ(fb.status, VStatus::verified) << fb.reason;
  EXPECT_LT(fb.b - fb.a, 1e-8);
  const double step_end = fb.status_a == VStatus::verified ? fb.a : fb.b;
  const double freeze_end = fb.status_a == VStatus::freezes ? fb.a : fb.b;
  const RefField ref;
  EXPECT_FALSE(ref.step(mp(step_end) - mp("1e-9")).frozen) << step_end;
  EXPECT_TRUE(ref.step(mp(freeze_end) + mp("1e-9")).frozen) << freeze_end;
  // and it differs from the small-angle boundary [-0.38031220855, -0.38031220850] (README)
  EXPECT_TRUE(fb.b < -0.3804 || fb.a > -0.3802) << fb.a << " " << fb.b;
  std::printf("nonlinear freezing boundary in [%.17g, %.17g] (%s at a, %s at b)\n", fb.a, fb.b,
              fr::to_string(fb.status_a).c_str(), fr::to_string(fb.status_b).c_str());
}

// ---------------------------------------------------------------- the double-precision nonlinear step

TEST(NonlinearDoubleStep, AgreesWithTheIndependentReference) {
  const auto c = fog::ip_constants<double>(fog::IPParams{});
  const RefField ref;
  const mp cos_th = boost::multiprecision::cos(mp("0.2"));
  fog::StepOptions so;
  so.model = fog::StepModel::nonlinear;
  for (double w : {-0.6, -0.5, -0.45, -0.42}) {
    const auto r = fog::step(c, w, so);
    ASSERT_EQ(r.status, fog::StepStatus::step) << w;
    const auto o = ref.step(mp(w));
    const mp dw("1e-7");
    const auto op = ref.step(mp(w) + dw), om = ref.step(mp(w) - dw);
    EXPECT_NEAR(r.T, static_cast<double>(o.T), 1e-14) << w;
    EXPECT_NEAR(r.w_next, static_cast<double>(o.omegaT * cos_th), 1e-14) << w;
    EXPECT_NEAR(r.df_dw, static_cast<double>((op.omegaT - om.omegaT) * cos_th / (2 * dw)), 1e-9) << w;
    EXPECT_NEAR(r.dT_dw, static_cast<double>((op.T - om.T) / (2 * dw)), 1e-9) << w;
  }
  for (double w : {-0.38, -0.3, -0.05}) {
    ASSERT_TRUE(ref.step(mp(w)).frozen);
    EXPECT_EQ(fog::step(c, w, so).status, fog::StepStatus::freeze) << w;
  }
}

}  // namespace

// ---------------------------------------------------------------- the cascade jet of the integrator

namespace jet_test {
// Independent reference for the jet: the CLOSED-FORM jet of the small-angle map
// (cascade::step_jet_stable, exact formulas of the linear flow, with the reset time's total
// derivatives) against the integrator's jet on the LINEAR field (phase-augmented field and its
// variational equation: no closed form involved). Both enclose the same true values: they must
// meet, for point (w, phi) and for boxes in both.
void expect_meet(const IntervalD& a, const IntervalD& b, const char* name, double max_width) {
  IntervalD tmp;
  EXPECT_TRUE(VD::intersect(a, b, tmp)) << name << ": " << VD::str(a) << " vs " << VD::str(b);
  EXPECT_LE(VD::width(a), max_width) << name << ": " << VD::str(a);
  EXPECT_TRUE(VD::is_finite(a)) << name;
}
}  // namespace jet_test

TEST(NonlinearStepJet, LinearFieldAgreesWithTheClosedFormJet) {
  fr::NonlinearStepOptions o;
  o.field = fr::IPFieldKind::linear;
  for (double phi : {-1.5707963267948966, -0.82}) {
    for (double w : {-0.45, -0.42}) {
      for (double width : {0.0, 1e-8}) {
        fog::IPRaw<IntervalD> raw = fog::ip_raw<IntervalD>(fog::IPParams{});
        raw.phi = VD::from_bounds(phi, phi + width);
        const fog::cascade::JetConstants<IntervalD> jc(raw);
        const IntervalD W = VD::from_bounds(w, w + width);
        const auto cf = fr::verified_step<IntervalD>(jc.c, W);
        ASSERT_EQ(cf.status, VStatus::verified);
        const auto ref = fog::cascade::step_jet_stable(jc, W, cf.T);
        const auto nj = fr::nonlinear_step_jet<IntervalD>(jc.c, W, o);
        SCOPED_TRACE("phi = " + std::to_string(phi) + " w = " + std::to_string(w) + " width " + fog::fmt_double(width) +
                     ": " + nj.step.reason);
        ASSERT_EQ(nj.step.status, VStatus::verified);
        // point inputs: near rounding level; boxes of width 1e-8 in w and phi: the interval
        // Jacobian of the 7-D augmented set over the box (measured: T_w 1.6e-5 wide, f'_w 1.1e-2
        // at phi = -0.82, w = -0.42, where |f'_w| ~ 90)
        const double tol1 = width > 0 ? 1e-4 : 1e-9, tol2 = width > 0 ? 5e-2 : 1e-6;
        jet_test::expect_meet(nj.jet.T, ref.T, "T", tol1);
        jet_test::expect_meet(nj.jet.f, ref.f, "f", tol1);
        jet_test::expect_meet(nj.jet.fx, ref.fx, "f_w", tol1);
        jet_test::expect_meet(nj.jet.fphi, ref.fphi, "f_phi", tol1);
        jet_test::expect_meet(nj.jet.d, ref.d, "f'", tol1);
        jet_test::expect_meet(nj.jet.dx, ref.dx, "f'_w", tol2);
        jet_test::expect_meet(nj.jet.dphi, ref.dphi, "f'_phi", tol2);
        jet_test::expect_meet(nj.jet.T_x, ref.T_x, "T_w", tol1);
        jet_test::expect_meet(nj.jet.T_phi, ref.T_phi, "T_phi", tol1);
        // the step part agrees with the plain nonlinear step (same field)
        const auto plain = fr::nonlinear_step<IntervalD>(jc.c, W, o);
        if (width == 0) jet_test::expect_meet(nj.step.f, plain.f, "f (plain step)", tol1);
      }
    }
  }
}

TEST(NonlinearStepJet, ContainsTheIndependentHighPrecisionDerivatives) {
  // the NONLINEAR jet against the MPFR RK4 reference above (its own field, error ~3e-17) with the
  // phase and second derivatives by central differences in (w, phi): first order with e = 1e-7
  // (error ~1e-11), second order with e = 1e-5 (truncation ~1e-9, rounding 3e-17 / 1e-10 ~ 3e-7)
  const double w = -0.42;
  const mp pm = -fog::Math<mp>::pi() / 2, e1("1e-7"), e2("1e-5"), cos_th = boost::multiprecision::cos(mp("0.2"));
  const auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  const auto nj = fr::nonlinear_step_jet<IntervalD>(c, IntervalD(w));
  ASSERT_EQ(nj.step.status, VStatus::verified) << nj.step.reason;
  auto F = [&](const mp& dw, const mp& dp) {
    const auto o = RefField(pm + dp).step(mp(w) + dw);
    EXPECT_FALSE(o.frozen);
    return std::make_pair(o.omegaT * cos_th, o.T);
  };
  const auto c0 = F(0, 0), wp = F(e2, 0), wm = F(-e2, 0), pp = F(0, e1), pn = F(0, -e1);
  const auto a = F(e2, e2), b = F(e2, -e2), cc = F(-e2, e2), d = F(-e2, -e2);
  const double fphi = static_cast<double>((pp.first - pn.first) / (2 * e1));
  const double Tphi = static_cast<double>((pp.second - pn.second) / (2 * e1));
  const double fww = static_cast<double>((wp.first - 2 * c0.first + wm.first) / (e2 * e2));
  const double fwp = static_cast<double>((a.first - b.first - cc.first + d.first) / (4 * e2 * e2));
  EXPECT_LE(dist(nj.jet.f, static_cast<double>(c0.first)), 1e-16) << VD::str(nj.jet.f);
  EXPECT_LE(dist(nj.jet.T, static_cast<double>(c0.second)), 1e-16) << VD::str(nj.jet.T);
  EXPECT_LE(dist(nj.jet.fphi, fphi), 1e-9) << VD::str(nj.jet.fphi) << " vs " << fphi;
  EXPECT_LE(dist(nj.jet.T_phi, Tphi), 1e-9) << VD::str(nj.jet.T_phi) << " vs " << Tphi;
  EXPECT_LE(dist(nj.jet.dx, fww), 1e-5) << VD::str(nj.jet.dx) << " vs " << fww;
  EXPECT_LE(dist(nj.jet.dphi, fwp), 1e-5) << VD::str(nj.jet.dphi) << " vs " << fwp;
  // and they are tight: the reference's error, not the enclosure, limits the comparison
  EXPECT_LT(VD::width(nj.jet.fphi), 1e-10);
  EXPECT_LT(VD::width(nj.jet.dx), 1e-7);
  EXPECT_LT(VD::width(nj.jet.dphi), 1e-7);
  // the plain nonlinear step gives the same f', T' (its own 2-D integration)
  const auto plain = fr::nonlinear_step<IntervalD>(c, IntervalD(w));
  IntervalD tmp;
  EXPECT_TRUE(VD::intersect(plain.df_dw, nj.jet.d, tmp));
  EXPECT_TRUE(VD::intersect(plain.dT_dw, nj.jet.T_x, tmp));
}
