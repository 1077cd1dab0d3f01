// Tests of the closed-form IP flow (IPFlow), its partial derivatives and the double step map.
//
// Independent references used here:
//  * a numerical integrator (odeint runge_kutta_fehlberg78, tolerances 1e-14) for the flow;
//  * central finite differences for every derivative;
//  * a brute-force scan of the closed form on a fine grid (1e-5 s) plus bisection for the first
//    event of a step (the step map uses a 0.02 s grid with incremental recurrences, extremum
//    splitting and bracketed Newton: a different algorithm).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

#include "fog/ip_model.hpp"
#include "fog/step_map.hpp"

using namespace fog;

namespace {

int multiplier() {
  const char* s = std::getenv("FOG_TEST_MULTIPLIER");
  int m = s ? std::atoi(s) : 1;
  return m > 0 ? m : 1;
}

IPParams random_params(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> tl(0, 8), tr(0, 60), ph(-2 * M_PI, 0), mm(40, 100), th(-0.2, -0.03);
  IPParams p;
  p.tau_l = Value::from_double(tl(rng));
  p.tau_r = Value::from_double(tr(rng));
  p.phi = Value::from_double(ph(rng));
  p.m = Value::from_double(mm(rng));
  p.theta_reset = Value::from_double(th(rng));
  return p;
}

// Brute-force first event of a step from (-theta_reset, w) at clock 0: the first grid point with
// theta <= theta_reset (strike) or omega >= 0 (freeze), refined by bisection on that cell.
struct Brute {
  StepStatus status = StepStatus::no_event;
  double t = 0;
};
Brute brute_first_event(const IPConstants<double>& c, double w, double dt = 1e-5, double t_max = 30) {
  IPFlow<double> fl(c, -c.theta_reset, w, 0.0);
  auto g_s = [&](double t) { return fl.at(t).theta - c.theta_reset; };
  auto g_f = [&](double t) { return -fl.at(t).omega; };
  auto bisect = [](auto g, double lo, double hi) {
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
      double mid = 0.5 * (lo + hi);
      (g(mid) > 0 ? lo : hi) = mid;
    }
    return hi;
  };
  Brute b;
  long n = long(t_max / dt);
  for (long i = 1; i <= n; ++i) {
    double t0 = (i - 1) * dt, t1 = i * dt;
    bool s = g_s(t1) <= 0, f = g_f(t1) <= 0;
    if (!s && !f) continue;
    double ts = s ? bisect(g_s, t0, t1) : 1e300, tf = f ? bisect(g_f, t0, t1) : 1e300;
    b.status = ts <= tf ? StepStatus::step : StepStatus::freeze;
    b.t = std::min(ts, tf);
    return b;
  }
  return b;
}

}  // namespace

// IPFlow against an 8th-order integrator (agreement required: 1e-12 relative) of theta' = omega, omega' = k^2 theta + Gamma(t0 + t).
TEST(Flow, ClosedFormMatchesIntegrator) {
  namespace ode = boost::numeric::odeint;
  using State = std::array<double, 2>;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> th(-0.3, 0.3), om(-2, 1), t0d(0, 20), td(0.05, 1.5);
  double worst = 0;
  for (int i = 0; i < 40 * multiplier(); ++i) {
    IPParams p = random_params(rng);
    auto c = ip_constants<double>(p);
    double th0 = th(rng), om0 = om(rng), t0 = t0d(rng), T = td(rng);
    IPFlow<double> fl(c, th0, om0, t0);
    State x = {th0, om0};
    auto rhs = [&](const State& s, State& d, double t) {
      d[0] = s[1];
      d[1] = c.k2 * s[0] + ip_forcing(c, t0 + t);
    };
    ode::integrate_adaptive(ode::make_controlled(1e-15, 1e-14, ode::runge_kutta_fehlberg78<State>()), rhs, x, 0.0, T,
                            1e-3);
    FlowState<double> s = fl.at(T);
    double scale = 1 + std::fabs(s.theta) + std::fabs(s.omega);
    double e = std::max(std::fabs(s.theta - x[0]), std::fabs(s.omega - x[1])) / scale;
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-12) << "case " << i;  // observed worst ~1e-14
    // alpha is the vector field's omega' at T
    EXPECT_NEAR(s.alpha, c.k2 * s.theta + ip_forcing(c, t0 + T), 1e-11 * scale);
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", worst);
  RecordProperty("worst_relative_error", buf);
}

