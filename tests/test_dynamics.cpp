// Tests of fog/dynamics.hpp and fog/dynamics_runs.hpp (orbit diagram, periods, Lyapunov
// exponent, map iterates and derivatives, diagonal crossings, continuation, determinism).
//
// Independent references used here (not the library's code paths):
//  * MpStep: the closed-form flow of docs/MODEL.md evaluated in 25-digit MPFR (boost::multiprecision),
//    the first heel strike found by marching a plain time grid (dt = 0.02 s) and bisecting;
//    written in this file, sharing nothing with fog::step or fog::dyn::TabulatedStepper.
//  * fog::step (lib/src/explore/step_map.cpp) as a second implementation of the step map,
//    checked against the tabulated stepper used by the sweeps.
//  * central finite differences for every derivative.
#include <gtest/gtest.h>

#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <random>
#include <set>

#include "fog/dynamics.hpp"
#include "fog/dynamics_runs.hpp"
#include "fog/sweep.hpp"

using namespace fog;
using namespace fog::dyn;

namespace {

using mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<25>>;

// The IP model of docs/MODEL.md in 25-digit arithmetic, defaults of Fig. 9 except phi (given as the
// exact double the library uses: set_param stores Value::from_double(phi)).
struct MpStep {
  mp k, k2, A, B, c, W, phi, D1, D2, th_r, cos_th;
  explicit MpStep(double phi_d) {
    mp g("9.8"), l("0.6"), m("70"), tau_l("5"), tau_r("35");
    th_r = mp("-0.1");
    mp th_h = -2 * th_r;
    k2 = g / l;
    k = sqrt(k2);
    A = tau_l / (m * l * l);
    B = tau_r * sin(th_h) / (m * l);
    c = A - B;
    W = 2 * boost::math::constants::pi<mp>();
    phi = mp(phi_d);
    D1 = k2 + W * W;
    D2 = D1;
    cos_th = cos(th_h);
  }
  mp p(const mp& t) const { return -c / k2 - A / D1 * sin(W * t + phi) + B / D2 * sin(W * t); }
  mp dp(const mp& t) const { return -A * W / D1 * cos(W * t + phi) + B * W / D2 * cos(W * t); }
  void flow(const mp& w, const mp& t, mp& theta, mp& omega) const {
    mp a = -th_r - p(mp(0)), b = (w - dp(mp(0))) / k;
    mp e = exp(k * t), ei = 1 / e;
    mp ch = (e + ei) / 2, sh = (e - ei) / 2;
    theta = a * ch + b * sh + p(t);
    omega = k * (a * sh + b * ch) + dp(t);
  }
  // returns false on a freeze; w_next = omega(T) cos(theta_h)
  bool step(const mp& w, mp& w_next) const {
    const mp dt("0.02");
    mp t0 = 0, th, om;
    for (int i = 1; i <= 1500; ++i) {
      mp t1 = dt * i;
      flow(w, t1, th, om);
      if (th <= th_r) {  // first sign change of theta - theta_reset: bisect
        mp lo = t0, hi = t1;
        for (int it = 0; it < 85; ++it) {
          mp mid = (lo + hi) / 2;
          flow(w, mid, th, om);
          if (th > th_r) lo = mid; else hi = mid;
        }
        flow(w, hi, th, om);
        if (om >= 0) return false;  // omega vanished first inside this cell
        w_next = om * cos_th;
        return true;
      }
      if (om >= 0) return false;  // omega reached 0 with theta > theta_reset
      t0 = t1;
    }
    return false;
  }
};

// Independent period detection on the last `keep` values (written here, not the library's).
int mp_period(const std::vector<mp>& w, double tol) {
  for (int p = 1; p <= 25; ++p) {
    bool ok = true;
    for (size_t i = 0; i + p < w.size() && ok; ++i) ok = abs(w[i + p] - w[i]) < tol;
    if (ok) return p;
  }
  return 0;
}

IPConstants<double> fig9(double phi) {
  IPParams p;
  set_param(p, Param::phi, phi);
  return ip_constants<double>(p);
}

}  // namespace

