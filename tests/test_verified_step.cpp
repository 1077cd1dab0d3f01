// Tests of fog::rigorous::verified_step. The expected values come from an independent reference
// written in this file: the closed-form flow of docs/MODEL.md evaluated at 320-bit MPFR point
// precision (boost::multiprecision mpfr_float), the first crossing found by scanning a 1/128 s
// grid (with a search for interior maxima of omega through the sign of omega' = k^2 theta +
// Gamma(t), so that a short excursion of omega above 0 is not missed) and plain bisection, and
// f'(w), T'(w) by central finite differences of the reference map (so the implicit-function
// formula of ip_map_jet is not used by the reference). FOG_TEST_MULTIPLIER=k runs k times more
// random boxes.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "fog/rigorous/cascade.hpp"
#include "fog/rigorous/certificate.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace {

namespace fr = fog::rigorous;
using fr::IntervalD;
using fr::IntervalMP;
using fr::VStatus;
using R = fr::MpPoint;
using VD = fr::IV<IntervalD>;
using VM = fr::IV<IntervalMP>;

int multiplier() {
  const char* s = std::getenv("FOG_TEST_MULTIPLIER");
  int k = s ? std::atoi(s) : 1;
  return k > 0 ? k : 1;
}

constexpr unsigned kRefBits = 320;

R mp_pi() {
  R p;
  mpfr_const_pi(p.backend().data(), MPFR_RNDN);
  return p;
}

/// The real number of a decimal / pi-multiple text, at the reference precision.
R exact(const fog::Value& v) {
  R x(v.num());
  if (v.has_pi()) x *= mp_pi();
  x /= R(v.den());
  return v.negative() ? R(-x) : x;
}

// ---------------------------------------------------------------- the reference map

struct RefStep {
  enum Kind { step, freeze, none } kind = none;
  R T, f, t_zero;  // t_zero: first zero of omega (freeze)
};

struct Ref {
  R k, k2, A, B, W1, W2, phi, tr, cth, a1, b2, pc;
  // parameters: defaults of docs/MODEL.md (exact text), tau_l and phi given exactly; theta_reset
  // too when given (theta_h tied to it as by the default twice_step rule, or fixed when given)
  Ref(const R& tau_l, const R& phi_, const R* theta_reset = nullptr, const R* theta_h = nullptr) {
    fog::IPParams p;
    R g = exact(p.g), l = exact(p.l), m = exact(p.m), tau_r = exact(p.tau_r);
    tr = theta_reset ? *theta_reset : exact(p.theta_reset);
    R th = theta_h ? *theta_h : R(-2 * tr);  // theta_h = 2 |theta_reset| (twice_step)
    k2 = g / l;
    k = sqrt(k2);
    A = tau_l / (m * l * l);
    B = tau_r * sin(th) / (m * l);
    W1 = 2 * mp_pi() * exact(p.f1);
    W2 = 2 * mp_pi() * exact(p.f2);
    phi = phi_;
    cth = cos(th);
    a1 = A / (k2 + W1 * W1);
    b2 = B / (k2 + W2 * W2);
    pc = -(A - B) / k2;
  }
  R p(const R& t) const { return pc - a1 * sin(W1 * t + phi) + b2 * sin(W2 * t); }
  R dp(const R& t) const { return -a1 * W1 * cos(W1 * t + phi) + b2 * W2 * cos(W2 * t); }
  R gamma(const R& t) const { return A * (sin(W1 * t + phi) + 1) - B * (sin(W2 * t) + 1); }

  struct Flow {
    const Ref& r;
    R a, b;
    Flow(const Ref& ref, const R& w) : r(ref) {
      R zero(0);
      a = -r.tr - r.p(zero);
      b = (w - r.dp(zero)) / r.k;
    }
    R theta(const R& t) const { return a * cosh(r.k * t) + b * sinh(r.k * t) + r.p(t); }
    R omega(const R& t) const { return r.k * (a * sinh(r.k * t) + b * cosh(r.k * t)) + r.dp(t); }
    R alpha(const R& t) const { return r.k2 * theta(t) + r.gamma(t); }  // omega' from the ODE
  };

  template <class F>
  static R bisect(F fn, R lo, R hi, bool lo_positive) {
    for (unsigned i = 0; i < kRefBits + 20; ++i) {
      R mid = (lo + hi) / 2;
      bool pos = fn(mid) > 0;
      if (pos == lo_positive) lo = mid; else hi = mid;
    }
    return (lo + hi) / 2;
  }

