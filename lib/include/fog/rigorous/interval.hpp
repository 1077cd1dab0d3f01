// fog/rigorous/interval.hpp -- rigorous interval scalars for the generic model code.
//
// Two interval types, both usable as the scalar S of fog/ip_model.hpp (through fog::Math<S>):
//
//  * IntervalD  = boost::numeric::interval<double, Policies> with
//      - rounding policy `rounded_arith_rn_eft` (this file): outward rounding for + - * / sqrt
//        WITHOUT switching the FPU rounding mode. Each operation is computed once in the default
//        round-to-nearest mode and its exact rounding error is recovered with an error-free
//        transformation (TwoSum for + -, FMA residual for * / sqrt). From the sign of the error
//        the correctly rounded RD / RU results follow exactly: RD(x) = s if err >= 0 else
//        pred(s). Results are the same as Boost's rounded_arith_std with a switched rounding
//        mode (the tests compare every operation with MPFR_RNDD / MPFR_RNDU), but they cannot be
//        broken by the optimiser: GCC without -frounding-math assumes round-to-nearest and may
//        CSE `x + y` across fesetround() calls or fold -((-x) - y) into x + y (Boost's default
//        rounded_arith_opp), which silently turns [RD, RU] into [RN, RN]. Here the code is
//        *correct* under exactly the assumption GCC makes (round-to-nearest, IEEE binary64, no
//        -ffast-math; checked at compile time below). Measured with this GCC 12.2 (x86_64):
//        Boost's default policy (save_state<rounded_arith_opp>) returns [0.1]+[0.2] with
//        lo == hi at -O2 (constants folded), and save_state<rounded_arith_std> returns [1]/[3]
//        with lo == hi at -O2 even WITH -frounding-math; both are correct at -O0. The tests
//        (test_interval_arith) compare every operation with MPFR RNDD/RNDU. Tiny results (|r| < 2^-960, where the
//        residual may itself underflow) and overflows are widened by one ulp / to the next
//        representable bound, which is conservative.
//      - checking policy `checking_reject` (this file): creating an empty interval or a NaN
//        endpoint throws fog::rigorous::DomainError; NaN results of the rounded operations
//        (0 * inf, inf - inf) also throw.
//      - transcendentals exp, sinh, cosh, sin, cos through MPFR at 53 bits (interval.cpp):
//        each endpoint is evaluated by a correctly rounded MPFR call whose ternary value tells
//        on which side of the exact value the result lies, which yields exactly the RNDD and
//        RNDU results (one MPFR call per endpoint instead of two); monotone pieces are used for
//        exp / sinh (increasing) and cosh (minimum 1 at 0); for sin / cos every multiple j pi/2
//        that may lie in the argument is found with a 128-bit MPFR enclosure of pi, and the
//        extremum values +-1 are included. Arguments wider than 2 pi, or of magnitude > 1e17,
//        give [-1, 1]. Boost.Interval's own transcendental functions are never used.
//  * IntervalMP = boost::multiprecision::mpfi_float with et_off (MPFI: correctly rounded outward interval
//    arithmetic and transcendentals at a variable precision; set it in bits with
//    set_mp_precision_bits or the RAII ScopedMpPrecision; values keep the precision they were
//    created with).
//
// `IV<I>` is a uniform traits layer for the algorithms (endpoints as conservative doubles,
// midpoint, hull, intersection, certain comparisons, bisection, construction from doubles).
// Hex-float I/O: hex(double) prints "%a", parse_hex reads it back exactly.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <boost/multiprecision/mpfi.hpp>
#include <boost/numeric/interval.hpp>

#include "fog/scalar.hpp"
#include "fog/value.hpp"

#if defined(__FAST_MATH__)
#error "fog/rigorous/interval.hpp: -ffast-math breaks the error-free transformations (outward rounding)"
#endif
static_assert(std::numeric_limits<double>::is_iec559, "IEEE binary64 double required");