// Partial derivatives of IPFlow against central differences. The flow is affine in (theta0,
// omega0, A, B), so differences are exact up to rounding there; phi needs h^2 control.
TEST(Flow, PartialDerivativesMatchCentralDifferences) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> th(-0.2, 0.2), om(-1.5, 0), t0d(0, 5), td(0.05, 1.2);
  for (int i = 0; i < 40 * multiplier(); ++i) {
    IPParams p = random_params(rng);
    auto c = ip_constants<double>(p);
    double th0 = th(rng), om0 = om(rng), t0 = t0d(rng), t = td(rng);
    IPFlow<double> fl(c, th0, om0, t0);
    FlowState<double> s = fl.at(t);
    double dth, dom;
    const double h = 1e-5;
    auto diff = [&](const IPFlow<double>& plus, const IPFlow<double>& minus, double& a, double& b) {
      FlowState<double> sp = plus.at(t), sm = minus.at(t);
      a = (sp.theta - sm.theta) / (2 * h);
      b = (sp.omega - sm.omega) / (2 * h);
    };
    double a, b;
    IPFlow<double>::d_omega0(c, s, dth, dom);
    diff(IPFlow<double>(c, th0, om0 + h, t0), IPFlow<double>(c, th0, om0 - h, t0), a, b);
    EXPECT_NEAR(dth, a, 1e-8 * (1 + std::fabs(a)));
    EXPECT_NEAR(dom, b, 1e-8 * (1 + std::fabs(b)));
    IPFlow<double>::d_theta0(c, s, dth, dom);
    diff(IPFlow<double>(c, th0 + h, om0, t0), IPFlow<double>(c, th0 - h, om0, t0), a, b);
    EXPECT_NEAR(dth, a, 1e-8 * (1 + std::fabs(a)));
    EXPECT_NEAR(dom, b, 1e-8 * (1 + std::fabs(b)));

    double thA, omA, thB, omB, thP, omP;
    fl.d_forcing(t, s, thA, omA, thB, omB, thP, omP);
    auto shifted = [&](double dA, double dB, double dphi) {
      IPConstants<double> c2 = c;
      c2.A += dA;
      c2.B += dB;
      c2.c = c2.A - c2.B;
      c2.phi += dphi;
      return IPFlow<double>(c2, th0, om0, t0);
    };
    diff(shifted(h, 0, 0), shifted(-h, 0, 0), a, b);
    EXPECT_NEAR(thA, a, 1e-8 * (1 + std::fabs(a))) << "d/dA case " << i;
    EXPECT_NEAR(omA, b, 1e-8 * (1 + std::fabs(b))) << "d/dA case " << i;
    diff(shifted(0, h, 0), shifted(0, -h, 0), a, b);
    EXPECT_NEAR(thB, a, 1e-8 * (1 + std::fabs(a))) << "d/dB case " << i;
    EXPECT_NEAR(omB, b, 1e-8 * (1 + std::fabs(b))) << "d/dB case " << i;
    diff(shifted(0, 0, h), shifted(0, 0, -h), a, b);
    EXPECT_NEAR(thP, a, 1e-8 * (1 + std::fabs(a))) << "d/dphi case " << i;
    EXPECT_NEAR(omP, b, 1e-8 * (1 + std::fabs(b))) << "d/dphi case " << i;
  }
}