  RefStep step(const R& w) const {
    Flow fl(*this, w);
    RefStep out;
    const R dt = R(1) / 128;
    R t0(0);
    auto g = [&](const R& t) { return fl.theta(t) - tr; };
    for (int i = 1; i <= 128 * 5; ++i) {
      R t1 = dt * i;
      // interior maximum of omega in [t0, t1] (alpha from + to -): a freeze if omega >= 0 there
      R tmax = t1;
      if (fl.alpha(t0) > 0 && fl.alpha(t1) < 0)
        tmax = bisect([&](const R& t) { return fl.alpha(t); }, t0, t1, true);
      R tend = (fl.omega(tmax) >= 0) ? tmax : t1;
      bool freezes = fl.omega(tend) >= 0;
      if (freezes) tend = bisect([&](const R& t) { return fl.omega(t); }, t0, tend, false);
      if (g(tend) <= 0) {  // crossing first (omega < 0 up to tend)
        out.kind = RefStep::step;
        out.T = bisect(g, t0, tend, true);
        out.f = fl.omega(out.T) * cth;
        return out;
      }
      if (freezes) {
        out.kind = RefStep::freeze;
        out.t_zero = tend;
        return out;
      }
      t0 = t1;
    }
    return out;
  }
};

bool in(const R& x, const IntervalD& I) { return x >= R(I.lower()) && x <= R(I.upper()); }
bool in(const R& x, const IntervalMP& I) {
  mpfi_srcptr p = I.backend().data();
  return mpfr_cmp(x.backend().data(), &p->left) >= 0 && mpfr_cmp(x.backend().data(), &p->right) <= 0;
}

struct RefJet {
  RefStep s;
  R dT, df;
};
RefJet ref_jet(const Ref& ref, const R& w) {
  RefJet j;
  j.s = ref.step(w);
  const R h("1e-30");
  RefStep p = ref.step(w + h), m = ref.step(w - h);
  if (j.s.kind == RefStep::step && p.kind == RefStep::step && m.kind == RefStep::step) {
    j.dT = (p.T - m.T) / (2 * h);
    j.df = (p.f - m.f) / (2 * h);
  }
  return j;
}

class VerifiedStepTest : public ::testing::Test {
 protected:
  fr::ScopedMpPrecision prec_{kRefBits};  // reference precision for R values
};

// ---------------------------------------------------------------- tests

// Random small w boxes (and tau_l / phi boxes) in the walking region: every verified enclosure
// must contain the reference T, f, T', f' at corners and random interior points of the box.
TEST_F(VerifiedStepTest, RandomBoxesContainReference) {
  std::mt19937_64 rng(2020);
  std::uniform_real_distribution<double> u(0, 1);
  const double phi0 = fog::Value("-pi/2").approx();
  int n = 16 * multiplier(), verified = 0;
  for (int i = 0; i < n; ++i) {
    double wc = -1.2 + 0.75 * u(rng);
    double rw = std::pow(10.0, -7 + 3.5 * u(rng));
    double rt = (i % 2) ? std::pow(10.0, -8 + 4 * u(rng)) : 0.0;
    double rp = (i % 2) ? std::pow(10.0, -8 + 4 * u(rng)) : 0.0;
    double wl = wc - rw, wh = wc + rw, tl = 5 - rt, th = 5 + rt, pl = phi0 - rp, ph = phi0 + rp;
    fog::IPRaw<IntervalD> raw = fog::ip_raw<IntervalD>(fog::IPParams{});
    if (rt > 0) raw.tau_l = VD::from_bounds(tl, th);
    if (rp > 0) raw.phi = VD::from_bounds(pl, ph);
    auto c = fog::ip_constants(raw);
    auto r = fr::verified_step<IntervalD>(c, VD::from_bounds(wl, wh));
    if (r.status != VStatus::verified) {
      ADD_FAILURE() << "box " << i << " w [" << wl << ", " << wh << "] not verified: " << r.reason;
      continue;
    }
    ++verified;
    for (int k = 0; k < 3; ++k) {
      double s0 = k == 0 ? 0.0 : (k == 1 ? 1.0 : u(rng));
      double s1 = k == 2 ? u(rng) : s0, s2 = k == 2 ? u(rng) : s0;
      R w = R(wl) + (R(wh) - R(wl)) * s0;  // exact point of the box (not a double)
      // the phi box uses the double phi0 +- rp; without a box phi is exactly -pi/2
      R tau = rt > 0 ? R(tl) + (R(th) - R(tl)) * s1 : R(5);
      R phi = rp > 0 ? R(pl) + (R(ph) - R(pl)) * s2 : R(-mp_pi() / 2);
      Ref ref(tau, phi);
      RefJet j = ref_jet(ref, w);
      ASSERT_EQ(j.s.kind, RefStep::step) << "reference disagrees: no step at box " << i;
      EXPECT_TRUE(in(j.s.T, r.T)) << "T box " << i << " " << VD::str(r.T);
      EXPECT_TRUE(in(j.s.f, r.f)) << "f box " << i << " " << VD::str(r.f);
      EXPECT_TRUE(in(j.dT, r.dT_dw)) << "T' box " << i << " " << VD::str(r.dT_dw);
      EXPECT_TRUE(in(j.df, r.df_dw)) << "f' box " << i << " " << VD::str(r.df_dw);
    }
    // the enclosures are not absurdly wide: f is Lipschitz with constant |f'| ~ 1..3
    EXPECT_LT(VD::width(r.f), 20 * rw + 1e3 * (rt + rp) + 1e-12) << "box " << i;
  }
  EXPECT_EQ(verified, n);
}

