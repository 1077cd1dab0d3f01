// Tests of covering relations, the exact spectral-radius bounds and the implied periods
// (fog/rigorous/covering.hpp).
//
// Expected values come from independent sources: closed forms (golden ratio (1+sqrt 5)/2, the
// tribonacci constant, log 2), OEIS A006206 (primitive necklaces of the golden-mean shift:
// 1, 1, 1, 1, 2, 2, 4, 5, 8, 11, 18, 25) and the double exploration map fog::step (fog_explore)
// for the location of the local extrema and the freezing region used by the map tests.
#include <gtest/gtest.h>

#include <cmath>

#include "fog/rigorous/covering.hpp"
#include "fog/step_map.hpp"

namespace {

using namespace fog;
using namespace fog::rigorous;

const double kGolden = (1.0 + std::sqrt(5.0)) / 2.0;

TEST(SpectralBound, GoldenMeanMatrix) {
  SpectralBound b = spectral_radius_bounds({{0, 1}, {1, 1}});
  ASSERT_TRUE(b.positive) << b.reason;
  EXPECT_GE(b.rho_lower, kGolden - 1e-9);
  EXPECT_LE(b.rho_lower, kGolden + 1e-15);  // a lower bound can never exceed rho
  EXPECT_LE(b.log_rho_lower, std::log(kGolden) + 1e-15);
  EXPECT_GE(b.log_rho_lower, std::log(kGolden) - 1e-9);
  ASSERT_TRUE(b.has_upper);
  EXPECT_GE(b.rho_upper, kGolden - 1e-15);
  EXPECT_LE(b.rho_upper, kGolden + 1e-9);
}

TEST(SpectralBound, FullTwoShiftIsExactlyTwo) {
  SpectralBound b = spectral_radius_bounds({{1, 1}, {1, 1}});
  ASSERT_TRUE(b.positive);
  EXPECT_EQ(b.rho_lower, 2.0);
  EXPECT_LE(b.log_rho_lower, std::log(2.0));
  EXPECT_GE(b.log_rho_lower, std::log(2.0) - 1e-15);
}

TEST(SpectralBound, TribonacciConstant) {
  // companion matrix of x^3 - x^2 - x - 1: rho = 1.839286755214161132551852564653286600...
  const double trib = 1.8392867552141612;
  SpectralBound b = spectral_radius_bounds({{1, 1, 1}, {1, 0, 0}, {0, 1, 0}});
  ASSERT_TRUE(b.positive);
  EXPECT_GE(b.rho_lower, trib - 1e-9);
  EXPECT_LE(b.rho_lower, trib + 1e-15);
}

TEST(SpectralBound, ImprimitiveAndAcyclicGraphs) {
  SpectralBound cyc = spectral_radius_bounds({{0, 1}, {1, 0}});  // a 2-cycle: rho = 1
  ASSERT_TRUE(cyc.positive);
  EXPECT_EQ(cyc.rho_lower, 1.0);
  EXPECT_LE(cyc.log_rho_lower, 0.0);
  SpectralBound nil = spectral_radius_bounds({{0, 1}, {0, 0}});  // nilpotent: rho = 0
  EXPECT_FALSE(nil.positive);
  // reducible: a 2-shift block plus a transient vertex -> rho = 2
  SpectralBound red = spectral_radius_bounds({{1, 1, 0}, {1, 1, 0}, {1, 0, 0}});
  ASSERT_TRUE(red.positive);
  EXPECT_GE(red.rho_lower, 2.0 - 1e-9);
  EXPECT_LE(red.rho_lower, 2.0);
}

TEST(SpectralBound, RejectsNonZeroOneMatrices) {
  EXPECT_THROW(spectral_radius_bounds({{0, 2}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(spectral_radius_bounds({{0, 1, 0}, {1, 1}}), std::invalid_argument);
}

TEST(ImpliedPeriods, GoldenMeanNecklaceCounts) {
  // OEIS A006206
  const int expected[] = {1, 1, 1, 1, 2, 2, 4, 5, 8, 11, 18, 25};
  auto per = implied_periods({{0, 1}, {1, 1}}, 12);
  ASSERT_EQ(per.size(), 12u);
  for (int n = 1; n <= 12; ++n) {
    EXPECT_EQ(per[size_t(n - 1)].orbit_count, std::to_string(expected[n - 1])) << "n = " << n;
    EXPECT_TRUE(per[size_t(n - 1)].exists);
  }
  // a single 2-cycle forces period 2 only
  auto two = implied_periods({{0, 1}, {1, 0}}, 6);
  EXPECT_FALSE(two[0].exists);
  EXPECT_TRUE(two[1].exists);
  EXPECT_FALSE(two[2].exists);
  EXPECT_FALSE(two[3].exists);  // 1-2-1-2 is not primitive
}

// ---- the step map at the defaults (tau_l = 5, tau_r = 35, phi = -pi/2) ----
// From the double map (fog step): f increases on [-0.44, -0.4052] to its local maximum
// f(c1) ~ -0.38440, decreases to its local minimum f(c2) ~ -0.42680 at c2 ~ -0.38442, and
// freezes for w >= -0.3803. L = [a, b], R = [b, d] below satisfy f(a) ~ -0.40545 < b,
// f(b) ~ -0.38440 > d, f(d) ~ -0.426799 < a.
const std::vector<std::pair<double, double>> kLR = {{-0.42659, -0.40524}, {-0.40524, -0.38442}};

TEST(Covering, DefaultGoldenHorseshoeIsProven) {
  IPParams p;
  auto c = ip_constants<IntervalD>(p);
  // independent sanity check of the intended geometry with the double map
  auto cd = ip_constants<double>(p);
  ASSERT_LT(step(cd, kLR[0].first).w_next, kLR[0].second);
  ASSERT_GT(step(cd, kLR[0].second).w_next, kLR[1].second);
  ASSERT_LT(step(cd, kLR[1].second).w_next, kLR[0].first);
  CoveringResult r = prove_coverings(c, kLR, {{0, 1}, {1, 1}});
  for (auto& s : r.intervals) EXPECT_TRUE(s.continuous) << s.continuity_reason;
  EXPECT_TRUE(r.claims_proven) << r.claims_reason;
  EXPECT_EQ(r.A, (IntMatrix{{0, 1}, {1, 1}}));
  EXPECT_TRUE(r.endpoint_condition) << r.endpoint_reason;
  EXPECT_TRUE(r.exact_periods);
  EXPECT_TRUE(r.entropy_proven);
  EXPECT_GE(r.spectral.log_rho_lower, std::log(kGolden) - 1e-9);
  EXPECT_LE(r.spectral.log_rho_lower, std::log(kGolden));
}

TEST(Covering, WrongCoveringClaimIsRejected) {
  IPParams p;
  auto c = ip_constants<IntervalD>(p);
  // L -> L is false: f(L) ~ [-0.40545, -0.38440] does not contain L
  CoveringResult r = prove_coverings(c, kLR, {{1, 1}, {1, 1}});
  EXPECT_FALSE(r.claims_proven);
  EXPECT_FALSE(r.entropy_proven);
  EXPECT_EQ(r.A[0][0], 0);
  // the same intervals at another phase (phi = -0.8, a stable fixed point regime) do not cover
  IPParams q;
  q.phi = Value("-0.8");
  CoveringOptions few;
  few.max_pieces_per_interval = 8;  // keep the test short: failure is expected either way
  CoveringResult rq = prove_coverings(ip_constants<IntervalD>(q), kLR, {{0, 1}, {1, 1}}, few);
  EXPECT_FALSE(rq.claims_proven && rq.entropy_proven);
}

TEST(Covering, FreezingIntervalIsNotContinuous) {
  IPParams p;
  auto c = ip_constants<IntervalD>(p);
  // [-0.3800, -0.3790] freezes (fog step: freeze for w >= -0.3803)
  CoveringResult r = prove_coverings(c, {{-0.3800, -0.3790}});
  ASSERT_EQ(r.intervals.size(), 1u);
  EXPECT_FALSE(r.intervals[0].continuous);
  EXPECT_FALSE(r.entropy_proven);
  EXPECT_EQ(r.A[0][0], 0);
}

TEST(Covering, OverlappingIntervalsAreRejectedForEntropy) {
  IPParams p;
  auto c = ip_constants<IntervalD>(p);
  CoveringResult r = prove_coverings(c, {{-0.42659, -0.40000}, {-0.40524, -0.38442}}, {});
  EXPECT_FALSE(r.disjoint_interiors);
  EXPECT_FALSE(r.entropy_proven);
  EXPECT_THROW(prove_coverings(c, {{-0.40, -0.41}}), std::invalid_argument);
}

}  // namespace
