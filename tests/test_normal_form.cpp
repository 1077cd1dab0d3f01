// Tests of the truncated Taylor type (fog/taylor.hpp) and of the flip normal form
// (fog/rigorous/flip_normal_form.hpp).
//
// Reference values, all computed independently IN THIS FILE:
//  (a) Taylor series: closed-form coefficients (e^a/k!, derivatives of sin/cos/sinh/cosh/sqrt,
//      the geometric series, e^{sin t} = 1 + t + t^2/2 - t^4/8 - t^5/15 - t^6/240 + ...), in double
//      and in a 256-bit mpfr_float; interval results must contain the mpfr values.
//  (b) g'' and g''' of g = f^p at the flip points k = 1..4: the docs/MODEL.md closed-form flow coded
//      again here in 256-bit mpfr_float (no fog flow headers), the reset time by a grid scan,
//      bisection and Newton, the flip point by Newton on the extended system (finite-difference
//      Jacobian), then g'' and g''' by central differences of f^p with Richardson extrapolation:
//        D2(h) = (g(x+h) - 2g(x) + g(x-h))/h^2,  D3(h) = (g(x+2h) - 2g(x+h) + 2g(x-h) - g(x-2h))/(2h^3),
//        R(h) = (4 D(h/2) - D(h))/3  (error O(h^4)),  h = 1e-9; error estimate |R(h) - R(h/2)|,
//      asserted to be below 1e-3 of the enclosure's width (so the containment test is meaningful).
//  (c) one-step Taylor coefficients (T_k, f_k, k = 1..3) at a point: the same reference model,
//      Richardson central differences of T(w) and f(w).
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/fd_newton.hpp"
#include "common/mp_math.hpp"
#include "fog/rigorous/cascade.hpp"
#include "fog/rigorous/flip_normal_form.hpp"
#include "fog/taylor.hpp"

namespace {
// 77 decimal digits (~256 bits), fixed: a type private to the tests (its fog::Math is
// tests/common/mp_math.hpp, plain mpfr), so that it cannot clash with a library one.
using mp = fog::test::MpFixed<77>;
}  // namespace