// A slow step near the freezing boundary (phi = -0.71, w near the attracting fixed point -0.41207:
// T about 1.07 s; f' about -0.53 is the difference of cosh(kT) ~ 14 and alpha T' ~ -14.5). Over a
// w box and over a phi box the enclosures must contain the reference and be tight. Before f' was
// also enclosed in the form without that cancellation, f' on this w box was [-5.1, 3.7] and f
// [-0.4131, -0.4111] (ten times the reference spread); before BoxedStepMap tightened T by its
// parameter mean value form, f at one w over this phi box was 6e-3 wide where the reference moves
// by 2e-5. Those enclosures were valid but too wide to prove a trapping band around the fixed point.
TEST_F(VerifiedStepTest, SlowStepNearTheFreezingBoundaryIsTight) {
  fog::IPParams P;
  P.phi = fog::Value("-0.71");
  const double wl = -0.4122, wh = -0.4118;
  auto r = fr::verified_step<IntervalD>(fog::ip_constants<IntervalD>(P), VD::from_bounds(wl, wh));
  ASSERT_EQ(r.status, VStatus::verified) << r.reason;
  const Ref ref(R(5), R(-71) / 100);
  R fmin(1), fmax(-1), dmin(1e9), dmax(-1e9);
  for (int k = 0; k <= 4; ++k) {
    const R w = R(wl) + (R(wh) - R(wl)) * k / 4;
    const RefJet j = ref_jet(ref, w);
    ASSERT_EQ(j.s.kind, RefStep::step);
    EXPECT_TRUE(in(j.s.T, r.T)) << "T " << VD::str(r.T);
    EXPECT_TRUE(in(j.s.f, r.f)) << "f " << VD::str(r.f);
    EXPECT_TRUE(in(j.df, r.df_dw)) << "f' " << VD::str(r.df_dw);
    fmin = std::min(fmin, j.s.f), fmax = std::max(fmax, j.s.f), dmin = std::min(dmin, j.df), dmax = std::max(dmax, j.df);
  }
  EXPECT_LT(VD::width(r.df_dw), 4 * static_cast<double>(dmax - dmin)) << VD::str(r.df_dw);
  EXPECT_LT(VD::width(r.f), 2 * static_cast<double>(fmax - fmin)) << VD::str(r.f);

  fr::ParamBox box;
  const double pl = -0.7125, ph = -0.709375;
  box.phi = fr::ParamBounds{pl, ph};
  const fr::BoxedStepMap map(fog::IPParams{}, box);
  const double w0 = -0.412;
  const auto vs = map.step(IntervalD(w0));
  ASSERT_EQ(vs.status, VStatus::verified) << vs.reason;
  R gmin(1), gmax(-1);
  for (int k = 0; k <= 4; ++k) {
    const R phi = R(pl) + (R(ph) - R(pl)) * k / 4;
    const RefStep st = Ref(R(5), phi).step(R(w0));
    ASSERT_EQ(st.kind, RefStep::step);
    EXPECT_TRUE(in(st.T, vs.T)) << "T " << VD::str(vs.T);
    EXPECT_TRUE(in(st.f, vs.f)) << "f " << VD::str(vs.f);
    gmin = std::min(gmin, st.f), gmax = std::max(gmax, st.f);
  }
  EXPECT_LT(VD::width(vs.f), 10 * static_cast<double>(gmax - gmin)) << VD::str(vs.f);
}

