// Tests of fog::simulate_* (hybrid time-domain simulation).
//
// Independent references: the numerical integrator (odeint dopri5 + RKF78 event location) and the
// closed-form flow (IPFlow + monotone-piece event search) are two different computations of the
// same IP trajectory and must agree; the per_step closed form must reproduce the step map
// fog::iterate (a third, separate implementation: incremental recurrences + bracketed Newton).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "fog/simulate.hpp"
#include "fog/step_map.hpp"

using namespace fog;

namespace {

int multiplier() {
  const char* s = std::getenv("FOG_TEST_MULTIPLIER");
  int m = s ? std::atoi(s) : 1;
  return m > 0 ? m : 1;
}

IPParams random_ip(std::mt19937_64& rng, ForcingClock clock) {
  std::uniform_real_distribution<double> tl(0, 6), tr(0, 50), ph(-2 * M_PI, 0), mm(50, 90);
  IPParams p;
  p.tau_l = Value::from_double(tl(rng));
  p.tau_r = Value::from_double(tr(rng));
  p.phi = Value::from_double(ph(rng));
  p.m = Value::from_double(mm(rng));
  p.clock = clock;
  return p;
}

double max_state_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}

void expect_same_run(const SimResult& a, const SimResult& b, double tol, const std::string& what) {
  ASSERT_EQ(a.events.size(), b.events.size()) << what;
  EXPECT_EQ(a.end, b.end) << what;
  for (size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].kind, b.events[i].kind) << what << " event " << i;
    EXPECT_NEAR(a.events[i].t, b.events[i].t, tol) << what << " event " << i;
    EXPECT_LE(max_state_diff(a.events[i].before, b.events[i].before), tol) << what << " event " << i;
    EXPECT_LE(max_state_diff(a.events[i].after, b.events[i].after), tol) << what << " event " << i;
  }
  ASSERT_EQ(a.t.size(), b.t.size()) << what;
  double worst = 0;
  for (size_t i = 0; i < a.t.size(); ++i) {
    EXPECT_NEAR(a.t[i], b.t[i], tol) << what << " sample " << i;
    worst = std::max(worst, max_state_diff(a.x[i], b.x[i]));
  }
  EXPECT_LE(worst, tol) << what;
  EXPECT_NEAR(a.walking_time, b.walking_time, tol) << what;
}

}  // namespace

// Integrator vs closed form on random parameters, both forcing clocks. With rtol = 1e-12 the
// observed agreement is ~1e-11 (events and samples); the test demands 1e-9.
TEST(Simulate, IntegratorMatchesClosedFormRandom) {
  std::mt19937_64 rng(20201);
  std::uniform_real_distribution<double> wd(-1.3, -0.3);
  SimOptions o;
  o.t_end = 3;
  o.sample_dt = 0.01;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  int n = 12 * multiplier(), with_events = 0;
  for (int i = 0; i < n; ++i) {
    for (ForcingClock clock : {ForcingClock::per_step, ForcingClock::global}) {
      IPParams p = random_ip(rng, clock);
      double w = wd(rng);
      SimResult a = simulate_ip(p, 0.1, w, o);
      SimResult b = simulate_ip_closed_form(p, 0.1, w, o);
      with_events += !a.events.empty();
      expect_same_run(a, b, 1e-9, "case " + std::to_string(i) + " clock " + to_string(clock));
    }
  }
  EXPECT_GT(with_events, n / 2);  // the comparison exercised events, not just free flight
}

