// tests/common/mp_math.hpp -- fog::Math for the fixed-precision mpfr types the tests use for their
// independent reference values (boost::multiprecision::mpfr_float_backend<Digits>, expression
// templates off). Plain mpfr arithmetic (correctly rounded at ~3.32 Digits bits): no interval or
// library code, so a reference computed in it stays independent of the code under test. The
// library specialises Math for none of these types (so no clash).
//
//   using mp = fog::test::MpFixed<77>;   // 77 decimal digits ~ 256 bits
//   mp x = fog::Math<mp>::from_value(fog::Value("-pi/2"));
#pragma once

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include "fog/scalar.hpp"
#include "fog/value.hpp"

namespace fog {
namespace test {
template <unsigned Digits>
using MpFixed = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<Digits>,
                                              boost::multiprecision::et_off>;
}  // namespace test

template <unsigned Digits>
struct Math<test::MpFixed<Digits>> {
  using mp = test::MpFixed<Digits>;
  static constexpr bool rigorous = false;
  static mp from_value(const Value& v) {
    mp x = mp(v.num()) / mp(v.den());  // decimal strings, correctly rounded at the type's precision
    if (v.has_pi()) x *= boost::math::constants::pi<mp>();
    return v.negative() ? mp(-x) : x;
  }
  static mp from_int(long n) { return mp(n); }
  static mp pi() { return boost::math::constants::pi<mp>(); }
  static mp exp(const mp& x) { return boost::multiprecision::exp(x); }
  static mp sin(const mp& x) { return boost::multiprecision::sin(x); }
  static mp cos(const mp& x) { return boost::multiprecision::cos(x); }
  static mp sinh(const mp& x) { return boost::multiprecision::sinh(x); }
  static mp cosh(const mp& x) { return boost::multiprecision::cosh(x); }
  static mp sqrt(const mp& x) { return boost::multiprecision::sqrt(x); }
  static mp abs(const mp& x) { return boost::multiprecision::abs(x); }
  static void sincos(const mp& x, mp& s, mp& c) {
    s = sin(x);
    c = cos(x);
  }
  static void sinhcosh(const mp& x, mp& s, mp& c) {
    s = sinh(x);
    c = cosh(x);
  }
};
}  // namespace fog