// The step-length intervention over a theta_reset box. theta_reset moves the initial angle, the
// crossing level and (twice_step rule) theta_h = -2 theta_reset. (a) The seeded derivatives at a
// point (param_seeded, Seed::theta_reset) against central differences of the 320-bit reference
// step: dT/dtheta_reset must include the crossing level's own derivative (T_q = -(theta_q - 1) /
// omega), and df/dtheta_reset the change of cos(theta_h). (b) BoxedStepMap over a box of 2e-5:
// T and f contain the reference at 5 points of the box and f is at most 2x as wide as the
// reference spread (measured: 3.5e-5 against 3.41e-5). Before the theta_reset mean-value form, f
// there was 6.9e-4 wide (plain interval evaluation over the box); the basin boundary over a box of
// 5e-5 was 4e-3 wide and the slow-side tiling ran out of pieces. Leaving out the crossing level's
// derivative in T_q gives dT/dtheta_reset = -9.24 against the reference -12.66, and box enclosures
// that miss the reference.
TEST_F(VerifiedStepTest, StepLengthBoxHasTheMeanValueForm) {
  namespace fc = fog::cascade;
  const double w0 = -0.3;
  const double tl = -0.05452, th = -0.0545;
  {
    fog::IPParams P;
    P.theta_reset = fog::Value("-0.0545");
    const fog::IPRaw<IntervalD> raw = fog::ip_raw<IntervalD>(P);
    const auto jc = fc::param_seeded(raw, fc::Seed::theta_reset, -2);
    auto vs = fr::verified_step<IntervalD>(jc.c, IntervalD(w0));
    ASSERT_EQ(vs.status, VStatus::verified) << vs.reason;
    const auto j = fc::step_jet_stable(jc, IntervalD(w0), vs.T);
    const R trc = R(-545) / 10000, h("1e-30");
    const R tp = trc + h, tm = trc - h;
    const RefStep sp = Ref(R(5), -mp_pi() / 2, &tp).step(R(w0)), sm = Ref(R(5), -mp_pi() / 2, &tm).step(R(w0));
    ASSERT_EQ(sp.kind, RefStep::step);
    ASSERT_EQ(sm.kind, RefStep::step);
    const R dT = (sp.T - sm.T) / (2 * h), df = (sp.f - sm.f) / (2 * h);
    EXPECT_TRUE(in(dT, j.T_phi)) << "dT/dtheta_reset " << VD::str(j.T_phi) << " reference " << static_cast<double>(dT);
    EXPECT_TRUE(in(df, j.fphi)) << "df/dtheta_reset " << VD::str(j.fphi) << " reference " << static_cast<double>(df);
    EXPECT_LT(VD::width(j.fphi), 1e-9);
  }
  fr::ParamBox box;
  box.theta_reset = fr::ParamBounds{tl, th};
  const fr::BoxedStepMap map(fog::IPParams{}, box);
  const auto vs = map.step(IntervalD(w0));
  ASSERT_EQ(vs.status, VStatus::verified) << vs.reason;
  R gmin(1), gmax(-1);
  for (int k = 0; k <= 4; ++k) {
    const R tr = R(tl) + (R(th) - R(tl)) * k / 4;
    const RefStep st = Ref(R(5), -mp_pi() / 2, &tr).step(R(w0));
    ASSERT_EQ(st.kind, RefStep::step);
    EXPECT_TRUE(in(st.T, vs.T)) << "T " << VD::str(vs.T);
    EXPECT_TRUE(in(st.f, vs.f)) << "f " << VD::str(vs.f);
    gmin = std::min(gmin, st.f), gmax = std::max(gmax, st.f);
  }
  EXPECT_LT(VD::width(vs.f), 2 * static_cast<double>(gmax - gmin))
      << VD::str(vs.f) << " against the reference spread " << static_cast<double>(gmax - gmin);

  // the fixed hip rule (theta_h = 0.3 whatever the step): the theta_reset seed must leave theta_h
  // alone (slope 0); with the twice_step slope -2 the enclosures would be of another model
  fog::IPParams Pf;
  Pf.hip_rule = fog::HipAngleRule::fixed;
  Pf.theta_h = fog::Value("0.3");
  const fr::BoxedStepMap mapf(Pf, box);
  const auto vf = mapf.step(IntervalD(w0));
  ASSERT_EQ(vf.status, VStatus::verified) << vf.reason;
  const R thf = R(3) / 10;
  R hmin(1), hmax(-1);
  for (int k = 0; k <= 4; ++k) {
    const R tr = R(tl) + (R(th) - R(tl)) * k / 4;
    const RefStep st = Ref(R(5), -mp_pi() / 2, &tr, &thf).step(R(w0));
    ASSERT_EQ(st.kind, RefStep::step);
    EXPECT_TRUE(in(st.T, vf.T)) << "fixed rule: T " << VD::str(vf.T);
    EXPECT_TRUE(in(st.f, vf.f)) << "fixed rule: f " << VD::str(vf.f);
    hmin = std::min(hmin, st.f), hmax = std::max(hmax, st.f);
  }
  EXPECT_LT(VD::width(vf.f), 2 * static_cast<double>(hmax - hmin)) << "fixed rule: " << VD::str(vf.f);
}

