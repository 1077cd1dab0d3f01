// Tests of the BVP shooting solvers (fog/bvp.hpp), the verified IP enclosure
// (fog/rigorous/bvp_verified.hpp) and the landscape sweeps.
//
// Independent references used below:
//  * IP: the interval enclosure of the closed form in IntervalMP at 256 bits (MPFI) and in IntervalD,
//    and a long-double RK4 integration of the ODE itself (no closed form).
//  * biped: fog::simulate_biped (the "simulation" helper's dopri5/rkf78 integrator with Brent event
//    location, written independently of the shooting integrator), and central finite differences of
//    the value-only hybrid flow for the dual-number Jacobian through a heel strike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <string>

#include "fog/bvp.hpp"
#include "fog/rigorous/bvp_verified.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/simulate.hpp"
#include "fog/step_map.hpp"

namespace fog {
namespace {

IPParams ip_at(double tau_l, double tau_r) {
  IPParams p;
  p.tau_l = Value::from_double(tau_l);
  p.tau_r = Value::from_double(tau_r);
  p.validate();
  return p;
}

// theta(T) by integrating the IP ODE numerically (classical RK4 in long double, 20000 steps, forcing by
// std::sin in long double): independent of the closed form IPFlow.
double ip_theta_T_by_ode(const IPParams& p, double theta0, double omega0, double T) {
  auto c = ip_constants<double>(p);
  using L = long double;
  const L k2 = c.k2, A = c.A, B = c.B, W1 = c.W1, W2 = c.W2, phi = c.phi;
  auto acc = [&](L th, L t) { return k2 * th + A * (std::sin(W1 * t + phi) + 1) - B * (std::sin(W2 * t) + 1); };
  const int n = 20000;
  const L h = L(T) / n;
  L th = theta0, om = omega0;
  for (int i = 0; i < n; ++i) {
    L t = h * i;
    L k1t = om, k1o = acc(th, t);
    L k2t = om + h / 2 * k1o, k2o = acc(th + h / 2 * k1t, t + h / 2);
    L k3t = om + h / 2 * k2o, k3o = acc(th + h / 2 * k2t, t + h / 2);
    L k4t = om + h * k3o, k4o = acc(th + h * k3t, t + h);
    th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    om += h / 6 * (k1o + 2 * k2o + 2 * k3o + k4o);
  }
  return double(th);
}

// ---------------------------------------------------------------------------------------------
// IP
// ---------------------------------------------------------------------------------------------

TEST(IPBvp, ShootingMatchesClosedFormAndOde) {
  for (double tl : {0.0, 2.0, 5.0, 17.5, 30.0})
    for (double tr : {0.0, 11.0, 35.0, 80.0}) {
      IPParams p = ip_at(tl, tr);
      auto c = ip_constants<double>(p);
      IPBvpResult r = solve_ip_bvp(c, IPBvpSpec{}, NewtonOptions{}, 3.0);  // deliberately poor guess
      ASSERT_EQ(r.status, BvpStatus::converged) << r.reason;
      IPBvpClosed<double> cf = ip_bvp_closed_form(c, 0.0, -0.1, 0.5);
      EXPECT_NEAR(r.omega0, cf.omega0, 1e-12) << tl << " " << tr;
      EXPECT_NEAR(r.omegaT, cf.omegaT, 1e-12);
      EXPECT_NEAR(r.speed_diff, cf.speed_diff, 1e-12);
      EXPECT_LE(r.iterations, 2);  // affine shooting function: one Newton step (plus the check)
      // The found omega(0) meets the boundary condition on an independently integrated trajectory.
      EXPECT_NEAR(ip_theta_T_by_ode(p, 0.0, r.omega0, 0.5), -0.1, 1e-11);
    }
}

TEST(IPBvp, ShootingInsideVerifiedEnclosureAndMultiprecisionOverlap) {
  using rigorous::IntervalD;
  using rigorous::IntervalMP;
  for (double tl : {0.0, 5.0, 30.0})
    for (double tr : {0.0, 35.0, 80.0}) {
      IPParams p = ip_at(tl, tr);
      auto c = ip_constants<double>(p);
      IPBvpResult r = solve_ip_bvp(c, IPBvpSpec{});
      ASSERT_EQ(r.status, BvpStatus::converged);
      rigorous::VerifiedIPBvp v = rigorous::verified_ip_bvp(p, rigorous::VerifiedIPBvpSpec{});
      // verified (omega < 0 on [0, T] proven) unless the solution starts backwards (omega(0) > 0 at
      // tau_l = 0, tau_r = 80), which must then be proven (freezes) and seen by the sampled check too.
      ASSERT_TRUE(v.status == rigorous::BvpVerdict::verified || v.status == rigorous::BvpVerdict::freezes)
          << v.reason;
      EXPECT_EQ(v.status == rigorous::BvpVerdict::freezes, !r.monotone) << tl << " " << tr;
      double w = v.omega0.upper() - v.omega0.lower();
      EXPECT_GT(w, 0.0);
      EXPECT_LT(w, 1e-14);
      // The double solver's error is bounded by its distance to the enclosure plus its width.
      EXPECT_LE(r.omega0, v.omega0.upper() + 1e-12);
      EXPECT_GE(r.omega0, v.omega0.lower() - 1e-12);
      EXPECT_LE(r.speed_diff, v.speed_diff.upper() + 1e-12);
      EXPECT_GE(r.speed_diff, v.speed_diff.lower() - 1e-12);
      // 256-bit MPFI enclosure of the same closed form must overlap the 53-bit one.
      rigorous::ScopedMpPrecision prec(256);
      IPConstants<IntervalMP> cm = ip_constants(ip_raw<IntervalMP>(p));
      IPBvpClosed<IntervalMP> mp = ip_bvp_closed_form(cm, IntervalMP(0), rigorous::enclose_mp(Value("-0.1")),
                                                      rigorous::enclose_mp(Value("0.5")));
      double mlo = rigorous::IV<IntervalMP>::lo_d(mp.omega0), mhi = rigorous::IV<IntervalMP>::hi_d(mp.omega0);
      EXPECT_LE(mlo, v.omega0.upper());
      EXPECT_GE(mhi, v.omega0.lower());
    }
}

TEST(IPBvp, VerifiedSignOfSpeedDifferenceOnParameterBoxes) {
  // Parameter boxes (a 1 N m x 2 N cell at each corner of the default plane): the enclosure covers
  // every tau in the cell, so the sign of the speed difference is proven for the whole cell.
  using rigorous::IntervalD;
  auto box = [](double l0, double l1, double r0, double r1) {
    IPRaw<IntervalD> raw = ip_raw<IntervalD>(IPParams{});
    raw.tau_l = IntervalD(l0, l1);
    raw.tau_r = IntervalD(r0, r1);
    return rigorous::verified_ip_bvp(raw, rigorous::VerifiedIPBvpSpec{});
  };
  rigorous::VerifiedIPBvp loss = box(29, 30, 0, 2);  // high tau_l, low tau_r
  ASSERT_EQ(loss.status, rigorous::BvpVerdict::verified) << loss.reason;
  EXPECT_GT(loss.speed_diff.lower(), 0.0);
  rigorous::VerifiedIPBvp gain = box(0, 1, 60, 62);  // low tau_l, high tau_r
  ASSERT_NE(gain.status, rigorous::BvpVerdict::domain_error) << gain.reason;
  EXPECT_LT(gain.speed_diff.upper(), 0.0);
  // A box straddling the zero contour (tau_l ~ 20.7 at tau_r = 0) cannot decide the sign.
  rigorous::VerifiedIPBvp mid = box(20, 21.5, 0, 1);
  EXPECT_LT(mid.speed_diff.lower(), 0.0);
  EXPECT_GT(mid.speed_diff.upper(), 0.0);
}

TEST(IPBvp, VerifiedDetectsBackwardMotion) {
  // theta(0) = 0, theta(T) = 0.05 (a backward target): omega(0) > 0, so "omega < 0 on [0, T]" is false
  // and the verifier must not report verified.
  rigorous::VerifiedIPBvpSpec s;
  s.theta_T = "0.05";
  rigorous::VerifiedIPBvp v = rigorous::verified_ip_bvp(ip_at(5, 35), s);
  EXPECT_EQ(v.status, rigorous::BvpVerdict::freezes) << v.reason;
  EXPECT_GT(v.omega0.lower(), 0.0);
}

TEST(IPBvp, BadInputIsRejected) {
  auto c = ip_constants<double>(ip_at(5, 35));
  IPBvpSpec s;
  s.theta_T = -0.3;  // below theta_reset: never reached by a stance trajectory
  EXPECT_THROW(solve_ip_bvp(c, s), ParamError);
  s = IPBvpSpec{};
  s.T = 0;
  EXPECT_THROW(solve_ip_bvp(c, s), ParamError);
  s.T = std::nan("");
  EXPECT_THROW(solve_ip_bvp(c, s), ParamError);
  s = IPBvpSpec{};
  s.theta0 = -0.2;
  EXPECT_THROW(solve_ip_bvp(c, s), ParamError);
}

TEST(IPBvp, SpeedDifferenceSignsInTheCornersOfThePlane) {
  // Paper (Figs. 6B, 8B): higher tau_l and lower tau_r lose speed (speed difference > 0).
  // Default plane tau_l in [0, 30], tau_r in [0, 80] (LandscapeGrid).
  LandscapeGrid g;
  auto sd = [](double tl, double tr) {
    return solve_ip_bvp(ip_constants<double>(ip_at(tl, tr)), IPBvpSpec{}).speed_diff;
  };
  EXPECT_GT(sd(g.tau_l_max, g.tau_r_min), 0.0);
  EXPECT_LT(sd(g.tau_l_min, g.tau_r_max), 0.0);
  EXPECT_GT(sd(20, 10), sd(10, 10));  // increasing tau_l loses speed
  EXPECT_LT(sd(10, 40), sd(10, 10));  // increasing tau_r gains speed
}

// ---------------------------------------------------------------------------------------------
// Newton machinery
// ---------------------------------------------------------------------------------------------

TEST(BvpNewton, ReportsSingularJacobianAndNoSolution) {
  ResidualFn f = [](const Eigen::VectorXd& x, Eigen::VectorXd& F, Eigen::MatrixXd* J, std::string&) {
    F[0] = x[0] * x[0] + 1.0;  // no real root; J = 0 at x = 0
    if (J) (*J)(0, 0) = 2 * x[0];
    return true;
  };
  Eigen::VectorXd x0(1);
  x0[0] = 0.0;
  NewtonResult r = newton_solve(f, x0);
  EXPECT_EQ(r.status, BvpStatus::singular_jacobian);
  EXPECT_FALSE(r.reason.empty());
  NewtonOptions o;
  o.nlopt_fallback = true;
  o.lower = Eigen::VectorXd::Constant(1, -2.0);
  o.upper = Eigen::VectorXd::Constant(1, 2.0);
  x0[0] = 1.0;
  r = newton_solve(f, x0, o);
  EXPECT_EQ(r.status, BvpStatus::no_solution) << r.reason;
}

TEST(BvpNewton, FallbackRescuesPoorGuessAndIterationBoundIsReported) {
  // F(x) = atan(x) - 1: plain Newton from x0 = 10 diverges without a safeguard; the line search fixes it.
  ResidualFn f = [](const Eigen::VectorXd& x, Eigen::VectorXd& F, Eigen::MatrixXd* J, std::string&) {
    F[0] = std::atan(x[0]) - 1.0;
    if (J) (*J)(0, 0) = 1.0 / (1.0 + x[0] * x[0]);
    return true;
  };
  Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 10.0);
  NewtonResult r = newton_solve(f, x0);
  ASSERT_EQ(r.status, BvpStatus::converged) << r.reason;
  EXPECT_NEAR(r.x[0], std::tan(1.0), 1e-12);
  NewtonOptions o;
  o.max_iterations = 1;
  r = newton_solve(f, x0, o);
  EXPECT_EQ(r.status, BvpStatus::max_iterations);
}

// ---------------------------------------------------------------------------------------------
// Biped
// ---------------------------------------------------------------------------------------------

BipedParams biped_at(double tau_l, double tau_r) {
  BipedParams p;
  p.ip.tau_l = Value::from_double(tau_l);
  p.ip.tau_r = Value::from_double(tau_r);
  p.validate();
  return p;
}

TEST(BipedBvp, NoStrikeSolutionEqualsIP) {
  // With no heel strike in [0, T] the stance equation is the IP's, so omega1(0) is the IP closed form
  // (up to the RK4 error, ~1e-13).
  BipedParams p = biped_at(2.3, 15.74);
  BipedBvpResult r = solve_biped_bvp(p, BipedBvpSpec{});
  ASSERT_EQ(r.status, BvpStatus::converged) << r.reason;
  EXPECT_TRUE(r.strike_times.empty());
  IPBvpClosed<double> cf = ip_bvp_closed_form(ip_constants<double>(p.ip), 0.0, -0.1, 0.5);
  EXPECT_NEAR(r.omega1_0, cf.omega0, 1e-11);
  EXPECT_NEAR(r.speed_diff, cf.speed_diff, 1e-11);
}

TEST(BipedBvp, HeelStrikeInsideWindowAgainstDirectSimulation) {
  // T = 0.8, theta1(T) = -0.05: besides the no-strike solution (omega1(0) ~ -0.01) there is a solution
  // with one heel strike near t = 0.37 (found by a scan of omega1(0)); start Newton near it.
  BipedParams p = biped_at(2.3, 15.74);
  BipedBvpSpec s;
  s.T = 0.8;
  s.theta1_T = -0.05;
  s.omega1_guess = -0.45;
  BipedBvpResult r = solve_biped_bvp(p, s);
  ASSERT_EQ(r.status, BvpStatus::converged) << r.reason;
  ASSERT_EQ(r.strike_times.size(), 1u);
  EXPECT_GT(r.strike_times[0], 0.0);
  EXPECT_LT(r.strike_times[0], 0.8);
  EXPECT_LT(r.omega1_0, -0.3);
  // Direct simulation from the found initial condition with the independent integrator.
  SimOptions so;
  so.t_end = 0.8;
  so.sample_dt = 0.8;
  so.stop_at_freeze = false;
  SimResult sim = simulate_biped(p, {0.0, -0.1, r.omega1_0, 1.0}, so);
  ASSERT_EQ(sim.heel_strikes(), 1);
  double t_strike = -1;
  for (auto& e : sim.events)
    if (e.kind == "heel_strike") t_strike = e.t;
  EXPECT_NEAR(t_strike, r.strike_times[0], 1e-8);
  ASSERT_EQ(sim.x_final.size(), 4u);
  EXPECT_NEAR(sim.x_final[0], -0.05, 1e-8);  // the boundary condition, met by the simulated trajectory
  EXPECT_NEAR(sim.x_final[2], r.xT[2], 1e-8);
  EXPECT_NEAR(sim.x_final[1], r.xT[1], 1e-8);
  // Refining the shooting integrator changes the solution only at the discretisation level.
  HybridOptions fine;
  fine.h = 2.5e-4;
  BipedBvpResult rf = solve_biped_bvp(p, s, NewtonOptions{}, fine);
  ASSERT_EQ(rf.status, BvpStatus::converged);
  EXPECT_NEAR(rf.omega1_0, r.omega1_0, 1e-10);
}

TEST(BipedBvp, DualJacobianThroughStrikeMatchesFiniteDifferences) {
  // The saltation/jump correction: d theta1(T)/d omega1(0) across a heel strike from the duals
  // (event time by the implicit function theorem) against central differences of the value-only flow.
  // Both hip rules: actual_at_strike takes |theta1 - psi| at the strike (Math<Dual>::abs, the one
  // biped_reset for doubles and duals).
  for (HipAngleRule hr : {HipAngleRule::twice_step, HipAngleRule::actual_at_strike}) {
    BipedParams p = biped_at(2.3, 15.74);
    p.ip.hip_rule = hr;
    auto cd = biped_constants<double>(p);
    auto cu = biped_constants<Dual<double>>(p);
    for (double w : {-0.48, -0.4, -0.3}) {
      using D = Dual<double>;
      auto hd = biped_hybrid_flow(cu, p.ip.clock, {D(0.0), D(-0.1), D(w, 1.0), D(1.0)}, 0.8);
      ASSERT_EQ(hd.status, HybridStatus::ok);
      ASSERT_EQ(hd.strike_times.size(), 1u);
      const double dw = 1e-6;
      auto hp = biped_hybrid_flow(cd, p.ip.clock, {0.0, -0.1, w + dw, 1.0}, 0.8);
      auto hm = biped_hybrid_flow(cd, p.ip.clock, {0.0, -0.1, w - dw, 1.0}, 0.8);
      ASSERT_EQ(hp.strike_times.size(), 1u);
      ASSERT_EQ(hm.strike_times.size(), 1u);
      for (int k = 0; k < 4; ++k) {
        double fd = (hp.x[k] - hm.x[k]) / (2 * dw);
        EXPECT_NEAR(hd.x[k].d, fd, 1e-6 * std::max(1.0, std::fabs(fd))) << "w " << w << " component " << k;
        EXPECT_NEAR(hd.x[k].v, biped_hybrid_flow(cd, p.ip.clock, {0.0, -0.1, w, 1.0}, 0.8).x[k], 1e-15);
      }
    }
  }
}

TEST(Dual, AbsHasTheDerivativeOfTheSign) {
  using D = Dual<double>;
  D a = Math<D>::abs(D(-0.3, 2.0)), b = Math<D>::abs(D(0.25, 2.0)), z = Math<D>::abs(D(0.0, 2.0));
  EXPECT_EQ(a.v, 0.3);
  EXPECT_EQ(a.d, -2.0);
  EXPECT_EQ(b.v, 0.25);
  EXPECT_EQ(b.d, 2.0);
  EXPECT_EQ(z.v, 0.0);
  EXPECT_EQ(z.d, 2.0);  // the right derivative at the kink
}

TEST(BipedBvp, GlobalClockAndTwoUnknowns) {
  BipedParams p = biped_at(2.3, 15.74);
  p.ip.clock = ForcingClock::global;
  BipedBvpSpec s;
  s.T = 0.8;
  s.theta1_T = -0.05;
  s.omega1_guess = -0.45;
  BipedBvpResult r = solve_biped_bvp(p, s);
  ASSERT_EQ(r.status, BvpStatus::converged) << r.reason;
  ASSERT_EQ(r.strike_times.size(), 1u);
  SimOptions so;
  so.t_end = 0.8;
  so.sample_dt = 0.8;
  so.stop_at_freeze = false;
  SimResult sim = simulate_biped(p, {0.0, -0.1, r.omega1_0, 1.0}, so);
  EXPECT_NEAR(sim.x_final[0], -0.05, 1e-8);
  // Two unknowns (omega1(0), omega2(0)) with theta2(T) prescribed too, no strike (T = 0.5).
  BipedBvpSpec s2;
  s2.solve_omega2 = true;
  s2.theta2_T = 0.2;
  p.ip.clock = ForcingClock::per_step;
  BipedBvpResult r2 = solve_biped_bvp(p, s2);
  ASSERT_EQ(r2.status, BvpStatus::converged) << r2.reason;
  SimResult sim2 = simulate_biped(p, {0.0, -0.1, r2.omega1_0, r2.omega2_0}, [] {
    SimOptions o;
    o.t_end = 0.5;
    o.sample_dt = 0.5;
    o.stop_at_freeze = false;
    return o;
  }());
  EXPECT_NEAR(sim2.x_final[0], -0.1, 1e-8);
  EXPECT_NEAR(sim2.x_final[1], 0.2, 1e-8);
}

TEST(BipedBvp, SpeedDifferenceSignsInTheCorners) {
  LandscapeGrid g;
  auto sd = [](double tl, double tr) {
    BipedBvpResult r = solve_biped_bvp(biped_at(tl, tr), BipedBvpSpec{});
    EXPECT_EQ(r.status, BvpStatus::converged);
    return r.speed_diff;
  };
  EXPECT_GT(sd(g.tau_l_max, g.tau_r_min), 0.0);
  EXPECT_LT(sd(g.tau_l_min, g.tau_r_max), 0.0);
}

TEST(BipedBvp, BadInputIsRejected) {
  BipedParams p = biped_at(2.3, 15.74);
  BipedBvpSpec s;
  s.T = -1;
  EXPECT_THROW(solve_biped_bvp(p, s), ParamError);
  s = BipedBvpSpec{};
  s.theta2_0 = std::nan("");
  EXPECT_THROW(solve_biped_bvp(p, s), ParamError);
  s = BipedBvpSpec{};
  HybridOptions h;
  h.h = 0;
  EXPECT_THROW(solve_biped_bvp(p, s, NewtonOptions{}, h), ParamError);
  BipedParams bad = p;
  bad.ip.tau_l = "-1";
  EXPECT_THROW(bad.validate(), ParamError);
}

TEST(BipedBvp, UnreachableTargetFailsCleanly) {
  // max_strikes = 0 forbids any heel strike: with a target only the strike branch reaches from this
  // guess the solver must report a failure with a reason, never a number.
  BipedParams p = biped_at(2.3, 15.74);
  BipedBvpSpec s;
  s.T = 0.8;
  s.theta1_T = -0.05;
  s.omega1_guess = -0.45;
  s.scan_fallback = false;
  HybridOptions h;
  h.max_strikes = 0;
  BipedBvpResult r = solve_biped_bvp(p, s, NewtonOptions{}, h);
  EXPECT_NE(r.status, BvpStatus::converged);
  EXPECT_FALSE(r.reason.empty());
}

// ---------------------------------------------------------------------------------------------
// Landscapes
// ---------------------------------------------------------------------------------------------

TEST(BvpLandscape, SweepIsDeterministicAcrossThreadsAndHasNoNaN) {
  for (LandscapeModel m : {LandscapeModel::ip, LandscapeModel::biped}) {
    LandscapeJob j;
    j.model = m;
    j.grid.n_tau_l = 5;
    j.grid.n_tau_r = 4;
    sweep::SweepSpec s = speed_diff_sweep(j);
    s.progress = false;
    s.threads = 1;
    std::string a = sweep::run_sweep_to_string(s);
    s.threads = 2;
    std::string b = sweep::run_sweep_to_string(s);
    EXPECT_EQ(a, b);
    EXPECT_EQ(a.find("nan"), std::string::npos);
    EXPECT_NE(a.find("tau_ranges_reading"), std::string::npos);
  }
}

TEST(BvpLandscape, IPWalkingTimeMatchesStepMapAndCorners) {
  // per_step clock, closed-form simulation vs iterating the step map from the same state
  // (theta0 = -theta_reset = 0.1, omega0 = -1): the walking time is the sum of the reset times
  // that end inside the window.
  WalkingTimeSpec w;
  for (auto [tl, tr] : {std::pair{2.0, 11.0}, std::pair{10.0, 10.0}, std::pair{0.0, 80.0}}) {
    std::string row = ip_walking_time_row(IPParams{}, w, tl, tr);
    double wt = std::stod(row.substr(row.find(',') + 1));
    Orbit o = iterate(ip_constants<double>(ip_at(tl, tr)), -1.0, 100000);
    double sum = 0;
    for (double T : o.T) {
      if (sum + T > w.window) break;
      sum += T;
    }
    EXPECT_NEAR(wt, sum, 1e-8) << tl << " " << tr << " " << row;
  }
  auto wt_of = [&](double tl, double tr) {
    std::string row = ip_walking_time_row(IPParams{}, w, tl, tr);
    return std::stod(row.substr(row.find(',') + 1));
  };
  EXPECT_GT(wt_of(0, 80), 9.0);   // strong push-off, no braking: walks through the window
  EXPECT_LT(wt_of(30, 0), 5.0);   // strong braking, no push-off: freezes early
}

// ---------------------------------------------------------------------------------------------
// Command line (skipped when the fog binary has not been built)
// ---------------------------------------------------------------------------------------------

struct CmdRun {
  int rc;
  std::string out;
};
CmdRun run_fog(const std::string& args) {
  std::string cmd = std::string(FOG_BIN_DIR) + "/fog " + args + " 2>&1";
  CmdRun r{-1, ""};
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) r.out.append(buf, n);
  int st = pclose(f);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

TEST(BvpCli, CommandsAndBadInput) {
  std::FILE* f = std::fopen((std::string(FOG_BIN_DIR) + "/fog").c_str(), "r");
  if (!f) FAIL() << "fog not built (the test needs build/bin/fog)";
  std::fclose(f);
  CmdRun r = run_fog("bvp --json --verified --tau-l 2 --tau-r 11");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("\"speed_diff\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"status\": \"verified\""), std::string::npos) << r.out;
  r = run_fog("bvp --model biped --T 0.8 --theta-T -0.05 --omega1-guess -0.45 --json");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("\"strike_times\": [0.36"), std::string::npos) << r.out;
  for (const char* bad : {"bvp --theta-T -0.3", "bvp --T 0", "bvp --tau-l -1", "bvp --model biped --verified",
                          "bvp --model biped --rk-step 1", "speed-diff --tau-l-min 5 --tau-l-max 1 -q",
                          "speed-diff --n-tau-l 0 -q", "walking-time --x0 1,2 -q", "speed-diff --shard 3/2 -q"}) {
    r = run_fog(bad);
    EXPECT_EQ(r.rc, 2) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("error"), std::string::npos) << bad << ": " << r.out;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << bad;
  }
  r = run_fog("speed-diff --model biped --n-tau-l 3 --n-tau-r 2 -q -o -");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  EXPECT_NE(r.out.find("index,tau_l,tau_r,status"), std::string::npos);
}

}  // namespace
}  // namespace fog
