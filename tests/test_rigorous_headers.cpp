// Every rigorous header in one translation unit, and the two Krawczyk drivers side by side.
//
// The compile itself is the first test: until 2026-12 cascade.hpp and krawczyk.hpp defined
// different fog::rigorous::KrawczykOptions / PeriodicOrbitProof in the same library (an ODR
// violation: two weak destructors of different layouts under one mangled name), so no file could
// include both. The runtime test cross-checks the two independent orbit provers (krawczyk.hpp:
// shooting Krawczyk on IPConstants with epsilon inflation; cascade.hpp: Krawczyk on the
// multiple-shooting system with parameter boxes) on the period-3 orbit of the paper's defaults:
// their enclosures must intersect and both must classify it as attracting.
#include <gtest/gtest.h>

#include <type_traits>
#include <vector>

#include "fog/rigorous/bvp_verified.hpp"
#include "fog/rigorous/cascade.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/rigorous/certificate.hpp"
#include "fog/rigorous/covering.hpp"
#include "fog/rigorous/flip_normal_form.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/krawczyk.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace {
using namespace fog;
using namespace fog::rigorous;

static_assert(!std::is_same_v<KrawczykOptions, CascadeKrawczykOptions>);
static_assert(!std::is_same_v<PeriodicOrbitProof<IntervalD>, CascadeOrbitProof<IntervalD>>);

bool overlap(const IntervalD& a, const IntervalD& b) {
  IntervalD out;
  return IV<IntervalD>::intersect(a, b, out);
}

TEST(RigorousHeaders, TwoKrawczykDriversAgreeOnThePeriod3Orbit) {
  IPParams P;  // docs/MODEL.md defaults: tau_l = 5, tau_r = 35, phi = -pi/2
  // double exploration guess (fog orbit --w0 -0.433 --steps 500), the same for both drivers
  const std::vector<double> guess{-0.426799484328856, -0.405770700695017, -0.384417931016629};
  PeriodicOrbitProof<IntervalD> a = prove_periodic_orbit(ip_constants<IntervalD>(P), guess);
  ASSERT_EQ(a.status, KrawczykStatus::zero_exists_unique) << a.message;
  std::vector<IntervalD> g;
  for (double x : guess) g.push_back(IntervalD(x));
  CascadeOrbitProof<IntervalD> b = prove_periodic_orbit<IntervalD>(P, g);
  ASSERT_EQ(b.status, CascadeStatus::verified) << b.reason;
  ASSERT_EQ(a.enclosure.size(), 3u);
  ASSERT_EQ(b.x.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(overlap(a.enclosure[i], b.x[i]))
        << "point " << i << ": [" << a.enclosure[i].lower() << ", " << a.enclosure[i].upper() << "] vs ["
        << b.x[i].lower() << ", " << b.x[i].upper() << "]";
  }
  EXPECT_TRUE(overlap(a.multiplier, b.multiplier));
  EXPECT_EQ(a.stability, Stability::attracting);
  EXPECT_TRUE(b.attracting);
}

}  // namespace
