// Tests of the Krawczyk periodic-orbit prover (fog/rigorous/krawczyk.hpp).
//
// Reference values are computed independently IN THIS FILE: a 200-bit mpfr_float orbit found by
// Newton on f^3(x) - x, with the reset time T found by marching a time grid and bisecting
// theta(t) = theta_reset in mpfr (no interval code, no verified_step, no Krawczyk).
// The double guesses for the other periods come from fog::iterate (fog_explore).
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <cmath>

#include "common/mp_math.hpp"
#include "fog/ip_model.hpp"
#include "fog/rigorous/krawczyk.hpp"
#include "fog/step_map.hpp"

namespace {
// A fixed-precision mpfr type private to the tests (61 decimal digits ~ 203 bits; its fog::Math is
// tests/common/mp_math.hpp, plain mpfr), so that it cannot clash with any library one.
using Mp = fog::test::MpFixed<61>;
}  // namespace

namespace {

using namespace fog;
using namespace fog::rigorous;
using V = IV<IntervalD>;

/// Reference step in mpfr: first grid point (h = 0.005) where theta <= theta_reset, then 230
/// bisections. Also checks omega < 0 on the grid (it is a reference, not a proof).
bool mp_step(const IPConstants<Mp>& c, const Mp& w, Mp& f, Mp& df) {
  IPFlow<Mp> fl(c, -c.theta_reset, w, Mp(0));
  Mp h("0.005"), t(0);
  for (int i = 0; i < 6000; ++i) {
    FlowState<Mp> s = fl.at(t + h);
    if (s.omega >= 0) return false;
    if (s.theta <= c.theta_reset) {
      Mp a = t, b = t + h;
      for (int k = 0; k < 230; ++k) {
        Mp m = (a + b) / 2;
        if (fl.at(m).theta > c.theta_reset) a = m; else b = m;
      }
      MapJet<Mp> j = ip_map_jet(c, w, Mp((a + b) / 2));
      f = j.f;
      df = j.df_dw;
      return true;
    }
    t += h;
  }
  return false;
}

/// Newton on f^p(x) - x in mpfr from a double guess; returns the orbit x_1..x_p.
std::vector<Mp> mp_orbit(const IPConstants<Mp>& c, double guess, int p) {
  Mp x(guess);
  for (int it = 0; it < 12; ++it) {
    Mp y = x, d(1), f, df;
    for (int i = 0; i < p; ++i) {
      EXPECT_TRUE(mp_step(c, y, f, df));
      d *= df;
      y = f;
    }
    x -= (y - x) / (d - 1);
  }
  std::vector<Mp> orb{x};
  for (int i = 1; i < p; ++i) {
    Mp f, df;
    EXPECT_TRUE(mp_step(c, orb.back(), f, df));
    orb.push_back(f);
  }
  return orb;
}

bool contains_mp(const IntervalD& X, const Mp& x) { return Mp(X.lower()) <= x && x <= Mp(X.upper()); }

IPParams with_phi(const char* phi) {
  IPParams p;
  p.phi = Value(phi);
  return p;
}

TEST(Krawczyk, Period3DefaultTightAndContainsIndependentMpOrbit) {
  IPParams p;  // tau_l = 5, tau_r = 35, phi = -pi/2
  auto c = ip_constants<IntervalD>(p);
  // guess: double exploration value quoted in the brief (fog orbit --w0 -0.433 --steps 500)
  auto r = prove_periodic_orbit(c, {-0.426799484328856, -0.405770700695017, -0.384417931016629});
  ASSERT_EQ(r.status, KrawczykStatus::zero_exists_unique) << r.message;
  EXPECT_TRUE(r.enclosure_inside_uniqueness);
  EXPECT_LE(r.max_width(), 1e-12);
  EXPECT_TRUE(r.minimal_period_proven) << r.period_reason;
  EXPECT_EQ(r.minimal_period, 3);
  EXPECT_EQ(r.stability, Stability::attracting);
  // independent 200-bit orbit (Newton on f^3 - x, bisection first crossing)
  auto cm = ip_constants<Mp>(p);
  std::vector<Mp> orb = mp_orbit(cm, -0.426799484328856, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(contains_mp(r.enclosure[size_t(i)], orb[size_t(i)]))
        << "x_" << i + 1 << " = " << orb[size_t(i)].str(25) << " not in " << V::str(r.enclosure[size_t(i)]);
    EXPECT_TRUE(contains_mp(r.uniqueness_box[size_t(i)], orb[size_t(i)]));
  }
  // the multiplier enclosure contains the mpfr multiplier
  Mp mult(1), f, df;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(mp_step(cm, orb[size_t(i)], f, df));
    mult *= df;
  }
  EXPECT_TRUE(contains_mp(r.multiplier, mult)) << mult.str(20) << " vs " << V::str(r.multiplier);
}

