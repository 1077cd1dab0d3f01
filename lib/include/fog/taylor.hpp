// fog/taylor.hpp -- truncated Taylor series (univariate jets) over any scalar with a Math<S>.
//
// Taylor<S, N> holds the coefficients c[0..N] of  x(eps) = c0 + c1 eps + ... + cN eps^N  (mod
// eps^(N+1)); c[k] = x^(k)(0) / k!. Arithmetic and the elementary functions follow the standard
// recurrences of automatic differentiation (Griewank & Walther, "Evaluating Derivatives", ch. 13):
//   a * b : r_k = sum_{j=0..k} a_j b_{k-j}
//   a / b : q_k = (a_k - sum_{j=1..k} b_j q_{k-j}) / b_0
//   exp a : e_k = (1/k) sum_{j=1..k} j a_j e_{k-j}
//   sin a, cos a : s_k = (1/k) sum j a_j c_{k-j},  c_k = -(1/k) sum j a_j s_{k-j}
//   sinh a, cosh a : sh_k = (1/k) sum j a_j ch_{k-j},  ch_k = (1/k) sum j a_j sh_{k-j}
//   sqrt a : r_k = (a_k - sum_{j=1..k-1} r_j r_{k-j}) / (2 r_0)
// Only the constant terms go through Math<S> (exp, sincos, sinhcosh, sqrt); everything else is
// + - * / in S. With Math<Taylor<S, N>> below the generic model code (ip_model.hpp,
// cascade_point.hpp) runs unchanged on jets: in double / mpfr_float it gives derivatives up to
// order N (not rigorous), in IntervalD / IntervalMP every coefficient is an enclosure of the
// true coefficient for every point of the input boxes (each recurrence is an interval
// evaluation of an exact formula).
#pragma once

#include <algorithm>
#include <array>
#include <type_traits>
#include <vector>

#include "fog/scalar.hpp"

namespace fog {

template <class S, int N>
struct Taylor {
  static_assert(N >= 0, "Taylor order must be >= 0");
  std::array<S, N + 1> c;

  Taylor() {
    for (auto& x : c) x = S(0);
  }
  Taylor(const S& v) {  // NOLINT: constants are jets with zero higher coefficients
    c[0] = v;
    for (int k = 1; k <= N; ++k) c[k] = S(0);
  }
  Taylor(int n) : Taylor(S(n)) {}  // NOLINT
  /// The independent variable x0 + eps.
  static Taylor variable(const S& x0) {
    Taylor t(x0);
    if constexpr (N >= 1) t.c[1] = S(1);
    return t;
  }
  S& operator[](int k) { return c[static_cast<std::size_t>(k)]; }
  const S& operator[](int k) const { return c[static_cast<std::size_t>(k)]; }