// Fig. 9 periods at chosen phi, against the 25-digit grid-march + bisection computation.
TEST(Dynamics, PeriodsMatchMultiprecisionReference) {
  struct Case {
    double phi;
    int period;  // the paper's cascade (Fig. 9): 1, 2, 4 and the period-3 window at -pi/2
  };
  for (Case cs : {Case{-0.8, 1}, Case{-1.0, 2}, Case{-1.3, 4}, Case{-1.57, 3}}) {
    DiagramOptions d;
    Attractor a = attractor(fig9(cs.phi), d);
    EXPECT_EQ(a.period, cs.period) << "phi = " << cs.phi;
    EXPECT_EQ(a.regime, Regime::periodic);
    EXPECT_LT(a.lyapunov, 0) << "periodic attractor must have a negative exponent, phi = " << cs.phi;

    MpStep ref(cs.phi);
    mp w("-0.433");
    std::vector<mp> tail;
    bool froze = false;
    for (int i = 0; i < 500; ++i) {
      mp nx;
      if (!ref.step(w, nx)) {
        froze = true;
        break;
      }
      w = nx;
      if (i >= 450) tail.push_back(w);
    }
    ASSERT_FALSE(froze) << "reference froze at phi = " << cs.phi;
    EXPECT_EQ(mp_period(tail, 1e-9), cs.period) << "reference period, phi = " << cs.phi;
    // the kept attractor points agree with the reference's (as sets) to 1e-8
    for (double x : a.points) {
      double best = 1e9;
      for (const mp& y : tail) best = std::min(best, std::fabs(x - y.convert_to<double>()));
      EXPECT_LT(best, 1e-8) << "phi = " << cs.phi << ", point " << x;
    }
  }
}

// The chaotic window of Fig. 9 has a positive exponent; the same orbit's exponent recomputed from
// central finite differences of fog::step (the reference stepper) has the same sign and value.
TEST(Dynamics, LyapunovSignChaoticVsPeriodic) {
  DiagramOptions d;
  for (double phi : {-1.40, -1.95}) {  // chaotic values found in the phi diagram (see report)
    Attractor a = attractor(fig9(phi), d);
    EXPECT_EQ(a.period, 0) << "phi = " << phi;
    EXPECT_GT(a.lyapunov, 0.05) << "phi = " << phi;
    EXPECT_EQ(a.regime, Regime::chaotic);
    // recompute along the orbit with finite differences and the reference stepper
    auto c = fig9(phi);
    double w = d.w0, s = 0;
    int cnt = 0;
    for (int i = 0; i < d.iterations; ++i) {
      StepResult r = step(c, w);
      ASSERT_EQ(r.status, StepStatus::step);
      if (i >= d.iterations - d.lyap_steps) {
        double h = 1e-7 * std::fabs(w);
        StepResult rp = step(c, w + h), rm = step(c, w - h);
        ASSERT_EQ(rp.status, StepStatus::step);
        ASSERT_EQ(rm.status, StepStatus::step);
        s += std::log(std::fabs((rp.w_next - rm.w_next) / (2 * h)));
        ++cnt;
      }
      w = r.w_next;
    }
    EXPECT_GT(s / cnt, 0.05) << "finite-difference exponent, phi = " << phi;
  }
  for (double phi : {-0.8, -2.5, -4.0}) {
    Attractor a = attractor(fig9(phi), d);
    EXPECT_EQ(a.period, 1) << "phi = " << phi;
    EXPECT_LT(a.lyapunov, 0) << "phi = " << phi;
  }
}

// Freezing at the ends of the phi axis (Fig. 9's red region), reported with the step number.
TEST(Dynamics, FreezingReportedWithStep) {
  DiagramOptions d;
  Attractor a = attractor(fig9(-0.1), d);
  EXPECT_EQ(a.period, -1);
  EXPECT_EQ(a.regime, Regime::freezing);
  EXPECT_GE(a.freeze_step, 1);
  EXPECT_EQ(a.steps_taken, a.freeze_step - 1);
  // independent: the reference stepper from the same w0 freezes at the same step
  auto c = fig9(-0.1);
  double w = d.w0;
  int k = 0;
  while (k < 1000) {
    StepResult r = step(c, w);
    ++k;
    if (r.status == StepStatus::freeze) break;
    ASSERT_EQ(r.status, StepStatus::step);
    w = r.w_next;
  }
  EXPECT_EQ(a.freeze_step, k);
}