TEST(Krawczyk, Period3ForAParameterBox) {
  // tau_l in [5, 5.00001] (an IPRaw box): one orbit for every tau_l of the box, and the box
  // enclosure contains the 200-bit orbits at both end values (computed independently below).
  IPParams p;
  IPRaw<IntervalD> raw = ip_raw<IntervalD>(p);
  raw.tau_l = V::hull(Math<IntervalD>::from_value(Value("5")), Math<IntervalD>::from_value(Value("5.00001")));
  auto r = prove_periodic_orbit(ip_constants(raw), {-0.426799484328856, -0.405770700695017, -0.384417931016629});
  ASSERT_EQ(r.status, KrawczykStatus::zero_exists_unique) << r.message;
  EXPECT_TRUE(r.minimal_period_proven);
  EXPECT_EQ(r.stability, Stability::attracting);
  for (const char* tl : {"5", "5.00001"}) {
    IPParams q;
    q.tau_l = Value(tl);
    std::vector<Mp> orb = mp_orbit(ip_constants<Mp>(q), -0.426799484328856, 3);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(contains_mp(r.enclosure[size_t(i)], orb[size_t(i)])) << tl;
  }
}

TEST(Krawczyk, BoxAwayFromTheOrbitIsNotProven) {
  IPParams p;
  auto c = ip_constants<IntervalD>(p);
  // boxes 3e-3 to the right of the orbit points, width 1e-4: contain no period-3 orbit
  std::vector<IntervalD> X = {V::from_bounds(-0.42385, -0.42375), V::from_bounds(-0.40282, -0.40272),
                              V::from_bounds(-0.38147, -0.38137)};
  auto t = krawczyk_test(c, X);
  EXPECT_NE(t.status, KrawczykStatus::zero_exists_unique) << t.message;
  // a box on the wrong side entirely (shifted by 1e-2): no zero or not verified, never proven
  std::vector<IntervalD> Z = {V::from_bounds(-0.4170, -0.4168), V::from_bounds(-0.3959, -0.3957),
                              V::from_bounds(-0.3946, -0.3944)};
  auto tz = krawczyk_test(c, Z);
  EXPECT_NE(tz.status, KrawczykStatus::zero_exists_unique) << tz.message;
}

TEST(Krawczyk, Period1AtPhiMinus0p8IsAttracting) {
  IPParams p = with_phi("-0.8");
  Orbit o = iterate(ip_constants<double>(p), -0.433, 400);
  ASSERT_EQ(o.end, OrbitEnd::completed);
  auto r = prove_periodic_orbit(ip_constants<IntervalD>(p), {o.w.back()});
  ASSERT_EQ(r.status, KrawczykStatus::zero_exists_unique) << r.message;
  EXPECT_EQ(r.minimal_period, 1);
  EXPECT_EQ(r.stability, Stability::attracting);
  auto cm = ip_constants<Mp>(p);
  std::vector<Mp> orb = mp_orbit(cm, o.w.back(), 1);
  EXPECT_TRUE(contains_mp(r.enclosure[0], orb[0])) << orb[0].str(25);
}

