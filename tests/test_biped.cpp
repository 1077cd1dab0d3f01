// Tests of the biped model (fog/biped.hpp) and its simulation (fog::simulate_biped).
//
// Independent references: conserved quantities of the unforced stance leg, the algebraic
// properties of the reset map, closed-form solutions of the swing equation for constant omega1
// (harmonic for g > l omega1^2, hyperbolic otherwise), and the IP closed form IPFlow for the
// stance leg (the biped's stance equation is the IP's).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

#include "fog/biped.hpp"
#include "fog/simulate.hpp"

using namespace fog;

namespace {
BipedParams fig5(SwingAngle sw = SwingAngle::inertial) {
  BipedParams p;
  p.ip.tau_l = "2.3";
  p.ip.tau_r = "15.74";
  p.ip.phi = "-pi/2";
  p.omega2_0 = "2";
  p.swing = sw;
  return p;
}
/// Fig. 5's run from (0.1, -0.1, -0.6, 2) for 6 s, sampled every 0.01 s, tight tolerances.
SimResult fig5_run(const BipedParams& p) {
  SimOptions o;
  o.t_end = 6;
  o.sample_dt = 0.01;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  return simulate_biped(p, {0.1, -0.1, -0.6, 2.0}, o);
}
}  // namespace

// tau_l = tau_r = 0: the stance leg is a free inverted pendulum, omega1^2 - k^2 theta1^2 is
// constant along every segment between heel strikes.
TEST(Biped, UnforcedStanceConservesInvariant) {
  for (SwingAngle sw : {SwingAngle::inertial, SwingAngle::relative}) {
    BipedParams p;
    p.ip.tau_l = "0";
    p.ip.tau_r = "0";
    p.omega2_0 = "2";
    p.swing = sw;
    double k2 = 9.8 / 0.6;
    SimOptions o;
    o.t_end = 3;
    o.sample_dt = 0.005;
    SimResult r = simulate_biped(p, {0.1, -0.1, -0.8, 2.0}, o);
    ASSERT_GT(r.heel_strikes(), 0) << to_string(sw);
    double E = 0, worst = 0;
    bool start = true;
    for (size_t i = 0; i < r.t.size(); ++i) {
      double e = r.x[i][2] * r.x[i][2] - k2 * r.x[i][0] * r.x[i][0];
      if (start) E = e;
      worst = std::max(worst, std::fabs(e - E));
      // a heel strike appears as two rows with equal t: the second starts a new segment
      start = (i + 1 < r.t.size() && r.t[i + 1] == r.t[i]);
    }
    EXPECT_LT(worst, 1e-9) << to_string(sw);
  }
}

// Reset map: applied to a heel-strike state (on the surface, theta1 < 0) it gives theta1 > 0, a
// state again on the surface, omega1 scaled by cos(theta_h) (or by cos of the actual inter-leg
// angle), omega2 = omega2^0.
TEST(Biped, ResetMapProperties) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> th(-0.4, -0.01), om(-2, 0), om2(-3, 3);
  for (SwingAngle sw : {SwingAngle::inertial, SwingAngle::relative})
    for (HipAngleRule hr : {HipAngleRule::twice_step, HipAngleRule::actual_at_strike}) {
      BipedParams p = fig5(sw);
      p.ip.hip_rule = hr;
      auto c = biped_constants<double>(p);
      for (int i = 0; i < 50; ++i) {
        double t1 = th(rng);
        // on the surface: inertial theta2 = -theta1; relative 2 theta1 + theta2 = 0
        double t2 = sw == SwingAngle::inertial ? -t1 : -2 * t1;
        BipedState<double> x = {t1, t2, om(rng), om2(rng)};
        ASSERT_NEAR(biped_reset_function(c, x), 0.0, 1e-15);
        BipedState<double> y = biped_reset(c, x);
        EXPECT_GT(y[0], 0.0);
        EXPECT_NEAR(biped_reset_function(c, y), 0.0, 1e-15);
        double psi = biped_swing_inertial(c, x);
        double factor = hr == HipAngleRule::twice_step ? std::cos(0.2) : std::cos(std::fabs(x[0] - psi));
        EXPECT_NEAR(y[2], x[2] * factor, 1e-15);
        EXPECT_EQ(y[3], 2.0);
        // the inter-leg angle at the strike is 2 |theta1| in both conventions
        EXPECT_NEAR(std::fabs(x[0] - psi), 2 * std::fabs(x[0]), 1e-15);
      }
    }
}

