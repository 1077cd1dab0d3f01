// checker/src/parse.cpp -- see parse.hpp.
#include "parse.hpp"

#include <flint/fmpz.h>

#include <cctype>
#include <cstdlib>

namespace fogcheck {

namespace {

int hexval(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// unsigned decimal "123.45e-6" -> num / den exactly (den a power of 10). false if malformed.
bool parse_decimal(const std::string& s, fmpz_t num, fmpz_t den) {
  size_t i = 0;
  std::string digits;
  long frac = 0;
  bool any = false, dot = false;
  for (; i < s.size(); ++i) {
    char c = s[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digits += c;
      any = true;
      if (dot) ++frac;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      break;
    }
  }
  if (!any) return false;
  long ex = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    if (i >= s.size()) return false;
    std::string ed;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) ed += s[i];
    if (ed.empty() || ed.size() > 5 || i != s.size()) return false;
    ex = std::atol(ed.c_str());
    if (eneg) ex = -ex;
  }
  if (i != s.size()) return false;
  if (digits.size() > 2000) return false;
  fmpz_set_str(num, digits.c_str(), 10);
  long e10 = ex - frac;
  fmpz_one(den);
  fmpz_t ten;
  fmpz_init_set_ui(ten, 10);
  if (e10 >= 0) {
    fmpz_t p;
    fmpz_init(p);
    fmpz_pow_ui(p, ten, static_cast<ulong>(e10));
    fmpz_mul(num, num, p);
    fmpz_clear(p);
  } else {
    fmpz_pow_ui(den, ten, static_cast<ulong>(-e10));
  }
  fmpz_clear(ten);
  return true;
}

}  // namespace

void parse_hex(arf_t out, const std::string& text, const std::string& field) {
  auto bad = [&](const char* why) { throw BadInput(field + ": " + why + ": \"" + text.substr(0, 60) + "\""); };
  size_t i = 0;
  const std::string& s = text;
  bool negative = false;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) negative = s[i++] == '-';
  if (s.compare(i, 2, "0x") != 0 && s.compare(i, 2, "0X") != 0) bad("expected a hex float (0x...p...)");
  i += 2;
  fmpz_t m;
  fmpz_init(m);
  long frac_digits = 0;
  bool dot = false, any = false;
  for (; i < s.size(); ++i) {
    int v = hexval(s[i]);
    if (v >= 0) {
      fmpz_mul_ui(m, m, 16);
      fmpz_add_ui(m, m, static_cast<ulong>(v));
      any = true;
      if (dot) ++frac_digits;
      if (frac_digits > 1000) { fmpz_clear(m); bad("too many digits"); }
    } else if (s[i] == '.' && !dot) {
      dot = true;
    } else {
      break;
    }
  }
  if (!any) { fmpz_clear(m); bad("no hex digits"); }
  long e = 0;
  if (i < s.size() && (s[i] == 'p' || s[i] == 'P')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    std::string ed;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) ed += s[i];
    if (ed.empty() || ed.size() > 6) { fmpz_clear(m); bad("bad binary exponent"); }
    e = std::atol(ed.c_str());
    if (eneg) e = -e;
  }
  if (i != s.size()) { fmpz_clear(m); bad("trailing characters"); }
  if (negative) fmpz_neg(m, m);
  arf_set_fmpz(out, m);
  arf_mul_2exp_si(out, out, e - 4 * frac_digits);
  fmpz_clear(m);
}

Ball hex_to_ball(const std::string& text, const std::string& field) {
  arf_t a;
  arf_init(a);
  try {
    parse_hex(a, text, field);
  } catch (...) {
    arf_clear(a);
    throw;
  }
  Ball b = Ball::exact(a);
  arf_clear(a);
  return b;
}

Ball parse_value(const std::string& text, const std::string& field) {
  auto bad = [&]() -> BadInput {
    return BadInput(field + ": \"" + text.substr(0, 60) + "\" is not an exact number ([sign] decimal [*] [pi] [/ decimal], or a hex float)");
  };
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  if (s.empty()) throw bad();
  // hex float text (Value::from_double writes these)
  {
    size_t j = (s[0] == '-' || s[0] == '+') ? 1 : 0;
    if (s.compare(j, 2, "0x") == 0 || s.compare(j, 2, "0X") == 0) return hex_to_ball(s, field);
  }
  size_t i = 0;
  bool negative = false;
  if (s[i] == '-' || s[i] == '+') negative = s[i++] == '-';
  std::string rest = s.substr(i);
  std::string numtxt, dentxt;
  bool has_pi = false;
  size_t slash = rest.find('/');
  std::string head = slash == std::string::npos ? rest : rest.substr(0, slash);
  if (slash != std::string::npos) {
    dentxt = rest.substr(slash + 1);
    if (dentxt.empty()) throw bad();
  }
  size_t pip = head.find("pi");
  if (pip != std::string::npos) {
    if (pip + 2 != head.size()) throw bad();
    has_pi = true;
    numtxt = head.substr(0, pip);
    if (!numtxt.empty() && numtxt.back() == '*') numtxt.pop_back();
    if (numtxt.empty()) numtxt = "1";
  } else {
    numtxt = head;
  }
  fmpz_t n1, d1, n2, d2;
  fmpz_init(n1); fmpz_init(d1); fmpz_init(n2); fmpz_init(d2);
  bool ok = parse_decimal(numtxt, n1, d1);
  if (ok && !dentxt.empty()) ok = parse_decimal(dentxt, n2, d2);
  else { fmpz_one(n2); fmpz_one(d2); }
  if (ok && fmpz_is_zero(n2)) ok = false;
  Ball r;
  if (ok) {
    // (n1/d1) / (n2/d2) = n1 d2 / (d1 n2)
    fmpz_mul(n1, n1, d2);
    fmpz_mul(d1, d1, n2);
    if (negative) fmpz_neg(n1, n1);
    arb_fmpz_div_fmpz(r.get(), n1, d1, prec() + 32);
    if (has_pi) r = r * pi_ball();
  }
  fmpz_clear(n1); fmpz_clear(d1); fmpz_clear(n2); fmpz_clear(d2);
  if (!ok) throw bad();
  return r;
}

double approx_value(const std::string& text, const std::string& field) {
  return parse_value(text, field).mid_d();
}

}  // namespace fogcheck
