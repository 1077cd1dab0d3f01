// Certified parameter regions (proofs/prove-regions.cpp, ParamBox proofs of fog/rigorous/cascade.hpp)
// checked against an INDEPENDENT computation: the double-precision first-crossing step map of
// fog_explore (fog::step / fog::iterate: a grid march with bracketed Newton, not the interval
// code) at random interior parameter points of the certified boxes.
//   * every box of a small prove-regions tiling classified "attracting_pP" or "fast_walking": at
//     random parameter points the double step maps sample speeds of each band piece J_i into
//     J_{i+1} (the trapping band), and the walk from the band converges (|w_n - w_{n-P}| < 1e-9
//     after 6000 steps) to an orbit whose multiplier prod f'(x_i) lies in the certified enclosure
//     and |.| < 1 (double tolerance 1e-9 on the enclosure ends);
//   * every box with w0_freezes = 1: the double walk from w0 freezes at every sample point;
//   * direct ParamBox proofs (period 1 and period 3): the double orbit at random interior points
//     lies in the proven x boxes, its multiplier in the enclosure;
//   * a box straddling the freezing boundary (double: one sample point walks for 2000 steps, one
//     freezes) is not proven to freeze.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fog/rigorous/cascade.hpp"
#include "fog/step_map.hpp"

