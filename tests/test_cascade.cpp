// Tests of the period-doubling cascade proofs (fog/rigorous/cascade.hpp, prove-cascade).
//
// Reference values come from an independent computation written here: the closed-form flow of
// docs/MODEL.md coded again in boost::multiprecision::mpfr_float at 256 bits, the reset time by a grid
// scan + pure bisection (no Newton, no interval code, no fog headers for the flow), f' from the
// docs/MODEL.md formula, and Newton on the extended system with a finite-difference Jacobian.
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/fd_newton.hpp"
#include "fog/rigorous/cascade.hpp"
#include "fog/rigorous/certificate.hpp"

using namespace fog;
using namespace fog::rigorous;
using nlohmann::json;

namespace {

using mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>, boost::multiprecision::et_off>;

// ---- independent reference (docs/MODEL.md formulas, mpfr_float) ----
struct RefModel {
  mp k, k2, A, B, c, W1, W2, D1, D2, cth, thr, phi;
  RefModel() {
    mp g("9.8"), l("0.6"), m("70"), tau_l("5"), tau_r("35");
    thr = mp("-0.1");
    mp thh = -2 * thr;
    mp pi = boost::math::constants::pi<mp>();
    k2 = g / l;
    k = sqrt(k2);
    A = tau_l / (m * l * l);
    B = tau_r * sin(thh) / (m * l);
    c = A - B;
    W1 = 2 * pi;
    W2 = 2 * pi;
    D1 = k2 + W1 * W1;
    D2 = k2 + W2 * W2;
    cth = cos(thh);
  }
  // theta, omega, omega' at time t of the step starting at (-thr, w)
  void state(const mp& w, const mp& t, mp& th, mp& om, mp& al) const {
    auto P = [&](const mp& s, mp& p, mp& dp, mp& ddp) {
      mp s1 = sin(W1 * s + phi), c1 = cos(W1 * s + phi), s2 = sin(W2 * s), c2 = cos(W2 * s);
      p = -c / k2 - A / D1 * s1 + B / D2 * s2;
      dp = -A * W1 / D1 * c1 + B * W2 / D2 * c2;
      ddp = A * W1 * W1 / D1 * s1 - B * W2 * W2 / D2 * s2;
    };
    mp p0, dp0, ddp0, p, dp, ddp;
    P(mp(0), p0, dp0, ddp0);
    P(t, p, dp, ddp);
    mp a = -thr - p0, b = (w - dp0) / k;
    mp ch = cosh(k * t), sh = sinh(k * t);
    th = a * ch + b * sh + p;
    om = k * (a * sh + b * ch) + dp;
    al = k2 * (a * ch + b * sh) + ddp;
  }
  // reset time: first grid point with theta <= thr (omega < 0 checked on the grid), then bisection
  mp reset(const mp& w) const {
    mp th, om, al, lo(0), hi;
    const mp h("0.01");
    for (int i = 1; i <= 3000; ++i) {
      hi = h * i;
      state(w, hi, th, om, al);
      if (!(om < 0)) throw std::runtime_error("reference: omega >= 0 before heel strike (freeze)");
      if (th <= thr) break;
      lo = hi;
    }
    for (int it = 0; it < 400 && hi - lo > mp("1e-70"); ++it) {
      mp mid = (lo + hi) / 2;
      state(w, mid, th, om, al);
      if (th > thr) lo = mid; else hi = mid;
    }
    return (lo + hi) / 2;
  }
  void f_fp(const mp& w, mp& f, mp& fp) const {
    mp T = reset(w), th, om, al;
    state(w, T, th, om, al);
    f = om * cth;
    fp = cth * (cosh(k * T) - al * sinh(k * T) / (k * om));
  }
};

std::vector<mp> residual(RefModel& R, const std::vector<mp>& X) {
  const std::size_t p = X.size() - 1;
  R.phi = X[p];
  std::vector<mp> G(p + 1);
  mp prod = 1;
  for (std::size_t i = 0; i < p; ++i) {
    mp f, fp;
    R.f_fp(X[i], f, fp);
    G[i] = f - X[(i + 1) % p];
    prod *= fp;
  }
  G[p] = prod + 1;
  return G;
}

// Newton with a forward-difference Jacobian and Gaussian elimination (partial pivoting).
std::vector<mp> reference_period_doubling(std::vector<mp> X) {
  RefModel R;
  return test::fd_newton([&R](const std::vector<mp>& Y) { return residual(R, Y); }, std::move(X), mp("1e-35"), mp("1e-45"),
                         30);
}

json guess_file() {
  std::ifstream in(std::string(FOG_SOURCE_DIR) + "/proofs/data/cascade_guess.json");
  if (!in) throw std::runtime_error("proofs/data/cascade_guess.json missing");
  return json::parse(in);
}

IPParams default_params() {
  IPParams P;  // defaults are m = 70, tau_l = 5, tau_r = 35, theta_reset = -0.1
  P.tau_l = "5";
  P.tau_r = "35";
  return P;
}

template <class I>
std::vector<I> points(const json& arr) {
  std::vector<I> v;
  for (const auto& s : arr) v.push_back(I(std::stod(s.get<std::string>())));
  return v;
}

bool contains(const IntervalD& x, const mp& v) { return mp(x.lower()) <= v && v <= mp(x.upper()); }

struct Fixture : ::testing::Test {
  static void SetUpTestSuite() {
    mp::default_precision(77);  // ~256 bits
    json g = guess_file();
    for (int k = 1; k <= 4; ++k) {
      const json& L = g["levels"][k - 1];
      // proof from the same candidates the proof executable uses
      PeriodDoublingProof<IntervalD> pr = prove_period_doubling<IntervalD>(
          default_params(), points<IntervalD>(L["x"]), IntervalD(std::stod(L["phi"].get<std::string>())));
      proofs().push_back(pr);
      // independent reference from the double candidates
      std::vector<mp> X;
      for (const auto& s : L["x"]) X.push_back(mp(s.get<std::string>()));
      X.push_back(mp(L["phi"].get<std::string>()));
      refs().push_back(reference_period_doubling(X));
    }
  }
  static std::vector<PeriodDoublingProof<IntervalD>>& proofs() {
    static std::vector<PeriodDoublingProof<IntervalD>> v;
    return v;
  }
  static std::vector<std::vector<mp>>& refs() {
    static std::vector<std::vector<mp>> v;
    return v;
  }
};

TEST_F(Fixture, EnclosuresContainIndependentHighPrecisionValues) {
  ASSERT_EQ(proofs().size(), 4u);
  for (int k = 1; k <= 4; ++k) {
    const auto& pr = proofs()[k - 1];
    const auto& X = refs()[k - 1];
    ASSERT_EQ(pr.status, ProofStatus::verified) << "k = " << k << ": " << pr.reason;
    EXPECT_TRUE(pr.transversal) << k;
    EXPECT_TRUE(pr.minimal_period_proven()) << k;
    const std::size_t p = pr.x.size();
    ASSERT_EQ(p, static_cast<std::size_t>(1) << (k - 1));
    EXPECT_TRUE(contains(pr.phi, X[p])) << "k = " << k << " phi_ref = " << X[p].str(25) << " enclosure "
                                        << IV<IntervalD>::str(pr.phi);
    for (std::size_t i = 0; i < p; ++i) EXPECT_TRUE(contains(pr.x[i], X[i])) << "k = " << k << " i = " << i;
    // the enclosures are tight: the proof is not vacuous
    EXPECT_LT(IV<IntervalD>::width(pr.phi), 1e-9) << k;
  }
}

TEST_F(Fixture, FeigenbaumRatiosConsistent) {
  for (int k = 2; k <= 3; ++k) {
    IntervalD d = (proofs()[k - 1].phi - proofs()[k - 2].phi) / (proofs()[k].phi - proofs()[k - 1].phi);
    std::size_t pa = refs()[k - 2].size() - 1, pb = refs()[k - 1].size() - 1, pc = refs()[k].size() - 1;
    mp dref = (refs()[k - 1][pb] - refs()[k - 2][pa]) / (refs()[k][pc] - refs()[k - 1][pb]);
    EXPECT_TRUE(contains(d, dref)) << "delta_" << k << " ref " << dref.str(20) << " enclosure " << IV<IntervalD>::str(d);
    EXPECT_LT(IV<IntervalD>::width(d), 1e-6);
  }
}

TEST_F(Fixture, SlopeMatchesFiniteDifferenceOfMultiplier) {
  // the transversality slope d(multiplier)/dphi of level 1 against a reference difference quotient
  RefModel R;
  const mp phi1 = refs()[0][1], x1 = refs()[0][0];
  const mp h("1e-20");
  auto mult = [&](const mp& phi) {
    // period-1 orbit at phi by Newton on f(x) - x with a difference quotient
    R.phi = phi;
    mp x = x1;
    for (int it = 0; it < 40; ++it) {
      mp f, fp, f2, fp2;
      R.f_fp(x, f, fp);
      mp dx = -(f - x) / (fp - 1);
      x += dx;
      if (abs(dx) < mp("1e-50")) break;
    }
    mp f, fp;
    R.f_fp(x, f, fp);
    return fp;
  };
  mp s = (mult(phi1 + h) - mult(phi1 - h)) / (2 * h);
  EXPECT_TRUE(contains(proofs()[0].slope, s)) << s.str(20) << " vs " << IV<IntervalD>::str(proofs()[0].slope);
}

TEST(Cascade, PerturbedBoxFailsTheCheck) {
  json g = guess_file();
  const json& L = g["levels"][1];
  IPParams P = default_params();
  PeriodDoublingProof<IntervalD> pr =
      prove_period_doubling<IntervalD>(P, points<IntervalD>(L["x"]), IntervalD(std::stod(L["phi"].get<std::string>())));
  ASSERT_EQ(pr.status, ProofStatus::verified) << pr.reason;
  KrawczykCheck<IntervalD> ok = krawczyk_check<IntervalD>(P, true, pr.box);
  EXPECT_TRUE(ok.inside) << ok.reason;
  // shift the phi component by three widths: the zero is no longer inside, the check must fail
  std::vector<IntervalD> bad = pr.box;
  double w = bad.back().upper() - bad.back().lower();
  bad.back() = IntervalD(bad.back().lower() + 3 * w, bad.back().upper() + 3 * w);
  EXPECT_FALSE(krawczyk_check<IntervalD>(P, true, bad).inside);
  // shift an orbit point instead
  bad = pr.box;
  double wx = bad[0].upper() - bad[0].lower();
  bad[0] = IntervalD(bad[0].lower() - 3 * wx, bad[0].upper() - 3 * wx);
  EXPECT_FALSE(krawczyk_check<IntervalD>(P, true, bad).inside);
  // a different parameter (tau_r) moves phi_2 away: the same box fails
  IPParams Q = P;
  Q.tau_r = "35.001";
  EXPECT_FALSE(krawczyk_check<IntervalD>(Q, true, pr.box).inside);
}

TEST(Cascade, WindowOrbitAttractingAndMultiprecisionLevel) {
  json g = guess_file();
  const json& W = g["windows"][2];
  IPParams P = default_params();
  P.phi = Value(W["phi"].get<std::string>());
  PeriodicOrbitProof<IntervalD> po = prove_periodic_orbit<IntervalD>(P, points<IntervalD>(W["x"]));
  ASSERT_EQ(po.status, ProofStatus::verified) << po.reason;
  EXPECT_EQ(po.period, 4);
  EXPECT_TRUE(po.attracting());
  EXPECT_TRUE(po.minimal_period_proven());
  // the same orbit at a phase where it has already lost stability: proven, but not attracting
  IPParams Q = P;
  Q.phi = "-1.3477";  // just beyond phi_3 = -1.347635...: the period-4 orbit has |multiplier| > 1
  const json& L3 = g["levels"][2];
  PeriodicOrbitProof<IntervalD> pq = prove_periodic_orbit<IntervalD>(Q, points<IntervalD>(L3["x"]));
  ASSERT_EQ(pq.status, ProofStatus::verified) << pq.reason;
  EXPECT_FALSE(pq.attracting());
  EXPECT_TRUE(IV<IntervalD>::certainly_lt(pq.multiplier, IntervalD(-1)));

  // IntervalMP at 160 bits: level 3 proven with a much narrower phi enclosure
  ScopedMpPrecision prec(160);
  std::vector<IntervalMP> xm;
  for (const auto& s : L3["x"]) xm.push_back(IntervalMP(s.get<std::string>()));
  PeriodDoublingProof<IntervalMP> pm = prove_period_doubling<IntervalMP>(default_params(), xm, IntervalMP(L3["phi"].get<std::string>()));
  ASSERT_EQ(pm.status, ProofStatus::verified) << pm.reason;
  EXPECT_LT(IV<IntervalMP>::width(pm.phi), 1e-30);
  EXPECT_TRUE(pm.transversal);
}

// Positive entropy: a 2-horseshoe of f^4 at phi = -1.3725 from the guess file is proven; the same
// candidate at a phase inside the cascade (phi = -1.30, attracting period 4: entropy 0) must fail,
// and so must a candidate whose covering interval is too long.
TEST(Cascade, HorseshoeProvenAndRejected) {
  json g = guess_file();
  const json* C = nullptr;
  for (const auto& c : g["chaos"])
    if (c["phi"] == "-1.3725") C = &c;
  ASSERT_NE(C, nullptr) << "guess file has no chaos candidate at -1.3725";
  HorseshoeCandidate h;
  h.n = (*C)["n"].get<int>();
  h.high = (*C)["variant"] == "high";
  h.u1 = std::stod((*C)["u1"].get<std::string>());
  h.u2m = std::stod((*C)["u2m"].get<std::string>());
  h.u2p = std::stod((*C)["u2p"].get<std::string>());
  h.u3 = std::stod((*C)["u3"].get<std::string>());
  IPParams P = default_params();
  P.phi = "-1.3725";
  HorseshoeProof hp = prove_horseshoe(P, h);
  ASSERT_EQ(hp.status, ProofStatus::verified) << hp.reason;
  EXPECT_GT(hp.entropy_lower, 0.17);  // log(2)/4 = 0.1733
  EXPECT_LE(hp.entropy_lower, std::log(2.0) / h.n);
  IPParams Q = default_params();
  Q.phi = "-1.30";
  EXPECT_NE(prove_horseshoe(Q, h).status, ProofStatus::verified);
  HorseshoeCandidate wide = h;
  wide.u3 = h.u3 + 0.05;  // f^n(u2) no longer exceeds u3 (low variant) / f^n(u3) fails
  EXPECT_NE(prove_horseshoe(P, wide).status, ProofStatus::verified);
  HorseshoeCandidate unordered = h;
  std::swap(unordered.u2m, unordered.u2p);
  EXPECT_NE(prove_horseshoe(P, unordered).status, ProofStatus::verified);
}

// End-to-end: the proof executable writes a certificate that --check re-verifies, and a
// perturbed certificate is rejected.
TEST(Cascade, CertificateRoundTripAndPerturbation) {
  std::string bin = std::string(FOG_BIN_DIR) + "/prove-cascade";
  if (!std::ifstream(bin)) FAIL() << "prove-cascade not built in " << FOG_BIN_DIR;
  std::string guess = std::string(FOG_SOURCE_DIR) + "/proofs/data/cascade_guess.json";
  std::string dir = ::testing::TempDir();
  std::string cert = dir + "/cascade_cert_test.json", bad = dir + "/cascade_cert_bad.json";
  std::string q = " > /dev/null 2>&1";
  auto rc = [](int s) { return WIFEXITED(s) ? WEXITSTATUS(s) : -1; };
  ASSERT_EQ(rc(std::system((bin + " --quiet --no-chaos --levels 3 --guess " + guess + " --out " + cert + q).c_str())), 0);
  EXPECT_EQ(rc(std::system((bin + " --check " + cert + q).c_str())), 0);
  json c;
  {
    std::ifstream in(cert);
    c = json::parse(in);
  }
  EXPECT_EQ(c["schema_version"], kCertificateSchemaVersion);
  EXPECT_EQ(c["kind"], "cascade");
  EXPECT_EQ(c["inputs"]["params"]["tau_r"], "35");
  // perturb phi_2: shift the box's phi component and the claimed phi by 4 widths
  json d = c;
  double lo = parse_hex(d["levels"][1]["phi"][0]), hi = parse_hex(d["levels"][1]["phi"][1]);
  double w = hi - lo;
  d["levels"][1]["phi"] = json::array({hex(lo + 4 * w), hex(hi + 4 * w)});
  d["levels"][1]["box"].back() = d["levels"][1]["phi"];
  {
    std::ofstream o(bad);
    o << d.dump(1);
  }
  EXPECT_EQ(rc(std::system((bin + " --check " + bad + q).c_str())), 1);
  // perturb a delta claim: a narrower interval that cannot contain the recomputed ratio
  json e = c;
  double dl = parse_hex(e["deltas"][0]["delta"][0]);
  e["deltas"][0]["delta"] = json::array({hex(dl + 1.0), hex(dl + 1.0)});
  {
    std::ofstream o(bad);
    o << e.dump(1);
  }
  EXPECT_EQ(rc(std::system((bin + " --check " + bad + q).c_str())), 1);
  // bad input: exit 2
  EXPECT_EQ(rc(std::system((bin + " --levels 0 --guess " + guess + q).c_str())), 2);
  EXPECT_EQ(rc(std::system((bin + " --guess /nonexistent.json" + q).c_str())), 2);
}

}  // namespace
