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

std::vector<IntervalD> pts(const std::vector<double>& x) {
  std::vector<IntervalD> v;
  for (double d : x) v.push_back(IntervalD(d));
  return v;
}

const std::vector<double> kP3 = {-0.426799484328856, -0.405770700695017, -0.384417931016629};

TEST(Krawczyk, Period3DefaultTightAndContainsIndependentMpOrbit) {
  IPParams p;  // tau_l = 5, tau_r = 35, phi = -pi/2
  // guess: double exploration value (fog orbit --w0 -0.433 --steps 500)
  auto r = prove_periodic_orbit<IntervalD>(p, pts(kP3));
  ASSERT_EQ(r.status, ProofStatus::verified) << r.reason;
  EXPECT_LE(r.max_width(), 1e-12);
  EXPECT_TRUE(r.minimal_period_proven()) << r.period_reason;
  EXPECT_EQ(r.minimal_period, 3);
  EXPECT_EQ(r.stability, Stability::attracting);
  ASSERT_EQ(r.x.size(), 3u);
  ASSERT_EQ(r.box.size(), 3u);
  // independent 200-bit orbit (Newton on f^3 - x, bisection first crossing)
  auto cm = ip_constants<Mp>(p);
  std::vector<Mp> orb = mp_orbit(cm, kP3[0], 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(contains_mp(r.x[size_t(i)], orb[size_t(i)]))
        << "x_" << i + 1 << " = " << orb[size_t(i)].str(25) << " not in " << V::str(r.x[size_t(i)]);
    EXPECT_TRUE(contains_mp(r.box[size_t(i)], orb[size_t(i)]));
    EXPECT_TRUE(V::subset(r.x[size_t(i)], r.box[size_t(i)]));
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
  // tau_l in [5, 5 + 2^-17] (exact double ends): one orbit for every tau_l of the box, and the box
  // enclosure contains the 200-bit orbits at both end values (computed independently below).
  IPParams p;
  OrbitOptions o;
  o.params.tau_l = ParamBounds{5.0, 5.0 + 0x1p-17};
  auto r = prove_periodic_orbit<IntervalD>(p, pts(kP3), o);
  ASSERT_EQ(r.status, ProofStatus::verified) << r.reason;
  EXPECT_TRUE(r.minimal_period_proven());
  EXPECT_EQ(r.stability, Stability::attracting);
  for (const char* tl : {"5", "5.00000762939453125"}) {  // 5 + 2^-17 exactly
    IPParams q;
    q.tau_l = Value(tl);
    std::vector<Mp> orb = mp_orbit(ip_constants<Mp>(q), kP3[0], 3);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(contains_mp(r.x[size_t(i)], orb[size_t(i)])) << tl;
  }
}

TEST(Krawczyk, BoxAwayFromTheOrbitIsNotProven) {
  IPParams p;
  // boxes 3e-3 to the right of the orbit points, width 1e-4: contain no period-3 orbit
  std::vector<IntervalD> X = {V::from_bounds(-0.42385, -0.42375), V::from_bounds(-0.40282, -0.40272),
                              V::from_bounds(-0.38147, -0.38137)};
  auto t = krawczyk_check<IntervalD>(p, false, X);
  EXPECT_FALSE(t.inside) << t.reason;
  // a box on the wrong side entirely (shifted by 1e-2): never proven
  std::vector<IntervalD> Z = {V::from_bounds(-0.4170, -0.4168), V::from_bounds(-0.3959, -0.3957),
                              V::from_bounds(-0.3946, -0.3944)};
  auto tz = krawczyk_check<IntervalD>(p, false, Z);
  EXPECT_FALSE(tz.inside) << tz.reason;
}

TEST(Krawczyk, Period1AtPhiMinus0p8IsAttracting) {
  IPParams p = with_phi("-0.8");
  Orbit o = iterate(ip_constants<double>(p), -0.433, 400);
  ASSERT_EQ(o.end, OrbitEnd::completed);
  auto r = prove_periodic_orbit<IntervalD>(p, pts({o.w.back()}));
  ASSERT_EQ(r.status, ProofStatus::verified) << r.reason;
  EXPECT_EQ(r.minimal_period, 1);
  EXPECT_EQ(r.stability, Stability::attracting);
  auto cm = ip_constants<Mp>(p);
  std::vector<Mp> orb = mp_orbit(cm, o.w.back(), 1);
  EXPECT_TRUE(contains_mp(r.x[0], orb[0])) << orb[0].str(25);
}

TEST(Krawczyk, Period2AtPhiMinus1p0) {
  IPParams p = with_phi("-1.0");
  Orbit o = iterate(ip_constants<double>(p), -0.433, 600);
  ASSERT_EQ(o.end, OrbitEnd::completed);
  std::vector<double> g(o.w.end() - 2, o.w.end());
  auto r = prove_periodic_orbit<IntervalD>(p, pts(g));
  ASSERT_EQ(r.status, ProofStatus::verified) << r.reason;
  EXPECT_TRUE(r.minimal_period_proven()) << r.period_reason;
  EXPECT_EQ(r.minimal_period, 2);
  EXPECT_EQ(r.stability, Stability::attracting);
  auto cm = ip_constants<Mp>(p);
  std::vector<Mp> orb = mp_orbit(cm, g[0], 2);
  EXPECT_TRUE(contains_mp(r.x[0], orb[0]));
  EXPECT_TRUE(contains_mp(r.x[1], orb[1]));
}

// ---- the minimal period is never claimed for a repeated orbit (the false-theorem regression) ----
// A period-q orbit traversed p/q times is an isolated zero of the period-p shooting system
// (det(diag(f') - P) = +-(mult^(p/q) - 1) != 0), so Krawczyk proves it; only the minimal-period
// test stands between it and a false "minimal period p". Comparing x_0 with x_{p/2} alone passes
// a period-2 orbit repeated to 6 points (x_0 != x_3) and a period-3 orbit repeated to 9 (x_0 != x_4...).

std::vector<double> repeat(const std::vector<double>& orbit, std::size_t n) {
  std::vector<double> g;
  while (g.size() < n) g.push_back(orbit[g.size() % orbit.size()]);
  return g;
}

void expect_repeated_orbit_refused(const IPParams& p, const std::vector<double>& orbit, std::size_t n,
                                   int true_period) {
  auto r = prove_periodic_orbit<IntervalD>(p, pts(repeat(orbit, n)));
  ASSERT_EQ(r.status, ProofStatus::verified) << "n = " << n << ": " << r.reason;
  EXPECT_FALSE(r.minimal_period_proven()) << "n = " << n << ": " << r.period_reason;
  EXPECT_EQ(r.minimal_period, 0);
  EXPECT_NE(r.period_reason.find("cannot exclude period " + std::to_string(true_period)), std::string::npos)
      << r.period_reason;
  EXPECT_NE(r.reason.find("minimal period NOT proven"), std::string::npos) << r.reason;
}

TEST(KrawczykMinimalPeriod, Period2OrbitRepeatedTo6And10IsRefused) {
  for (const char* phi : {"-1.035", "-1.2"}) {
    IPParams p = with_phi(phi);
    Orbit o = iterate(ip_constants<double>(p), -0.433, 800);
    ASSERT_EQ(o.end, OrbitEnd::completed) << phi;
    std::vector<double> g(o.w.end() - 2, o.w.end());
    auto base = prove_periodic_orbit<IntervalD>(p, pts(g));
    ASSERT_TRUE(base.minimal_period_proven()) << phi << ": " << base.reason;  // it IS a period-2 orbit
    for (std::size_t n : {4u, 6u, 10u}) expect_repeated_orbit_refused(p, g, n, 2);
  }
}

TEST(KrawczykMinimalPeriod, Period3OrbitRepeatedTo6And9And15IsRefused) {
  IPParams p;
  for (std::size_t n : {6u, 9u, 15u}) expect_repeated_orbit_refused(p, kP3, n, 3);
}

TEST(KrawczykMinimalPeriod, EveryProperDivisorIsChecked) {
  // synthetic enclosures a b a b a b (period 2 in a 6-cycle): x_0 vs x_3 are disjoint, so a test of
  // x_0 against x_{p/2} alone would claim 6; divisor 2 cannot be excluded.
  const IntervalD a = V::from_bounds(-0.5, -0.4), b = V::from_bounds(-0.3, -0.2);
  std::string why;
  EXPECT_EQ(proven_minimal_period(std::vector<IntervalD>{a, b, a, b, a, b}, why), 0);
  EXPECT_NE(why.find("cannot exclude period 2"), std::string::npos) << why;
  // a b c a b c a b c: divisor 3 cannot be excluded (x_0 vs x_4 disjoint would have passed p/2)
  const IntervalD c = V::from_bounds(-0.1, -0.05);
  EXPECT_EQ(proven_minimal_period(std::vector<IntervalD>{a, b, c, a, b, c, a, b, c}, why), 0);
  EXPECT_NE(why.find("cannot exclude period 3"), std::string::npos) << why;
  // six distinct points: minimal period 6
  std::vector<IntervalD> six;
  for (int i = 0; i < 6; ++i) six.push_back(V::from_bounds(-1.0 + 0.1 * i, -0.95 + 0.1 * i));
  EXPECT_EQ(proven_minimal_period(six, why), 6) << why;
  // overlapping enclosures: nothing can be excluded
  EXPECT_EQ(proven_minimal_period(std::vector<IntervalD>{a, a}, why), 0);
}

TEST(Krawczyk, InvalidGuessIsADomainError) {
  IPParams p;
  auto r = prove_periodic_orbit<IntervalD>(p, pts({0.3}));
  EXPECT_EQ(r.status, ProofStatus::domain_error);
  EXPECT_NE(r.reason.find("< 0"), std::string::npos) << r.reason;
  auto e = prove_periodic_orbit<IntervalD>(p, {});
  EXPECT_EQ(e.status, ProofStatus::domain_error);
}

TEST(Krawczyk, FreezingBoxIsReportedNotProven) {
  IPParams p;
  // w in [-0.3795, -0.3790] freezes at the default parameters (fog step: freeze for w >= -0.3803)
  std::vector<IntervalD> X = {V::from_bounds(-0.3795, -0.3790)};
  auto t = krawczyk_check<IntervalD>(p, false, X);
  EXPECT_FALSE(t.inside);
  EXPECT_NE(t.status, ProofStatus::verified);
  EXPECT_NE(t.reason.find("orbit point 0"), std::string::npos) << t.reason;
}

TEST(Krawczyk, MultiplierClassification) {
  EXPECT_EQ(classify_multiplier(V::from_bounds(-0.5, 0.9)), Stability::attracting);
  EXPECT_EQ(classify_multiplier(V::from_bounds(1.1, 3.0)), Stability::repelling);
  EXPECT_EQ(classify_multiplier(V::from_bounds(-3.0, -1.5)), Stability::repelling);
  EXPECT_EQ(classify_multiplier(V::from_bounds(0.5, 1.0)), Stability::unknown);
  EXPECT_EQ(classify_multiplier(V::from_bounds(-1.2, 0.0)), Stability::unknown);
}

}  // namespace