namespace {

using namespace fog;

IPConstants<double> at(double tl, double tr) {
  IPParams p;  // phi = -pi/2, theta_reset = -0.1, m = 70: the Fig. 14 plane
  IPRaw<double> r = ip_raw<double>(p);
  r.tau_l = tl;
  r.tau_r = tr;
  return ip_constants(r);
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool q = false;
  for (char ch : line) {
    if (ch == '"') q = !q;
    else if (ch == ',' && !q) {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  f.push_back(cur);
  return f;
}

double hexd(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

TEST(Regions, TilingClaimsHoldAtRandomInteriorPoints) {
  const std::string out = ::testing::TempDir() + "regions_test.csv";
  const std::string cmd = std::string(FOG_BIN_DIR) + "/prove-regions --coarse 4x4 --max-depth 1 --p3-depth 0 --no-timing -q --threads 2 --out " +
                          out + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  ASSERT_TRUE(in.good());
  std::string line;
  std::vector<std::string> cols;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (cols.empty()) cols = fields(line);
    else rows.push_back(fields(line));
  }
  auto col = [&](const char* n) {
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == n) return i;
    ADD_FAILURE() << "column " << n;
    return std::size_t(0);
  };
  const std::size_t ic = col("class"), ial = col("tau_l_lo_hex"), iml = col("multiplier_lo"), imh = col("multiplier_hi"),
                    ip = col("attr_period"), iband = col("band"), iw0 = col("w0_freezes");
  auto pairs = [](const std::string& t) {
    std::vector<std::pair<double, double>> v;
    std::string item;
    std::istringstream is(t);
    while (std::getline(is, item, ';')) v.push_back({hexd(item.substr(0, item.find(':'))), hexd(item.substr(item.find(':') + 1))});
    return v;
  };
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  int n_band = 0, n_freeze = 0, converged = 0, samples_attr = 0;
  for (const auto& r : rows) {
    const double a0 = hexd(r[ial]), a1 = hexd(r[ial + 1]), b0 = hexd(r[ial + 2]), b1 = hexd(r[ial + 3]);
    if (r[ic].rfind("attracting_p", 0) == 0 || r[ic] == "fast_walking") {
      ++n_band;
      const int P = std::stoi(r[ip]);
      const double mlo = hexd(r[iml]), mhi = hexd(r[imh]);
      const auto J = pairs(r[iband]);
      ASSERT_EQ(static_cast<int>(J.size()), P);
      EXPECT_LT(mhi, 1.0);
      EXPECT_GT(mlo, -1.0);
      for (int s = 0; s < 3; ++s) {
        const double tl = a0 + (a1 - a0) * u(rng), tr = b0 + (b1 - b0) * u(rng);
        IPConstants<double> c = at(tl, tr);
        // the band traps: the double step maps sample speeds of J_i into J_{i+1} and never freezes
        for (int i = 0; i < P; ++i)
          for (int k = 0; k <= 4; ++k) {
            const double w = J[static_cast<std::size_t>(i)].first + (J[static_cast<std::size_t>(i)].second - J[static_cast<std::size_t>(i)].first) * k / 4;
            StepResult st = step(c, w);
            ASSERT_EQ(st.status, StepStatus::step) << "w=" << w << " tau_l=" << tl << " tau_r=" << tr;
            const auto& nx = J[static_cast<std::size_t>((i + 1) % P)];
            EXPECT_GE(st.w_next, nx.first - 1e-12) << "w=" << w << " tau_l=" << tl << " tau_r=" << tr;
            EXPECT_LE(st.w_next, nx.second + 1e-12) << "w=" << w << " tau_l=" << tl << " tau_r=" << tr;
          }
        // from the band's midpoint the walk converges to the proven orbit, with its multiplier
        Orbit o = iterate(c, 0.5 * (J[0].first + J[0].second), 6000);
        ++samples_attr;
        ASSERT_EQ(o.end, OrbitEnd::completed);
        const std::size_t N = o.w.size() - 1;
        if (std::fabs(o.w[N] - o.w[N - static_cast<std::size_t>(P)]) > 1e-9 * std::max(1.0, std::fabs(o.w[N]))) continue;
        ++converged;
        double mult = 1;
        for (int i = 0; i < P; ++i) mult *= o.df_dw[o.df_dw.size() - 1 - static_cast<std::size_t>(i)];
        EXPECT_GE(mult, mlo - 1e-9) << "tau_l=" << tl << " tau_r=" << tr;
        EXPECT_LE(mult, mhi + 1e-9) << "tau_l=" << tl << " tau_r=" << tr;
        EXPECT_LT(std::fabs(mult), 1.0);
      }
    }
    if (r[iw0] == "1") {
      ++n_freeze;
      for (int s = 0; s < 3; ++s) {
        const double tl = a0 + (a1 - a0) * u(rng), tr = b0 + (b1 - b0) * u(rng);
        Orbit o = iterate(at(tl, tr), -0.4, 2000);
        EXPECT_EQ(o.end, OrbitEnd::freeze) << "tau_l=" << tl << " tau_r=" << tr;
      }
    }
  }
  // the tiny tiling has both kinds (measured: see the report); the claims must have been exercised
  EXPECT_GT(n_band, 0);
  EXPECT_GT(n_freeze, 0);
  EXPECT_GE(converged, (samples_attr * 4) / 5) << "most sample points of the bands converge (slowly contracting orbits)";
  std::remove(out.c_str());
}

TEST(Regions, AttractingBoxEnclosesTheOrbitOfEveryParameter) {
  // box [1, 1.5] x [45, 47.5] (period-1 attractor; proven by the tau mean-value form)
  rigorous::ParamBox pb;
  pb.tau_l = rigorous::ParamBounds{1.0, 1.5};
  pb.tau_r = rigorous::ParamBounds{45.0, 47.5};
  Orbit oc = iterate(at(1.25, 46.25), -0.4, 6000);
  ASSERT_EQ(oc.end, OrbitEnd::completed);
  rigorous::OrbitOptions ko;
  ko.params = pb;
  IPParams P;
  auto pr = rigorous::prove_periodic_orbit<rigorous::IntervalD>(P, {rigorous::IntervalD(oc.w.back())}, ko);
  ASSERT_EQ(pr.status, rigorous::ProofStatus::verified) << pr.reason;
  EXPECT_TRUE(pr.attracting());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < 8; ++s) {
    const double tl = 1.0 + 0.5 * u(rng), tr = 45.0 + 2.5 * u(rng);
    Orbit o = iterate(at(tl, tr), -0.4, 6000);
    ASSERT_EQ(o.end, OrbitEnd::completed);
    const double x = o.w.back();
    EXPECT_LT(std::fabs(o.w[o.w.size() - 2] - x), 1e-12);
    EXPECT_GE(x, pr.x[0].lower()) << "fixed point at tau_l=" << tl << " tau_r=" << tr << " outside the proven box";
    EXPECT_LE(x, pr.x[0].upper()) << "fixed point at tau_l=" << tl << " tau_r=" << tr << " outside the proven box";
    EXPECT_GE(o.df_dw.back(), pr.multiplier.lower() - 1e-9);
    EXPECT_LE(o.df_dw.back(), pr.multiplier.upper() + 1e-9);
  }
}

TEST(Regions, Period3BoxEnclosesTheOrbitOfEveryParameter) {
  // box [5, 5.001] x [35, 35.005] near the paper's default (tau_l = 5, tau_r = 35): attracting
  // period-3 orbit proven over the whole box (box size: the largest that proves, measured)
  rigorous::ParamBox pb;
  pb.tau_l = rigorous::ParamBounds{5.0, 5.001};
  pb.tau_r = rigorous::ParamBounds{35.0, 35.005};
  Orbit oc = iterate(at(5.0005, 35.0025), -0.4, 4000);
  ASSERT_EQ(oc.end, OrbitEnd::completed);
  std::vector<double> g(oc.w.end() - 3, oc.w.end());
  std::rotate(g.begin(), std::min_element(g.begin(), g.end()), g.end());
  rigorous::OrbitOptions ko;
  ko.params = pb;
  IPParams P;
  std::vector<rigorous::IntervalD> xg;
  for (double v : g) xg.push_back(rigorous::IntervalD(v));
  auto pr = rigorous::prove_periodic_orbit<rigorous::IntervalD>(P, xg, ko);
  ASSERT_EQ(pr.status, rigorous::ProofStatus::verified) << pr.reason;
  EXPECT_TRUE(pr.minimal_period_proven());
  EXPECT_TRUE(pr.attracting());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < 6; ++s) {
    const double tl = 5.0 + 0.001 * u(rng), tr = 35.0 + 0.005 * u(rng);
    Orbit o = iterate(at(tl, tr), -0.4, 4000);
    ASSERT_EQ(o.end, OrbitEnd::completed);
    const std::size_t N = o.w.size() - 1;
    EXPECT_LT(std::fabs(o.w[N] - o.w[N - 3]), 1e-12);
    EXPECT_GT(std::fabs(o.w[N] - o.w[N - 1]), 1e-3) << "least period 3";
    double mult = 1;
    for (int i = 0; i < 3; ++i) {
      const double x = o.w[N - static_cast<std::size_t>(i)];
      bool in = false;
      for (const auto& b : pr.x) in = in || (b.lower() <= x && x <= b.upper());
      EXPECT_TRUE(in) << "orbit point " << x << " at tau_l=" << tl << " tau_r=" << tr << " outside the proven boxes";
      mult *= o.df_dw[o.df_dw.size() - 1 - static_cast<std::size_t>(i)];
    }
    EXPECT_GE(mult, pr.multiplier.lower() - 1e-9);
    EXPECT_LE(mult, pr.multiplier.upper() + 1e-9);
  }
}

