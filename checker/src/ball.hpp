// checker/src/ball.hpp -- a thin RAII value type over FLINT/Arb's arb_t (ball arithmetic).
//
// Every operation is Arb's: the result ball contains every result of the operation applied to
// points of the argument balls (rigorous, including exp/sin/cos/sinh/cosh). The working
// precision is one process-wide setting (fog-check is single-threaded). No double ever enters a
// Ball except through exact conversion (Ball::exact_d) or from exact text (parse.hpp).
#pragma once

#include <arb.h>
#include <arf.h>

#include <string>
#include <utility>

namespace fogcheck {

/// Working precision in bits (default 128).
slong& prec();
/// Diagnostic output on stderr (environment variable FOGCHECK_DEBUG set).
bool debug_enabled();

class Ball {
 public:
  Ball() { arb_init(x_); }
  Ball(const Ball& o) {
    arb_init(x_);
    arb_set(x_, o.x_);
  }
  Ball(Ball&& o) noexcept {
    arb_init(x_);
    arb_swap(x_, o.x_);
  }
  explicit Ball(slong n) {
    arb_init(x_);
    arb_set_si(x_, n);
  }
  ~Ball() { arb_clear(x_); }
  Ball& operator=(const Ball& o) {
    if (this != &o) arb_set(x_, o.x_);
    return *this;
  }
  Ball& operator=(Ball&& o) noexcept {
    arb_swap(x_, o.x_);
    return *this;
  }
  /// The double d exactly (a point ball).
  static Ball exact_d(double d) {
    Ball b;
    arb_set_d(b.x_, d);
    return b;
  }
  /// The exact arf value.
  static Ball exact(const arf_t a) {
    Ball b;
    arb_set_arf(b.x_, a);
    return b;
  }
  /// A ball containing the real interval [a, b] (a <= b).
  static Ball hull(const arf_t a, const arf_t b) {
    Ball r;
    arb_set_interval_arf(r.x_, a, b, prec());
    return r;
  }
  arb_ptr get() { return x_; }
  arb_srcptr get() const { return x_; }

  friend Ball operator+(const Ball& a, const Ball& b) { Ball r; arb_add(r.x_, a.x_, b.x_, prec()); return r; }
  friend Ball operator-(const Ball& a, const Ball& b) { Ball r; arb_sub(r.x_, a.x_, b.x_, prec()); return r; }
  friend Ball operator*(const Ball& a, const Ball& b) { Ball r; arb_mul(r.x_, a.x_, b.x_, prec()); return r; }
  friend Ball operator/(const Ball& a, const Ball& b) { Ball r; arb_div(r.x_, a.x_, b.x_, prec()); return r; }
  friend Ball operator-(const Ball& a) { Ball r; arb_neg(r.x_, a.x_); return r; }
  Ball& operator+=(const Ball& b) { arb_add(x_, x_, b.x_, prec()); return *this; }
  Ball& operator-=(const Ball& b) { arb_sub(x_, x_, b.x_, prec()); return *this; }
  Ball& operator*=(const Ball& b) { arb_mul(x_, x_, b.x_, prec()); return *this; }

  // certain comparisons (true only if it holds for every pair of points)
  friend bool lt(const Ball& a, const Ball& b) { return arb_lt(a.x_, b.x_); }
  friend bool gt(const Ball& a, const Ball& b) { return arb_gt(a.x_, b.x_); }
  friend bool le(const Ball& a, const Ball& b) { return arb_le(a.x_, b.x_); }
  bool pos() const { return arb_is_positive(x_); }
  bool neg() const { return arb_is_negative(x_); }
  bool has_zero() const { return arb_contains_zero(x_); }
  bool finite() const { return arb_is_finite(x_); }
  /// this ball contains every point of b
  bool contains(const Ball& b) const { return arb_contains(x_, b.x_); }
  bool overlaps(const Ball& b) const { return arb_overlaps(x_, b.x_); }

  /// lower / upper bound as double, rounded outward
  double lo_d() const;
  double hi_d() const;
  double mid_d() const { return arf_get_d(arb_midref(x_), ARF_RND_NEAR); }
  double rad_d() const { return mag_get_d(arb_radref(x_)); }
  /// the midpoint as an exact point ball
  Ball mid() const {
    Ball r;
    arb_set_arf(r.x_, arb_midref(x_));
    return r;
  }
  std::string str(slong digits = 17) const;

 private:
  arb_t x_;
};

inline Ball sqrt(const Ball& a) { Ball r; arb_sqrt(r.get(), a.get(), prec()); return r; }
inline Ball abs(const Ball& a) { Ball r; arb_abs(r.get(), a.get()); return r; }
inline Ball pi_ball() { Ball r; arb_const_pi(r.get(), prec()); return r; }
inline Ball log(const Ball& a) { Ball r; arb_log(r.get(), a.get(), prec()); return r; }
inline void sin_cos(const Ball& a, Ball& s, Ball& c) { arb_sin_cos(s.get(), c.get(), a.get(), prec()); }
inline void sinh_cosh(const Ball& a, Ball& s, Ball& c) { arb_sinh_cosh(s.get(), c.get(), a.get(), prec()); }
inline Ball union_of(const Ball& a, const Ball& b) { Ball r; arb_union(r.get(), a.get(), b.get(), prec()); return r; }
/// r = a cap b; false if the intersection is empty
inline bool intersect(const Ball& a, const Ball& b, Ball& r) {
  if (!arb_overlaps(a.get(), b.get())) return false;
  Ball t;
  arb_intersection(t.get(), a.get(), b.get(), prec());
  r = t;
  return true;
}

/// An exact closed interval [lo, hi] with arf (exact binary) ends: a claim of a certificate.
/// Containment tests against it never widen it.
class Interval {
 public:
  Interval() { arf_init(lo_); arf_init(hi_); }
  Interval(const Interval& o) { arf_init(lo_); arf_init(hi_); arf_set(lo_, o.lo_); arf_set(hi_, o.hi_); }
  Interval& operator=(const Interval& o) { arf_set(lo_, o.lo_); arf_set(hi_, o.hi_); return *this; }
  ~Interval() { arf_clear(lo_); arf_clear(hi_); }
  arf_ptr lo() { return lo_; }
  arf_ptr hi() { return hi_; }
  arf_srcptr lo() const { return lo_; }
  arf_srcptr hi() const { return hi_; }
  /// a ball containing the interval (for computing with it)
  Ball ball() const { return Ball::hull(lo_, hi_); }
  Ball lo_ball() const { return Ball::exact(lo_); }
  Ball hi_ball() const { return Ball::exact(hi_); }
  /// every point of b lies in [lo, hi]
  bool contains(const Ball& b) const;
  /// every point of b lies in (lo, hi)
  bool contains_interior(const Ball& b) const;
  bool contains(const Interval& o) const { return arf_cmp(lo_, o.lo_) <= 0 && arf_cmp(o.hi_, hi_) <= 0; }
  std::string str() const;

 private:
  arf_t lo_, hi_;
};

}  // namespace fogcheck
