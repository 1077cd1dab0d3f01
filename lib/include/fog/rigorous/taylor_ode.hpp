// fog/rigorous/taylor_ode.hpp -- a validated integrator for x' = F(t, x), x in R^n, for ANY vector
// field F given as a functor templated on the scalar type (as in kv):
//
//   struct MyField {
//     template <class S> void operator()(const S& t, const std::array<S, n>& x,
//                                        std::array<S, n>& dx) const;
//   };
//
// The functor is evaluated on interval scalars I, on Dual<I> (variational equations) and on
// Taylor<I, k> / Taylor<Dual<I>, k> jets (automatic Taylor coefficients): write it with + - * /,
// Math<S> functions and constants of type I or int (taylor.hpp multiplies a jet by such a constant
// in O(N)). Nothing else is asked of the field.
//
// Method (one step [t0, t0 + h], order N):
//  * Taylor coefficients by recursion on jets: with x truncated to order k, F evaluated on
//    Taylor<U, k> jets (t = t0 + eps) gives F's coefficient k exactly, and x_{k+1} = F_k / (k+1);
//    orders k = 0..N-1 use jets of growing order (template recursion), ~N^3/3 operations per
//    nonlinearity instead of N^3.
//  * A-priori enclosure (Picard-Lindelof): a box B with Y0 + [0, h] G([t0, t0 + h], B) inside the
//    interior of B, for the field and its variational equation together (G = F on Dual<I>);
//    then every solution from Y0 exists on [t0, t0 + h] and stays in B.
//  * Lagrange remainder: x(t0 + s) = sum_{j<N} a_j(t0, x0) s^j + a_N(xi, x(xi)) s^N with xi in
//    [t0, t0 + s]; a_N is enclosed by the order-N coefficient evaluated on ([t0, t0 + h], B).
//  * Mean-value (Lohner-type) treatment of the initial set x0 = c0 + E r, r in R (a box of m
//    directions, centred at 0): the state is kept as x(t) in c(t) + J(t) r with c(t) an
//    enclosure of the flow of the centre c0 (thin) and J(t) an interval enclosure of the
//    Jacobian D_r x(t) over the whole set (variational equation v' = D_x F v with v(0) = the
//    columns of E, integrated on Dual<I>: J_{k+1} encloses D phi_h(X_k) J_k). The set X_k is the
//    intersection of c + J r with the direct interval Taylor image. The wrapping of a box
//    through the flow enters only through J, not through the state.
// Every coefficient is an interval evaluation of an exact formula, so every enclosure holds for
// every initial point of the set and every parameter of the boxes the field holds.
// Time: t0 and h are multiples of 2^-30 (exact doubles), so the cells cover [0, t] without gaps.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "fog/rigorous/interval.hpp"
#include "fog/scalar.hpp"
#include "fog/taylor.hpp"

namespace fog::rigorous::ode {

template <class I, int n>
using Vec = std::array<I, n>;

// ---- lifting interval constants into the nested scalar types ----
template <class S, class I>
struct Lift {
  static S of(const I& x) { return S(x); }
};
template <class U, class I>
struct Lift<Dual<U>, I> {
  static Dual<U> of(const I& x) { return Dual<U>(Lift<U, I>::of(x)); }
};
template <class U, int K, class I>
struct Lift<Taylor<U, K>, I> {
  static Taylor<U, K> of(const I& x) { return Taylor<U, K>(Lift<U, I>::of(x)); }
};
/// An interval (or double, int) constant as a scalar of the nested type S (Taylor<Dual<I>, k>, ...).
template <class S, class I>
S lift(const I& x) {
  return Lift<S, I>::of(x);
}

struct TaylorOdeOptions {
  double h_max = 0.125;     ///< largest step, s
  double h_min = 0x1p-24;   ///< smallest step before giving up, s
  double tol = 1e-17;       ///< target bound on the remainder term per step (absolute, per component)
  int picard_tries = 8;     ///< inflation rounds of the a-priori enclosure before halving h
};

/// The set at time t: x in c + J r (r in R, m directions), and its enclosure x.
template <class I, int n, int m>
struct OdeSet {
  double t = 0;
  Vec<I, n> c;                 ///< encloses the flow of the centre c0
  std::array<Vec<I, n>, m> J;  ///< J[j] encloses column j of D_r x(t) over the whole set
  Vec<I, n> x;                 ///< encloses x(t) for every initial point of the set
  Vec<I, m> r;                 ///< the offsets r in R (constant)
};

/// One validated step: polynomials of the centre, of the set and of the Jacobian columns on
/// [t0, t0 + h] in s = t - t0 (coefficient N is the remainder enclosure, valid for s in [0, h]).
template <class I, int n, int m, int N>
struct OdeStep {
  double t0 = 0, h = 0;
  std::array<std::array<I, N + 1>, n> pc, px;  ///< centre, whole set
  std::array<std::array<std::array<I, N + 1>, n>, m> pj;
  Vec<I, n> apriori;                  ///< a-priori enclosure of x on the step
  std::array<Vec<I, n>, m> apriori_j;
  Vec<I, m> r;
  bool thin = false;  ///< a thin set (r exact 0): px is pc, the direct image is the centre's