TEST(Krawczyk, Period2AtPhiMinus1p0) {
  IPParams p = with_phi("-1.0");
  Orbit o = iterate(ip_constants<double>(p), -0.433, 600);
  ASSERT_EQ(o.end, OrbitEnd::completed);
  std::vector<double> g(o.w.end() - 2, o.w.end());
  auto r = prove_periodic_orbit(ip_constants<IntervalD>(p), g);
  ASSERT_EQ(r.status, KrawczykStatus::zero_exists_unique) << r.message;
  EXPECT_TRUE(r.minimal_period_proven) << r.period_reason;
  EXPECT_EQ(r.minimal_period, 2);
  EXPECT_EQ(r.stability, Stability::attracting);
  auto cm = ip_constants<Mp>(p);
  std::vector<Mp> orb = mp_orbit(cm, g[0], 2);
  EXPECT_TRUE(contains_mp(r.enclosure[0], orb[0]));
  EXPECT_TRUE(contains_mp(r.enclosure[1], orb[1]));
}

TEST(Krawczyk, DoubledPeriod3OrbitHasNoProvenMinimalPeriod6) {
  // The period-3 orbit traversed twice is an isolated zero of the period-6 system, but its
  // minimal period is 3, so the minimal-period test must not claim 6.
  IPParams p;
  std::vector<double> g = {-0.426799484328856, -0.405770700695017, -0.384417931016629};
  g.insert(g.end(), g.begin(), g.end());
  auto r = prove_periodic_orbit(ip_constants<IntervalD>(p), g);
  ASSERT_EQ(r.status, KrawczykStatus::zero_exists_unique) << r.message;
  EXPECT_FALSE(r.minimal_period_proven);
  EXPECT_EQ(r.minimal_period, 0);
}

TEST(Krawczyk, InvalidGuessIsADomainError) {
  IPParams p;
  auto r = prove_periodic_orbit(ip_constants<IntervalD>(p), {0.3});
  EXPECT_EQ(r.status, KrawczykStatus::domain_error);
  auto e = prove_periodic_orbit(ip_constants<IntervalD>(p), {});
  EXPECT_EQ(e.status, KrawczykStatus::domain_error);
}

TEST(Krawczyk, FreezingBoxIsReportedNotProven) {
  IPParams p;
  // w in [-0.3795, -0.3790] freezes at the default parameters (fog step: freeze for w >= -0.3803)
  std::vector<IntervalD> X = {V::from_bounds(-0.3795, -0.3790)};
  auto t = krawczyk_test(ip_constants<IntervalD>(p), X);
  EXPECT_NE(t.status, KrawczykStatus::zero_exists_unique);
  EXPECT_NE(t.status, KrawczykStatus::no_zero);
  EXPECT_EQ(t.failed_component, 0);
}

TEST(Krawczyk, ShootingInverseIsAnInverse) {
  std::vector<double> d = {1.5, 0.08, -0.0009, 2.0};
  DMatrix Y;
  ASSERT_TRUE(shooting_inverse(d, Y));
  const size_t p = d.size();
  for (size_t i = 0; i < p; ++i)
    for (size_t j = 0; j < p; ++j) {
      // (Y J)_ij with J = diag(d) - P, P_{k,k+1} = 1
      double s = Y[i][j] * d[j] - Y[i][(j + p - 1) % p];
      EXPECT_NEAR(s, i == j ? 1.0 : 0.0, 1e-12);
    }
  EXPECT_FALSE(shooting_inverse({1.0}, Y));  // f' = 1: singular
}

TEST(Krawczyk, MultiplierClassification) {
  EXPECT_EQ(classify_multiplier(V::from_bounds(-0.5, 0.9)), Stability::attracting);
  EXPECT_EQ(classify_multiplier(V::from_bounds(1.1, 3.0)), Stability::repelling);
  EXPECT_EQ(classify_multiplier(V::from_bounds(-3.0, -1.5)), Stability::repelling);
  EXPECT_EQ(classify_multiplier(V::from_bounds(0.5, 1.0)), Stability::unknown);
  EXPECT_EQ(classify_multiplier(V::from_bounds(-1.2, 0.0)), Stability::unknown);
}

}  // namespace