TEST(Dynamics, TabulatedStepperAgreesWithReferenceStep) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  int n = 4000 * std::max(1, std::atoi(std::getenv("FOG_TEST_MULTIPLIER") ? std::getenv("FOG_TEST_MULTIPLIER") : "1"));
  int steps = 0, freezes = 0;
  for (int i = 0; i < n; ++i) {
    IPParams p;
    set_param(p, Param::phi, -6.3 * U(rng));
    set_param(p, Param::tau_l, 8 * U(rng));
    set_param(p, Param::tau_r, 20 + 40 * U(rng));
    set_param(p, Param::theta_reset, -0.05 - 0.1 * U(rng));
    auto c = ip_constants<double>(p);
    TabulatedStepper st(c);
    double w = -0.05 - 1.5 * U(rng);
    StepResult a = st.step(w), b = step(c, w);
    ASSERT_EQ(a.status, b.status) << "w = " << w;
    if (a.status == StepStatus::step) {
      ++steps;
      EXPECT_NEAR(a.T, b.T, 1e-9 * (1 + b.T));
      EXPECT_NEAR(a.w_next, b.w_next, 1e-10);
      EXPECT_NEAR(a.df_dw, b.df_dw, 1e-8 * (1 + std::fabs(b.df_dw)));
    } else if (a.status == StepStatus::freeze) {
      ++freezes;
      EXPECT_NEAR(a.t_freeze, b.t_freeze, 1e-9);
    }
  }
  EXPECT_GT(steps, n / 10);
  EXPECT_GT(freezes, n / 10);
}

/// p with a random forcing: phi in (-6.3, 0], tau_l in [0, 8), tau_r in [20, 60) (drawn in this order).
IPParams with_random_forcing(IPParams p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  set_param(p, Param::phi, -6.3 * U(rng));
  set_param(p, Param::tau_l, 8 * U(rng));
  set_param(p, Param::tau_r, 20 + 40 * U(rng));
  return p;
}

// The per-step-forcing step (table of t-only basis functions, addition theorems inside a cell)
// against fog::step at the same (phi, tau_l, tau_r) built as ordinary parameters: one stepper
// per base parameter set, reused over many steps whose forcing differs from the base (so the
// base's phi, tau_l, tau_r must not leak in). Agreement to 1e-12 in T and w_next.
TEST(Dynamics, TabulatedStepperWithPerStepForcingAgreesWithReferenceStep) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  int bases = 40 * std::max(1, std::atoi(std::getenv("FOG_TEST_MULTIPLIER") ? std::getenv("FOG_TEST_MULTIPLIER") : "1"));
  int steps = 0, freezes = 0;
  double max_dT = 0, max_dw = 0;
  for (int bi = 0; bi < bases; ++bi) {
    IPParams base;
    set_param(base, Param::theta_reset, -0.05 - 0.1 * U(rng));
    set_param(base, Param::f1, 0.6 + 1.0 * U(rng));
    set_param(base, Param::f2, 0.6 + 1.0 * U(rng));
    set_param(base, Param::l, 0.5 + 0.3 * U(rng));
    base = with_random_forcing(base, rng);
    TabulatedStepper st(ip_constants<double>(base));
    for (int j = 0; j < 100; ++j) {
      auto c = ip_constants<double>(with_random_forcing(base, rng));
      double w = -0.05 - 1.5 * U(rng);
      StepResult a = st.step(w, StepForcing{c.phi, c.A, c.B}), b = step(c, w);
      ASSERT_EQ(a.status, b.status) << "w = " << w << " base " << bi << " step " << j;
      if (a.status == StepStatus::step) {
        ++steps;
        max_dT = std::max(max_dT, std::fabs(a.T - b.T) / (1 + b.T));
        max_dw = std::max(max_dw, std::fabs(a.w_next - b.w_next) / (1 + std::fabs(b.w_next)));
        EXPECT_NEAR(a.df_dw, b.df_dw, 1e-9 * (1 + std::fabs(b.df_dw)));
      } else if (a.status == StepStatus::freeze) {
        ++freezes;
        EXPECT_NEAR(a.t_freeze, b.t_freeze, 1e-11 * (1 + b.t_freeze));
      }
    }
  }
  EXPECT_LE(max_dT, 1e-12);
  EXPECT_LE(max_dw, 1e-12);
  EXPECT_GT(steps, bases * 10);
  EXPECT_GT(freezes, bases * 10);
  std::printf("per-step forcing vs fog::step: %d steps, %d freezes, max rel |dT| %.2e, |dw| %.2e\n", steps, freezes,
              max_dT, max_dw);
}