TEST(Regions, BoxStraddlingTheFreezingBoundaryIsNotCertifiedToFreeze) {
  // tau_r in [20, 21]; tau_l in [3, 5]: the double walk from w0 = -0.4 walks at tau_l = 3 and
  // freezes at tau_l = 5 (checked here first).
  Orbit walk = iterate(at(3.0, 20.5), -0.4, 2000), frz = iterate(at(5.0, 20.5), -0.4, 2000);
  ASSERT_EQ(walk.end, OrbitEnd::completed);
  ASSERT_EQ(frz.end, OrbitEnd::freeze);
  rigorous::ParamBox pb;
  pb.tau_l = rigorous::ParamBounds{3.0, 5.0};
  pb.tau_r = rigorous::ParamBounds{20.0, 21.0};
  IPParams P;
  rigorous::FreezeProof fp = rigorous::prove_freeze(P, pb, -0.4, 60);
  EXPECT_NE(fp.status, rigorous::ProofStatus::verified) << fp.reason;
  // its freezing half alone is provable (so the test above can fail for the right reason)
  pb.tau_l = rigorous::ParamBounds{4.75, 5.0};
  pb.tau_r = rigorous::ParamBounds{20.0, 20.625};
  EXPECT_EQ(rigorous::prove_freeze(P, pb, -0.4, 60).status, rigorous::ProofStatus::verified);
}