namespace fog::rigorous {

/// An interval operation outside its domain (empty interval, NaN, sqrt of a negative number...).
class DomainError : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

namespace detail {

/// The next double above x (IEEE binary64 bit pattern; the same results as std::nextafter(x, +inf),
/// which is a library call on the hot path of every outward rounding): +inf and NaN map to
/// themselves, +-0 to the smallest subnormal.
inline double succ(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;  // +inf, NaN
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  u = x > 0 ? u + 1 : u - 1;
  std::memcpy(&x, &u, sizeof u);
  return x;
}
/// The next double below x (std::nextafter(x, -inf)).
inline double pred(double x) { return -succ(-x); }
/// Below this magnitude an FMA residual may be inexact (underflow): widen instead.
constexpr double kTiny = 0x1p-960;
constexpr double kMax = DBL_MAX;

[[noreturn]] void throw_nan(const char* op);

}  // namespace detail

/// Boost.Interval rounding policy: outward rounding by error-free transformations in the default
/// round-to-nearest mode (see the file comment). Stateless; no FPU mode changes.
struct rounded_arith_rn_eft {
  void init() {}

  // ---- conversions ----
  template <class U>
  double conv_down(const U& v) {
    if constexpr (std::is_floating_point_v<U>) {
      if constexpr (sizeof(U) <= sizeof(double)) {
        return static_cast<double>(v);
      } else {
        double d = static_cast<double>(v);
        return (static_cast<U>(d) > v) ? detail::pred(d) : d;
      }
    } else {
      static_assert(std::is_integral_v<U>, "conv_down: arithmetic types only");
      double d = static_cast<double>(v);
      return (static_cast<long double>(d) > static_cast<long double>(v)) ? detail::pred(d) : d;
    }
  }
  template <class U>
  double conv_up(const U& v) {
    if constexpr (std::is_floating_point_v<U>) {
      if constexpr (sizeof(U) <= sizeof(double)) {
        return static_cast<double>(v);
      } else {
        double d = static_cast<double>(v);
        return (static_cast<U>(d) < v) ? detail::succ(d) : d;
      }
    } else {
      static_assert(std::is_integral_v<U>, "conv_up: arithmetic types only");
      double d = static_cast<double>(v);
      return (static_cast<long double>(d) < static_cast<long double>(v)) ? detail::succ(d) : d;
    }
  }

  // ---- + - : TwoSum (Knuth), exact in round-to-nearest for finite operands ----
  static double sum_err(double a, double b, double s) {
    double bb = s - a;
    return (a - (s - bb)) + (b - bb);
  }
  double add_down(double a, double b) {
    double s = a + b;
    if (!std::isfinite(s)) return nonfinite(a, b, s, false, "+");
    return sum_err(a, b, s) < 0 ? detail::pred(s) : s;
  }
  double add_up(double a, double b) {
    double s = a + b;
    if (!std::isfinite(s)) return nonfinite(a, b, s, true, "+");
    return sum_err(a, b, s) > 0 ? detail::succ(s) : s;
  }
  double sub_down(double a, double b) { return add_down(a, -b); }
  double sub_up(double a, double b) { return add_up(a, -b); }

  // ---- * : residual fma(a, b, -p) is exact unless the product is tiny ----
  double mul_down(double a, double b) {
    double p = a * b;
    if (!std::isfinite(p)) return nonfinite(a, b, p, false, "*");
    if (a == 0 || b == 0) return p;
    if (std::fabs(p) < detail::kTiny) return detail::pred(p);
    return std::fma(a, b, -p) < 0 ? detail::pred(p) : p;
  }
  double mul_up(double a, double b) {
    double p = a * b;
    if (!std::isfinite(p)) return nonfinite(a, b, p, true, "*");
    if (a == 0 || b == 0) return p;
    if (std::fabs(p) < detail::kTiny) return detail::succ(p);
    return std::fma(a, b, -p) > 0 ? detail::succ(p) : p;
  }

  // ---- / : remainder r = a - q b = fma(-q, b, a) is exact (q, a not tiny); a/b = q + r/b ----
  double div_down(double a, double b) {
    double q = a / b;
    if (!std::isfinite(q) || b == 0) return div_nonfinite(a, b, q, false);
    if (a == 0) return q;
    if (std::fabs(q) < detail::kTiny || std::fabs(a) < detail::kTiny) return detail::pred(q);
    double r = std::fma(-q, b, a);
    bool exact_below = (r > 0 && b < 0) || (r < 0 && b > 0);  // r/b < 0: a/b < q
    return exact_below ? detail::pred(q) : q;
  }
  double div_up(double a, double b) {
    double q = a / b;
    if (!std::isfinite(q) || b == 0) return div_nonfinite(a, b, q, true);
    if (a == 0) return q;
    if (std::fabs(q) < detail::kTiny || std::fabs(a) < detail::kTiny) return detail::succ(q);
    double r = std::fma(-q, b, a);
    bool exact_above = (r > 0 && b > 0) || (r < 0 && b < 0);  // r/b > 0: a/b > q
    return exact_above ? detail::succ(q) : q;
  }