// Swing equation for constant omega1 = W: psi'' = -(g - l W^2) psi / l, closed form harmonic or
// hyperbolic. The field's swing component is integrated with theta1 = 0, omega1 = W held fixed
// and no forcing (so theta1'' = 0 and the relative convention reduces to the same equation).
TEST(Biped, SwingEquationMatchesClosedFormForConstantOmega1) {
  namespace ode = boost::numeric::odeint;
  using S2 = std::array<double, 2>;
  for (SwingAngle sw : {SwingAngle::inertial, SwingAngle::relative})
    for (double W : {0.0, -0.8, -2.0, -5.0}) {  // g - l W^2 = 9.8, 9.416, 7.4, -5.2
      BipedParams p;
      p.ip.tau_l = "0";
      p.ip.tau_r = "0";
      p.swing = sw;
      auto c = biped_constants<double>(p);
      auto rhs = [&](const S2& s, S2& d, double t) {
        BipedState<double> x = {0.0, s[0], W, s[1]};
        BipedState<double> f = biped_field(c, t, x);
        d[0] = f[1];
        d[1] = f[3];
      };
      S2 s = {-0.1, 1.5};
      const double T = 1.3;
      ode::integrate_adaptive(ode::make_controlled(1e-15, 1e-14, ode::runge_kutta_fehlberg78<S2>()), rhs, s, 0.0, T, 1e-3);
      double q = (9.8 - 0.6 * W * W) / 0.6, psi, dpsi;
      if (q > 0) {
        double nu = std::sqrt(q);
        psi = -0.1 * std::cos(nu * T) + 1.5 / nu * std::sin(nu * T);
        dpsi = 0.1 * nu * std::sin(nu * T) + 1.5 * std::cos(nu * T);
      } else {
        double mu = std::sqrt(-q);
        psi = -0.1 * std::cosh(mu * T) + 1.5 / mu * std::sinh(mu * T);
        dpsi = -0.1 * mu * std::sinh(mu * T) + 1.5 * std::cosh(mu * T);
      }
      EXPECT_NEAR(s[0], psi, 1e-11 * (1 + std::fabs(psi))) << "W = " << W;
      EXPECT_NEAR(s[1], dpsi, 1e-11 * (1 + std::fabs(dpsi))) << "W = " << W;
    }
}

// The stance leg of the simulated biped follows the IP closed form on every segment, with the
// clock restarted (per_step) or not (global) at each heel strike.
TEST(Biped, StanceLegFollowsIPClosedForm) {
  for (ForcingClock ck : {ForcingClock::per_step, ForcingClock::global}) {
    BipedParams p = fig5();
    p.ip.clock = ck;
    auto c = ip_constants<double>(p.ip);
    SimResult r = fig5_run(p);
    ASSERT_GE(r.heel_strikes(), 3) << to_string(ck);
    double t_seg = 0, worst = 0;
    std::vector<double> x0 = {0.1, -0.1, -0.6, 2.0};
    for (size_t i = 0; i < r.t.size(); ++i) {
      IPFlow<double> fl(c, x0[0], x0[2], ck == ForcingClock::global ? t_seg : 0.0);
      FlowState<double> s = fl.at(r.t[i] - t_seg);
      worst = std::max({worst, std::fabs(s.theta - r.x[i][0]), std::fabs(s.omega - r.x[i][2])});
      if (i + 1 < r.t.size() && r.t[i + 1] == r.t[i]) {  // heel strike: next row is the reset state
        t_seg = r.t[i];
        x0 = r.x[i + 1];
      }
    }
    EXPECT_LT(worst, 1e-9) << to_string(ck);
  }
}