  /// Horner evaluation of a polynomial (with remainder coefficient) at s, s inside [0, h].
  static I horner(const std::array<I, N + 1>& p, const I& s) {
    I v = p[N];
    for (int j = N - 1; j >= 0; --j) v = v * s + p[static_cast<std::size_t>(j)];
    return v;
  }
  /// Enclosure of the Jacobian columns at t0 + s (s inside [0, h]) for every initial point.
  std::array<Vec<I, n>, m> jacobian(const I& s) const {
    std::array<Vec<I, n>, m> J;
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < n; ++i) {
        I v = horner(pj[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)], s);
        I w;
        J[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] =
            IV<I>::intersect(v, apriori_j[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)], w) ? w : v;
      }
    return J;
  }
  /// Enclosure of the centre's state at t0 + s.
  Vec<I, n> centre(const I& s) const {
    Vec<I, n> x;
    for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i)] = horner(pc[static_cast<std::size_t>(i)], s);
    return x;
  }
  /// Enclosure of x(t0 + s) for every initial point: (c(s) + J(s) r) intersected with the direct
  /// image and the a-priori enclosure.
  Vec<I, n> state(const I& s) const { return state(s, centre(s), jacobian(s)); }
  /// The same from c(s) and J(s) already evaluated at s. A thin set: c + J 0 = c, and the direct
  /// image is the centre's polynomial again (px = pc), so neither is formed.
  Vec<I, n> state(const I& s, Vec<I, n> x, const std::array<Vec<I, n>, m>& J) const {
    for (int i = 0; i < n; ++i) {
      I mv = x[static_cast<std::size_t>(i)], out;
      if (!thin) {
        for (int j = 0; j < m; ++j) mv = mv + J[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] * r[static_cast<std::size_t>(j)];
        I d = horner(px[static_cast<std::size_t>(i)], s);
        if (IV<I>::intersect(mv, d, out)) mv = out;
      }
      if (IV<I>::intersect(mv, apriori[static_cast<std::size_t>(i)], out)) mv = out;
      x[static_cast<std::size_t>(i)] = mv;
    }
    return x;
  }
};

/// The initial set c0 + E r, r in R (E: m columns of R^n, exact).
template <class I, int n, int m>
OdeSet<I, n, m> initial_set(double t0, const Vec<I, n>& c0, const std::array<Vec<I, n>, m>& E, const Vec<I, m>& R) {
  OdeSet<I, n, m> s;
  s.t = t0;
  s.c = c0;
  s.J = E;
  s.r = R;
  for (int i = 0; i < n; ++i) {
    I v = c0[static_cast<std::size_t>(i)];
    for (int j = 0; j < m; ++j) v = v + E[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] * R[static_cast<std::size_t>(j)];
    s.x[static_cast<std::size_t>(i)] = v;
  }
  return s;
}

enum class OdeStatus { ok, failed };