  // ---- sqrt : residual x - s^2 ----
  double sqrt_down(double x) {
    if (x < 0 || std::isnan(x)) detail::throw_nan("sqrt");
    double s = std::sqrt(x);
    if (x == 0 || std::isinf(x)) return s;
    if (x < detail::kTiny) return detail::pred(s) < 0 ? 0.0 : detail::pred(s);
    return std::fma(-s, s, x) < 0 ? detail::pred(s) : s;
  }
  double sqrt_up(double x) {
    if (x < 0 || std::isnan(x)) detail::throw_nan("sqrt");
    double s = std::sqrt(x);
    if (x == 0 || std::isinf(x)) return s;
    if (x < detail::kTiny) return detail::succ(s);
    return std::fma(-s, s, x) > 0 ? detail::succ(s) : s;
  }

  double median(double x, double y) { return 0.5 * x + 0.5 * y; }  // any point inside is fine
  double int_down(double x) { return std::floor(x); }
  double int_up(double x) { return std::ceil(x); }

 private:
  // s = a op b is +-inf or NaN.
  static double nonfinite(double a, double b, double s, bool up, const char* op) {
    if (std::isnan(s)) detail::throw_nan(op);
    if (std::isinf(a) || std::isinf(b)) return s;  // exact infinite result
    // overflow of a finite exact value: RD(+big) = DBL_MAX, RU(+big) = +inf, symmetric below
    if (s > 0) return up ? s : detail::kMax;
    return up ? -detail::kMax : s;
  }
  static double div_nonfinite(double a, double b, double q, bool up) {
    if (std::isnan(q)) detail::throw_nan("/");
    if (b == 0 || std::isinf(a) || std::isinf(b)) return q;  // IEEE value, as directed rounding gives
    if (q > 0) return up ? q : detail::kMax;
    return up ? -detail::kMax : q;
  }
};

/// Boost.Interval checking policy: empty intervals and NaN endpoints throw DomainError.
struct checking_reject : boost::numeric::interval_lib::checking_base<double> {
  static double nan();
  static double empty_lower();
  static double empty_upper();
};

using IntervalPolicies = boost::numeric::interval_lib::policies<rounded_arith_rn_eft, checking_reject>;
using IntervalD = boost::numeric::interval<double, IntervalPolicies>;

/// The tape's convolutions sum_{j<n} a(j) b(j) in IntervalD by midpoint-radius arithmetic with one
/// a-posteriori rounding bound for the whole sum (Rump, "Fast and parallel interval arithmetic",
/// BIT 39 (1999); Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed., Sec. 3.1),
/// all in round-to-nearest, inline, no branches on signs. For x = [xl, xu] take mx = RN(xl/2 + xu/2)
/// and rx = RN(max(xu - mx, mx - xl)) (true rx <= computed (1 + u), u = 2^-53); then
/// x y in mx my +- (|mx| ry + rx (|my| + ry)), so the exact sum lies in
///   sum mx my +- R,  R = sum (|mx| ry + rx (|my| + ry)).
/// With M, A, Rc the computed sums of mx my, |mx my| and of the radius terms (n terms):
/// |M - sum mx my| <= gamma_n sum |mx my| (Higham (3.5)) and sum |mx my| <= (1 + u)(1 + gamma_{n-1}) A,
/// so |M - sum mx my| <= 1.03 n u A for n u < 0.01 (plus underflow); the true R <= Rc (1 +
/// gamma_{n+6}) (each radius term has 4 rounded operations on inputs rounded once); with
/// c = (2 n + 14) u (>= both factors, with a margin of 2) and at most 3 n products that may
/// underflow (absolute error <= 2^-1075 each), t = Rc + c (Rc + A) + (10 n + 16) 2^-1074 bounds
/// the whole radius; its own
/// 4 roundings (non-negative terms, relative error <= 4u) are covered by the factor 1 + 2^-50
/// (>= 1 + 8u), and the end points mid -+ t by one ulp outward (pred/succ). Non-finite inputs or
/// results fall back to the plain interval loop. The result may be up to 1.5x wider than the
/// inf-sup sum for wide factors, and within a few ulps of it for narrow ones.
}  // namespace fog::rigorous
namespace fog {
template <>
struct TapeDot<rigorous::IntervalD> {
  using IntervalD = rigorous::IntervalD;
  /// The midpoint-radius form (mx, rx) of one factor, as the analysis above takes it.
  struct MR {
    double m, r;
    explicit MR(const IntervalD& x) {
      const double xl = x.lower(), xu = x.upper();
      m = 0.5 * xl + 0.5 * xu;
      r = std::max(xu - m, m - xl);
    }
  };
  struct Acc {
    double mid = 0, absum = 0, rad = 0;
    void add(const IntervalD& x, const IntervalD& y) { add(MR(x), MR(y)); }
    void add(const MR& x, const MR& y) {
      const double p = x.m * y.m;
      mid += p;
      absum += std::fabs(p);
      rad += std::fabs(x.m) * y.r + x.r * (std::fabs(y.m) + y.r);
    }
    /// The enclosure of (exact sum) / k from the n accumulated terms; false if not finite.
    bool finish(int n, int k, IntervalD& out) const {
      constexpr double dmin = std::numeric_limits<double>::denorm_min();
      const double c = (2.0 * n + 14.0) * 0x1p-53;
      double t = rad + c * (rad + absum) + (10.0 * n + 16.0) * dmin;
      t = t * (1 + 0x1p-50);
      double m = mid;
      if (k != 1) {
        // S / k in mid / k +- t / k; RN(mid / k) is within 2^-53 |.| (+ underflow) of mid / k and
        // t / k <= RN(t / k) (1 + 2^-51) + dmin; the three roundings of t below by 1 + 2^-50
        const double dk = static_cast<double>(k);
        m = mid / dk;
        t = (t / dk * (1 + 0x1p-51) + std::fabs(m) * 0x1p-52 + 4 * dmin) * (1 + 0x1p-50);
      }
      const double lo = rigorous::detail::pred(m - t), hi = rigorous::detail::succ(m + t);
      if (!(std::isfinite(lo) && std::isfinite(hi) && std::isfinite(absum))) return false;
      out = IntervalD(lo, hi);
      return true;
    }
  };
  template <class A, class B>
  static IntervalD dot(int n, const A& a, const B& b, int k = 1) {
    Acc acc;
    for (int j = 0; j < n; ++j) acc.add(a(j), b(j));
    IntervalD r;
    if (n <= 100000 && acc.finish(n, k, r)) return r;
    // (the bound assumes n u < 0.01; the tape's sums have n <= order + 1) or not finite
    IntervalD s = a(0) * b(0);
    for (int j = 1; j < n; ++j) s = s + a(j) * b(j);
    return k == 1 ? s : IntervalD(s / IntervalD(static_cast<double>(k)));
  }
  template <class A1, class B1, class A2, class B2>
  static IntervalD dot2(int n, const A1& a1, const B1& b1, const A2& a2, const B2& b2, int k = 1) {
    Acc acc;
    for (int j = 0; j < n; ++j) {
      acc.add(a1(j), b1(j));
      acc.add(a2(j), b2(j));
    }
    IntervalD r;
    if (n <= 50000 && acc.finish(2 * n, k, r)) return r;
    IntervalD s = a1(0) * b1(0) + a2(0) * b2(0);
    for (int j = 1; j < n; ++j) s = s + (a1(j) * b1(j) + a2(j) * b2(j));
    return k == 1 ? s : IntervalD(s / IntervalD(static_cast<double>(k)));
  }
};
template <>
struct ExactZero<rigorous::IntervalD> {
  static bool test(const rigorous::IntervalD& x) { return x.lower() == 0 && x.upper() == 0; }
};

/// Dual<IntervalD> convolutions: the value part (sum a.v b.v) and the derivative part (sum a.d b.v
/// + a.v b.d) in one loop, each factor's midpoint-radius form computed once for both (the generic
/// TapeDot<Dual<S>> makes a dot and a dot2 pass, which form a.v's and b.v's twice). The same
/// accumulations in the same order as those two passes, so the same results to the last bit; the
/// fallbacks are those passes themselves. (Declared here, beside TapeDot<IntervalD>: every
/// translation unit that can name Dual<IntervalD> sees it.)
template <>
struct TapeDot<Dual<rigorous::IntervalD>> {
  using IntervalD = rigorous::IntervalD;
  using D = Dual<IntervalD>;
  using T1 = TapeDot<IntervalD>;
  template <class A, class B>
  static D dot(int n, const A& a, const B& b, int k = 1) {
    T1::Acc v, d;
    for (int j = 0; j < n; ++j) {
      const D& x = a(j);
      const D& y = b(j);
      const T1::MR xv(x.v), yv(y.v);
      v.add(xv, yv);
      d.add(T1::MR(x.d), yv);
      d.add(xv, T1::MR(y.d));
    }
    IntervalD rv, rd;
    auto av = [&](int j) -> const IntervalD& { return a(j).v; };
    auto ad = [&](int j) -> const IntervalD& { return a(j).d; };
    auto bv = [&](int j) -> const IntervalD& { return b(j).v; };
    auto bd = [&](int j) -> const IntervalD& { return b(j).d; };
    if (!(n <= 100000 && v.finish(n, k, rv))) rv = T1::dot(n, av, bv, k);
    if (!(n <= 50000 && d.finish(2 * n, k, rd))) rd = T1::dot2(n, ad, bv, av, bd, k);
    return D(rv, rd);
  }
};
}  // namespace fog
namespace fog::rigorous {
/// mpfi_float with expression templates OFF: the generic model code passes `t0 + t` to
/// templates deducing S, which an expression-template type would break.
using IntervalMP =
    boost::multiprecision::number<boost::multiprecision::mpfi_float_backend<0>, boost::multiprecision::et_off>;
/// Multiprecision point type (mpfr_float, expression templates off), for reference computations.
using MpPoint =
    boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>, boost::multiprecision::et_off>;

// ---- multiprecision precision control (bits) ----
/// Set the default precision of IntervalMP (and MpPoint) values created from now on, in bits.
/// The effective precision is the smallest Boost digits10 setting giving >= bits.
void set_mp_precision_bits(unsigned bits);
/// Precision in bits of IntervalMP values created now.
unsigned mp_precision_bits();
/// Precision in bits of one value.
unsigned precision_bits(const IntervalMP& x);

class ScopedMpPrecision {
 public:
  explicit ScopedMpPrecision(unsigned bits);
  ~ScopedMpPrecision();
  ScopedMpPrecision(const ScopedMpPrecision&) = delete;
  ScopedMpPrecision& operator=(const ScopedMpPrecision&) = delete;

