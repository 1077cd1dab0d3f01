// Tests of fog/rigorous/interventions.hpp: the basin-boundary theorem at the defaults, "no slow
// walking" past the push-off fold and at a short step, the minimality witness, and the mapping of
// interventions to parameters.
// Expected values: the fixed points were computed independently with python3-mpmath (40 digits) on
// the closed-form flow of docs/MODEL.md (mp.findroot on theta(T) = theta_reset, omega(T) cos(theta_h)
// = w, with omega < 0 checked on 400 points of [0, T]; f'(w) by mp.diff of the map):
//   defaults   w* = -0.46318250261859988621, f'(w*) = 1.52694708835;
//              w_fast = -1.4277026040783571345, f'(w_fast) = 0.959482384695
//   theta_reset = -0.05: w* = -0.30899326997663143461, f'(w*) = 1.28003949964.
// The push-off fold (the low-speed fixed points vanish between tau_r = 46.02 and 46.04) and the
// attracting low fixed point at tau_r = 46 (w = -0.39307, f' = 0.902) are from the double map's
// diagonal crossings (`fog maps --family tau_r`, a grid march with refined roots: another method).
#include <gtest/gtest.h>

#include "fog/params.hpp"
#include "fog/rigorous/interventions.hpp"

using namespace fog;
using namespace fog::rigorous;

namespace {

BasinOptions quick() {
  BasinOptions o;
  o.w_lo = -2;
  return o;
}

}  // namespace

TEST(Interventions, BasinBoundaryAtTheDefaults) {
  const BasinBoundary r = prove_basin_boundary(IPParams{}, ParamBox{}, quick());
  ASSERT_EQ(r.status, ProofStatus::verified) << r.reason;
  ASSERT_TRUE(r.boundary_proven && r.fast_proven && r.fast_side && r.slow_side);
  const IntervalD E = r.boundary.x[0];
  EXPECT_LE(E.lower(), -0.46318250261859988621);
  EXPECT_GE(E.upper(), -0.46318250261859988621);
  EXPECT_LT(E.upper() - E.lower(), 1e-12);
  EXPECT_LE(r.boundary.multiplier.lower(), 1.52694708835 + 1e-10);
  EXPECT_GE(r.boundary.multiplier.upper(), 1.52694708835 - 1e-10);
  EXPECT_GT(r.dfU.lower(), 1.0);  // repelling on the whole neighbourhood U
  EXPECT_LT(r.U.first, E.lower());
  EXPECT_GT(r.U.second, E.upper());
  const IntervalD F = r.fast.x[0];
  EXPECT_LE(F.lower(), -1.4277026040783571345);
  EXPECT_GE(F.upper(), -1.4277026040783571345);
  EXPECT_LE(r.fast.multiplier.lower(), 0.959482384695 + 1e-10);
  EXPECT_GE(r.fast.multiplier.upper(), 0.959482384695 - 1e-10);
  // the band holds the fast orbit and ends below the boundary; every image is inside it
  ASSERT_EQ(r.band.J.size(), 1u);
  EXPECT_LT(r.band.J[0].first, F.lower());
  EXPECT_GT(r.band.J[0].second, F.upper());
  EXPECT_LE(r.band.J[0].second, r.U.first);
  EXPECT_GE(r.band.image[0].lower(), r.band.J[0].first);
  EXPECT_LE(r.band.image[0].upper(), r.band.J[0].second);
  // slow walking exists at the defaults (the proven period-3 attractor): "no slow walking" must not hold
  EXPECT_FALSE(r.no_slow_walking);
  EXPECT_NE(r.slow_freeze_reason.find("slow walking"), std::string::npos) << r.slow_freeze_reason;
}