// f'(w) and T'(w) returned by fog::step against central differences of fog::step itself.
TEST(Flow, StepDerivativesMatchCentralDifferences) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wd(-1.5, -0.2);
  int checked = 0;
  for (int i = 0; i < 200 * multiplier() && checked < 60 * multiplier(); ++i) {
    IPParams p = random_params(rng);
    auto c = ip_constants<double>(p);
    double w = wd(rng);
    const double h = 1e-6;
    StepResult r = step(c, w), rp = step(c, w + h), rm = step(c, w - h);
    if (r.status != StepStatus::step || rp.status != StepStatus::step || rm.status != StepStatus::step) continue;
    double dT = (rp.T - rm.T) / (2 * h), df = (rp.w_next - rm.w_next) / (2 * h);
    // skip points where T jumps between neighbours (first crossing changes branch)
    if (std::fabs(rp.T - rm.T) > 1e-2) continue;
    ++checked;
    EXPECT_NEAR(r.dT_dw, dT, 1e-5 * (1 + std::fabs(dT))) << "case " << i << " w " << w;
    EXPECT_NEAR(r.df_dw, df, 1e-5 * (1 + std::fabs(df))) << "case " << i << " w " << w;
  }
  EXPECT_GE(checked, 30);
}

// fog::step's first event (status and time) against the brute-force scan on random parameters.
TEST(Flow, StepFindsFirstEventRandom) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> wd(-1.5, -0.05);
  int steps = 0, freezes = 0;
  for (int i = 0; i < 150 * multiplier(); ++i) {
    IPParams p = random_params(rng);
    auto c = ip_constants<double>(p);
    double w = wd(rng);
    StepResult r = step(c, w);
    Brute b = brute_first_event(c, w);
    if (b.status == StepStatus::no_event) continue;
    ASSERT_EQ(r.status, b.status) << "case " << i << " w " << w;
    if (r.status == StepStatus::step) {
      ++steps;
      EXPECT_NEAR(r.T, b.t, 1e-9) << "case " << i;
    } else {
      ++freezes;
      EXPECT_NEAR(r.t_freeze, b.t, 1e-7) << "case " << i;  // omega's zero is flat near a touch
    }
  }
  EXPECT_GT(steps, 20);
  EXPECT_GT(freezes, 20);
}

// Cases constructed at the freezing boundary: bisection in w (in the test) locates w* where the
// outcome switches between "step" and "freeze" - there theta's minimum touches theta_reset just
// as omega reaches 0 (or omega's maximum touches 0). Just either side, theta dips below theta_reset
// by a tiny amount before turning back, or stops just above it: fog::step must match the
// brute-force scan on both sides.
TEST(Flow, StepFirstCrossingNearFreezingBoundary) {
  std::mt19937_64 rng(5);
  int boundaries = 0;
  for (int i = 0; i < 60 * multiplier() && boundaries < 15 * multiplier(); ++i) {
    IPParams p = random_params(rng);
    auto c = ip_constants<double>(p);
    // coarse scan for a status change
    double w_prev = -1.5;
    StepStatus s_prev = step(c, w_prev).status;
    double lo = 0, hi = 0;
    bool found = false;
    for (double w = -1.49; w < -0.05 && !found; w += 0.01) {
      StepStatus s = step(c, w).status;
      if (s != s_prev && s != StepStatus::no_event && s_prev != StepStatus::no_event) {
        lo = w_prev;
        hi = w;
        found = true;
      }
      w_prev = w;
      s_prev = s;
    }
    if (!found) continue;
    StepStatus s_lo = step(c, lo).status;
    for (int it = 0; it < 60; ++it) {
      double mid = 0.5 * (lo + hi);
      (step(c, mid).status == s_lo ? lo : hi) = mid;
    }
    ++boundaries;
    for (double d : {1e-7, 1e-6, 1e-5, 1e-4}) {
      for (double w : {lo - d, hi + d}) {
        StepResult r = step(c, w);
        Brute b = brute_first_event(c, w, 1e-5);
        ASSERT_EQ(r.status, b.status) << "case " << i << " w " << w << " (boundary " << lo << ")";
        if (r.status == StepStatus::step) {
          EXPECT_NEAR(r.T, b.t, 1e-9) << "case " << i << " w " << w;
          // the step must be a FIRST crossing: omega < 0 on [0, T] on a fine grid
          IPFlow<double> fl(c, -c.theta_reset, w, 0.0);
          for (int k = 1; k < 2000; ++k) ASSERT_LT(fl.at(r.T * k / 2000.0).omega, 0.0);
        } else {
          EXPECT_NEAR(r.t_freeze, b.t, 1e-6) << "case " << i << " w " << w;
          EXPECT_GT(r.theta_freeze, c.theta_reset);
        }
      }
    }
  }
  EXPECT_GE(boundaries, 5);
}