TEST(Regions, StraddleStepEnclosesTheStepsOfABoxAcrossTheFreezingBoundary) {
  // tau_l = 1.005, tau_r = 25.005: the double map steps at w = -0.36880 and freezes at -0.36870
  // (the stall boundary lies in between): verified_step cannot decide a box across it; the straddle
  // enclosure must contain f(w) of every double step sampled in the box, and every sampled w above
  // w_freeze must freeze (the double first-crossing map is the independent computation)
  IPConstants<double> cd = at(1.005, 25.005);
  ASSERT_EQ(step(cd, -0.3688).status, StepStatus::step);
  ASSERT_EQ(step(cd, -0.3687).status, StepStatus::freeze);
  IPRaw<rigorous::IntervalD> raw = ip_raw<rigorous::IntervalD>(IPParams{});
  raw.tau_l = rigorous::IntervalD(1.005);
  raw.tau_r = rigorous::IntervalD(25.005);
  // (1.005 and 25.005 as the doubles they are: the same parameters as the double map's)
  IPConstants<rigorous::IntervalD> c = ip_constants(raw);
  const double lo = -0.36880, hi = -0.36876;
  rigorous::VerifiedStep<rigorous::IntervalD> vs = rigorous::verified_step(c, rigorous::IntervalD(lo, hi));
  EXPECT_NE(vs.status, rigorous::VStatus::verified);
  rigorous::StraddleStep ss = rigorous::verified_step_straddle(c, rigorous::IntervalD(lo, hi));
  ASSERT_EQ(ss.status, rigorous::VStatus::verified) << ss.reason;
  int steps = 0, freezes = 0;
  for (int i = 0; i <= 200; ++i) {
    const double w = lo + (hi - lo) * i / 200;
    StepResult st = step(cd, w);
    if (st.status == StepStatus::step) {
      ++steps;
      EXPECT_LE(w, ss.w_freeze + 1e-12) << "w = " << w << " steps above w_freeze";
      EXPECT_GE(st.w_next, ss.f.lower() - 1e-9) << "w = " << w;
      EXPECT_LE(st.w_next, ss.f.upper() + 1e-9) << "w = " << w;
    } else {
      ++freezes;
    }
  }
  EXPECT_GT(steps, 0);
  EXPECT_GT(freezes, 0);
}

TEST(Regions, TrappingBandOfTheFastOrbitTrapsAtRandomParameters) {
  // the fast walking fixed point over tau_l in [1, 1.01] x tau_r in [25, 25.05]: the band is
  // checked with the double map at random parameters of the box and speeds of the band
  rigorous::ParamBox pb;
  pb.tau_l = rigorous::ParamBounds{1.0, 1.01};
  pb.tau_r = rigorous::ParamBounds{25.0, 25.05};
  Orbit oc = iterate(at(1.005, 25.025), -0.7, 4000);
  ASSERT_EQ(oc.end, OrbitEnd::completed);
  rigorous::OrbitOptions ko;
  ko.params = pb;
  IPParams P;
  auto po = rigorous::prove_periodic_orbit<rigorous::IntervalD>(P, {rigorous::IntervalD(oc.w.back())}, ko);
  ASSERT_EQ(po.status, rigorous::ProofStatus::verified) << po.reason;
  rigorous::TrappingBand tb = rigorous::prove_trapping_band(P, pb, po.x, {0.05, 0.01, 1e-3});
  ASSERT_EQ(tb.status, rigorous::ProofStatus::verified) << tb.reason;
  ASSERT_EQ(tb.J.size(), 1u);
  EXPECT_LE(tb.J[0].first, po.x[0].lower());
  EXPECT_GE(tb.J[0].second, po.x[0].upper());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < 20; ++s) {
    IPConstants<double> c = at(1.0 + 0.01 * u(rng), 25.0 + 0.05 * u(rng));
    const double w = tb.J[0].first + (tb.J[0].second - tb.J[0].first) * u(rng);
    StepResult st = step(c, w);
    ASSERT_EQ(st.status, StepStatus::step);
    EXPECT_GE(st.w_next, tb.J[0].first);
    EXPECT_LE(st.w_next, tb.J[0].second);
  }
}