  friend Taylor operator+(const Taylor& a, const Taylor& b) {
    Taylor r;
    for (int k = 0; k <= N; ++k) r[k] = a[k] + b[k];
    return r;
  }
  friend Taylor operator-(const Taylor& a, const Taylor& b) {
    Taylor r;
    for (int k = 0; k <= N; ++k) r[k] = a[k] - b[k];
    return r;
  }
  friend Taylor operator-(const Taylor& a) {
    Taylor r;
    for (int k = 0; k <= N; ++k) r[k] = -a[k];
    return r;
  }
  friend Taylor operator*(const Taylor& a, const Taylor& b) {
    Taylor r;
    for (int k = 0; k <= N; ++k) {
      S s = a[0] * b[k];
      for (int j = 1; j <= k; ++j) s = s + a[j] * b[k - j];
      r[k] = s;
    }
    return r;
  }
  friend Taylor operator/(const Taylor& a, const Taylor& b) {
    Taylor q;
    for (int k = 0; k <= N; ++k) {
      S s = a[k];
      for (int j = 1; j <= k; ++j) s = s - b[j] * q[k - j];
      q[k] = s / b[0];
    }
    return q;
  }
  // A jet with a constant c of the coefficient type (or anything convertible to it, e.g. an
  // interval constant into a Taylor<Dual<I>, N>): O(N) instead of the O(N^2) convolution with
  // the constant's jet; the same values (the convolution only adds exact zeros).
  template <class C, class = std::enable_if_t<std::is_convertible_v<const C&, S> && !std::is_same_v<C, Taylor>>>
  friend Taylor operator*(const Taylor& a, const C& s) {
    const S v(s);
    Taylor r;
    for (int k = 0; k <= N; ++k) r[k] = a[k] * v;
    return r;
  }
  template <class C, class = std::enable_if_t<std::is_convertible_v<const C&, S> && !std::is_same_v<C, Taylor>>>
  friend Taylor operator*(const C& s, const Taylor& a) {
    return a * s;
  }
  template <class C, class = std::enable_if_t<std::is_convertible_v<const C&, S> && !std::is_same_v<C, Taylor>>>
  friend Taylor operator+(const Taylor& a, const C& s) {
    Taylor r = a;
    r[0] = a[0] + S(s);
    return r;
  }
  template <class C, class = std::enable_if_t<std::is_convertible_v<const C&, S> && !std::is_same_v<C, Taylor>>>
  friend Taylor operator-(const Taylor& a, const C& s) {
    Taylor r = a;
    r[0] = a[0] - S(s);
    return r;
  }
  Taylor& operator+=(const Taylor& o) { return *this = *this + o; }
  Taylor& operator-=(const Taylor& o) { return *this = *this - o; }
  Taylor& operator*=(const Taylor& o) { return *this = *this * o; }
  Taylor& operator/=(const Taylor& o) { return *this = *this / o; }
};

namespace taylor_detail {

/// out_k = (sign/k) sum_{j=1..k} j a_j b_{k-j} for the coupled recurrences (b already known up to k-1).
template <class S, int N>
S coupled(const Taylor<S, N>& a, const Taylor<S, N>& b, int k) {
  using M = Math<S>;
  S s = a[1] * b[k - 1];
  for (int j = 2; j <= k; ++j) s = s + M::from_int(j) * a[j] * b[k - j];
  return s / M::from_int(k);
}

}  // namespace taylor_detail

/// sin, cos, sinh, cosh of a Math specialisation from its sincos / sinhcosh (CRTP: Derived is the
/// Math<T> that defines the two pair functions).
template <class T, class Derived>
struct MathFromPairs {
  static T one_of(void (*pair)(const T&, T&, T&), const T& a, bool second) {
    T s, c;
    pair(a, s, c);
    return second ? c : s;
  }
  static T sin(const T& a) { return one_of(&Derived::sincos, a, false); }
  static T cos(const T& a) { return one_of(&Derived::sincos, a, true); }
  static T sinh(const T& a) { return one_of(&Derived::sinhcosh, a, false); }
  static T cosh(const T& a) { return one_of(&Derived::sinhcosh, a, true); }
};

template <class S, int N>
struct Math<Taylor<S, N>> : MathFromPairs<Taylor<S, N>, Math<Taylor<S, N>>> {
  using T = Taylor<S, N>;
  using M = Math<S>;
  static constexpr bool rigorous = M::rigorous;
  static T from_value(const Value& v) { return T(M::from_value(v)); }
  static T from_int(long n) { return T(M::from_int(n)); }
  static T pi() { return T(M::pi()); }
  static T exp(const T& a) {
    T e;
    e[0] = M::exp(a[0]);
    for (int k = 1; k <= N; ++k) e[k] = taylor_detail::coupled(a, e, k);
    return e;
  }
  static void sincos(const T& a, T& s, T& c) {
    T ss, cc;
    M::sincos(a[0], ss[0], cc[0]);
    for (int k = 1; k <= N; ++k) {
      ss[k] = taylor_detail::coupled(a, cc, k);
      cc[k] = -taylor_detail::coupled(a, ss, k);
    }
    s = ss;
    c = cc;
  }
  static void sinhcosh(const T& a, T& s, T& c) {
    T ss, cc;
    M::sinhcosh(a[0], ss[0], cc[0]);
    for (int k = 1; k <= N; ++k) {
      ss[k] = taylor_detail::coupled(a, cc, k);
      cc[k] = taylor_detail::coupled(a, ss, k);
    }
    s = ss;
    c = cc;
  }
  static T sqrt(const T& a) {
    T r;
    r[0] = M::sqrt(a[0]);
    S two_r0 = r[0] + r[0];
    for (int k = 1; k <= N; ++k) {
      S s = a[k];
      for (int j = 1; j < k; ++j) s = s - r[j] * r[k - j];
      r[k] = s / two_r0;
    }
    return r;
  }
};

// ---- Taylor coefficients of the solution of an ODE, for any field templated on the scalar ----

namespace taylor_detail {

/// x[i] holds coefficients 0..k (valid) of the solution jet; computes coefficient k+1 from F
/// evaluated on jets of order k, then recurses up to order N.
template <int k, int N, std::size_t n, class U, class F>
void taylor_rec(const F& field, const U& t0, std::array<std::array<U, N + 1>, n>& x) {
  if constexpr (k < N) {
    using J = Taylor<U, k>;
    std::array<J, n> xj, dx;
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j <= k; ++j) xj[i][j] = x[i][static_cast<std::size_t>(j)];
    J tj(t0);
    if constexpr (k >= 1) tj[1] = U(1);
    field(tj, xj, dx);
    const U inv = U(1) / U(k + 1);
    for (std::size_t i = 0; i < n; ++i) x[i][static_cast<std::size_t>(k + 1)] = dx[i][k] * inv;
    taylor_rec<k + 1, N>(field, t0, x);
  }
}

}  // namespace taylor_detail