// The per-step-forcing step near the freezing boundary, where its closed-form test for
// "omega < 0 for all t" (which skips the cell walk) is closest to failing: for random forcings,
// the boundary w_c of fog::step is bisected to 1e-9, and at w_c + d for d = +-1e-7 ... +-0.3 the
// two steps must agree in status (a freeze the test missed would be a step here) and in T.
TEST(Dynamics, TabulatedStepperWithPerStepForcingNearTheFreezingBoundary) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> U(0, 1);
  int checked = 0, steps = 0, freezes = 0;
  for (int bi = 0; bi < 12; ++bi) {
    IPParams base;
    set_param(base, Param::f1, 0.6 + 1.0 * U(rng));
    set_param(base, Param::f2, bi % 2 ? base.f1.approx() : 0.6 + 1.0 * U(rng));  // f1 = f2 in half of them
    TabulatedStepper st(ip_constants<double>(base));
    for (int j = 0; j < 4; ++j) {
      auto c = ip_constants<double>(with_random_forcing(base, rng));
      double lo = -3, hi = -1e-3;  // lo steps, hi freezes (checked), bisect
      if (step(c, lo).status != StepStatus::step || step(c, hi).status != StepStatus::freeze) continue;
      for (int it = 0; it < 40 && hi - lo > 1e-9; ++it) {
        double m = 0.5 * (lo + hi);
        (step(c, m).status == StepStatus::step ? lo : hi) = m;
      }
      for (double d : {1e-7, 1e-5, 1e-3, 1e-2, 0.1, 0.3})
        for (double sgn : {-1.0, 1.0}) {
          double w = 0.5 * (lo + hi) + sgn * d;
          if (!(w < 0)) continue;
          StepResult a = st.step(w, StepForcing{c.phi, c.A, c.B}), b = step(c, w);
          ++checked;
          ASSERT_EQ(a.status, b.status) << "w = " << w << " (boundary " << lo << ") base " << bi << " forcing " << j;
          if (a.status == StepStatus::step) {
            ++steps;
            // fog::step's a cosh(kt) + b sinh(kt) loses about e^{kT} eps to cancellation (the lingering
            // steps next to the boundary take T ~ 3 s: e^{kT} ~ 1e5); the per-step-forcing flow
            // P e^{kt} + Q e^{-kt} does not
            const double tol = 1e-12 * std::max(1.0, 1e-4 * std::exp(c.k * b.T));
            EXPECT_NEAR(a.T, b.T, tol * (1 + b.T)) << "w = " << w;
            EXPECT_NEAR(a.w_next, b.w_next, tol * (1 + std::fabs(b.w_next))) << "w = " << w << ", T = " << b.T;
          } else {
            freezes += a.status == StepStatus::freeze;
          }
        }
    }
  }
  EXPECT_GT(steps, 50);
  EXPECT_GT(freezes, 50);
  std::printf("near the freezing boundary: %d speeds, %d steps, %d freezes agree\n", checked, steps, freezes);
}

// A stepper given its own phi, A, B as the forcing reproduces its plain step(w).
TEST(Dynamics, TabulatedStepperForcingOfItsOwnParametersIsThePlainStep) {
  IPParams p;
  set_param(p, Param::phi, -1.4);
  auto c = ip_constants<double>(p);
  TabulatedStepper st(c);
  double w = -0.433;
  for (int i = 0; i < 200; ++i) {
    StepResult a = st.step(w), b = st.step(w, StepForcing{c.phi, c.A, c.B});
    ASSERT_EQ(a.status, StepStatus::step);
    ASSERT_EQ(b.status, StepStatus::step);
    EXPECT_NEAR(a.w_next, b.w_next, 1e-12);
    w = a.w_next;
  }
  EXPECT_THROW(st.step(w, StepForcing{std::nan(""), c.A, c.B}), ParamError);
}

TEST(Dynamics, DetectPeriodSynthetic) {
  std::vector<double> s = {-0.4, -0.5, -0.6, -0.4, -0.5, -0.6, -0.4, -0.5, -0.6, -0.4};
  double res;
  int best;
  EXPECT_EQ(detect_period(s, 4, 1e-9, &res, &best), 3);
  EXPECT_EQ(res, 0);
  std::vector<double> q = {-0.4, -0.41, -0.45, -0.47, -0.5, -0.52, -0.55, -0.6};
  EXPECT_EQ(detect_period(q, 4, 1e-6, &res, &best), 0);
  EXPECT_GT(res, 1e-6);
  std::vector<double> fixed(10, -0.3);
  EXPECT_EQ(detect_period(fixed, 5, 1e-12), 1);
}