// The other kind of freezing boundary, constructed by bisection in theta_reset (at fixed w): the
// minimum of theta (where omega turns positive) touches theta_reset. On the step side theta dips
// below theta_reset and comes back above it, so theta = theta_reset has a LATER root that a bare
// Newton iteration (the paper's Eq. 39) may converge to; the first one is required.
TEST(Flow, StepFirstCrossingWhenThetaTouchesReset) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> wd(-1.2, -0.1);
  int touches = 0, later_roots = 0;
  for (int i = 0; i < 300 * multiplier() && touches < 8 * multiplier(); ++i) {
    // a turning point (omega = 0) at theta = theta_reset < 0 needs a braking forcing
    // Gamma > -k^2 theta_reset, i.e. a strong leading-leg torque: tau_l in [10, 40]
    IPParams p = random_params(rng);
    p.tau_l = Value::from_double(10 + 30 * std::uniform_real_distribution<double>(0, 1)(rng));
    p.tau_r = Value::from_double(20 * std::uniform_real_distribution<double>(0, 1)(rng));
    p.hip_rule = HipAngleRule::fixed;  // keep the push-off geometry fixed while theta_reset varies
    p.theta_h = "0.2";
    double w = wd(rng);
    auto consts = [&](double thr) {
      IPParams q = p;
      q.theta_reset = Value::from_double(thr);
      return ip_constants<double>(q);
    };
    double prev = -0.3;
    StepStatus s_prev = step(consts(prev), w).status;
    double lo = 0, hi = 0;
    bool found = false;
    for (double thr = -0.295; thr < -0.02 && !found; thr += 0.005) {
      StepStatus s = step(consts(thr), w).status;
      if (s != s_prev && s != StepStatus::no_event && s_prev != StepStatus::no_event) {
        lo = prev;
        hi = thr;
        found = true;
      }
      prev = thr;
      s_prev = s;
    }
    if (!found) continue;
    StepStatus s_lo = step(consts(lo), w).status;
    for (int it = 0; it < 60; ++it) {
      double mid = 0.5 * (lo + hi);
      (step(consts(mid), w).status == s_lo ? lo : hi) = mid;
    }
    double thr_freeze = s_lo == StepStatus::freeze ? lo : hi;
    StepResult rf = step(consts(thr_freeze), w);
    if (rf.status != StepStatus::freeze || rf.theta_freeze - consts(thr_freeze).theta_reset > 1e-6) continue;  // omega-touch kind
    ++touches;
    for (double d : {1e-6, 1e-5, 1e-4}) {
      for (double thr : {lo - d, hi + d}) {
        auto c = consts(thr);
        StepResult r = step(c, w);
        Brute b = brute_first_event(c, w, 1e-5);
        ASSERT_EQ(r.status, b.status) << "case " << i << " theta_reset " << thr;
        if (r.status == StepStatus::step) {
          EXPECT_NEAR(r.T, b.t, 1e-9) << "case " << i << " theta_reset " << thr;
          IPFlow<double> fl(c, -c.theta_reset, w, 0.0);
          for (double t = r.T + 1e-4; t < r.T + 3; t += 1e-4)
            if (fl.at(t).theta > c.theta_reset) {
              ++later_roots;
              break;
            }
        } else {
          EXPECT_NEAR(r.t_freeze, b.t, 1e-6) << "case " << i << " theta_reset " << thr;
          EXPECT_GT(r.theta_freeze, c.theta_reset);
        }
      }
    }
  }
  EXPECT_GE(touches, 3);
  EXPECT_GT(later_roots, 0);  // multi-root cases were really constructed and the first root taken
}
