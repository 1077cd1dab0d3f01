// checker/src/ball.cpp -- see ball.hpp.
#include "ball.hpp"

#include <cstdio>
#include <cstdlib>

namespace fogcheck {

bool debug_enabled() {
  static const bool on = std::getenv("FOGCHECK_DEBUG") != nullptr;
  return on;
}

slong& prec() {
  static slong p = 128;
  return p;
}

double Ball::lo_d() const {
  arf_t t;
  arf_init(t);
  arb_get_lbound_arf(t, x_, prec());
  double d = arf_get_d(t, ARF_RND_FLOOR);
  arf_clear(t);
  return d;
}

double Ball::hi_d() const {
  arf_t t;
  arf_init(t);
  arb_get_ubound_arf(t, x_, prec());
  double d = arf_get_d(t, ARF_RND_CEIL);
  arf_clear(t);
  return d;
}

std::string Ball::str(slong digits) const {
  // [lo, hi] with both ends rounded outward to doubles, printed with `digits` significant digits
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.*g, %.*g]", int(digits), lo_d(), int(digits), hi_d());
  return buf;
}

bool Interval::contains(const Ball& b) const {
  if (!b.finite()) return false;
  arf_t l, u;
  arf_init(l);
  arf_init(u);
  arb_get_lbound_arf(l, b.get(), prec() + 64);
  arb_get_ubound_arf(u, b.get(), prec() + 64);
  bool ok = arf_cmp(lo_, l) <= 0 && arf_cmp(u, hi_) <= 0;
  arf_clear(l);
  arf_clear(u);
  return ok;
}

bool Interval::contains_interior(const Ball& b) const {
  if (!b.finite()) return false;
  arf_t l, u;
  arf_init(l);
  arf_init(u);
  arb_get_lbound_arf(l, b.get(), prec() + 64);
  arb_get_ubound_arf(u, b.get(), prec() + 64);
  bool ok = arf_cmp(lo_, l) < 0 && arf_cmp(u, hi_) < 0;
  arf_clear(l);
  arf_clear(u);
  return ok;
}

std::string Interval::str() const {
  char* a = arf_get_str(lo_, 17);
  char* b = arf_get_str(hi_, 17);
  std::string r = std::string("[") + a + ", " + b + "]";
  flint_free(a);
  flint_free(b);
  return r;
}

}  // namespace fogcheck