TEST(Interventions, ShortStepRemovesSlowWalking) {
  const IPParams p = apply_intervention(IPParams{}, Intervention::step_length, Value("-0.05"));
  EXPECT_EQ(p.theta_reset.text(), "-0.05");
  BasinOptions o = quick();
  o.fast_side = false;
  const BasinBoundary r = prove_basin_boundary(p, ParamBox{}, o);
  ASSERT_EQ(r.status, ProofStatus::verified) << r.reason;
  ASSERT_TRUE(r.boundary_proven);
  EXPECT_LE(r.boundary.x[0].lower(), -0.30899326997663143461);
  EXPECT_GE(r.boundary.x[0].upper(), -0.30899326997663143461);
  EXPECT_LE(r.boundary.multiplier.lower(), 1.28003949964 + 1e-10);
  EXPECT_GE(r.boundary.multiplier.upper(), 1.28003949964 - 1e-10);
  EXPECT_TRUE(r.slow_side);
  EXPECT_TRUE(r.no_slow_walking) << r.slow_freeze_reason;
  EXPECT_EQ(r.slow_fate.left_low, 0);
}

TEST(Interventions, PushOffPastTheFoldOverABox) {
  // tau_r in [46.1, 46.105]: past the fold (46.02 .. 46.04) no basin boundary is left and every
  // speed freezes or enters the band, for every tau_r of the box
  const ParamBox box = intervention_box(Intervention::push_off, 46.1, 46.105);
  ASSERT_TRUE(box.tau_r.has_value());
  BasinOptions o = quick();
  o.fast_side = false;
  const BasinBoundary r = prove_basin_boundary(IPParams{}, box, o);
  ASSERT_EQ(r.status, ProofStatus::verified) << r.reason;
  EXPECT_FALSE(r.boundary_proven);
  EXPECT_TRUE(r.no_slow_walking);
  EXPECT_GT(r.slow_fate.absorbed, 0);
  EXPECT_EQ(r.slow_fate.left_low, 0);
}

TEST(Interventions, SlowWalkingBeforeTheFold) {
  // tau_r = 46: an attracting low-speed fixed point (the witness that 46.1 is minimal within 0.1 N)
  const IPParams p = apply_intervention(IPParams{}, Intervention::push_off, Value("46"));
  const LowSpeedOrbit s = prove_low_speed_orbit(p, -0.3951, -0.02);
  ASSERT_EQ(s.status, ProofStatus::verified) << s.reason;
  EXPECT_EQ(s.orbit.period, 1);
  EXPECT_TRUE(s.orbit.attracting());
  EXPECT_NEAR(s.orbit.x[0].lower(), -0.39307, 1e-4);
  EXPECT_NEAR(s.orbit.multiplier.lower(), 0.902, 2e-3);
  // and "no slow walking" is then not proven (it is false)
  BasinOptions o = quick();
  o.fast_side = false;
  o.fate_pieces = 5000;
  EXPECT_FALSE(prove_basin_boundary(p, ParamBox{}, o).no_slow_walking);
}

TEST(Interventions, Mapping) {
  const IPParams c = apply_intervention(IPParams{}, Intervention::cadence, Value("1.3"));
  EXPECT_EQ(c.f1.text(), "1.3");
  EXPECT_EQ(c.f2.text(), "1.3");
  const ParamBox b = intervention_box(Intervention::cadence, 1.2, 1.3);
  ASSERT_TRUE(b.f1 && b.f2);
  EXPECT_EQ(b.f1->lo, 1.2);
  EXPECT_EQ(b.f2->hi, 1.3);
  EXPECT_THROW(apply_intervention(IPParams{}, Intervention::sway, Value("-0.5")), ParamError);
  IPParams fixed;
  fixed.hip_rule = HipAngleRule::fixed;
  EXPECT_THROW(apply_intervention(fixed, Intervention::step_length, Value("-0.05")), ParamError);
  EXPECT_THROW(apply_intervention(IPParams{}, Intervention::push_off, Value("-1")), ParamError);
  EXPECT_THROW(parse_intervention("walk"), ParamError);
  EXPECT_EQ(parse_intervention("push-off"), Intervention::push_off);
}

TEST(Interventions, BadSpeedRangeIsAStatusNotACrash) {
  BasinOptions o;
  o.w_lo = -0.1;
  o.w_hi = -0.5;
  const BasinBoundary r = prove_basin_boundary(IPParams{}, ParamBox{}, o);
  EXPECT_EQ(r.status, ProofStatus::not_verified);
  EXPECT_NE(r.reason.find("w_lo < w_hi < 0"), std::string::npos);
}
