// fog/scalar.hpp -- the one interface through which model code does arithmetic.
//
// Model code (flow, map, derivatives, biped vector field) is written once as templates over a
// scalar type S and calls transcendental functions and constants only through `Math<S>`. This
// header gives the double specialisation (exploration, libm: fast, not rigorous) and a forward-mode
// dual number. The rigorous specialisations (Boost.Interval over double with MPFR-rounded
// transcendentals; MPFI multiprecision intervals `IntervalMP`) and the multiprecision point type
// `MpPoint` (mpfr_float) all live in fog/rigorous/interval.hpp.
#pragma once

#include <cmath>
#include <type_traits>

#include "fog/value.hpp"

namespace fog {

template <class S>
struct Math;  // specialised per scalar type

template <>
struct Math<double> {
  static constexpr bool rigorous = false;
  static double from_value(const Value& v) { return v.approx(); }
  static double from_int(long n) { return static_cast<double>(n); }
  static double pi() { return 3.141592653589793238462643383279502884; }
  static double exp(double x) { return std::exp(x); }
  static double sin(double x) { return std::sin(x); }
  static double cos(double x) { return std::cos(x); }
  static double sinh(double x) { return std::sinh(x); }
  static double cosh(double x) { return std::cosh(x); }
  static double sqrt(double x) { return std::sqrt(x); }
  static double abs(double x) { return std::fabs(x); }
  static void sincos(double x, double& s, double& c) {
    s = std::sin(x);
    c = std::cos(x);
  }
  static void sinhcosh(double x, double& s, double& c) {
    double e = std::exp(x), ei = 1.0 / e;
    s = 0.5 * (e - ei);
    c = 0.5 * (e + ei);
    if (std::fabs(x) < 1e-3) s = std::sinh(x);  // avoid cancellation near 0
  }
};

/// Forward-mode dual number a + b eps (eps^2 = 0) over any scalar S with a Math<S>.
/// Plugged into the generic model code it gives exact derivatives with respect to any one
/// parameter, in double or in interval arithmetic (then the derivative is an enclosure).
template <class S>
struct Dual {
  S v, d;
  Dual() : v(0), d(0) {}
  Dual(const S& value) : v(value), d(0) {}  // NOLINT: constants are duals with d = 0
  Dual(const S& value, const S& deriv) : v(value), d(deriv) {}
  Dual(int n) : v(n), d(0) {}  // NOLINT
  friend Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d}; }
  friend Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d}; }
  friend Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
  friend Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
  friend Dual operator/(const Dual& a, const Dual& b) {
    S q = a.v / b.v;
    return {q, (a.d - q * b.d) / b.v};
  }
  Dual& operator+=(const Dual& o) { return *this = *this + o; }
  Dual& operator-=(const Dual& o) { return *this = *this - o; }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }
};

/// Is x exactly zero (every value it stands for is 0)? Only a scalar that specialises this says
/// yes (rigorous/interval.hpp does for IntervalD: [0, 0]); the default never does, which is always
/// safe: it only turns off a shortcut (taylor.hpp, MulConst).
template <class S>
struct ExactZero {
  static bool test(const S&) { return false; }
};

/// Customization point for the convolutions of the Taylor tape (taylor.hpp): dot = (sum_{j<n}
/// a(j) b(j)) / k and dot2 = (sum_{j<n} a1(j) b1(j) + a2(j) b2(j)) / k, the a, b callables returning
/// const S&, k >= 1 an exact integer divisor. The default is the plain loop; a rigorous scalar may
/// specialise it with one rounding analysis for the whole sum (fog/rigorous/interval.hpp does for
/// IntervalD). Duals: the value part is a dot, the derivative part a dot2.
template <class S>
struct TapeDot {
  template <class A, class B>
  static S dot(int n, const A& a, const B& b, int k = 1) {
    S s = a(0) * b(0);
    for (int j = 1; j < n; ++j) s = s + a(j) * b(j);
    return k == 1 ? s : S(s / Math<S>::from_int(k));
  }
  template <class A1, class B1, class A2, class B2>
  static S dot2(int n, const A1& a1, const B1& b1, const A2& a2, const B2& b2, int k = 1) {
    S s = a1(0) * b1(0) + a2(0) * b2(0);
    for (int j = 1; j < n; ++j) s = s + (a1(j) * b1(j) + a2(j) * b2(j));
    return k == 1 ? s : S(s / Math<S>::from_int(k));
  }
};
template <class S>
struct TapeDot<Dual<S>> {
  template <class A, class B>
  static Dual<S> dot(int n, const A& a, const B& b, int k = 1) {
    auto av = [&](int j) -> const S& { return a(j).v; };
    auto ad = [&](int j) -> const S& { return a(j).d; };
    auto bv = [&](int j) -> const S& { return b(j).v; };
    auto bd = [&](int j) -> const S& { return b(j).d; };
    return Dual<S>(TapeDot<S>::dot(n, av, bv, k), TapeDot<S>::dot2(n, ad, bv, av, bd, k));
  }
};

template <class S>
struct Math<Dual<S>> {
  using D = Dual<S>;
  using M = Math<S>;
  static constexpr bool rigorous = M::rigorous;
  static D from_value(const Value& v) { return D(M::from_value(v)); }
  static D from_int(long n) { return D(M::from_int(n)); }
  static D pi() { return D(M::pi()); }
  static D exp(const D& x) {
    S e = M::exp(x.v);
    return {e, e * x.d};
  }
  static D sin(const D& x) {
    S s, c;
    M::sincos(x.v, s, c);
    return {s, c * x.d};
  }
  static D cos(const D& x) {
    S s, c;
    M::sincos(x.v, s, c);
    return {c, -s * x.d};
  }
  static D sinh(const D& x) { return {M::sinh(x.v), M::cosh(x.v) * x.d}; }
  static D cosh(const D& x) { return {M::cosh(x.v), M::sinh(x.v) * x.d}; }
  static D sqrt(const D& x) {
    S r = M::sqrt(x.v);
    return {r, x.d / (r + r)};
  }
  static void sincos(const D& x, D& s, D& c) {
    S sv, cv;
    M::sincos(x.v, sv, cv);
    s = D(sv, cv * x.d);
    c = D(cv, -sv * x.d);
  }
  static void sinhcosh(const D& x, D& s, D& c) {
    S sv, cv;
    M::sinhcosh(x.v, sv, cv);
    s = D(sv, cv * x.d);
    c = D(cv, sv * x.d);
  }
  /// |x|, derivative sign(x) x.d (at x = 0, where |.| has no derivative, the right derivative
  /// x.d). Point scalars only: over an interval containing 0 the derivative is not a single
  /// number, so Dual<interval>::abs is deliberately not defined (a compile error, not a guess).
  template <class T = S, class = std::enable_if_t<std::is_floating_point_v<T>>>
  static D abs(const D& x) {
    return x.v < 0 ? D(-x.v, -x.d) : x;
  }
};

}  // namespace fog