// LONG (CTest label "long", run by long_containment; DISABLED_ keeps it out of the unit run):
// >= 10^5 random containment checks x FOG_TEST_MULTIPLIER against the 320-bit reference of this
// file: (a) 98,000 flow checks, the closed-form flow enclosures (IPFlow::at_exp and IPFlow::at over
// random w / t / tau_l / phi boxes) must contain the reference theta and omega at random points of
// the boxes; (b) 2,000 step checks, T, f, f', T' of verified_step at 500 random walking speeds
// must contain the reference values.
TEST_F(VerifiedStepTest, DISABLED_LongRandomContainment) {
  std::mt19937_64 rng(99991);
  std::uniform_real_distribution<double> u(0, 1);
  const double phi0 = fog::Value("-pi/2").approx();
  const int m = multiplier();
  long checks = 0;
  for (int i = 0; i < 24500 * m; ++i) {
    const double wc = -1.3 + 1.0 * u(rng), tc = 1.0 * u(rng);
    const double rw = std::pow(10.0, -12 + 8 * u(rng)), rt = std::pow(10.0, -12 + 9 * u(rng));
    const double rtl = (i % 3 == 0) ? std::pow(10.0, -10 + 6 * u(rng)) : 0.0;
    const double rp = (i % 3 == 1) ? std::pow(10.0, -10 + 6 * u(rng)) : 0.0;
    fog::IPRaw<IntervalD> raw = fog::ip_raw<IntervalD>(fog::IPParams{});
    if (rtl > 0) raw.tau_l = VD::from_bounds(5 - rtl, 5 + rtl);
    if (rp > 0) raw.phi = VD::from_bounds(phi0 - rp, phi0 + rp);
    const auto c = fog::ip_constants(raw);
    const IntervalD W = VD::from_bounds(wc - rw, wc + rw), T = VD::from_bounds(std::max(0.0, tc - rt), tc + rt);
    const fog::IPFlow<IntervalD> fl(c, -c.theta_reset, W, IntervalD(0));
    const fog::FlowState<IntervalD> se = fl.at_exp(T), sc = fl.at(T);
    for (int k = 0; k < 2; ++k) {
      R w = R(W.lower()) + (R(W.upper()) - R(W.lower())) * u(rng);
      R t = R(T.lower()) + (R(T.upper()) - R(T.lower())) * u(rng);
      R tau = rtl > 0 ? R(5 - rtl) + R(2 * rtl) * u(rng) : R(5);
      R phi = rp > 0 ? R(phi0 - rp) + R(2 * rp) * u(rng) : R(-mp_pi() / 2);
      Ref ref(tau, phi);
      Ref::Flow rf(ref, w);
      const R th = rf.theta(t), om = rf.omega(t);
      ASSERT_TRUE(in(th, se.theta) && in(th, sc.theta)) << "theta, box " << i << ": " << VD::str(se.theta);
      ASSERT_TRUE(in(om, se.omega) && in(om, sc.omega)) << "omega, box " << i << ": " << VD::str(se.omega);
      checks += 2;
    }
  }
  for (int i = 0; i < 500 * m; ++i) {
    const double w = -1.2 + 0.75 * u(rng);
    auto r = fr::verified_step<IntervalD>(fog::ip_constants<IntervalD>(fog::IPParams{}), IntervalD(w));
    if (r.status != VStatus::verified) continue;  // (near the freezing boundary)
    Ref ref(R(5), R(-mp_pi() / 2));
    RefJet j = ref_jet(ref, R(w));
    ASSERT_EQ(j.s.kind, RefStep::step) << fr::hex(w);
    ASSERT_TRUE(in(j.s.T, r.T)) << "T at w = " << fr::hex(w) << ": " << VD::str(r.T);
    ASSERT_TRUE(in(j.s.f, r.f)) << "f at w = " << fr::hex(w) << ": " << VD::str(r.f);
    ASSERT_TRUE(in(j.df, r.df_dw)) << "f' at w = " << fr::hex(w) << ": " << VD::str(r.df_dw);
    ASSERT_TRUE(in(j.dT, r.dT_dw)) << "T' at w = " << fr::hex(w) << ": " << VD::str(r.dT_dw);
    checks += 4;
  }
  EXPECT_GE(checks, 100000L * m - 2000L * m);  // (a few steps may be undecided near the freezing boundary)
  std::printf("long containment: %ld checks\n", checks);
}