 private:
  unsigned saved_d10_i_, saved_d10_r_;
};

// ---- hex floats ----
/// "%a" text of a double (exact), e.g. "-0x1.ae147ae147ae1p-2".
std::string hex(double x);
/// x in decimal with `digits` significant digits, rounded DOWN (up = false) or UP (MPFR directed
/// rounding, exact input): the pair (decimal(lo, false), decimal(hi, true)) contains [lo, hi].
std::string decimal_directed(double x, bool up, int digits = 17);
/// Parses a hex float exactly (decimal text is accepted too, rounded to nearest); throws std::invalid_argument unless the
/// whole string is one finite number.
double parse_hex(const std::string& s);

// ---- IntervalD transcendentals (MPFR, interval.cpp) ----
IntervalD exp(const IntervalD& x);
IntervalD sinh(const IntervalD& x);
IntervalD cosh(const IntervalD& x);
IntervalD sin(const IntervalD& x);
IntervalD cos(const IntervalD& x);
void sincos(const IntervalD& x, IntervalD& s, IntervalD& c);
void sinhcosh(const IntervalD& x, IntervalD& s, IntervalD& c);
/// sqrt; throws DomainError unless x >= 0 is certain.
IntervalD sqrt(const IntervalD& x);
/// exp(x) for small arguments, |x| <= 1/2 (else DomainError), by a Taylor polynomial (degree 10,
/// 14 or 17 by the bound on |x|) evaluated by outward-rounded interval Horner plus the Lagrange
/// remainder bound e^{1/2} |x|^(N+1) / (N+1)! (< 2^-62): no library call, 20-35 interval operations.
/// For the incremental march of the verified step (offsets inside a time cell).
IntervalD exp_small(const IntervalD& x);
/// sin and cos for |x| <= 1/2 (else DomainError), the same way (polynomials up to x^9 / x^13 / x^17
/// for sin, one degree more for cos, remainder |x|^(n+1) / (n+1)! beyond the last term).
void sincos_small(const IntervalD& x, IntervalD& s, IntervalD& c);
/// Encloses the exact real number of a Value (decimal text / multiple of pi / quotient).
IntervalD enclose_d(const Value& v);
/// [pi_lo, pi_hi] at 53 bits (cached).
const IntervalD& pi_d();

// ---- IntervalMP functions (MPFI, interval.cpp), results at the current default precision ----
IntervalMP enclose_mp(const Value& v);
IntervalMP pi_mp();
IntervalMP exp(const IntervalMP& x);
IntervalMP sinh(const IntervalMP& x);
IntervalMP cosh(const IntervalMP& x);
IntervalMP sin(const IntervalMP& x);
IntervalMP cos(const IntervalMP& x);
IntervalMP sqrt_mp(const IntervalMP& x);  ///< throws DomainError unless x >= 0 is certain
IntervalMP abs_mp(const IntervalMP& x);

// ---- traits layer ----
template <class I>
struct IV;

template <>
struct IV<IntervalD> {
  using I = IntervalD;
  static constexpr const char* name = "IntervalD";
  static double lo_d(const I& x) { return x.lower(); }
  static double hi_d(const I& x) { return x.upper(); }
  static I mid(const I& x) { return I(boost::numeric::median(x)); }
  static double width(const I& x) { return rounded_arith_rn_eft().sub_up(x.upper(), x.lower()); }
  static double rad(const I& x) { return 0.5 * width(x); }
  static I hull(const I& a, const I& b) { return boost::numeric::hull(a, b); }
  static bool intersect(const I& a, const I& b, I& out) {
    double l = std::max(a.lower(), b.lower()), u = std::min(a.upper(), b.upper());
    if (!(l <= u)) return false;
    out = I(l, u);
    return true;
  }
  static bool subset(const I& a, const I& b) { return b.lower() <= a.lower() && a.upper() <= b.upper(); }
  static bool interior(const I& a, const I& b) { return b.lower() < a.lower() && a.upper() < b.upper(); }
  static bool certainly_lt(const I& a, const I& b) { return a.upper() < b.lower(); }
  static bool certainly_gt(const I& a, const I& b) { return a.lower() > b.upper(); }
  static bool certainly_neg(const I& a) { return a.upper() < 0; }
  static bool certainly_pos(const I& a) { return a.lower() > 0; }
  static bool possibly_zero(const I& a) { return a.lower() <= 0 && 0 <= a.upper(); }
  static bool contains(const I& x, double d) { return x.lower() <= d && d <= x.upper(); }
  static bool is_finite(const I& x) { return std::isfinite(x.lower()) && std::isfinite(x.upper()); }
  static bool is_point(const I& x) { return x.lower() == x.upper(); }
  static std::pair<I, I> split(const I& x) {
    double m = boost::numeric::median(x);
    if (!(m >= x.lower() && m <= x.upper())) m = x.lower();
    return {I(x.lower(), m), I(m, x.upper())};
  }
  static I from_bounds(double lo, double hi) {
    if (!(lo <= hi)) throw DomainError("interval bounds out of order or NaN");
    return I(lo, hi);
  }
  static I make_point(double d) { return from_bounds(d, d); }
  static I lower_point(const I& x) { return I(x.lower()); }
  static I upper_point(const I& x) { return I(x.upper()); }
  static std::string str(const I& x) { return "[" + hex(x.lower()) + ", " + hex(x.upper()) + "]"; }
};

template <>
struct IV<IntervalMP> {
  using I = IntervalMP;
  static constexpr const char* name = "IntervalMP";
  static mpfi_srcptr raw(const I& x) { return x.backend().data(); }
  static mpfi_ptr raw(I& x) { return x.backend().data(); }
  static double lo_d(const I& x) { return mpfr_get_d(&raw(x)->left, MPFR_RNDD); }
  static double hi_d(const I& x) { return mpfr_get_d(&raw(x)->right, MPFR_RNDU); }
  static I mid(const I& x);
  static double width(const I& x);  ///< upper bound, as a double
  static double rad(const I& x) { return 0.5 * width(x); }
  static I hull(const I& a, const I& b);
  static bool intersect(const I& a, const I& b, I& out);
  static bool subset(const I& a, const I& b) { return mpfi_is_inside(raw(a), raw(b)) > 0; }
  static bool interior(const I& a, const I& b) { return mpfi_is_strictly_inside(raw(a), raw(b)) > 0; }
  static bool certainly_lt(const I& a, const I& b) { return mpfr_less_p(&raw(a)->right, &raw(b)->left) != 0; }
  static bool certainly_gt(const I& a, const I& b) { return mpfr_greater_p(&raw(a)->left, &raw(b)->right) != 0; }
  static bool certainly_neg(const I& a) { return mpfr_sgn(&raw(a)->right) < 0; }
  static bool certainly_pos(const I& a) { return mpfr_sgn(&raw(a)->left) > 0; }
  static bool possibly_zero(const I& a) { return mpfr_sgn(&raw(a)->left) <= 0 && mpfr_sgn(&raw(a)->right) >= 0; }
  static bool contains(const I& x, double d) { return mpfi_is_inside_d(d, raw(x)) > 0; }
  static bool is_finite(const I& x) { return mpfr_number_p(&raw(x)->left) && mpfr_number_p(&raw(x)->right); }
  static bool is_point(const I& x) { return mpfr_equal_p(&raw(x)->left, &raw(x)->right) != 0; }
  static std::pair<I, I> split(const I& x);
  static I from_bounds(double lo, double hi);
  static I make_point(double d) { return from_bounds(d, d); }
  static I lower_point(const I& x);
  static I upper_point(const I& x);
  static std::string str(const I& x) { return "[" + hex(lo_d(x)) + ", " + hex(hi_d(x)) + "]"; }
};

}  // namespace fog::rigorous