// Fig. 7 parameters over 25 s: many steps and a freeze; the two methods must agree on the number
// of steps, the freeze time and the walking time (chaotic amplification stays below 1e-7 here).
TEST(Simulate, IntegratorMatchesClosedFormFig7AllReadings) {
  for (ForcingClock clock : {ForcingClock::per_step, ForcingClock::global})
    for (ResetFactor rf : {ResetFactor::hip_angle, ResetFactor::strike_angle}) {
      IPParams p;
      p.tau_l = "2";
      p.tau_r = "11";
      p.phi = "-pi/2";
      p.clock = clock;
      SimOptions o;
      o.t_end = 25;
      o.rtol = 1e-12;
      o.atol = 1e-14;
      o.store_samples = false;
      o.reset_factor = rf;
      SimResult a = simulate_ip(p, 0.1, -1.0, o);
      SimResult b = simulate_ip_closed_form(p, 0.1, -1.0, o);
      std::string what = to_string(clock) + "/" + to_string(rf);
      ASSERT_EQ(a.heel_strikes(), b.heel_strikes()) << what;
      EXPECT_EQ(a.end, b.end) << what;
      EXPECT_NEAR(a.walking_time, b.walking_time, 1e-7) << what;
      EXPECT_NEAR(a.t_final, b.t_final, 1e-7) << what;
    }
}

// The closed form with the per_step clock, started at theta0 = -theta_reset, is the step map.
TEST(Simulate, ClosedFormPerStepReproducesStepMap) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> wd(-1.2, -0.3);
  int n = 30 * multiplier(), freezes = 0;
  for (int i = 0; i < n; ++i) {
    IPParams p = random_ip(rng, ForcingClock::per_step);
    double w0 = wd(rng);
    auto c = ip_constants<double>(p);
    Orbit orb = iterate(c, w0, 20);
    if (orb.end == OrbitEnd::no_event) continue;
    double total = orb.walking_time() + (orb.end == OrbitEnd::freeze ? orb.t_freeze : 0.0);
    SimOptions o;
    o.t_end = total + 1.0;
    o.max_events = 20;
    o.store_samples = false;
    SimResult r = simulate_ip_closed_form(p, -c.theta_reset, w0, o);
    ASSERT_EQ(size_t(r.heel_strikes()), orb.T.size()) << "case " << i;
    double t_prev = 0;
    for (size_t k = 0; k < orb.T.size(); ++k) {
      EXPECT_NEAR(r.events[k].t - t_prev, orb.T[k], 1e-11 * (1 + r.events[k].t)) << "case " << i << " step " << k;
      EXPECT_NEAR(r.events[k].after[1], orb.w[k + 1], 1e-11) << "case " << i << " step " << k;
      t_prev = r.events[k].t;
    }
    if (orb.end == OrbitEnd::freeze) {
      ++freezes;
      EXPECT_EQ(r.end, SimEnd::freeze) << "case " << i;
      EXPECT_NEAR(r.t_final - r.walking_time, orb.t_freeze, 1e-9) << "case " << i;
      EXPECT_NEAR(r.x_final[1], 0.0, 1e-12) << "case " << i;
    } else {
      EXPECT_EQ(r.end, SimEnd::max_events) << "case " << i;
    }
  }
  EXPECT_GT(freezes, 0);
}

// The sin(theta) stance equation: the odeint simulation (dopri5 + event location) against the
// nonlinear step map (a Taylor method with its own crossing search, fog::step with
// StepModel::nonlinear): the same step times and speeds, two different integrators.
TEST(Simulate, NonlinearStanceReproducesNonlinearStepMap) {
  std::mt19937_64 rng(78);
  std::uniform_real_distribution<double> wd(-1.2, -0.3);
  StepOptions so;
  so.model = StepModel::nonlinear;
  int n = 10 * multiplier(), compared = 0, differ = 0;
  for (int i = 0; i < n; ++i) {
    IPParams p = random_ip(rng, ForcingClock::per_step);
    double w0 = wd(rng);
    auto c = ip_constants<double>(p);
    Orbit orb = iterate(c, w0, 8, so);
    if (orb.end == OrbitEnd::no_event) continue;
    SimOptions o;
    o.t_end = orb.walking_time() + (orb.end == OrbitEnd::freeze ? orb.t_freeze : 0.0) + 1.0;
    o.max_events = 8;
    o.store_samples = false;
    o.rtol = 1e-12;
    o.atol = 1e-14;
    o.stance = StepModel::nonlinear;
    SimResult r = simulate_ip(p, -c.theta_reset, w0, o);
    ASSERT_EQ(size_t(r.heel_strikes()), orb.T.size()) << "case " << i;
    double t_prev = 0;
    for (size_t k = 0; k < orb.T.size(); ++k, ++compared) {
      EXPECT_NEAR(r.events[k].t - t_prev, orb.T[k], 1e-8 * (1 + r.events[k].t)) << "case " << i << " step " << k;
      EXPECT_NEAR(r.events[k].after[1], orb.w[k + 1], 1e-8) << "case " << i << " step " << k;
      t_prev = r.events[k].t;
    }
    Orbit lin = iterate(c, w0, 8);
    if (!orb.T.empty() && !lin.T.empty() && std::fabs(lin.T[0] - orb.T[0]) > 1e-6) ++differ;
  }
  EXPECT_GT(compared, 10);
  EXPECT_GT(differ, 0);  // the two stance equations are not the same map
}