// Heel-strike events: the start state lies on the surface (theta1 + theta2 = 0) and is not an
// event; every event is on the surface with theta1 < 0, crossing from > 0.
TEST(Biped, HeelStrikeEventsOnSurface) {
  for (SwingAngle sw : {SwingAngle::inertial, SwingAngle::relative}) {
    BipedParams p = fig5(sw);
    auto c = biped_constants<double>(p);
    SimOptions o;
    o.t_end = 12;
    SimResult r = simulate_biped(p, {0.1, -0.1, -0.6, 2.0}, o);
    ASSERT_GT(r.heel_strikes(), 2) << to_string(sw);
    EXPECT_GT(r.events[0].t, 0.1);
    for (auto& e : r.events) {
      if (e.kind != "heel_strike") continue;
      BipedState<double> x = {e.before[0], e.before[1], e.before[2], e.before[3]};
      EXPECT_NEAR(biped_reset_function(c, x), 0.0, 1e-10);
      EXPECT_LT(x[0], 0.0);
      EXPECT_EQ(e.after[3], 2.0);
    }
    // the Fig. 5 run ends in a freeze (omega1 = 0) in every swing convention
    EXPECT_EQ(r.end, SimEnd::freeze) << to_string(sw);
    EXPECT_NEAR(r.x_final[2], 0.0, 1e-10);
  }
}

// The sin(theta1) stance equation (BipedParams::stance = nonlinear): on every segment the
// simulated stance leg follows an independent fixed-step RK4 in long double (step <= 1e-4 s) of
// theta1'' = (g/l) sin(theta1) + A (sin(W t + phi) + 1) - B (sin(W t) + 1), with A, B written out
// from docs/MODEL.md (A = tau_l / (m l^2), B = tau_r sin(theta_h) / (m l), theta_h = 2 |theta_reset|,
// f1 = f2 = 1 Hz), the clock restarted at each heel strike. The small-angle run differs from it.
TEST(Biped, NonlinearStanceFollowsIndependentRK4) {
  BipedParams p = fig5();
  p.stance = StepModel::nonlinear;
  SimResult r = fig5_run(p);
  ASSERT_GE(r.heel_strikes(), 3);
  using LD = long double;
  const LD g = 9.8L, l = 0.6L, m = 70.0L, tau_l = 2.3L, tau_r = 15.74L, th_h = 0.2L;
  const LD W = 2 * 3.141592653589793238462643383279502884L, phi = -W / 4;
  const LD A = tau_l / (m * l * l), B = tau_r * std::sin(th_h) / (m * l);
  auto acc = [&](LD t, LD th) { return g / l * std::sin(th) + A * (std::sin(W * t + phi) + 1) - B * (std::sin(W * t) + 1); };
  LD th = 0.1L, om = -0.6L, t_seg = 0, t_prev = 0;
  double worst = 0;
  for (size_t i = 0; i < r.t.size(); ++i) {
    LD t_to = static_cast<LD>(r.t[i]) - t_seg;
    int n = static_cast<int>(std::ceil((t_to - t_prev) / 1e-4L));
    LD h = n > 0 ? (t_to - t_prev) / n : 0;
    for (int k = 0; k < n; ++k) {  // classical RK4 on (theta, omega)
      LD t = t_prev + k * h;
      LD k1t = om, k1o = acc(t, th);
      LD k2t = om + h / 2 * k1o, k2o = acc(t + h / 2, th + h / 2 * k1t);
      LD k3t = om + h / 2 * k2o, k3o = acc(t + h / 2, th + h / 2 * k2t);
      LD k4t = om + h * k3o, k4o = acc(t + h, th + h * k3t);
      th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
      om += h / 6 * (k1o + 2 * k2o + 2 * k3o + k4o);
    }
    t_prev = t_to;
    worst = std::max({worst, static_cast<double>(std::fabs(th - r.x[i][0])), static_cast<double>(std::fabs(om - r.x[i][2]))});
    if (i + 1 < r.t.size() && r.t[i + 1] == r.t[i]) {  // heel strike: restart from the reset state
      t_seg = r.t[i];
      t_prev = 0;
      th = r.x[i + 1][0];
      om = r.x[i + 1][2];
    }
  }
  EXPECT_LT(worst, 1e-9);
  // and the flag acts: the small-angle biped's first heel strike is elsewhere
  BipedParams q = fig5();
  SimResult s = fig5_run(q);
  ASSERT_GE(s.heel_strikes(), 1);
  EXPECT_GT(std::fabs(s.events[0].t - r.events[0].t), 1e-6);
}
