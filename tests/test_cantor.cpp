// Tests of fog/rigorous/cantor.hpp: the thermodynamic bounds (dimension, escape rate, entropy) on
// graph-directed systems whose answers are known in closed form, the shift-space checks, and the
// step-map proof's failure reporting. Expected values are closed forms (computed here with libm
// from the formula, independently of the bounds' bisection / Collatz-Wielandt machinery).
#include <gtest/gtest.h>

#include <cmath>

#include "fog/params.hpp"
#include "fog/rigorous/cantor.hpp"
#include "fog/step_map.hpp"

using namespace fog::rigorous;

namespace {

const double kTol = 1e-6;  // bisection tolerance passed to thermo_bounds

void expect_brackets(const ThermoBounds& t, double dim, double kappa, double entropy) {
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_LE(t.s_lo, dim);
  EXPECT_GE(t.s_hi, dim);
  EXPECT_LT(t.s_hi - t.s_lo, 5 * kTol);  // exact weights: only the bisection (and margins) remain
  EXPECT_LE(t.kappa_lo, kappa);
  EXPECT_GE(t.kappa_hi, kappa);
  EXPECT_LT(t.kappa_hi - t.kappa_lo, 1e-8);
  EXPECT_LE(t.log_rho0_lo, entropy);
  EXPECT_GE(t.log_rho0_hi, entropy);
  EXPECT_TRUE(t.measure_zero);
}

}  // namespace

// Middle-thirds Cantor set: I_0 = [0, 1/3], I_1 = [2/3, 1], f = 3x mod 1 on each, full 2-shift:
// dim = log 2 / log 3, the n-step survivors have measure (2/3)^n (kappa = log 3/2), h = log 2.
TEST(CantorThermo, MiddleThirds) {
  std::vector<ThermoEdge> e;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) e.push_back({i, j, 3.0, 3.0});
  expect_brackets(thermo_bounds(2, e, kTol), std::log(2.0) / std::log(3.0), std::log(1.5), std::log(2.0));
}

// Two branches of slopes 2 and 4 on one interval (one state, two loops): 2^-s + 4^-s = 1 gives
// 2^-s = 1/phi (golden ratio), dim = log(phi) / log 2; survivors 3/4 per step: kappa = log(4/3).
TEST(CantorThermo, TwoSlopesGoldenRatio) {
  std::vector<ThermoEdge> e{{0, 0, 2.0, 2.0}, {0, 0, 4.0, 4.0}};
  const double phi = 0.5 * (1 + std::sqrt(5.0));
  expect_brackets(thermo_bounds(1, e, kTol), std::log(phi) / std::log(2.0), std::log(4.0 / 3.0), std::log(2.0));
}

// Golden-mean graph 0 -> 0, 0 -> 1, 1 -> 0 with slope 3 everywhere: dim = log(phi) / log 3,
// survivors ~ (phi/3)^n: kappa = log(3/phi); h = log(phi).
TEST(CantorThermo, GoldenMeanGraph) {
  std::vector<ThermoEdge> e{{0, 0, 3.0, 3.0}, {0, 1, 3.0, 3.0}, {1, 0, 3.0, 3.0}};
  const double phi = 0.5 * (1 + std::sqrt(5.0));
  expect_brackets(thermo_bounds(2, e, kTol), std::log(phi) / std::log(3.0), std::log(3.0 / phi), std::log(phi));
}

// Slopes only known in [3, 3.3] (two loops on one state): the bounds are the two roots
// log 2 / log 3.3 <= s_lo <= s_hi <= log 2 / log 3 (within the bisection tolerance).
TEST(CantorThermo, IntervalSlopesBracket) {
  std::vector<ThermoEdge> e{{0, 0, 3.0, 3.3}, {0, 0, 3.0, 3.3}};
  ThermoBounds t = thermo_bounds(1, e, kTol);
  ASSERT_TRUE(t.ok);
  EXPECT_NEAR(t.s_lo, std::log(2.0) / std::log(3.3), 3 * kTol);
  EXPECT_NEAR(t.s_hi, std::log(2.0) / std::log(3.0), 3 * kTol);
  EXPECT_LE(t.s_lo, std::log(2.0) / std::log(3.3));
  EXPECT_GE(t.s_hi, std::log(2.0) / std::log(3.0));
}

// Full branches (slopes 1, so no hole): rho(M_r(1)) = 2 > 1: not measure zero, no dim bound < 1.
TEST(CantorThermo, NoHoleNoMeasureZero) {
  std::vector<ThermoEdge> e{{0, 0, 2.0, 2.0}, {0, 0, 2.0, 2.0}};  // the doubling map: no escape
  ThermoBounds t = thermo_bounds(1, e, kTol);
  ASSERT_TRUE(t.ok);
  EXPECT_FALSE(t.measure_zero);
  EXPECT_EQ(t.s_hi, 1.0);
}

TEST(CantorThermo, RejectsBadWeights) {
  EXPECT_FALSE(thermo_bounds(1, {{0, 0, 0.0, 2.0}}, kTol).ok);
  EXPECT_FALSE(thermo_bounds(1, {{0, 0, 3.0, 2.0}}, kTol).ok);
  EXPECT_FALSE(thermo_bounds(1, {{0, 1, 3.0, 3.0}}, kTol).ok);  // index out of range
}