TEST_F(VerifiedStepTest, PointEnclosuresAreTightInDouble) {
  auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  for (double w : {-0.42, -0.433, -1.0}) {
    auto r = fr::verified_step<IntervalD>(c, IntervalD(w));
    ASSERT_EQ(r.status, VStatus::verified) << r.reason;
    EXPECT_LT(VD::width(r.f), 1e-12) << w;
    EXPECT_LT(VD::width(r.T), 1e-12) << w;
    EXPECT_LT(VD::width(r.df_dw), 1e-9) << w;
    Ref ref(R(5), R(-mp_pi() / 2));
    RefJet j = ref_jet(ref, R(w));
    ASSERT_EQ(j.s.kind, RefStep::step);
    EXPECT_TRUE(in(j.s.T, r.T)) << w;
    EXPECT_TRUE(in(j.s.f, r.f)) << w;
    EXPECT_TRUE(in(j.df, r.df_dw)) << w;
    EXPECT_TRUE(in(j.dT, r.dT_dw)) << w;
  }
}

TEST_F(VerifiedStepTest, MultiprecisionPointEnclosuresBelow1e30) {
  Ref ref(R(5), R(-mp_pi() / 2));
  RefJet j = ref_jet(ref, R(-0.42));
  ASSERT_EQ(j.s.kind, RefStep::step);
  fr::ScopedMpPrecision prec(128);
  auto c = fog::ip_constants<IntervalMP>(fog::IPParams{});
  auto r = fr::verified_step<IntervalMP>(c, IntervalMP(-0.42));
  ASSERT_EQ(r.status, VStatus::verified) << r.reason;
  EXPECT_LT(VM::width(r.T), 1e-30);
  EXPECT_LT(VM::width(r.f), 1e-30);
  EXPECT_LT(VM::width(r.df_dw), 1e-30);
  EXPECT_TRUE(in(j.s.T, r.T));
  EXPECT_TRUE(in(j.s.f, r.f));
  EXPECT_TRUE(in(j.df, r.df_dw));
  EXPECT_TRUE(in(j.dT, r.dT_dw));
}

// w = -0.05 at the defaults: the double step freezes at t ~ 0.0347 s; it must be PROVEN to
// freeze, and the proven window must contain the reference zero of omega.
TEST_F(VerifiedStepTest, FreezesAreProven) {
  auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  Ref ref(R(5), R(-mp_pi() / 2));
  for (double w : {-0.05, -0.2, -0.3, -0.375}) {
    auto r = fr::verified_step<IntervalD>(c, IntervalD(w));
    ASSERT_EQ(r.status, VStatus::freezes) << w << ": " << r.reason;
    RefStep s = ref.step(R(w));
    ASSERT_EQ(s.kind, RefStep::freeze) << w;
    EXPECT_TRUE(in(s.t_zero, r.t_freeze_bound)) << w << " " << VD::str(r.t_freeze_bound);
  }
  auto r = fr::verified_step<IntervalD>(c, IntervalD(-0.05));
  EXPECT_LT(VD::lo_d(r.t_freeze_bound), 0.0347);
  EXPECT_GT(VD::hi_d(r.t_freeze_bound), 0.0346);
}

// The freezing boundary: a proven bracket [a, b]; the reference confirms a steps and b freezes;
// a box straddling it is never verified (and says why).
TEST_F(VerifiedStepTest, BoxStraddlingTheFreezingBoundaryIsNotVerified) {
  auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  auto fb = fr::verify_freezing_boundary(c, -0.42, -0.3, 1e-9);
  ASSERT_EQ(fb.status, VStatus::verified) << fb.reason;
  EXPECT_LE(fb.b - fb.a, 1e-9);
  EXPECT_EQ(fb.status_a, VStatus::verified);
  EXPECT_EQ(fb.status_b, VStatus::freezes);
  Ref ref(R(5), R(-mp_pi() / 2));
  double wl = fb.a - 1e-6, wh = fb.b + 1e-6;
  EXPECT_EQ(ref.step(R(wl)).kind, RefStep::step);
  EXPECT_EQ(ref.step(R(wh)).kind, RefStep::freeze);
  auto r = fr::verified_step<IntervalD>(c, VD::from_bounds(wl, wh));
  EXPECT_EQ(r.status, VStatus::not_verified) << r.reason;
  EXPECT_NE(r.reason.find("straddles"), std::string::npos) << r.reason;
  // boxes of width 1e-3 at distance 1e-2 on either side are decided (closer to the boundary the
  // margin of omega's maximum is smaller than the spread of the box: those must be split)
  auto left = fr::verified_step<IntervalD>(c, VD::from_bounds(fb.a - 1.1e-2, fb.a - 1e-2));
  EXPECT_EQ(left.status, VStatus::verified) << left.reason;
  auto right = fr::verified_step<IntervalD>(c, VD::from_bounds(fb.b + 1e-2, fb.b + 1.1e-2));
  EXPECT_EQ(right.status, VStatus::freezes) << right.reason;
}