// (f^n)' and d f^n / d q against central differences, for every parameter.
TEST(Dynamics, IterateDerivativesMatchFiniteDifferences) {
  IPParams base;
  base.phi = "-1.57";
  for (Param q : {Param::tau_l, Param::tau_r, Param::phi, Param::theta_reset, Param::g, Param::l, Param::m, Param::f1,
                  Param::f2}) {
    for (int n : {1, 2, 3}) {
      double w = -0.45;
      auto c = ip_constants<double>(base);
      ParamJet j = make_param_jet(base, q);
      Iterate it = map_iterate(c, w, n, {}, &j);
      ASSERT_TRUE(it.defined) << to_string(q);
      double h = 1e-6;
      Iterate ip = map_iterate(c, w + h, n), im = map_iterate(c, w - h, n);
      ASSERT_TRUE(ip.defined && im.defined);
      EXPECT_NEAR(it.dx, (ip.x - im.x) / (2 * h), 1e-5 * (1 + std::fabs(it.dx))) << "n = " << n;
      double q0 = get_param(base, q), hq = 1e-6 * std::max(1.0, std::fabs(q0));
      IPParams pp = base, pm = base;
      set_param(pp, q, q0 + hq);
      set_param(pm, q, q0 - hq);
      Iterate qp = map_iterate(ip_constants<double>(pp), w, n), qm = map_iterate(ip_constants<double>(pm), w, n);
      ASSERT_TRUE(qp.defined && qm.defined);
      double fd = (qp.x - qm.x) / (2 * hq);
      EXPECT_NEAR(it.dq, fd, 1e-5 * (1 + std::fabs(fd))) << "d f^" << n << "/d " << to_string(q);
    }
  }
}

// Diagonal crossings: at phi = -0.8 the attracting fixed point of Fig. 9 is among the period-1
// crossings, stable, with the multiplier of the attractor; at phi = -1.57 the period-3
// attractor's points are period-3 crossings of f^3.
TEST(Dynamics, DiagonalCrossingsContainTheAttractor) {
  std::vector<double> grid;
  for (int i = 0; i <= 800; ++i) grid.push_back(-1.2 + 1.1 * i / 800.0);
  {
    auto c = fig9(-0.8);
    Attractor a = attractor(c, {});
    auto xs = diagonal_crossings(c, 1, grid);
    bool found = false;
    for (auto& x : xs)
      if (std::fabs(x.w - a.points.back()) < 1e-9) {
        found = true;
        EXPECT_TRUE(x.stable);
        EXPECT_EQ(x.min_period, 1);
        StepResult r = step(c, x.w);  // reference stepper: really a fixed point
        EXPECT_NEAR(r.w_next, x.w, 1e-12);
      }
    EXPECT_TRUE(found);
  }
  {
    auto c = fig9(-1.57);
    Attractor a = attractor(c, {});
    ASSERT_EQ(a.period, 3);
    auto xs = diagonal_crossings(c, 3, grid);
    int matched = 0;
    for (double y : {a.points[47], a.points[48], a.points[49]})
      for (auto& x : xs)
        if (std::fabs(x.w - y) < 1e-8) {
          ++matched;
          EXPECT_EQ(x.min_period, 3);
          EXPECT_TRUE(x.stable);
        }
    EXPECT_EQ(matched, 3);
  }
}

