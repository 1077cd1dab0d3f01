// krawczyk.cpp -- Krawczyk operator on the multiple-shooting system of the step map.
// See fog/rigorous/krawczyk.hpp for the mathematics.
#include "fog/rigorous/krawczyk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fog::rigorous {

std::string to_string(KrawczykStatus s) {
  switch (s) {
    case KrawczykStatus::zero_exists_unique: return "zero_exists_unique";
    case KrawczykStatus::no_zero: return "no_zero";
    case KrawczykStatus::unknown: return "unknown";
    case KrawczykStatus::step_not_verified: return "step_not_verified";
    case KrawczykStatus::step_freezes: return "step_freezes";
    case KrawczykStatus::domain_error: return "domain_error";
  }
  return "?";
}

std::string to_string(Stability s) {
  switch (s) {
    case Stability::attracting: return "attracting";
    case Stability::repelling: return "repelling";
    case Stability::unknown: return "unknown";
  }
  return "?";
}

bool shooting_inverse(const std::vector<double>& d, DMatrix& Y) {
  const size_t p = d.size();
  if (p == 0) return false;
  // augmented [J | I]
  DMatrix a(p, std::vector<double>(2 * p, 0.0));
  for (size_t i = 0; i < p; ++i) {
    a[i][i] += d[i];
    a[i][(i + 1) % p] -= 1.0;
    a[i][p + i] = 1.0;
  }
  for (size_t col = 0; col < p; ++col) {
    size_t piv = col;
    for (size_t r = col + 1; r < p; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[piv][col])) piv = r;
    if (!(std::fabs(a[piv][col]) > 1e-300)) return false;
    std::swap(a[piv], a[col]);
    double inv = 1.0 / a[col][col];
    for (auto& v : a[col]) v *= inv;
    for (size_t r = 0; r < p; ++r) {
      if (r == col || a[r][col] == 0.0) continue;
      double f = a[r][col];
      for (size_t j = 0; j < 2 * p; ++j) a[r][j] -= f * a[col][j];
    }
  }
  Y.assign(p, std::vector<double>(p, 0.0));
  for (size_t i = 0; i < p; ++i)
    for (size_t j = 0; j < p; ++j) {
      Y[i][j] = a[i][p + j];
      if (!std::isfinite(Y[i][j])) return false;
    }
  return true;
}

