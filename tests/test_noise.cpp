// fog noise statistics (fog/noise.hpp) against a direct computation: every walker re-stepped with
// fog::step (the reference step, not the tabulated per-step-forcing step) at parameters built
// from noise::normal(seed, walker, step, component), its step times kept, and the level's
// P(freeze), mean steps walked and pooled stride-time CV computed by the two-pass textbook
// formulas (not the Welford / Chan combination of level_stats).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include "fog/dynamics.hpp"
#include "fog/noise.hpp"

using namespace fog;

TEST(Noise, LevelStatsAgreeWithDirectReferenceSteps) {
  noise::Config cfg;
  cfg.walkers = 40;
  cfg.steps = 30;
  cfg.transient = 3;
  cfg.seed = 99;
  cfg.chunk = 5;
  cfg.level = noise::Level{0.07, 0.2, 1.0};
  sweep::SweepSpec s = noise::walkers_spec(cfg, "noise");
  s.progress = false;
  int steps = 0;
  auto st = noise::level_stats(sweep::run_sweep_to_string(s), steps);
  ASSERT_EQ(steps, cfg.steps);
  ASSERT_EQ(st.size(), 1u);

  long frozen = 0;
  double walked_sum = 0;
  std::vector<double> Ts;
  for (long j = 0; j < cfg.walkers; ++j) {
    double w = cfg.w0;
    int walked = 0;
    for (int n = 1; n <= cfg.steps; ++n) {
      IPParams p;
      dyn::set_param(p, dyn::Param::phi, -M_PI / 2 + 0.07 * noise::normal(99, j, n, 0));
      dyn::set_param(p, dyn::Param::tau_l, 5 + 0.2 * noise::normal(99, j, n, 1));
      dyn::set_param(p, dyn::Param::tau_r, 35 + 1.0 * noise::normal(99, j, n, 2));
      StepResult r = step(ip_constants<double>(p), w);
      if (r.status == StepStatus::freeze) {
        ++frozen;
        break;
      }
      ASSERT_EQ(r.status, StepStatus::step);
      ++walked;
      if (n > cfg.transient) Ts.push_back(r.T);
      w = r.w_next;
    }
    walked_sum += walked;
  }
  ASSERT_GT(frozen, 0) << "no walker froze: the freeze statistics would not be tested";
  ASSERT_LT(frozen, cfg.walkers);
  const auto& L = st[0];
  EXPECT_EQ(L.frozen, frozen);
  EXPECT_EQ(L.censored + L.no_event, cfg.walkers - frozen);
  EXPECT_NEAR(L.restricted_mean, walked_sum / cfg.walkers, 1e-12);
  ASSERT_EQ(L.cv_n, static_cast<long>(Ts.size()));
  double mean = 0;
  for (double t : Ts) mean += t;
  mean /= Ts.size();
  double ss = 0;
  for (double t : Ts) ss += (t - mean) * (t - mean);
  double cv = std::sqrt(ss / (Ts.size() - 1)) / mean;
  EXPECT_NEAR(L.mean_T, mean, 1e-8);  // the two steppers differ by ulps, amplified along the (chaotic) orbits
  EXPECT_NEAR(L.cv_T, cv, 1e-8);
  std::printf("%ld of %ld walkers froze; %zu counted steps; |d mean_T| %.1e, |d cv_T| %.1e\n", frozen, cfg.walkers,
              Ts.size(), std::fabs(L.mean_T - mean), std::fabs(L.cv_T - cv));
  long cum = 0;
  for (int n = 1; n <= cfg.steps; ++n) cum += L.freezes_at[n];
  EXPECT_EQ(cum, frozen);
}

TEST(Noise, NormalsAreStandardAndKeyedByEveryCounter) {
  // mean 0, variance 1 over 2e5 draws (sampling error of the mean 2.2e-3, of the variance 3.2e-3)
  double s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double z = noise::normal(5, i / 100, i % 100, i % 3);
    s += z;
    s2 += z * z;
  }
  EXPECT_NEAR(s / n, 0.0, 0.012);
  EXPECT_NEAR(s2 / n, 1.0, 0.016);
  EXPECT_NE(noise::normal(1, 2, 3, 0), noise::normal(2, 2, 3, 0));
  EXPECT_NE(noise::normal(1, 2, 3, 0), noise::normal(1, 3, 3, 0));
  EXPECT_NE(noise::normal(1, 2, 3, 0), noise::normal(1, 2, 4, 0));
  EXPECT_NE(noise::normal(1, 2, 3, 0), noise::normal(1, 2, 3, 2));
  EXPECT_EQ(noise::normal(1, 2, 3, 1), noise::normal(1, 2, 3, 1));
  EXPECT_THROW(noise::normal(1, 2, 3, 3), ParamError);
}