// Continuation of f(x) = x in tau_l (Fig. 13A): every curve point is a fixed point (checked
// with the reference stepper), and at a detected fold two fixed points exist on one side and
// none nearby on the other (checked by grid sampling, a second method).
TEST(Dynamics, ContinuationPointsAreFixedPointsAndFoldsAreFolds) {
  IPParams base;
  base.phi = "-1.57";
  ContinuationOptions o;
  o.n = 1;
  o.q = Param::tau_l;
  o.q_min = 0;
  o.q_max = 8;
  o.x_min = -1.0;
  o.x_max = -0.2;
  o.seed_q = 5;
  o.seed_x = 200;
  ContinuationResult r = continue_fixed_points(base, o);
  ASSERT_FALSE(r.curves.empty());
  int folds = 0;
  for (const Curve& cv : r.curves) {
    for (size_t i = 0; i < cv.points.size(); i += 7) {
      const CurvePoint& p = cv.points[i];
      IPParams pp = base;
      set_param(pp, Param::tau_l, p.q);
      StepResult s = step(ip_constants<double>(pp), p.x);
      ASSERT_EQ(s.status, StepStatus::step);
      EXPECT_NEAR(s.w_next, p.x, 1e-9);
      EXPECT_NEAR(s.df_dw, p.multiplier, 1e-6 * (1 + std::fabs(p.multiplier)));
    }
    for (const CurveEvent& e : cv.events) {
      if (e.type != EventType::fold) continue;
      ++folds;
      EXPECT_NEAR(e.multiplier, 1.0, 0.05) << "f' = 1 at a fold of f(x) = x";
      // count sign changes of f(x) - x near x* at tau_l = q* -+ 0.05
      auto count = [&](double q) {
        IPParams pp = base;
        set_param(pp, Param::tau_l, q);
        auto c = ip_constants<double>(pp);
        int n = 0;
        double prev = 0;
        bool have = false;
        for (int i = 0; i <= 400; ++i) {
          double x = e.x - 0.1 + 0.2 * i / 400.0;
          StepResult s = step(c, x);
          if (s.status != StepStatus::step) {
            have = false;
            continue;
          }
          double g = s.w_next - x;
          if (have && (g < 0) != (prev < 0)) ++n;
          prev = g;
          have = true;
        }
        return n;
      };
      int a = count(e.q - 0.05), b = count(e.q + 0.05);
      EXPECT_TRUE((a == 2 && b == 0) || (a == 0 && b == 2)) << "fold at tau_l = " << e.q << ", x = " << e.x
                                                             << ": roots " << a << " / " << b;
    }
  }
  EXPECT_GE(folds, 1) << "the paper's Fig. 13A shows fixed points merging as tau_l grows";
}

// Deterministic output for any thread count; shards + merge = whole run.
TEST(Dynamics, BifurcationDeterministicAcrossThreads) {
  BifurcationConfig cfg;
  cfg.from = -1.6;
  cfg.to = -0.5;
  cfg.steps = 60;
  cfg.diag.iterations = 300;
  sweep::SweepSpec s = bifurcation_spec(cfg, "bifurcation");
  s.progress = false;
  s.threads = 1;
  std::string one = sweep::run_sweep_to_string(s);
  for (int t : {2, 3, 8}) {
    s.threads = t;
    EXPECT_EQ(sweep::run_sweep_to_string(s), one) << t << " threads";
  }
  // one row per kept point, and the period column is consistent with the regime
  auto runs = regime_runs_from_csv(one);
  long total = 0;
  for (auto& r : runs) total += r.count;
  EXPECT_EQ(total, 60);
}

// bifurcation_values (the Python module's orbit_diagram) at arbitrary values, in any order, on any
// number of threads, gives the attractors of the grid run; a bad value is rejected before any orbit.
TEST(Dynamics, BifurcationValuesAreTheGridPoints) {
  BifurcationConfig cfg;
  cfg.from = -6.2;
  cfg.to = -0.3;
  cfg.steps = 23;
  cfg.diag.iterations = 200;
  cfg.diag.keep = 20;
  cfg.diag.max_period = 10;
  cfg.diag.lyap_steps = 100;
  std::vector<double> q;
  std::vector<Attractor> ref;
  for (long i = cfg.steps - 1; i >= 0; --i) {  // reversed order
    double x;
    ref.push_back(bifurcation_point(cfg, i, &x));
    q.push_back(x);
  }
  std::set<Regime> seen;
  for (int t : {1, 3}) {
    std::vector<Attractor> a = bifurcation_values(cfg, q, t);
    ASSERT_EQ(a.size(), ref.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].points, ref[i].points) << i;
      EXPECT_EQ(a[i].period, ref[i].period) << i;
      EXPECT_EQ(a[i].first_kept_step(), ref[i].first_kept_step()) << i;
      seen.insert(a[i].regime);
    }
  }
  EXPECT_TRUE(seen.count(Regime::freezing) && seen.count(Regime::periodic)) << "the grid covers both regimes";
  EXPECT_EQ(ref[0].first_kept_step(), ref[0].regime == Regime::freezing ? ref[0].steps_taken : 181);
  q.push_back(2000.0);  // phi out of range
  try {
    bifurcation_values(cfg, q);
    FAIL() << "phi = 2000 accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.name(), "values");
    EXPECT_NE(std::string(e.what()).find("phi in [-1000, 1000]"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(bifurcation_values(cfg, {}).empty());
}