namespace {

template <class I>
double mid_d(const I& x) {
  return 0.5 * IV<I>::lo_d(x) + 0.5 * IV<I>::hi_d(x);
}

KrawczykStatus from_step(VStatus s) {
  switch (s) {
    case VStatus::verified: return KrawczykStatus::zero_exists_unique;  // unused
    case VStatus::not_verified: return KrawczykStatus::step_not_verified;
    case VStatus::freezes: return KrawczykStatus::step_freezes;
    case VStatus::domain_error: return KrawczykStatus::domain_error;
  }
  return KrawczykStatus::domain_error;
}

double pred(double x) { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }
double succ(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

/// [lo - delta, hi + delta] with exact double end points (rounded outwards).
template <class I>
I widen_out(const I& x, double delta) {
  double lo = pred(IV<I>::lo_d(x) - delta), hi = succ(IV<I>::hi_d(x) + delta);
  return IV<I>::from_bounds(lo, hi);
}

/// a few ulps of the magnitude of x
template <class I>
double ulps(const I& x, double n) {
  double m = std::max(std::fabs(IV<I>::lo_d(x)), std::fabs(IV<I>::hi_d(x)));
  return n * std::max(m, 1e-300) * std::numeric_limits<double>::epsilon();
}

}  // namespace

template <class I>
I tight_point_image(const IPConstants<I>& c, const I& w, const VerifiedStep<I>& vs) {
  using V = IV<I>;
  // Precondition: vs.status == verified for the point box w, so the first crossing T* is the
  // unique zero of theta(t) - theta_reset in vs.T and omega < 0 on vs.T. Interval Newton
  // contracts vs.T; the mean-value form omega(T*) in omega(t~) + alpha(T)(T - t~) with a point t~
  // avoids the cancellation of the closed form evaluated on an interval time.
  try {
    IPFlow<I> fl(c, -c.theta_reset, w, I(0));
    I T = vs.T;
    for (int it = 0; it < 6; ++it) {
      I tm = V::mid(T);
      I g = fl.at(tm).theta - c.theta_reset;
      I om = fl.at(T).omega;
      if (!V::certainly_neg(om)) break;
      I N = tm - g / om, X;
      if (!V::intersect(N, T, X)) return vs.f;  // cannot happen if vs is right; keep vs.f
      T = X;
    }
    I tm = V::mid(T);
    FlowState<I> sm = fl.at(tm), sT = fl.at(T);
    I f = (sm.omega + sT.alpha * (T - tm)) * c.cos_th, out;
    if (!V::intersect(f, vs.f, out)) return vs.f;
    return out;
  } catch (const DomainError&) {
    return vs.f;
  }
}

template <class I>
KrawczykTest<I> krawczyk_test(const IPConstants<I>& c, const std::vector<I>& X, const DMatrix* Y_in,
                              const VerifiedStepOptions& opt) {
  using V = IV<I>;
  KrawczykTest<I> r;
  const size_t p = X.size();
  if (p == 0) {
    r.status = KrawczykStatus::domain_error;
    r.message = "empty box";
    return r;
  }
  try {
    std::vector<I> m(p), fm(p), D(p);
    for (size_t i = 0; i < p; ++i) {
      m[i] = V::mid(X[i]);
      VerifiedStep<I> sx = verified_step(c, X[i], opt);
      if (sx.status != VStatus::verified) {
        r.status = from_step(sx.status);
        r.failed_component = int(i);
        r.message = "component " + std::to_string(i + 1) + " box " + V::str(X[i]) + ": " + to_string(sx.status) +
                    ": " + sx.reason;
        return r;
      }
      D[i] = sx.df_dw;
      VerifiedStep<I> sm = verified_step(c, m[i], opt);
      if (sm.status != VStatus::verified) {
        r.status = from_step(sm.status);
        r.failed_component = int(i);
        r.message = "midpoint of component " + std::to_string(i + 1) + ": " + to_string(sm.status) + ": " + sm.reason;
        return r;
      }
      fm[i] = tight_point_image(c, m[i], sm);
    }
    if (Y_in) {
      if (Y_in->size() != p) throw std::invalid_argument("preconditioner size mismatch");
      for (auto& row : *Y_in)
        if (row.size() != p) throw std::invalid_argument("preconditioner size mismatch");
      r.Y = *Y_in;
    } else {
      std::vector<double> d(p);
      for (size_t i = 0; i < p; ++i) d[i] = mid_d(D[i]);
      if (!shooting_inverse(d, r.Y)) {
        r.status = KrawczykStatus::domain_error;
        r.message = "DF(mid X) numerically singular (multiplier close to 1?)";
        return r;
      }
    }
    std::vector<I> F(p);
    for (size_t i = 0; i < p; ++i) F[i] = fm[i] - m[(i + 1) % p];
    r.K.resize(p);
    bool inside = true, disjoint = false;
    int bad = -1;
    for (size_t row = 0; row < p; ++row) {
      I acc = m[row];
      for (size_t j = 0; j < p; ++j) acc = acc - V::make_point(r.Y[row][j]) * F[j];
      for (size_t j = 0; j < p; ++j) {
        I Mrj = V::make_point(r.Y[row][(j + p - 1) % p]) - V::make_point(r.Y[row][j]) * D[j];
        if (row == j) Mrj = Mrj + I(1);
        acc = acc + Mrj * (X[j] - m[j]);
      }
      r.K[row] = acc;
      I tmp;
      if (!V::intersect(acc, X[row], tmp)) disjoint = true;
      if (!V::interior(acc, X[row])) {
        inside = false;
        if (bad < 0) bad = int(row);
      }
    }
    if (disjoint) {
      r.status = KrawczykStatus::no_zero;
      r.message = "K(X) does not meet X: no zero in X";
    } else if (inside) {
      r.status = KrawczykStatus::zero_exists_unique;
      r.message = "K(X) strictly inside X";
    } else {
      r.status = KrawczykStatus::unknown;
      r.message = "K(X) not strictly inside X (component " + std::to_string(bad + 1) + ": K = " + V::str(r.K[size_t(bad)]) +
                  ", X = " + V::str(X[size_t(bad)]) + ")";
    }
  } catch (const DomainError& e) {
    r.status = KrawczykStatus::domain_error;
    r.message = std::string("interval domain error: ") + e.what();
  }
  return r;
}

template <class I>
int proven_minimal_period(const std::vector<I>& E, std::string& reason) {
  using V = IV<I>;
  const size_t p = E.size();
  if (p == 0) {
    reason = "no enclosure";
    return 0;
  }
  if (p == 1) {
    reason = "p = 1: a fixed point has minimal period 1";
    return 1;
  }
  std::ostringstream os;
  for (size_t q = 1; q < p; ++q) {
    if (p % q) continue;
    bool excluded = false;
    size_t witness = 0;
    for (size_t i = 0; i < p && !excluded; ++i) {
      const I& a = E[i];
      const I& b = E[(i + q) % p];
      if (V::certainly_lt(a, b) || V::certainly_gt(a, b)) {
        excluded = true;
        witness = i;
      }
    }
    if (!excluded) {
      reason = "cannot exclude period " + std::to_string(q) + " (E_i meets E_{i+" + std::to_string(q) + "} for all i)";
      return 0;
    }
    os << "period " << q << " excluded: E_" << (witness + 1) << " and E_" << ((witness + q) % p + 1)
       << " are disjoint; ";
  }
  os << "so the minimal period is " << p;
  reason = os.str();
  return int(p);
}

template <class I>
Stability classify_multiplier(const I& mult) {
  using V = IV<I>;
  I one(1), mone(-1);
  if (V::certainly_gt(mult, mone) && V::certainly_lt(mult, one)) return Stability::attracting;
  if (V::certainly_gt(mult, one) || V::certainly_lt(mult, mone)) return Stability::repelling;
  return Stability::unknown;
}

template <class I>
double PeriodicOrbitProof<I>::max_width() const {
  double w = 0;
  for (auto& e : enclosure) w = std::max(w, IV<I>::width(e));
  return w;
}

template <class I>
PeriodicOrbitProof<I> prove_periodic_orbit(const IPConstants<I>& c, const std::vector<double>& guess,
                                           const KrawczykOptions& opt) {
  using V = IV<I>;
  PeriodicOrbitProof<I> out;
  const size_t p = guess.size();
  out.period = int(p);
  if (p == 0) {
    out.status = KrawczykStatus::domain_error;
    out.message = "empty guess";
    return out;
  }
  for (double g : guess)
    if (!(std::isfinite(g) && g < 0)) {
      out.status = KrawczykStatus::domain_error;
      out.message = "guess entries must be finite and < 0";
      return out;
    }
  try {
    // 1. non-rigorous point Newton refinement of the guess (the result is only a guess)
    std::vector<double> x = guess;
    for (int it = 0; it < opt.newton_steps; ++it) {
      std::vector<double> fx(p), d(p);
      bool ok = true;
      for (size_t i = 0; i < p && ok; ++i) {
        VerifiedStep<I> s = verified_step(c, V::make_point(x[i]), opt.step);
        if (s.status != VStatus::verified) {
          ok = false;
          break;
        }
        fx[i] = mid_d(s.f);
        d[i] = mid_d(s.df_dw);
      }
      DMatrix Y;
      if (!ok || !shooting_inverse(d, Y)) break;
      std::vector<double> F(p), nx(p);
      for (size_t i = 0; i < p; ++i) F[i] = fx[i] - x[(i + 1) % p];
      double step = 0;
      for (size_t i = 0; i < p; ++i) {
        double s = 0;
        for (size_t j = 0; j < p; ++j) s += Y[i][j] * F[j];
        nx[i] = x[i] - s;
        step = std::max(step, std::fabs(s));
      }
      bool finite = true;
      for (double v : nx) finite = finite && std::isfinite(v) && v < 0;
      if (!finite) break;
      x = nx;
      if (step < 1e-15) break;
    }
    out.guess = x;
    // 2. epsilon inflation
    std::vector<I> X(p);
    for (size_t i = 0; i < p; ++i) {
      double r = opt.initial_radius * std::max(1.0, std::fabs(x[i]));
      X[i] = V::from_bounds(pred(x[i] - r), succ(x[i] + r));
    }
    bool proven = false;
    KrawczykTest<I> last;
    while (out.tests < opt.max_inflation) {
      last = krawczyk_test(c, X, nullptr, opt.step);
      ++out.tests;
      if (last.status == KrawczykStatus::zero_exists_unique) {
        proven = true;
        break;
      }
      if (last.status != KrawczykStatus::unknown && last.status != KrawczykStatus::no_zero) {
        out.status = last.status;
        out.message = "epsilon inflation, test " + std::to_string(out.tests) + ": " + last.message;
        return out;
      }
      bool too_wide = false;
      for (size_t i = 0; i < p; ++i) {
        I h = V::hull(last.K[i], X[i]);
        if (last.status == KrawczykStatus::no_zero) h = last.K[i];
        X[i] = widen_out(h, opt.inflate_rel * V::width(h) + ulps(h, 4));
        if (V::rad(X[i]) > opt.max_radius) too_wide = true;
      }
      if (too_wide) {
        out.status = KrawczykStatus::unknown;
        out.message = "epsilon inflation diverged (radius > " + std::to_string(opt.max_radius) + ") after " +
                      std::to_string(out.tests) + " tests; last: " + last.message;
        return out;
      }
    }
    if (!proven) {
      out.status = KrawczykStatus::unknown;
      out.message = "no inclusion after " + std::to_string(out.tests) + " Krawczyk tests (iteration bound); last: " +
                    last.message;
      return out;
    }
    out.uniqueness_box = X;
    out.Y_uniqueness = last.Y;
    // 3. tightening: C = widen_out(K(B)) cap B, accept if K(C) strictly inside C
    std::vector<I> B = X;
    DMatrix YB = last.Y;
    std::vector<I> KB = last.K;
    for (int it = 0; it < opt.max_tighten; ++it) {
      bool accepted = false;
      for (double factor : {0.05, 0.5, 1.5}) {
        std::vector<I> C(p);
        double wB = 0, wC = 0;
        bool ok = true;
        for (size_t i = 0; i < p && ok; ++i) {
          I cand = widen_out(KB[i], factor * V::width(KB[i]) + ulps(KB[i], 8));
          ok = V::intersect(cand, B[i], C[i]);
          wB = std::max(wB, V::width(B[i]));
          wC = std::max(wC, V::width(C[i]));
        }
        if (!ok || !(wC < 0.95 * wB)) continue;
        KrawczykTest<I> t = krawczyk_test(c, C, nullptr, opt.step);
        ++out.tests;
        if (t.status != KrawczykStatus::zero_exists_unique) continue;
        B = C;
        YB = t.Y;
        KB = t.K;
        accepted = true;
        break;
      }
      if (!accepted) break;
    }
    out.enclosure = B;
    out.Y_enclosure = YB;
    out.enclosure_inside_uniqueness = true;
    for (size_t i = 0; i < p; ++i)
      out.enclosure_inside_uniqueness = out.enclosure_inside_uniqueness && V::subset(B[i], out.uniqueness_box[i]);
    out.status = KrawczykStatus::zero_exists_unique;
    out.message = "K(U) strictly inside U after " + std::to_string(out.tests) + " Krawczyk tests in total";
    // 4. minimal period and multiplier
    out.minimal_period = proven_minimal_period(B, out.period_reason);
    out.minimal_period_proven = out.minimal_period == int(p);
    out.df.resize(p);
    out.multiplier = I(1);
    for (size_t i = 0; i < p; ++i) {
      VerifiedStep<I> s = verified_step(c, B[i], opt.step);
      if (s.status != VStatus::verified) {
        out.stability = Stability::unknown;
        out.message += "; multiplier: step on E_" + std::to_string(i + 1) + " not verified: " + s.reason;
        out.multiplier = I(0);
        out.df.clear();
        return out;
      }
      out.df[i] = s.df_dw;
      out.multiplier = out.multiplier * s.df_dw;
    }
    out.stability = classify_multiplier(out.multiplier);
  } catch (const DomainError& e) {
    out.status = KrawczykStatus::domain_error;
    out.message = std::string("interval domain error: ") + e.what();
  }
  return out;
}

#define FOG_KRAWCZYK_INSTANTIATE(I)                                                                                  \
  template KrawczykTest<I> krawczyk_test<I>(const IPConstants<I>&, const std::vector<I>&, const DMatrix*,          \
                                            const VerifiedStepOptions&);                                           \
  template I tight_point_image<I>(const IPConstants<I>&, const I&, const VerifiedStep<I>&);                   \
  template int proven_minimal_period<I>(const std::vector<I>&, std::string&);                                      \
  template Stability classify_multiplier<I>(const I&);                                                             \
  template struct PeriodicOrbitProof<I>;                                                                           \
  template PeriodicOrbitProof<I> prove_periodic_orbit<I>(const IPConstants<I>&, const std::vector<double>&,         \
                                                         const KrawczykOptions&);

FOG_KRAWCZYK_INSTANTIATE(IntervalD)
FOG_KRAWCZYK_INSTANTIATE(IntervalMP)

}  // namespace fog::rigorous