TEST(Regions, WindowFateOfAFastWindowLeaves) {
  // at tau_l in [1, 1.01] x tau_r in [25, 25.01] every speed of W = [-0.8, -0.6] walks faster and
  // leaves W within a few steps (double map: -0.7 -> -0.796 in 3 steps); the window mode must prove
  // it (no_survivor, nothing freezes) and the double map must agree at sample points
  rigorous::ParamBox pb;
  pb.tau_l = rigorous::ParamBounds{1.0, 1.01};
  pb.tau_r = rigorous::ParamBounds{25.0, 25.01};
  const std::pair<double, double> W{-0.8, -0.6};
  std::vector<std::pair<double, double>> start;
  for (int i = 0; i < 8; ++i) start.push_back({-0.8 + 0.025 * i, i == 7 ? -0.6 : -0.8 + 0.025 * (i + 1)});
  IPParams P;
  rigorous::WalkFate wf = rigorous::prove_walk_fate(P, pb, start, &W, 60, 4000);
  ASSERT_EQ(wf.status, rigorous::ProofStatus::verified) << wf.reason;
  EXPECT_FALSE(wf.all_freeze);
  EXPECT_GT(wf.left, 0);
  for (int i = 0; i <= 20; ++i) {
    double w = -0.8 + 0.01 * i;
    IPConstants<double> c = at(1.005, 25.005);
    int k = 0;
    for (; k < wf.max_steps && w >= W.first && w <= W.second; ++k) {
      StepResult st = step(c, w);
      if (st.status != StepStatus::step) break;
      w = st.w_next;
    }
    EXPECT_TRUE(w < W.first || w > W.second || k < wf.max_steps) << "a double walk stayed in W beyond the proven steps";
  }
}

TEST(Regions, WindowFreezesAtAStallPhaseBox) {
  // phi in [-6, -5.9755] (tau_l = 5, tau_r = 35): every speed of W = [-0.8, -0.1] drifts up to the
  // stall-type freezing boundary (~ -0.419) and freezes. The window proof uses the monotone-freeze
  // lemma ([freeze_from, 0) frozen from one verified freeze) and the crossing-curve images; the
  // double map (grid march + bracketed Newton, fog_explore) must agree: every sampled walk freezes
  // within the proven number of steps, and speeds above freeze_from freeze at the first step.
  rigorous::ParamBox pb;
  pb.phi = rigorous::ParamBounds{-6.0, -5.9755};
  const std::pair<double, double> W{-0.8, -0.1};
  std::vector<std::pair<double, double>> start;
  for (int i = 0; i < 32; ++i) start.push_back({-0.8 + 0.7 * i / 32, i == 31 ? -0.1 : -0.8 + 0.7 * (i + 1) / 32});
  IPParams P;
  rigorous::WalkFate wf = rigorous::prove_walk_fate(P, pb, start, &W, 60, 300);
  ASSERT_EQ(wf.status, rigorous::ProofStatus::verified) << wf.reason;
  EXPECT_TRUE(wf.all_freeze);
  ASSERT_LT(wf.freeze_from, -0.41);
  EXPECT_GT(wf.freeze_from, -0.43);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> uphi(-6.0, -5.9755), uw(-0.8, -0.1), utop(wf.freeze_from, -0.1);
  for (int i = 0; i < 40; ++i) {
    IPRaw<double> r = ip_raw<double>(P);
    r.phi = uphi(rng);
    IPConstants<double> c = ip_constants(r);
    EXPECT_EQ(step(c, utop(rng)).status, StepStatus::freeze) << "phi " << r.phi;
    double w = uw(rng);
    const double w0 = w;
    int k = 0;
    for (; k < wf.max_steps; ++k) {
      StepResult st = step(c, w);
      if (st.status != StepStatus::step) break;
      w = st.w_next;
    }
    EXPECT_LT(k, wf.max_steps) << "phi " << r.phi << " w0 " << w0 << ": the double walk did not freeze within the proven steps";
  }
}

}  // namespace