// The monotone-freeze lemma against the tiled proof and the reference: at phi = -0.3 (the stall
// freezes of the phi axis) the least proven point freeze w_f; every piece of a tiling of
// [w_f, -0.1] is proven to freeze by verified_step itself (bisected where undecided), the
// reference freezes at random points above w_f and steps 1e-5 below it.
TEST_F(VerifiedStepTest, MonotoneFreezeLemmaAgreesWithTiledProof) {
  fog::IPParams p;
  p.phi = fog::Value("-0.3");
  auto c = fog::ip_constants<IntervalD>(p);
  auto ft = fr::freeze_threshold(c, -0.8, -0.1, 1e-7);
  ASSERT_EQ(ft.status, VStatus::verified) << ft.reason;
  EXPECT_LE(ft.w_freeze - ft.w_below, 1e-7);
  Ref ref(R(5), R("-0.3"));
  EXPECT_EQ(ref.step(R(ft.w_freeze)).kind, RefStep::freeze);
  EXPECT_EQ(ref.step(R(ft.w_freeze - 1e-5)).kind, RefStep::step);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(ft.w_freeze, -0.1);
  for (int i = 0; i < 12; ++i) {
    const double w = u(rng);
    EXPECT_EQ(ref.step(R(w)).kind, RefStep::freeze) << w;
  }
  std::vector<std::pair<double, double>> stack;
  const int n = 32;
  for (int i = 0; i < n; ++i)
    stack.push_back({ft.w_freeze + (-0.1 - ft.w_freeze) * i / n, i == n - 1 ? -0.1 : ft.w_freeze + (-0.1 - ft.w_freeze) * (i + 1) / n});
  int evaluated = 0;
  while (!stack.empty()) {
    auto [lo, hi] = stack.back();
    stack.pop_back();
    ASSERT_LT(++evaluated, 4000);
    auto r = fr::verified_step<IntervalD>(c, VD::from_bounds(lo, hi));
    ASSERT_NE(r.status, VStatus::verified) << "a piece above the proven freeze steps: [" << lo << ", " << hi << "]";
    if (r.status == VStatus::freezes) continue;
    const double mid = 0.5 * lo + 0.5 * hi;
    ASSERT_TRUE(mid > lo && mid < hi && hi - lo > 1e-9) << "cannot decide [" << lo << ", " << hi << "]: " << r.reason;
    stack.push_back({lo, mid});
    stack.push_back({mid, hi});
  }
  // the lemma is refused for the nonlinear flow (not proven there)
  fr::VerifiedStepOptions nl;
  nl.model = fog::StepModel::nonlinear;
  EXPECT_EQ(fr::freeze_threshold(c, -0.8, -0.1, 1e-7, 60, nl).status, VStatus::not_verified);
}

// Crossing-curve images at and below the freezing boundary (where the flow's spread in w grows
// like e^{kt}): every stepping reference point of each w box (320-bit closed form, grid scan +
// bisection: an independent method) has f inside the union of the images, also over a phi box
// (reference at three phases of it); the stepping points land above the freeze threshold.
TEST_F(VerifiedStepTest, CrossingImagesContainReference) {
  for (const char* box : {"point", "box"}) {
    const bool is_box = std::string(box) == "box";
    fog::IPParams p;
    p.phi = fog::Value("-0.3");
    fog::IPConstants<IntervalD> c = fog::ip_constants<IntervalD>(p);
    if (is_box) {
      fog::IPRaw<IntervalD> raw = fog::ip_raw<IntervalD>(p);
      raw.phi = VD::from_bounds(-0.3, -0.29);
      c = fog::ip_constants(raw);
    }
    auto ft = fr::freeze_threshold(c, -0.8, -0.1, 1e-7);
    ASSERT_EQ(ft.status, VStatus::verified) << ft.reason;
    std::vector<Ref> refs;
    refs.emplace_back(R(5), R("-0.3"));
    if (is_box) {
      refs.emplace_back(R(5), R("-0.295"));
      refs.emplace_back(R(5), R("-0.29"));
    }
    int stepped = 0;
    const double top = ft.w_freeze, width = 8e-4;
    for (int i = 0; i < 4; ++i) {
      const double lo = top - width * (i + 1), hi = top - width * i;
      auto ci = fr::verified_crossing_images(c, VD::from_bounds(lo, hi), 2e-3);
      ASSERT_EQ(ci.status, VStatus::verified) << box << " [" << lo << ", " << hi << "]: " << ci.reason;
      for (const IntervalD& y : ci.f) EXPECT_GE(y.lower(), ft.w_freeze) << box << " image " << VD::str(y);
      for (const Ref& ref : refs) {
        for (int j = 0; j <= 4; ++j) {
          const double w = lo + (hi - lo) * j / 4;
          RefStep s = ref.step(R(w));
          if (s.kind != RefStep::step) continue;
          ++stepped;
          bool inside = false;
          for (const IntervalD& y : ci.f) inside = inside || in(s.f, y);
          EXPECT_TRUE(inside) << box << " w = " << w << " f = " << s.f.str(17) << " not in the images";
        }
      }
    }
    EXPECT_GT(stepped, 8) << box;
  }
}