// The normals against Box-Muller in long double from the same counters: splitmix64 re-implemented
// here from its published constants, u1 = (h1 >> 11 + 1/2) 2^-53, u2 = (h2 >> 11) 2^-53 (the
// double expressions of fog/noise.hpp), z = sqrt(-2 log u1) (cos, sin)(2 pi u2) by logl, cosl, sinl. Both
// members of the pair, 2e5 pairs: |z - Z| <= 1e-15 r (r = sqrt(-2 log u1), |z| <= r).
TEST(Noise, NormalsAgreeWithLongDoubleBoxMuller) {
  auto sm = [](std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  };
  const long double two_pi = 6.283185307179586476925286766559005768L;
  double worst = 0;
  for (std::uint64_t i = 0; i < 200000; ++i) {
    const std::uint64_t seed = 17, walker = i / 500, step = i % 500, pair = i % 2;
    const std::uint64_t h1 = sm(sm(sm(seed) ^ walker) ^ (step * 2 + pair)), h2 = sm(h1);
    // u1, u2 as the double expressions (h1 >> 11 has up to 53 bits: + 0.5 rounds in double)
    const long double u1 = (static_cast<double>(h1 >> 11) + 0.5) * 0x1p-53, u2 = static_cast<double>(h2 >> 11) * 0x1p-53;
    const long double r = std::sqrt(-2 * std::log(u1));
    const long double Z0 = r * std::cos(two_pi * u2), Z1 = r * std::sin(two_pi * u2);
    const double z0 = noise::normal(seed, walker, step, pair == 0 ? 0 : 2);
    const double e0 = static_cast<double>(std::fabs(z0 - Z0) / r);
    worst = std::max(worst, e0);
    ASSERT_LE(e0, 1e-15) << "i = " << i << ": " << z0 << " vs " << static_cast<double>(Z0);
    if (pair == 0) {
      const double z1 = noise::normal(seed, walker, step, 1);
      const double e1 = static_cast<double>(std::fabs(z1 - Z1) / r);
      worst = std::max(worst, e1);
      ASSERT_LE(e1, 1e-15) << "i = " << i << ": " << z1 << " vs " << static_cast<double>(Z1);
    }
  }
  std::printf("normals against long double Box-Muller: largest |z - Z| / r = %.3g\n", worst);
}

// Two walkers stepped in lockstep (run_walker_pair, TabulatedStepper::step2) give each the row it
// gets alone (run_walker): every field to the last bit, over levels where partners freeze at
// different steps (the survivor goes on alone) and a level without noise in tau_r (pair 1 unused).
TEST(Noise, WalkersInPairsEqualWalkersAlone) {
  noise::Config cfg;
  cfg.steps = 400;
  cfg.transient = 10;
  cfg.seed = 2027;
  IPParams base = cfg.base;
  const auto c = ip_constants<double>(base);
  const auto fs = dyn::forcing_scale(base);
  int pairs = 0, unequal_ends = 0;
  for (const noise::Level lv : {noise::Level{0.005, 0.05, 0.2}, noise::Level{0.08, 0.3, 2.0}, noise::Level{0.03, 0, 0}}) {
    dyn::TabulatedStepper s1(c, cfg.step), s2(c, cfg.step);
    for (long j = 0; j < 60; j += 2, ++pairs) {
      noise::Walker pr[2];
      noise::run_walker_pair(s2, fs, cfg, lv, j, j + 1, pr);
      for (int i = 0; i < 2; ++i) {
        const noise::Walker a = noise::run_walker(s1, fs, cfg, lv, j + i);
        const noise::Walker& b = pr[i];
        EXPECT_EQ(a.outcome, b.outcome) << "walker " << j + i;
        EXPECT_EQ(a.freeze_step, b.freeze_step) << "walker " << j + i;
        EXPECT_EQ(a.steps_walked, b.steps_walked);
        EXPECT_EQ(a.cv_n, b.cv_n);
        for (auto [x, y] : {std::pair{a.walking_time, b.walking_time}, {a.w_last, b.w_last}, {a.mean_T, b.mean_T},
                            {a.m2_T, b.m2_T}, {a.mean_v, b.mean_v}, {a.m2_v, b.m2_v}})
          EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << "walker " << j + i << ": " << x << " vs " << y;
      }
      unequal_ends += pr[0].steps_walked != pr[1].steps_walked;
    }
  }
  // the survivor-alone path is exercised
  EXPECT_GT(unequal_ends, 10) << pairs << " pairs";
}