TEST(Simulate, SamplesEventsAndEndReasons) {
  IPParams p;  // defaults: tau_l = 5, tau_r = 35, phi = -pi/2
  SimOptions o;
  o.t_end = 2;
  o.sample_dt = 0.1;
  for (int meth = 0; meth < 2; ++meth) {
    SimResult r = meth ? simulate_ip_closed_form(p, 0.1, -0.42, o) : simulate_ip(p, 0.1, -0.42, o);
    EXPECT_EQ(r.end, SimEnd::time_limit);
    ASSERT_GT(r.heel_strikes(), 0);
    EXPECT_DOUBLE_EQ(r.walking_time, r.events.back().t);
    // every grid time 0, 0.1, ..., 2 appears; event times appear twice (before/after)
    int grid = 0;
    for (size_t i = 0; i < r.t.size(); ++i) {
      double k = r.t[i] / o.sample_dt;
      if (std::fabs(k - std::round(k)) < 1e-9) ++grid;
      if (i) {
        EXPECT_GE(r.t[i], r.t[i - 1]);
      }
    }
    EXPECT_GE(grid, 21);
    for (auto& e : r.events) {
      int rows = 0;
      for (double t : r.t) rows += (t == e.t);
      EXPECT_EQ(rows, 2) << "event at " << e.t;
    }
    for (auto& e : r.events) {
      EXPECT_NEAR(e.before[0], p.theta_reset.approx(), 1e-12);
      EXPECT_NEAR(e.after[0], -p.theta_reset.approx(), 1e-12);
      EXPECT_NEAR(e.after[1], e.before[1] * std::cos(0.2), 1e-15);
    }
    EXPECT_DOUBLE_EQ(r.t.back(), 2.0);
  }
  // max_events
  o.max_events = 2;
  SimResult r = simulate_ip(p, 0.1, -0.42, o);
  EXPECT_EQ(r.end, SimEnd::max_events);
  EXPECT_EQ(r.heel_strikes(), 2);
  // freeze: slow start with strong braking
  IPParams q;
  q.tau_l = "6";
  q.tau_r = "5";
  o.max_events = 100;
  for (int meth = 0; meth < 2; ++meth) {
    SimResult f = meth ? simulate_ip_closed_form(q, 0.1, -0.3, o) : simulate_ip(q, 0.1, -0.3, o);
    EXPECT_EQ(f.end, SimEnd::freeze);
    EXPECT_EQ(f.heel_strikes(), 0);
    EXPECT_EQ(f.walking_time, 0.0);
    ASSERT_EQ(f.events.size(), 1u);
    EXPECT_EQ(f.events[0].kind, "freeze");
    EXPECT_NEAR(f.x_final[1], 0.0, 1e-10);
    EXPECT_GT(f.x_final[0], q.theta_reset.approx());
  }
}

// stop_at_freeze = false: both methods record the freeze and keep going with the same clock.
TEST(Simulate, ContinueAfterFreeze) {
  IPParams q;
  q.tau_l = "6";
  q.tau_r = "5";
  SimOptions o;
  o.t_end = 1.5;
  o.stop_at_freeze = false;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  for (ForcingClock ck : {ForcingClock::per_step, ForcingClock::global}) {
    q.clock = ck;
    SimResult a = simulate_ip(q, 0.1, -0.3, o), b = simulate_ip_closed_form(q, 0.1, -0.3, o);
    ASSERT_GE(a.events.size(), 1u);
    EXPECT_EQ(a.events[0].kind, "freeze");
    EXPECT_EQ(a.end, SimEnd::time_limit);
    expect_same_run(a, b, 1e-9, "continue " + to_string(ck));
  }
}