namespace {

using namespace fog;
using namespace fog::rigorous;
using nlohmann::json;

bool contains(const IntervalD& x, const mp& v) { return mp(x.lower()) <= v && v <= mp(x.upper()); }
bool contains(const IntervalMP& x, const mp& v) {
  const mpfi_srcptr r = IV<IntervalMP>::raw(x);
  return mpfr_cmp(v.backend().data(), &r->left) >= 0 && mpfr_cmp(v.backend().data(), &r->right) <= 0;
}
double width(const IntervalD& x) { return IV<IntervalD>::width(x); }
/// x meets [v - e, v + e]
bool meets(const IntervalMP& x, const mp& v, const mp& e) {
  const mpfi_srcptr r = IV<IntervalMP>::raw(x);
  mp hi = v + e, lo = v - e;
  return mpfr_cmp(hi.backend().data(), &r->left) >= 0 && mpfr_cmp(lo.backend().data(), &r->right) <= 0;
}

// ---------------------------------------------------------------------------------------------
// (a) the Taylor type
// ---------------------------------------------------------------------------------------------

/// Closed-form coefficients of the elementary functions of a + eps, order 3.
template <class R>
struct Series {
  std::vector<R> exp, sin, cos, sinh, cosh, sqrt;
};
template <class R, class F>
Series<R> series_at(const R& a, F fn) {
  R e = fn.exp(a), s = fn.sin(a), c = fn.cos(a), sh = fn.sinh(a), ch = fn.cosh(a), r = fn.sqrt(a);
  Series<R> S;
  S.exp = {e, e, e / 2, e / 6};
  S.sin = {s, c, -s / 2, -c / 6};
  S.cos = {c, -s, -c / 2, s / 6};
  S.sinh = {sh, ch, sh / 2, ch / 6};
  S.cosh = {ch, sh, ch / 2, sh / 6};
  S.sqrt = {r, 1 / (2 * r), -1 / (8 * a * r), 1 / (16 * a * a * r)};
  return S;
}
struct DoubleFns {
  double exp(double x) const { return std::exp(x); }
  double sin(double x) const { return std::sin(x); }
  double cos(double x) const { return std::cos(x); }
  double sinh(double x) const { return std::sinh(x); }
  double cosh(double x) const { return std::cosh(x); }
  double sqrt(double x) const { return std::sqrt(x); }
};
struct MpFns {
  mp exp(const mp& x) const { return boost::multiprecision::exp(x); }
  mp sin(const mp& x) const { return boost::multiprecision::sin(x); }
  mp cos(const mp& x) const { return boost::multiprecision::cos(x); }
  mp sinh(const mp& x) const { return boost::multiprecision::sinh(x); }
  mp cosh(const mp& x) const { return boost::multiprecision::cosh(x); }
  mp sqrt(const mp& x) const { return boost::multiprecision::sqrt(x); }
};

/// The library jets of the elementary functions at a + eps, in scalar S.
template <class S>
std::vector<Taylor<S, 3>> library_jets(const S& a) {
  using T = Taylor<S, 3>;
  using M = Math<T>;
  T x = T::variable(a);
  return {M::exp(x), M::sin(x), M::cos(x), M::sinh(x), M::cosh(x), M::sqrt(x)};
}

TEST(Taylor, ElementaryFunctionsDouble) {
  const double a = 0.3;
  Series<double> S = series_at(a, DoubleFns{});
  std::vector<std::vector<double>> ref = {S.exp, S.sin, S.cos, S.sinh, S.cosh, S.sqrt};
  std::vector<Taylor<double, 3>> got = library_jets(a);
  for (std::size_t f = 0; f < ref.size(); ++f)
    for (int k = 0; k <= 3; ++k) EXPECT_NEAR(got[f][k], ref[f][k], 1e-15 * (1 + std::fabs(ref[f][k]))) << f << " " << k;
  // arithmetic: 1/(1 - t) = sum t^k; (1 + t)^2 / (1 + t) = 1 + t; exp(t) exp(-t) = 1
  using T = Taylor<double, 3>;
  T t = T::variable(0.0);
  T geo = T(1) / (T(1) - t);
  for (int k = 0; k <= 3; ++k) EXPECT_DOUBLE_EQ(geo[k], 1.0);
  T q = ((T(1) + t) * (T(1) + t)) / (T(1) + t);
  EXPECT_DOUBLE_EQ(q[0], 1.0);
  EXPECT_DOUBLE_EQ(q[1], 1.0);
  EXPECT_DOUBLE_EQ(q[2], 0.0);
  EXPECT_DOUBLE_EQ(q[3], 0.0);
  T one = Math<T>::exp(t) * Math<T>::exp(-t);
  EXPECT_DOUBLE_EQ(one[0], 1.0);
  for (int k = 1; k <= 3; ++k) EXPECT_NEAR(one[k], 0.0, 1e-16);
}

TEST(Taylor, CompositionsAndHigherOrder) {
  // e^{sin t} = 1 + t + t^2/2 + 0 t^3 - t^4/8 - t^5/15 - t^6/240 (order 6: N is a template parameter)
  using T6 = Taylor<double, 6>;
  T6 t = T6::variable(0.0);
  T6 e = Math<T6>::exp(Math<T6>::sin(t));
  const double ref[7] = {1, 1, 0.5, 0, -1.0 / 8, -1.0 / 15, -1.0 / 240};
  for (int k = 0; k <= 6; ++k) EXPECT_NEAR(e[k], ref[k], 1e-15) << k;
  // sqrt(cosh(t)^2 - sinh(t)^2) = 1; sin^2 + cos^2 = 1 on a jet at 0.7
  T6 u = T6::variable(0.7);
  T6 s, c, sh, ch;
  Math<T6>::sincos(u, s, c);
  Math<T6>::sinhcosh(u, sh, ch);
  T6 one = s * s + c * c, two = Math<T6>::sqrt(ch * ch - sh * sh);
  EXPECT_NEAR(one[0], 1.0, 1e-15);
  EXPECT_NEAR(two[0], 1.0, 1e-14);
  for (int k = 1; k <= 6; ++k) {
    EXPECT_NEAR(one[k], 0.0, 1e-14) << k;
    EXPECT_NEAR(two[k], 0.0, 1e-13) << k;
  }
  // series composition: compose(jet of exp at 0, jet of sin at 0) = jet of exp(sin t) - ...
  using T3 = Taylor<double, 3>;
  T3 x = T3::variable(0.0);
  T3 F = Math<T3>::exp(x);                            // e^y at y = 0
  T3 h = Math<T3>::sin(x);                            // sin t at t = 0 (h_0 = 0)
  T3 comp = cascade::compose(F, h), direct = Math<T3>::exp(Math<T3>::sin(x));
  for (int k = 0; k <= 3; ++k) EXPECT_NEAR(comp[k], direct[k], 1e-15) << k;
  // with a non-zero constant part: F = jet of cos at y0 = sin(0.4), h = jet of sin at 0.4
  T3 z = T3::variable(0.4);
  T3 hs = Math<T3>::sin(z), Fc = Math<T3>::cos(T3::variable(std::sin(0.4)));
  T3 c2 = cascade::compose(Fc, hs), d2 = Math<T3>::cos(Math<T3>::sin(z));
  for (int k = 0; k <= 3; ++k) EXPECT_NEAR(c2[k], d2[k], 1e-15) << k;
}

TEST(Taylor, MultiprecisionAndIntervalContainment) {
  const mp a("0.3");
  Series<mp> S = series_at(a, MpFns{});
  std::vector<std::vector<mp>> ref = {S.exp, S.sin, S.cos, S.sinh, S.cosh, S.sqrt};
  std::vector<Taylor<mp, 3>> got = library_jets(a);
  for (std::size_t f = 0; f < ref.size(); ++f)
    for (int k = 0; k <= 3; ++k) EXPECT_LT(abs(got[f][k] - ref[f][k]), mp("1e-70")) << f << " " << k;
  // IntervalD / IntervalMP on the exact double 0.3: must contain the mpfr values at that double
  const double ad = 0.3;
  Series<mp> Sd = series_at(mp(ad), MpFns{});
  std::vector<std::vector<mp>> refd = {Sd.exp, Sd.sin, Sd.cos, Sd.sinh, Sd.cosh, Sd.sqrt};
  std::vector<Taylor<IntervalD, 3>> gi = library_jets(IntervalD(ad));
  ScopedMpPrecision prec(128);
  std::vector<Taylor<IntervalMP, 3>> gm = library_jets(IV<IntervalMP>::make_point(ad));
  for (std::size_t f = 0; f < refd.size(); ++f)
    for (int k = 0; k <= 3; ++k) {
      EXPECT_TRUE(contains(gi[f][k], refd[f][k])) << f << " " << k << " " << IV<IntervalD>::str(gi[f][k]);
      EXPECT_LT(width(gi[f][k]), 1e-14) << f << " " << k;
      EXPECT_TRUE(contains(gm[f][k], refd[f][k])) << f << " " << k;
      EXPECT_LT(IV<IntervalMP>::width(gm[f][k]), 1e-30) << f << " " << k;
    }
  // division and a composition in intervals: 1/(1 - t) at t = 0 contains 1; exp(sin t) order 3
  using TI = Taylor<IntervalD, 3>;
  TI t = TI::variable(IntervalD(0));
  TI e = Math<TI>::exp(Math<TI>::sin(t)), g = TI(1) / (TI(1) - t);
  const double er[4] = {1, 1, 0.5, 0};
  for (int k = 0; k <= 3; ++k) {
    EXPECT_TRUE(IV<IntervalD>::contains(e[k], er[k])) << k;
    EXPECT_TRUE(IV<IntervalD>::contains(g[k], 1.0)) << k;
  }
}

// ---------------------------------------------------------------------------------------------
// independent reference model (docs/MODEL.md closed form, mpfr 256 bits)
// ---------------------------------------------------------------------------------------------

struct RefModel {
  mp k, k2, A, B, c, W1, W2, D1, D2, cth, thr, phi;
  RefModel() {
    mp g("9.8"), l("0.6"), m("70"), tau_l("5"), tau_r("35");
    thr = mp("-0.1");
    mp thh = -2 * thr;  // hip rule twice_step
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
  void state(const mp& w, const mp& t, mp& th, mp& om) const {
    auto P = [&](const mp& s, mp& p, mp& dp) {
      mp s1 = sin(W1 * s + phi), c1 = cos(W1 * s + phi), s2 = sin(W2 * s), c2 = cos(W2 * s);
      p = -c / k2 - A / D1 * s1 + B / D2 * s2;
      dp = -A * W1 / D1 * c1 + B * W2 / D2 * c2;
    };
    mp p0, dp0, p, dp;
    P(mp(0), p0, dp0);
    P(t, p, dp);
    mp a = -thr - p0, b = (w - dp0) / k;
    mp ch = cosh(k * t), sh = sinh(k * t);
    th = a * ch + b * sh + p;
    om = k * (a * sh + b * ch) + dp;
  }
  /// First crossing: grid scan (omega < 0 on the grid), 40 bisections, then Newton in the bracket.
  mp reset(const mp& w) const {
    mp th, om, lo(0), hi;
    const mp h("0.02");
    for (int i = 1; i <= 1500; ++i) {
      hi = h * i;
      state(w, hi, th, om);
      if (!(om < 0)) throw std::runtime_error("reference: omega >= 0 before heel strike (freeze)");
      if (th <= thr) break;
      lo = hi;
    }
    for (int it = 0; it < 40; ++it) {
      mp mid = (lo + hi) / 2;
      state(w, mid, th, om);
      if (th > thr) lo = mid; else hi = mid;
    }
    mp t = (lo + hi) / 2;
    for (int it = 0; it < 12; ++it) {
      state(w, t, th, om);
      mp dt = (th - thr) / om;
      t -= dt;
      if (!(t >= lo && t <= hi)) throw std::runtime_error("reference Newton left the bracket");
      if (abs(dt) < mp("1e-74")) break;
    }
    return t;
  }
  mp f(const mp& w) const {
    mp th, om;
    state(w, reset(w), th, om);
    return om * cth;
  }
  mp g(mp x, std::size_t p) const {
    for (std::size_t i = 0; i < p; ++i) x = f(x);
    return x;
  }
  /// f'(w) by a central difference (step 1e-30: error ~1e-60 relative, far below what is needed)
  mp fprime(const mp& w) const {
    const mp h("1e-30");
    return (f(w + h) - f(w - h)) / (2 * h);
  }
};

/// Newton on the extended system (x_0..x_{p-1}, phi), forward-difference Jacobian.
std::vector<mp> reference_flip_point(std::vector<mp> X) {
  RefModel R;
  const std::size_t n = X.size(), p = n - 1;
  auto residual = [&](const std::vector<mp>& Y) {
    R.phi = Y[p];
    std::vector<mp> G(n);
    mp prod = 1;
    for (std::size_t i = 0; i < p; ++i) {
      G[i] = R.f(Y[i]) - Y[(i + 1) % p];
      prod *= R.fprime(Y[i]);
    }
    G[p] = prod + 1;
    return G;
  };
  // the FD Jacobian limits convergence to ~linear 1e-25 steps: stop at steps below 1e-22
  return test::fd_newton(residual, std::move(X), mp("1e-25"), mp("1e-22"), 20);
}

/// Richardson-extrapolated central differences of a function F at x: second and third
/// derivatives with error estimates.
template <class F>
void fd_derivatives(F fn, const mp& x, const mp& h, mp& d2, mp& e2, mp& d3, mp& e3) {
  auto D2 = [&](const mp& s) { return (fn(x + s) - 2 * fn(x) + fn(x - s)) / (s * s); };
  auto D3 = [&](const mp& s) { return (fn(x + 2 * s) - 2 * fn(x + s) + 2 * fn(x - s) - fn(x - 2 * s)) / (2 * s * s * s); };
  mp a2 = D2(h), b2 = D2(h / 2), c2 = D2(h / 4);
  mp a3 = D3(h), b3 = D3(h / 2), c3 = D3(h / 4);
  mp r2h = (4 * b2 - a2) / 3, r2h2 = (4 * c2 - b2) / 3;
  mp r3h = (4 * b3 - a3) / 3, r3h2 = (4 * c3 - b3) / 3;
  d2 = r2h2;
  e2 = abs(r2h2 - r2h);
  d3 = r3h2;
  e3 = abs(r3h2 - r3h);
}
template <class F>
mp fd_first(F fn, const mp& x, const mp& h, mp& err) {
  auto D1 = [&](const mp& s) { return (fn(x + s) - fn(x - s)) / (2 * s); };
  mp a = D1(h), b = D1(h / 2), c = D1(h / 4);
  mp r1 = (4 * b - a) / 3, r2 = (4 * c - b) / 3;
  err = abs(r2 - r1);
  return r2;
}

json guess_file() {
  std::ifstream in(std::string(FOG_SOURCE_DIR) + "/proofs/data/cascade_guess.json");
  if (!in) throw std::runtime_error("proofs/data/cascade_guess.json missing");
  return json::parse(in);
}

IPParams cascade_params(const char* phi = "-1.3") {
  IPParams P;  // defaults: g = 9.8, l = 0.6, m = 70, theta_reset = -0.1, hip rule twice_step, f = 1
  P.tau_l = "5";
  P.tau_r = "35";
  P.phi = phi;
  P.validate();
  return P;
}

// ---------------------------------------------------------------------------------------------
// (b) normal form at the flip points k = 1..4 vs finite differences in mpfr
// ---------------------------------------------------------------------------------------------

struct FlipRef {
  std::vector<mp> X;  // x_0..x_{p-1}, phi
  mp g2, e2, g3, e3;
};

struct NormalFormFixture : ::testing::Test {
  static void SetUpTestSuite() {
    json g = guess_file();
    for (int k = 1; k <= 4; ++k) {
      const json& L = g["levels"][k - 1];
      std::vector<IntervalD> xg;
      std::vector<mp> X;
      for (const auto& s : L["x"]) {
        xg.push_back(IntervalD(std::stod(s.get<std::string>())));
        X.push_back(mp(s.get<std::string>()));
      }
      X.push_back(mp(L["phi"].get<std::string>()));
      proofs().push_back(prove_period_doubling<IntervalD>(cascade_params(), xg,
                                                          IntervalD(std::stod(L["phi"].get<std::string>()))));
      FlipRef r;
      r.X = reference_flip_point(X);
      RefModel R;
      const std::size_t p = r.X.size() - 1;
      R.phi = r.X[p];
      fd_derivatives([&](const mp& x) { return R.g(x, p); }, r.X[0], mp("1e-9"), r.g2, r.e2, r.g3, r.e3);
      refs().push_back(r);
    }
  }
  static std::vector<PeriodDoublingProof<IntervalD>>& proofs() {
    static std::vector<PeriodDoublingProof<IntervalD>> v;
    return v;
  }
  static std::vector<FlipRef>& refs() {
    static std::vector<FlipRef> v;
    return v;
  }
};

TEST_F(NormalFormFixture, EnclosuresContainFiniteDifferenceValuesK1to4) {
  ASSERT_EQ(proofs().size(), 4u);
  for (int k = 1; k <= 4; ++k) {
    const PeriodDoublingProof<IntervalD>& pr = proofs()[k - 1];
    const FlipRef& r = refs()[k - 1];
    ASSERT_EQ(pr.status, ProofStatus::verified) << k << ": " << pr.reason;
    // the reference flip point lies in the proven box (independent check of the inputs)
    for (std::size_t i = 0; i < pr.box.size(); ++i) ASSERT_TRUE(contains(pr.box[i], r.X[i])) << k << " " << i;
    std::vector<IntervalD> x(pr.box.begin(), pr.box.end() - 1);
    FlipNormalForm<IntervalD> nf = flip_normal_form<IntervalD>(cascade_params(), x, pr.box.back());
    ASSERT_EQ(nf.status, ProofStatus::verified) << k << ": " << nf.reason;
    EXPECT_TRUE(nf.computed);
    EXPECT_TRUE(IV<IntervalD>::contains(nf.g1, -1.0)) << k;
    // the FD errors are far below the enclosure widths, so containment is a real test
    EXPECT_LT(r.e2, mp(1e-3 * width(nf.g2))) << k << " FD error g'' " << r.e2;
    EXPECT_LT(r.e3, mp(1e-3 * width(nf.g3))) << k << " FD error g''' " << r.e3;
    std::printf("k = %d: g'' = %s (FD error %.1e, enclosure width %.1e), g''' = %s (FD error %.1e, width %.1e)\n", k,
                r.g2.str(20).c_str(), static_cast<double>(r.e2), width(nf.g2), r.g3.str(20).c_str(),
                static_cast<double>(r.e3), width(nf.g3));
    EXPECT_TRUE(contains(nf.g2, r.g2)) << k << ": g'' " << IV<IntervalD>::str(nf.g2) << " vs " << r.g2;
    EXPECT_TRUE(contains(nf.g3, r.g3)) << k << ": g''' " << IV<IntervalD>::str(nf.g3) << " vs " << r.g3;
    mp a = r.g2 / 2, b = r.g3 / 6, c = a * a + b;
    EXPECT_TRUE(contains(nf.c, c)) << k << ": c " << IV<IntervalD>::str(nf.c) << " vs " << c;
    EXPECT_TRUE(nf.nondegenerate && nf.supercritical && !nf.subcritical) << k;
    EXPECT_TRUE(contains(nf.schwarzian, -6 * c)) << k;
    // the enclosures are tight enough to mean something: relative width of c below 1e-3
    EXPECT_LT(width(nf.c), 1e-3 * std::fabs(nf.c.lower())) << k;
  }
}

TEST_F(NormalFormFixture, MultiprecisionEnclosuresK1K2) {
  ScopedMpPrecision prec(128);
  for (int k = 1; k <= 2; ++k) {
    const FlipRef& r = refs()[k - 1];
    const std::size_t p = r.X.size() - 1;
    // boxes of radius 1e-30 around the reference flip point (accurate to ~1e-45: its residual
    // uses f' by a 1e-30 central difference at 256 bits)
    std::vector<IntervalMP> x;
    auto box = [&](const mp& v) {
      IntervalMP c(v.str(40, std::ios_base::scientific));
      return c + IV<IntervalMP>::from_bounds(-1e-30, 1e-30);
    };
    for (std::size_t i = 0; i < p; ++i) x.push_back(box(r.X[i]));
    FlipNormalForm<IntervalMP> nf = flip_normal_form<IntervalMP>(cascade_params(), x, box(r.X[p]));
    ASSERT_EQ(nf.status, ProofStatus::verified) << k << ": " << nf.reason;
    // here the enclosure is far narrower than the FD error: it must meet [ref - err, ref + err]
    EXPECT_TRUE(meets(nf.g2, r.g2, r.e2)) << k << " " << nf.g2 << " vs " << r.g2 << " +- " << r.e2;
    EXPECT_TRUE(meets(nf.g3, r.g3, r.e3)) << k << " " << nf.g3 << " vs " << r.g3 << " +- " << r.e3;
    EXPECT_TRUE(nf.supercritical) << k;
    // much tighter than the double enclosure over the Krawczyk box
    FlipNormalForm<IntervalD> nd = flip_normal_form<IntervalD>(
        cascade_params(), std::vector<IntervalD>(proofs()[k - 1].box.begin(), proofs()[k - 1].box.end() - 1),
        proofs()[k - 1].box.back());
    EXPECT_LT(IV<IntervalMP>::width(nf.c), 1e-3 * width(nd.c)) << k;
  }
}

// Wrong inputs must not verify: a phase box away from phi_k (g' no longer contains -1) and boxes
// that are not an orbit (f(x_0) misses x_1).
TEST_F(NormalFormFixture, RejectsBoxesThatAreNotAFlipPoint) {
  const PeriodDoublingProof<IntervalD>& pr = proofs()[1];  // k = 2
  std::vector<IntervalD> x(pr.box.begin(), pr.box.end() - 1);
  IntervalD phi = pr.box.back();
  FlipNormalForm<IntervalD> off = flip_normal_form<IntervalD>(cascade_params(), x, phi + IntervalD(1e-4));
  EXPECT_EQ(off.status, ProofStatus::not_verified);
  std::vector<IntervalD> y = x;
  y[1] = y[1] + IntervalD(1e-6);
  FlipNormalForm<IntervalD> notorbit = flip_normal_form<IntervalD>(cascade_params(), y, phi);
  EXPECT_EQ(notorbit.status, ProofStatus::not_verified);
  EXPECT_NE(notorbit.reason.find("misses"), std::string::npos) << notorbit.reason;
  EXPECT_EQ(flip_normal_form<IntervalD>(cascade_params(), {}, phi).status, ProofStatus::not_verified);
}

// ---------------------------------------------------------------------------------------------
// (c) one step at a point: Taylor coefficients of T(w) and f(w) vs finite differences
// ---------------------------------------------------------------------------------------------

TEST(StepTaylor, OneStepCoefficientsMatchFiniteDifferences) {
  const double w0 = -0.41;  // the exact double nearest -0.41 is the point for every computation
  RefModel R;
  R.phi = mp("-1.3");
  const mp wm(w0), h("1e-9");
  // references: T'(w), T''/2, T'''/6 and f'(w), f''/2, f'''/6 by Richardson central differences
  mp eT1, eT2, eT3, ef1, ef2, ef3, T2, T3, f2, f3;
  auto Tfun = [&](const mp& w) { return R.reset(w); };
  auto ffun = [&](const mp& w) { return R.f(w); };
  mp T1 = fd_first(Tfun, wm, h, eT1), f1 = fd_first(ffun, wm, h, ef1);
  fd_derivatives(Tfun, wm, h, T2, eT2, T3, eT3);
  fd_derivatives(ffun, wm, h, f2, ef2, f3, ef3);
  const mp refT[4] = {R.reset(wm), T1, T2 / 2, T3 / 6}, reff[4] = {R.f(wm), f1, f2 / 2, f3 / 6};
  const mp errT[4] = {mp(0), eT1, eT2 / 2, eT3 / 6}, errf[4] = {mp(0), ef1, ef2 / 2, ef3 / 6};
  for (int k = 1; k <= 3; ++k) {
    EXPECT_LT(errT[k], mp("1e-20")) << k << " FD error estimate of T_k";
    EXPECT_LT(errf[k], mp("1e-20")) << k << " FD error estimate of f_k";
  }
  IPParams P = cascade_params("-1.3");
  // library in mpfr (Taylor<mp, 3> through the generic model code), T_0 from the reference
  {
    using T = Taylor<mp, 3>;
    IPConstants<T> ct = ip_constants(fog::lift_raw<T>(ip_raw<mp>(P)));
    cascade::StepTaylor<mp, 3> st = cascade::step_taylor(ct, T::variable(wm), refT[0]);
    for (int k = 0; k <= 3; ++k) {
      EXPECT_LT(abs(st.T[k] - refT[k]), errT[k] + mp("1e-20") * (1 + abs(refT[k]))) << "T_" << k;
      EXPECT_LT(abs(st.f[k] - reff[k]), errf[k] + mp("1e-20") * (1 + abs(reff[k]))) << "f_" << k;
    }
  }
  // library in double
  {
    using T = Taylor<double, 3>;
    IPConstants<T> ct = ip_constants(fog::lift_raw<T>(ip_raw<double>(P)));
    cascade::StepTaylor<double, 3> st = cascade::step_taylor(ct, T::variable(w0), static_cast<double>(refT[0]));
    for (int k = 0; k <= 3; ++k) {
      EXPECT_NEAR(st.T[k], static_cast<double>(refT[k]), 1e-9 * (1 + std::fabs(static_cast<double>(refT[k])))) << k;
      EXPECT_NEAR(st.f[k], static_cast<double>(reff[k]), 1e-9 * (1 + std::fabs(static_cast<double>(reff[k])))) << k;
    }
  }
  // IntervalD: T_0 from verified_step on the point box; every coefficient must contain the reference
  {
    using T = Taylor<IntervalD, 3>;
    IPRaw<IntervalD> raw = ip_raw<IntervalD>(P);
    VerifiedStep<IntervalD> vs = verified_step(ip_constants(raw), IntervalD(w0));
    ASSERT_EQ(vs.status, VStatus::verified) << vs.reason;
    IPConstants<T> ct = ip_constants(fog::lift_raw<T>(raw));
    cascade::StepTaylor<IntervalD, 3> st = cascade::step_taylor(ct, T::variable(IntervalD(w0)), vs.T);
    for (int k = 0; k <= 3; ++k) {
      EXPECT_TRUE(contains(st.T[k], refT[k])) << "T_" << k << " " << IV<IntervalD>::str(st.T[k]) << " vs " << refT[k];
      EXPECT_TRUE(contains(st.f[k], reff[k])) << "f_" << k << " " << IV<IntervalD>::str(st.f[k]) << " vs " << reff[k];
      EXPECT_LT(width(st.f[k]), 1e-8 * (1 + std::fabs(static_cast<double>(reff[k])))) << k;
    }
    EXPECT_TRUE(contains(vs.df_dw, reff[1]));  // consistency with verified_step's own f'
  }
}

}  // namespace
