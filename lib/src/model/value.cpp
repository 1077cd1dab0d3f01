#include "fog/value.hpp"
#include "fog/value_mpfr.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>

#include <mpfr.h>

namespace fog {
namespace {

bool is_decimal(const std::string& s) {
  // digits [ '.' digits ] [ (e|E) [sign] digits ], or a C99 hex float 0x...p...
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return end && *end == '\0';
  }
  std::size_t i = 0, n = s.size();
  std::size_t digits = 0;
  while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t ed = 0;
    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++ed;
    if (ed == 0) return false;
  }
  return i == n;
}

}  // namespace

void Value::parse(const std::string& text) {
  text_ = text;
  std::string s;
  for (char ch : text)
    if (!std::isspace(static_cast<unsigned char>(ch))) s += ch;
  auto bad = [&]() {
    return std::invalid_argument("not a number: '" + text +
                                 "' (expected a decimal such as -0.1, or a multiple of pi such as -pi/2)");
  };
  if (s.empty()) throw bad();
  std::size_t i = 0;
  if (s[i] == '+' || s[i] == '-') negative_ = (s[i++] == '-');
  std::string rest = s.substr(i);
  std::string den;
  auto slash = rest.find('/');
  if (slash != std::string::npos) {
    den = rest.substr(slash + 1);
    rest = rest.substr(0, slash);
    if (!is_decimal(den)) throw bad();
  }
  auto pipos = rest.find("pi");
  std::string num = rest;
  if (pipos != std::string::npos) {
    if (pipos + 2 != rest.size()) throw bad();
    has_pi_ = true;
    num = rest.substr(0, pipos);
    if (!num.empty() && num.back() == '*') num.pop_back();
    if (num.empty()) num = "1";
  }
  if (!is_decimal(num)) throw bad();
  num_ = num;
  den_ = den.empty() ? "1" : den;
  // approx: correctly rounded value of the represented real number (MPFR at 256 bits, then RN).
  mpfr_t a, b, p;
  mpfr_inits2(256, a, b, p, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_str(a, num_.c_str(), 0, MPFR_RNDN);
  mpfr_set_str(b, den_.c_str(), 0, MPFR_RNDN);
  if (mpfr_zero_p(b)) {
    mpfr_clears(a, b, p, static_cast<mpfr_ptr>(nullptr));
    throw std::invalid_argument("division by zero in number '" + text + "'");
  }
  if (has_pi_) {
    mpfr_const_pi(p, MPFR_RNDN);
    mpfr_mul(a, a, p, MPFR_RNDN);
  }
  mpfr_div(a, a, b, MPFR_RNDN);
  if (negative_) mpfr_neg(a, a, MPFR_RNDN);
  approx_ = mpfr_get_d(a, MPFR_RNDN);
  mpfr_clears(a, b, p, static_cast<mpfr_ptr>(nullptr));
  if (!std::isfinite(approx_)) throw std::invalid_argument("number out of range: '" + text + "'");
}

Value Value::from_double(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("not a finite number");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return Value(std::string(buf));
}

bool Value::exactly_double() const {
  if (has_pi_) return false;
  mpfr_t a, b;
  mpfr_inits2(4096, a, b, static_cast<mpfr_ptr>(nullptr));
  int inexact = mpfr_set_str(a, num_.c_str(), 0, MPFR_RNDN);
  mpfr_set_str(b, den_.c_str(), 0, MPFR_RNDN);
  inexact |= mpfr_div(a, a, b, MPFR_RNDN);
  bool exact = (inexact == 0) && mpfr_get_d(a, MPFR_RNDN) == mpfr_get_d(a, MPFR_RNDD) &&
               mpfr_cmp_d(a, mpfr_get_d(a, MPFR_RNDN)) == 0;
  mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
  return exact;
}

bool enclose_value_mpfr(const Value& v, mpfr_ptr lo, mpfr_ptr hi) {
  mpfr_prec_t p = mpfr_get_prec(lo);
  mpfr_t nl, nh, dl, dh, pl, ph;
  mpfr_inits2(p, nl, nh, dl, dh, pl, ph, static_cast<mpfr_ptr>(nullptr));
  int e1 = mpfr_set_str(nl, v.num().c_str(), 0, MPFR_RNDD);
  int e2 = mpfr_set_str(nh, v.num().c_str(), 0, MPFR_RNDU);
  int e3 = mpfr_set_str(dl, v.den().c_str(), 0, MPFR_RNDD);
  int e4 = mpfr_set_str(dh, v.den().c_str(), 0, MPFR_RNDU);
  bool ok = !(e1 || e2 || e3 || e4 || mpfr_sgn(dl) <= 0 || mpfr_sgn(nl) < 0);
  if (ok) {
    // num, den >= 0 (den > 0), the sign is separate: lo = num_lo (* pi_lo) / den_hi, hi = num_hi (* pi_hi) / den_lo
    if (v.has_pi()) {
      mpfr_const_pi(pl, MPFR_RNDD);
      mpfr_const_pi(ph, MPFR_RNDU);
      mpfr_mul(nl, nl, pl, MPFR_RNDD);
      mpfr_mul(nh, nh, ph, MPFR_RNDU);
    }
    mpfr_div(lo, nl, dh, MPFR_RNDD);
    mpfr_div(hi, nh, dl, MPFR_RNDU);
    if (v.negative()) {
      mpfr_swap(lo, hi);
      mpfr_neg(lo, lo, MPFR_RNDD);  // exact
      mpfr_neg(hi, hi, MPFR_RNDU);
    }
  }
  mpfr_clears(nl, nh, dl, dh, pl, ph, static_cast<mpfr_ptr>(nullptr));
  return ok;
}

int Value::compare(double b) const {
  // Enclose the number with directed rounding at growing precision until the enclosure excludes
  // b or is the point b itself (then the number equals b exactly).
  for (mpfr_prec_t prec = 128; prec <= (mpfr_prec_t(1) << 20); prec *= 8) {
    mpfr_t lo, hi;
    mpfr_inits2(prec, lo, hi, static_cast<mpfr_ptr>(nullptr));
    const bool ok = enclose_value_mpfr(*this, lo, hi);
    int c_lo = mpfr_cmp_d(lo, b), c_hi = mpfr_cmp_d(hi, b);
    bool point = mpfr_equal_p(lo, hi) != 0;
    mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr));
    if (!ok) throw std::invalid_argument("cannot enclose the number '" + text() + "'");
    if (c_lo > 0) return 1;
    if (c_hi < 0) return -1;
    if (point) return 0;
  }
  return 0;  // indistinguishable from b at 2^20 bits: only an exact decimal equal to b gets here
}

}  // namespace fog