TEST(Simulate, BadOptionsAreParamErrors) {
  IPParams p;
  SimOptions o;
  o.t_end = 0;
  EXPECT_THROW(simulate_ip(p, 0.1, -0.4, o), ParamError);
  o.t_end = 1;
  o.sample_dt = 2;
  EXPECT_THROW(simulate_ip_closed_form(p, 0.1, -0.4, o), ParamError);
  o.sample_dt = 0;
  EXPECT_THROW(simulate_ip(p, 0.1, -0.4, o), ParamError);
  o.sample_dt = 0.01;
  EXPECT_THROW(simulate_ip(p, NAN, -0.4, o), ParamError);
  EXPECT_THROW(simulate_ip_closed_form(p, 0.1, INFINITY, o), ParamError);
  BipedParams bp;
  EXPECT_THROW(simulate_biped(bp, {0.1, -0.1, NAN, 1}, o), ParamError);
  o.max_steps = 5;
  EXPECT_THROW(simulate_ip(p, 0.1, -0.4, o), SimError);  // step bound reported, not a hang
  try {
    o.t_end = -1;
    validate(o);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.name(), "t-end");
  }
}

// A pendulum pushed backwards (omega0 > 0, freeze not armed) falls over: SimEnd::diverged.
TEST(Simulate, DivergenceIsReported) {
  IPParams p;
  SimOptions o;
  o.t_end = 10;
  o.max_abs_state = 10;
  SimResult a = simulate_ip(p, 0.1, 2.0, o), b = simulate_ip_closed_form(p, 0.1, 2.0, o);
  EXPECT_EQ(a.end, SimEnd::diverged);
  EXPECT_EQ(b.end, SimEnd::diverged);
  EXPECT_LT(a.t_final, 10);
}

// Steps where theta dips below theta_reset and comes back above it later (strong braking,
// tau_l in [10, 40]): theta = theta_reset has several roots; both simulation methods must stop at
// the FIRST one, which fog::step (a separate first-crossing search) also returns.
TEST(Simulate, FirstCrossingWithLaterRoots) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0, 1);
  int cases = 0;
  for (int i = 0; i < 3000 && cases < 10 * multiplier(); ++i) {
    IPParams p;
    p.tau_l = Value::from_double(10 + 30 * u(rng));
    p.tau_r = Value::from_double(20 * u(rng));
    p.phi = Value::from_double(-2 * M_PI * u(rng));
    p.theta_reset = Value::from_double(-0.03 - 0.2 * u(rng));
    double w = -0.1 - 1.1 * u(rng);
    auto c = ip_constants<double>(p);
    StepResult s = step(c, w);
    if (s.status != StepStatus::step) continue;
    IPFlow<double> fl(c, -c.theta_reset, w, 0.0);
    bool later = false;
    for (double t = s.T + 1e-3; t < s.T + 2 && !later; t += 1e-3) later = fl.at(t).theta > c.theta_reset;
    if (!later) continue;
    ++cases;
    SimOptions o;
    o.t_end = s.T + 2;
    o.max_events = 1;
    o.store_samples = false;
    o.rtol = 1e-12;
    o.atol = 1e-14;
    SimResult a = simulate_ip_closed_form(p, -c.theta_reset, w, o), b = simulate_ip(p, -c.theta_reset, w, o);
    ASSERT_FALSE(a.events.empty());
    ASSERT_FALSE(b.events.empty());
    EXPECT_EQ(a.events[0].kind, "heel_strike") << "case " << i;
    EXPECT_EQ(b.events[0].kind, "heel_strike") << "case " << i;
    EXPECT_NEAR(a.events[0].t, s.T, 1e-11) << "case " << i;
    EXPECT_NEAR(b.events[0].t, s.T, 1e-9) << "case " << i;
  }
  EXPECT_GE(cases, 5);
}