/// Taylor coefficients 0..N of the solution of x' = F(t, x) through (t0, x0), by recursion on
/// jets: with x known to order k, F evaluated on Taylor<U, k> jets (t = t0 + eps) gives F's
/// coefficient k and x_{k+1} = F_k / (k+1) (jets of growing order: ~N^3/3 operations and N
/// evaluations of every elementary function per call). The reference implementation; the
/// integrators use taylor_coefficients (a tape: one evaluation of F), the tests compare both.
/// out[i][j] = x_i^(j)(t0) / j! (U = double, I, Dual<I>, ...; in interval arithmetic enclosures
/// over the boxes t0, x0).
template <int N, int n, class U, class F>
std::array<std::array<U, N + 1>, n> taylor_coefficients_by_jets(const F& field, const U& t0, const std::array<U, n>& x0) {
  std::array<std::array<U, N + 1>, n> x;
  for (int i = 0; i < n; ++i) {
    x[static_cast<std::size_t>(i)][0] = x0[static_cast<std::size_t>(i)];
    for (int j = 1; j <= N; ++j) x[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = U(0);
  }
  taylor_detail::taylor_rec<0, N>(field, t0, x);
  return x;
}

// ---- the same on a tape: F is evaluated ONCE on recording scalars (TapeJet), each elementary
// function's constant term through Math<U> once; then coefficient k of every node is computed
// from the recurrences at the top of this file, node by node, for k = 1..N (O(N^2) per
// nonlinearity, the standard "online" automatic Taylor expansion of kv / CAPD).

namespace taylor_tape {

enum class Op : unsigned char { var, add, sub, neg, mul, div, addc, csub, mulc, sin, cos, exp, sinh, cosh, sqrt };

/// x * j and x / k for a small integer j, k. A nested scalar (Dual) is scaled componentwise:
/// multiplying a Dual by the constant Dual(j) would cost a full Dual product (3 products, 1 sum)
/// and dividing by Dual(k) two divisions and a product. For interval U each component is the
/// interval operation with the exact integer, so the results are enclosures as before.
template <class U>
struct IntScale {
  static U mul(const U& x, int j) { return x * Math<U>::from_int(j); }
  static U div(const U& x, int k) { return x / Math<U>::from_int(k); }
};
template <class S>
struct IntScale<Dual<S>> {
  static Dual<S> mul(const Dual<S>& x, int j) { return Dual<S>(IntScale<S>::mul(x.v, j), IntScale<S>::mul(x.d, j)); }
  static Dual<S> div(const Dual<S>& x, int k) { return Dual<S>(IntScale<S>::div(x.v, k), IntScale<S>::div(x.d, k)); }
};

/// a * c for a tape constant c (mulc). A Dual constant whose derivative part is exactly 0 (a
/// lifted interval constant of the field: k^2, A, B) needs two products, not the three of a
/// Dual product: (a.v c.v, a.d c.v); a.v * 0 + a.d c.v is a.d c.v exactly (the exact zero is
/// recognised by ExactZero<S>, scalar.hpp: never for a scalar that does not say so).
template <class U>
struct MulConst {
  static bool simple(const U&) { return false; }
  static U mul(const U& a, const U& c, bool) { return a * c; }
};
template <class S>
struct MulConst<Dual<S>> {
  static bool simple(const Dual<S>& c) { return ExactZero<S>::test(c.d); }
  static Dual<S> mul(const Dual<S>& a, const Dual<S>& c, bool simple) {
    return simple ? Dual<S>(a.v * c.v, a.d * c.v) : a * c;
  }
};

template <class U>
struct Tape {
  struct Node {
    Op op;
    int a, b;  ///< operands (b: the partner node of a sin/cos or sinh/cosh pair)
    U c;       ///< constant operand (addc: a + c, csub: c - a, mulc: a c)
    int deg;   ///< the node is a polynomial of this degree in eps (coefficients above are exactly 0)
    bool simple_c = false;  ///< mulc: MulConst<U>::simple(c)
  };
  static constexpr int kInf = 1 << 20;
  int N1;  ///< coefficients per node (order + 1)
  std::vector<Node> nodes;
  std::vector<U> co;  ///< co[id * N1 + k]
  std::vector<U> dco;  ///< transcendental nodes: dco[id * N1 + j] = j a_j (a = the argument), so
                       ///< the recurrences below are plain convolutions (no product by j per term)
  explicit Tape(int order) : N1(order + 1) {
    nodes.reserve(32);
    co.reserve(32 * static_cast<std::size_t>(N1));
    dco.reserve(32 * static_cast<std::size_t>(N1));
  }
  U& at(int id, int k) { return co[static_cast<std::size_t>(id * N1 + k)]; }
  U& dat(int id, int k) { return dco[static_cast<std::size_t>(id * N1 + k)]; }
  /// Degree bookkeeping: the time variable has degree 1, the state variables kInf; sums keep the
  /// larger degree, products add them, transcendental functions of a non-constant have kInf.
  /// The recurrences skip the exactly-zero coefficients: sin(W t + phi) costs O(N), not O(N^2).
  int push(Op op, int a, int b, const U& c, int deg = kInf) {
    auto dg = [&](int i) { return i < 0 ? 0 : nodes[static_cast<std::size_t>(i)].deg; };
    switch (op) {
      case Op::var: break;
      case Op::add: case Op::sub: deg = std::max(dg(a), dg(b)); break;
      case Op::neg: case Op::addc: case Op::csub: case Op::mulc: deg = dg(a); break;
      case Op::mul: deg = std::min(kInf, dg(a) + dg(b)); break;
      default: deg = kInf;
    }
    nodes.push_back({op, a, b, c, deg, op == Op::mulc && MulConst<U>::simple(c)});
    co.resize(co.size() + static_cast<std::size_t>(N1), U(0));
    dco.resize(co.size(), U(0));
    return static_cast<int>(nodes.size()) - 1;
  }
  /// coefficient k >= 1 of node i (operands known to k, the node and its partner to k - 1)
  void compute(int i, int k) {
    const Node& nd = nodes[static_cast<std::size_t>(i)];
    auto A = [&](int j) -> const U& { return at(nd.a, j); };
    // a polynomial node of degree < k: coefficient k is exactly 0 (initialised); e.g. t W + phi
    if (k > nd.deg) return;
    switch (nd.op) {
      case Op::var: return;
      case Op::add: at(i, k) = A(k) + at(nd.b, k); return;
      case Op::sub: at(i, k) = A(k) - at(nd.b, k); return;
      case Op::neg: at(i, k) = -A(k); return;
      case Op::addc: at(i, k) = A(k); return;
      case Op::csub: at(i, k) = -A(k); return;
      case Op::mulc: at(i, k) = MulConst<U>::mul(A(k), nd.c, nd.simple_c); return;
      case Op::mul: {
        if (k > nd.deg) return;  // exactly 0 (initialised)
        const int da = nodes[static_cast<std::size_t>(nd.a)].deg, db = nodes[static_cast<std::size_t>(nd.b)].deg;
        const int j0 = std::max(0, k - db), j1 = std::min(k, da);
        at(i, k) = TapeDot<U>::dot(
            j1 - j0 + 1, [&](int q) -> const U& { return A(j0 + q); }, [&](int q) -> const U& { return at(nd.b, k - j0 - q); });
        return;
      }
      case Op::div: {
        U s = A(k);
        for (int j = 1; j <= k; ++j) s = s - at(nd.b, j) * at(i, k - j);
        at(i, k) = s / at(nd.b, 0);
        return;
      }
      case Op::sin: case Op::cos: case Op::sinh: case Op::cosh: case Op::exp: {
        const int partner = nd.op == Op::exp ? i : nd.b;  // exp: e_k = (1/k) sum j a_j e_{k-j}
        const int j1 = std::min(k, nodes[static_cast<std::size_t>(nd.a)].deg);
        if (k <= j1) dat(i, k) = IntScale<U>::mul(A(k), k);  // a_k is known now
        // (1/k) sum_{j=1..j1} j a_j p_{k-j} (TapeDot: one rounding analysis for the sum in IntervalD)
        const U s = TapeDot<U>::dot(
            j1, [&](int q) -> const U& { return dat(i, q + 1); }, [&](int q) -> const U& { return at(partner, k - 1 - q); }, k);
        at(i, k) = nd.op == Op::cos ? U(-s) : s;
        return;
      }
      case Op::sqrt: {
        U s = A(k);
        for (int j = 1; j < k; ++j) s = s - at(i, j) * at(i, k - j);
        at(i, k) = s / (at(i, 0) + at(i, 0));
        return;
      }
    }
  }
};

/// A recording scalar: a node of a tape, or a constant (tp == nullptr).
template <class U>
struct TapeJet {
  Tape<U>* tp = nullptr;
  int id = -1;
  U c = U(0);
  TapeJet() = default;
  template <class C, class = std::enable_if_t<std::is_convertible_v<const C&, U>>>
  TapeJet(const C& v) : c(U(v)) {}  // NOLINT: constants
  TapeJet(Tape<U>* t, int i) : tp(t), id(i) {}
  bool is_const() const { return tp == nullptr; }
  U v0() const { return is_const() ? c : tp->at(id, 0); }

  static TapeJet make(Tape<U>* t, Op op, int a, int b, const U& c, const U& value0, int deg = Tape<U>::kInf) {
    const int i = t->push(op, a, b, c, deg);
    t->at(i, 0) = value0;
    return TapeJet(t, i);
  }
  friend TapeJet operator+(const TapeJet& x, const TapeJet& y) {
    if (x.is_const() && y.is_const()) return TapeJet(x.c + y.c);
    if (y.is_const()) return make(x.tp, Op::addc, x.id, -1, y.c, x.v0() + y.c);
    if (x.is_const()) return make(y.tp, Op::addc, y.id, -1, x.c, x.c + y.v0());
    return make(x.tp, Op::add, x.id, y.id, U(0), x.v0() + y.v0());
  }
  friend TapeJet operator-(const TapeJet& x, const TapeJet& y) {
    if (x.is_const() && y.is_const()) return TapeJet(x.c - y.c);
    if (y.is_const()) return make(x.tp, Op::addc, x.id, -1, U(-y.c), x.v0() - y.c);
    if (x.is_const()) return make(y.tp, Op::csub, y.id, -1, x.c, x.c - y.v0());
    return make(x.tp, Op::sub, x.id, y.id, U(0), x.v0() - y.v0());
  }
  friend TapeJet operator-(const TapeJet& x) {
    if (x.is_const()) return TapeJet(U(-x.c));
    return make(x.tp, Op::neg, x.id, -1, U(0), U(-x.v0()));
  }
  friend TapeJet operator*(const TapeJet& x, const TapeJet& y) {
    if (x.is_const() && y.is_const()) return TapeJet(x.c * y.c);
    if (y.is_const()) return make(x.tp, Op::mulc, x.id, -1, y.c, x.v0() * y.c);
    if (x.is_const()) return make(y.tp, Op::mulc, y.id, -1, x.c, x.c * y.v0());
    return make(x.tp, Op::mul, x.id, y.id, U(0), x.v0() * y.v0());
  }
  friend TapeJet operator/(const TapeJet& x, const TapeJet& y) {
    if (x.is_const() && y.is_const()) return TapeJet(x.c / y.c);
    if (y.is_const()) return make(x.tp, Op::mulc, x.id, -1, U(U(1) / y.c), x.v0() / y.c);
    Tape<U>* t = y.tp;
    const int xa = x.is_const() ? make(t, Op::var, -1, -1, U(0), x.c, 0).id : x.id;  // a constant node
    return make(t, Op::div, xa, y.id, U(0), x.v0() / y.v0());
  }
  TapeJet& operator+=(const TapeJet& o) { return *this = *this + o; }
  TapeJet& operator-=(const TapeJet& o) { return *this = *this - o; }
  TapeJet& operator*=(const TapeJet& o) { return *this = *this * o; }
  TapeJet& operator/=(const TapeJet& o) { return *this = *this / o; }
};

}  // namespace taylor_tape

template <class U>
struct Math<taylor_tape::TapeJet<U>> : MathFromPairs<taylor_tape::TapeJet<U>, Math<taylor_tape::TapeJet<U>>> {
  using T = taylor_tape::TapeJet<U>;
  using Op = taylor_tape::Op;
  using M = Math<U>;
  static constexpr bool rigorous = M::rigorous;
  static T from_value(const Value& v) { return T(M::from_value(v)); }
  static T from_int(long n) { return T(M::from_int(n)); }
  static T pi() { return T(M::pi()); }
  /// A sin/cos or sinh/cosh pair: the constant terms by Math<U> (`pair_u`), then two consecutive
  /// nodes that reference each other (b = partner); constants stay constants.
  template <class PairU>
  static void pair(const T& a, PairU pair_u, Op op1, Op op2, T& r1, T& r2) {
    U v1, v2;
    pair_u(a.v0(), v1, v2);
    if (a.is_const()) {
      r1 = T(v1);
      r2 = T(v2);
      return;
    }
    const int i1 = a.tp->push(op1, a.id, -1, U(0));
    const int i2 = a.tp->push(op2, a.id, i1, U(0));
    a.tp->nodes[static_cast<std::size_t>(i1)].b = i2;
    a.tp->at(i1, 0) = v1;
    a.tp->at(i2, 0) = v2;
    r1 = T(a.tp, i1);
    r2 = T(a.tp, i2);
  }
  static void sincos(const T& a, T& s, T& c) {
    pair(a, [](const U& x, U& p, U& q) { M::sincos(x, p, q); }, Op::sin, Op::cos, s, c);
  }
  static void sinhcosh(const T& a, T& s, T& c) {
    pair(a, [](const U& x, U& p, U& q) { M::sinhcosh(x, p, q); }, Op::sinh, Op::cosh, s, c);
  }
  static T exp(const T& a) {
    if (a.is_const()) return T(M::exp(a.c));
    return T::make(a.tp, Op::exp, a.id, -1, U(0), M::exp(a.v0()));
  }
  static T sqrt(const T& a) {
    if (a.is_const()) return T(M::sqrt(a.c));
    return T::make(a.tp, Op::sqrt, a.id, -1, U(0), M::sqrt(a.v0()));
  }
};

/// Taylor coefficients 0..N of the solution of x' = F(t, x) through (t0, x0): out[i][j] =
/// x_i^(j)(t0) / j!, by one evaluation of F on a tape (taylor_tape above). F: a functor templated
/// on the scalar (see fog/rigorous/taylor_ode.hpp); U = double, I, Dual<I>, ... (in interval
/// arithmetic every coefficient encloses the true one over the boxes t0, x0).
template <int N, int n, class U, class F>
std::array<std::array<U, N + 1>, n> taylor_coefficients(const F& field, const U& t0, const std::array<U, n>& x0) {
  using J = taylor_tape::TapeJet<U>;
  taylor_tape::Tape<U> tp(N);
  std::array<J, n> xs, dx;
  for (std::size_t i = 0; i < n; ++i) xs[i] = J::make(&tp, taylor_tape::Op::var, -1, -1, U(0), x0[i]);
  const J t = J::make(&tp, taylor_tape::Op::var, -1, -1, U(0), t0, 1);
  if constexpr (N >= 1) tp.at(t.id, 1) = U(1);
  field(t, xs, dx);
  const int n_nodes = static_cast<int>(tp.nodes.size());
  std::array<std::array<U, N + 1>, n> out;
  for (std::size_t i = 0; i < n; ++i) {
    out[i][0] = x0[i];
    for (int j = 1; j <= N; ++j) out[i][static_cast<std::size_t>(j)] = U(0);
  }
  for (int k = 1; k <= N; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const U fk = dx[i].is_const() ? (k == 1 ? dx[i].c : U(0)) : tp.at(dx[i].id, k - 1);
      out[i][static_cast<std::size_t>(k)] = taylor_tape::IntScale<U>::div(fk, k);
      tp.at(xs[i].id, k) = out[i][static_cast<std::size_t>(k)];
    }
    if (k == N) break;
    for (int v = 0; v < n_nodes; ++v) tp.compute(v, k);
  }
  return out;
}

}  // namespace fog