namespace fog {

template <>
struct Math<rigorous::IntervalD> {
  using I = rigorous::IntervalD;
  static constexpr bool rigorous = true;
  static I from_value(const Value& v) { return rigorous::enclose_d(v); }
  static I from_int(long n) { return I(n); }
  static I pi() { return rigorous::pi_d(); }
  static I exp(const I& x) { return rigorous::exp(x); }
  static I sin(const I& x) { return rigorous::sin(x); }
  static I cos(const I& x) { return rigorous::cos(x); }
  static I sinh(const I& x) { return rigorous::sinh(x); }
  static I cosh(const I& x) { return rigorous::cosh(x); }
  static I sqrt(const I& x) { return rigorous::sqrt(x); }
  static I abs(const I& x) { return boost::numeric::abs(x); }
  static void sincos(const I& x, I& s, I& c) { rigorous::sincos(x, s, c); }
  static void sinhcosh(const I& x, I& s, I& c) { rigorous::sinhcosh(x, s, c); }
};

template <>
struct Math<rigorous::IntervalMP> {
  using I = rigorous::IntervalMP;
  static constexpr bool rigorous = true;
  static I from_value(const Value& v) { return rigorous::enclose_mp(v); }
  static I from_int(long n) { return I(n); }
  static I pi() { return rigorous::pi_mp(); }
  static I exp(const I& x) { return rigorous::exp(x); }
  static I sin(const I& x) { return rigorous::sin(x); }
  static I cos(const I& x) { return rigorous::cos(x); }
  static I sinh(const I& x) { return rigorous::sinh(x); }
  static I cosh(const I& x) { return rigorous::cosh(x); }
  static I sqrt(const I& x) { return rigorous::sqrt_mp(x); }
  static I abs(const I& x) { return rigorous::abs_mp(x); }
  static void sincos(const I& x, I& s, I& c) {
    s = rigorous::sin(x);
    c = rigorous::cos(x);
  }
  static void sinhcosh(const I& x, I& s, I& c) {
    s = rigorous::sinh(x);
    c = rigorous::cosh(x);
  }
};

}  // namespace fog