TEST_F(VerifiedStepTest, BadInputIsADomainError) {
  auto c = fog::ip_constants<IntervalD>(fog::IPParams{});
  EXPECT_EQ(fr::verified_step<IntervalD>(c, VD::from_bounds(-0.1, 0.1)).status, VStatus::domain_error);
  EXPECT_EQ(fr::verified_step<IntervalD>(c, IntervalD(0.5)).status, VStatus::domain_error);
  fr::VerifiedStepOptions bad;
  bad.h_min = 0;
  EXPECT_EQ(fr::verified_step<IntervalD>(c, IntervalD(-0.42), bad).status, VStatus::domain_error);
  // a subdivision budget that is too small is reported, not silently exceeded
  fr::VerifiedStepOptions tiny;
  tiny.max_subdivisions = 3;
  auto r = fr::verified_step<IntervalD>(c, IntervalD(-0.42), tiny);
  EXPECT_EQ(r.status, VStatus::not_verified);
  EXPECT_NE(r.reason.find("subdivision limit"), std::string::npos) << r.reason;
}

// The proof executable: exit codes (0 proven step, 0 proven freeze, 1 not proven, 2 bad input
// naming the parameter) and the certificate (hex enclosures that contain the reference values).
std::string err_path() { return ::testing::TempDir() + "fog_prove_step_test.err"; }
int run_cmd(const std::string& cmd) {
  int st = std::system((cmd + " > /dev/null 2> " + err_path()).c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST_F(VerifiedStepTest, ProveStepExecutable) {
  const std::string exe = std::string(FOG_BIN_DIR) + "/prove-step";
  if (!std::ifstream(exe).good()) FAIL() << exe << " not built";
  const std::string cert = ::testing::TempDir() + "fog_prove_step_cert.json";
  std::remove(cert.c_str());
  ASSERT_EQ(run_cmd(exe + " --w -0.42 --phi -pi/2 --certificate " + cert), 0);
  auto j = nlohmann::json::parse(read_text(cert));
  EXPECT_EQ(j["schema_version"], fr::kCertificateSchemaVersion);
  EXPECT_EQ(j["kind"], "step");
  EXPECT_EQ(j["verdict"], "verified");
  EXPECT_EQ(j["inputs"]["w"], "-0.42");
  EXPECT_EQ(j["inputs"]["params"]["phi"], "-pi/2");
  IntervalD T = VD::from_bounds(fr::parse_hex(j["enclosures"]["T"][0]), fr::parse_hex(j["enclosures"]["T"][1]));
  IntervalD f = VD::from_bounds(fr::parse_hex(j["enclosures"]["f"][0]), fr::parse_hex(j["enclosures"]["f"][1]));
  Ref ref(R(5), R(-mp_pi() / 2));
  RefStep s = ref.step(R("-0.42"));  // the exact decimal -0.42, as the certificate claims
  ASSERT_EQ(s.kind, RefStep::step);
  EXPECT_TRUE(in(s.T, T));
  EXPECT_TRUE(in(s.f, f));
  EXPECT_EQ(run_cmd(exe + " --w -0.05"), 0);                       // proven freeze
  EXPECT_EQ(run_cmd(exe + " --w -0.39 --w-hi -0.37"), 1);          // straddles the boundary
  EXPECT_EQ(run_cmd(exe + " --w 0.1"), 2);                         // w must be < 0
  EXPECT_NE(read_text(err_path()).find("w"), std::string::npos);
  EXPECT_EQ(run_cmd(exe + " --w -0.42 --tau-l -3"), 2);
  EXPECT_NE(read_text(err_path()).find("tau-l"), std::string::npos);
  EXPECT_EQ(run_cmd(exe + " --w -0.42 --phi nonsense"), 2);
  EXPECT_EQ(run_cmd(exe + " --w -0.42 --precision 128"), 0);
}

}  // namespace