/// Advances `set` by one validated step of order N with a step h <= h_request (chosen from the
/// coefficients and halved until the a-priori enclosure and the remainder bound hold). On
/// success `set` is the set at t0 + h and `step` holds the polynomials on [t0, t0 + h]; on
/// failure `reason` says why (set unchanged).
template <int N, class I, int n, int m, class F>
OdeStatus taylor_step(const F& field, OdeSet<I, n, m>& set, double h_request, const TaylorOdeOptions& opt,
                      OdeStep<I, n, m, N>& step, std::string& reason) {
  static_assert(N >= 2, "order N >= 2");
  using V = IV<I>;
  using D = Dual<I>;
  const auto ix = [](int i) { return static_cast<std::size_t>(i); };
  const double t0 = set.t;
  const I T0 = V::make_point(t0);
  bool thin = true;
  for (int j = 0; j < m; ++j) thin = thin && V::is_point(set.r[ix(j)]);

  // coefficients 0..N-1 of (x, J column j) over the set, at the point t0
  std::array<std::array<std::array<I, N + 1>, n>, m> pj{};
  std::array<std::array<I, N + 1>, n> px{}, pc{};
  for (int j = 0; j < m; ++j) {
    std::array<D, n> y0;
    for (int i = 0; i < n; ++i) y0[ix(i)] = D(thin ? set.c[ix(i)] : set.x[ix(i)], set.J[ix(j)][ix(i)]);
    const auto co = fog::taylor_coefficients<N - 1, n>(field, D(T0), y0);
    for (int i = 0; i < n; ++i)
      for (int q = 0; q < N; ++q) {
        pj[ix(j)][ix(i)][ix(q)] = co[ix(i)][ix(q)].d;
        if (j == 0) px[ix(i)][ix(q)] = co[ix(i)][ix(q)].v;
      }
  }
  if (m == 0) {
    const auto co = fog::taylor_coefficients<N - 1, n>(field, T0, thin ? set.c : set.x);
    for (int i = 0; i < n; ++i)
      for (int q = 0; q < N; ++q) px[ix(i)][ix(q)] = co[ix(i)][ix(q)];
  }
  if (thin) {
    pc = px;
  } else {
    const auto co = fog::taylor_coefficients<N - 1, n>(field, T0, set.c);
    for (int i = 0; i < n; ++i)
      for (int q = 0; q < N; ++q) pc[ix(i)][ix(q)] = co[ix(i)][ix(q)];
  }

  // step size from the last two coefficients (heuristic; the remainder is checked below)
  double h = std::min(h_request, opt.h_max);
  for (int i = 0; i < n; ++i)
    for (int q = N - 2; q <= N - 1; ++q) {
      const double a = std::max(std::fabs(V::lo_d(px[ix(i)][ix(q)])), std::fabs(V::hi_d(px[ix(i)][ix(q)])));
      if (a > 0 && std::isfinite(a)) h = std::min(h, 0.9 * std::pow(opt.tol / a, 1.0 / q));
    }
  h = std::ldexp(std::floor(std::ldexp(h, 30)), -30);  // multiple of 2^-30
  if (!(h >= opt.h_min)) h = opt.h_min;

  for (; h >= opt.h_min; h = std::ldexp(std::floor(std::ldexp(0.5 * h, 30)), -30)) {
    const I Tc = V::from_bounds(t0, t0 + h);  // exact: dyadic
    const I H = V::from_bounds(0, h);
    // a-priori enclosure of (x, every J column) by the Picard-Lindelof test, one Dual system per column
    Vec<I, n> Bx{};
    std::array<Vec<I, n>, std::max(m, 1)> Bj{};
    bool ok = true;
    for (int j = 0; j < std::max(m, 1) && ok; ++j) {
      std::array<D, n> y0, B, G;
      for (int i = 0; i < n; ++i) y0[ix(i)] = D(set.x[ix(i)], m > 0 ? set.J[ix(j)][ix(i)] : I(0));
      // first guess: the Taylor polynomial's range over [0, h] (from the coefficients above, at
      // the centre for a thin set), inflated; it usually passes the test at the first try
      for (int i = 0; i < n; ++i) {
        I gv = px[ix(i)][ix(N - 1)], gd = m > 0 ? pj[ix(j)][ix(i)][ix(N - 1)] : I(0);
        for (int q = N - 2; q >= 0; --q) {
          gv = gv * H + px[ix(i)][ix(q)];
          gd = gd * H + (m > 0 ? pj[ix(j)][ix(i)][ix(q)] : I(0));
        }
        B[ix(i)] = D(V::hull(gv, set.x[ix(i)]), m > 0 ? V::hull(gd, set.J[ix(j)][ix(i)]) : I(0));
      }
      bool found = false;
      for (int it = 0; it < opt.picard_tries && !found; ++it) {
        // inflate: by a quarter of the width (doubling per failed try) plus a relative floor
        const double grow = 0.25 * std::ldexp(1.0, it);
        for (int i = 0; i < n; ++i) {
          auto infl = [&](const I& x) {
            const double r = grow * V::width(x) + 1e-300 + 1e-14 * std::max(std::fabs(V::lo_d(x)), std::fabs(V::hi_d(x)));
            return x + V::from_bounds(-r, r);
          };
          B[ix(i)] = D(infl(B[ix(i)].v), infl(B[ix(i)].d));
        }
        field(D(Tc), B, G);
        bool inside = true;
        std::array<D, n> B1;
        for (int i = 0; i < n; ++i) {
          B1[ix(i)] = D(y0[ix(i)].v + H * G[ix(i)].v, y0[ix(i)].d + H * G[ix(i)].d);
          inside = inside && V::is_finite(B1[ix(i)].v) && V::is_finite(B1[ix(i)].d) &&
                   V::interior(B1[ix(i)].v, B[ix(i)].v) && V::interior(B1[ix(i)].d, B[ix(i)].d);
        }
        if (inside) {
          found = true;
          B = B1;  // Y0 + [0,h] G(B1) is inside Y0 + [0,h] G(B): B1 is also an a-priori enclosure
        } else {
          // epsilon-inflation of the IMAGE (Rump): the next candidate is Y0 + [0,h] G(B), inflated.
          // (Inflating hull(B, image) instead stalls for coupled components of different scales:
          // with x' = y, an image [0,h] B_y that just fails to lie inside B_x is, after the same
          // relative inflation of both, again exactly [0,h] B_y, on the boundary of B_x.)
          for (int i = 0; i < n; ++i) B[ix(i)] = B1[ix(i)];
        }
      }
      if (!found) {
        ok = false;
        break;
      }
      // remainder: coefficient N over ([t0, t0 + h], B)
      const auto co = fog::taylor_coefficients<N, n>(field, D(Tc), B);
      for (int i = 0; i < n; ++i) {
        if (j == 0) {
          Bx[ix(i)] = B[ix(i)].v;
          px[ix(i)][ix(N)] = co[ix(i)][ix(N)].v;
          pc[ix(i)][ix(N)] = co[ix(i)][ix(N)].v;
        }
        if (m > 0) {
          Bj[ix(j)][ix(i)] = B[ix(i)].d;
          pj[ix(j)][ix(i)][ix(N)] = co[ix(i)][ix(N)].d;
        }
      }
    }
    if (!ok) continue;
    // remainder small enough?
    const I HN = [&] {
      I p = V::make_point(h);
      I r = I(1);
      for (int q = 0; q < N; ++q) r = r * p;
      return r;
    }();
    bool small = true;
    for (int i = 0; i < n; ++i) {
      const I rem = px[ix(i)][ix(N)] * HN;
      const double mag = std::max(std::fabs(V::lo_d(rem)), std::fabs(V::hi_d(rem)));
      small = small && std::isfinite(mag) &&
              mag <= std::max(opt.tol, 1e-15 * std::max(std::fabs(V::lo_d(set.x[ix(i)])), std::fabs(V::hi_d(set.x[ix(i)]))));
    }
    if (!small && h > opt.h_min * 2) continue;

    step.t0 = t0;
    step.h = h;
    step.pc = pc;
    step.px = px;
    if constexpr (m > 0) {
      step.pj = pj;
      for (int j = 0; j < m; ++j) step.apriori_j[ix(j)] = Bj[ix(j)];
    }
    step.apriori = Bx;
    step.r = set.r;
    step.thin = thin;
    for (int j = 0; j < m; ++j) step.thin = step.thin && V::lo_d(set.r[ix(j)]) == 0 && V::hi_d(set.r[ix(j)]) == 0;
    const I Hp = V::make_point(h);
    set.c = step.centre(Hp);
    if constexpr (m > 0) set.J = step.jacobian(Hp);
    set.x = step.state(Hp, set.c, set.J);
    set.t = t0 + h;
    return OdeStatus::ok;
  }
  reason = "no step size >= h_min passed the a-priori enclosure (Picard-Lindelof) and remainder tests at t = " +
           std::to_string(t0);
  return OdeStatus::failed;
}

}  // namespace fog::rigorous::ode