// The Perron root of the golden-mean matrix (s = 0) is enclosed.
TEST(CantorThermo, PerronRootGoldenMean) {
  auto r = pressure_matrix_radius(2, {{0, 0, 1, 1}, {0, 1, 1, 1}, {1, 0, 1, 1}}, 0.0, true);
  const double phi = 0.5 * (1 + std::sqrt(5.0));
  EXPECT_LE(r.first, phi);
  EXPECT_GE(r.second, phi);
  EXPECT_LT(r.second - r.first, 1e-12);
}

TEST(CantorShift, PerfectAndIrreducible) {
  bool irr = false;
  EXPECT_TRUE(shift_space_perfect({{0, 1}, {0}}, irr));  // golden mean
  EXPECT_TRUE(irr);
  EXPECT_FALSE(shift_space_perfect({{1}, {0}}, irr));    // a single cycle: a periodic orbit only
  EXPECT_TRUE(irr);
  EXPECT_FALSE(shift_space_perfect({{0, 1}, {1}}, irr)); // 1 1 1 ... is isolated
  EXPECT_FALSE(irr);
}

// The step-map proof names what it could not prove: at tau_l = 5.45 f itself is not expanding on
// Lambda (f^2 is: |(f^2)'| >= 2.6, see checker/tests/cantor.sh), so with max_n = 1 the expansion
// check fails while escape, the Markov property, perfectness and measure zero are proven.
// (This test used rho(M_r(1)) < 1 failing at 1024 pieces; since the verified step encloses f'
// without the cosh(kT) - alpha T' cancellation, 160 pieces prove that bound.)
TEST(CantorProof, NamesTheFailedCheck) {
  fog::IPParams p;
  p.tau_l = fog::Value("5.45");
  p.tau_r = fog::Value("35");
  p.phi = fog::Value("-pi/2");
  CantorOptions opt;
  opt.pieces = 1024;
  opt.max_n = 1;
  CantorProof r = prove_cantor(fog::ip_constants<IntervalD>(p), parse_hex("-0x1.b310287dd9c31p-2"),
                               parse_hex("-0x1.88d12656ff255p-2"), opt);
  EXPECT_FALSE(r.proven);
  EXPECT_TRUE(r.pieces_decided && r.markov && r.monotone && r.measure_zero && r.perfect);
  EXPECT_FALSE(r.expansion);
  EXPECT_NE(r.reason.find("no n <= 1 with inf |(f^n)'| > 1 proven"), std::string::npos) << r.reason;
  // a window that is not below 0 is refused with a reason
  EXPECT_FALSE(prove_cantor(fog::ip_constants<IntervalD>(p), -0.4, 0.1, opt).proven);
}

// prove_exits_freeze at the report's parameters (tau_l = 5.45, the committed window of candidate 11):
// the escapes land above W and are proven to freeze; checked against the double map (fog::iterate,
// the exploration code, not the interval engine): every sampled speed of W that leaves W then
// freezes within the proven number of further steps, and the segments hold every image that left.
TEST(CantorProof, EscapedSpeedsFreeze) {
  fog::IPParams p;
  p.tau_l = fog::Value("5.45");
  p.tau_r = fog::Value("35");
  p.phi = fog::Value("-pi/2");
  const double A = parse_hex("-0x1.b310287dd9c31p-2"), B = parse_hex("-0x1.88d12656ff255p-2");
  CantorOptions opt;
  opt.pieces = 4096;
  CantorProof r = prove_cantor(fog::ip_constants<IntervalD>(p), A, B, opt);
  ASSERT_TRUE(r.proven) << r.reason;
  ExitFate e = prove_exits_freeze(p, r);
  ASSERT_TRUE(e.proven) << e.reason;
  ASSERT_FALSE(e.segments.empty());
  EXPECT_GE(e.max_steps, 1);
  const fog::IPConstants<double> cd = fog::ip_constants<double>(p);
  int left = 0;
  for (int i = 0; i < 4000; ++i) {
    double w = A + (B - A) * (i + 0.5) / 4000;
    fog::Orbit o = fog::iterate(cd, w, 400);
    // the first iterate outside W
    std::size_t n = 0;
    while (n < o.w.size() && o.w[n] >= A && o.w[n] <= B) ++n;
    if (n == o.w.size()) continue;  // froze inside W (or survived 400 steps: Lambda has measure 0)
    ++left;
    const double x = o.w[n];
    bool in_seg = false;
    for (auto& s : e.segments) in_seg = in_seg || (s.first <= x && x <= s.second);
    EXPECT_TRUE(in_seg) << "w0 = " << w << " leaves W to " << x << ", outside the proven segments";
    EXPECT_EQ(o.end, fog::OrbitEnd::freeze) << "w0 = " << w;
    // steps from the first outside speed to the freeze, the freezing step included (as max_steps)
    EXPECT_LE(o.w.size() - n, static_cast<std::size_t>(e.max_steps)) << "w0 = " << w << ": steps after leaving W";
  }
  EXPECT_GT(left, 1000);  // most of W leaves it
}
