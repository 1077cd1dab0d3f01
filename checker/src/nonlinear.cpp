// checker/src/nonlinear.cpp -- see nonlinear.hpp (the mathematics is described there).
#include "nonlinear.hpp"

#include <arb.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "parse.hpp"

namespace fogcheck {

namespace {

// theta, omega, theta_w, omega_w; with the phase (NlOptions::phase) also theta_phi, omega_phi,
// theta_ww, omega_ww, theta_wphi, omega_wphi
constexpr int kBase = 4, kDim = 10;

/// A ball holding [0, 2^-e] exactly.
Ball zero_to_pow2(slong e) {
  Ball r;
  arb_one(r.get());
  arb_mul_2exp_si(r.get(), r.get(), -e - 1);
  arb_add_error_2exp_si(r.get(), -e - 1);
  return r;
}

/// The whole real line (a valid enclosure of anything, confirms nothing).
Ball whole_line() {
  Ball r;
  arb_zero_pm_inf(r.get());
  return r;
}

/// Radius doubled plus a tiny absolute slack (the Picard candidate box).
void inflate(Ball& b) {
  mag_mul_2exp_si(arb_radref(b.get()), arb_radref(b.get()), 1);
  arb_add_error_2exp_si(b.get(), -prec() - 16);
}

/// The Taylor engine for one set of constants: coefficient recurrences, one validated step.
class Engine {
 public:
  Engine(const Consts& c, const NlOptions& o) : c_(c), o_(o), N_(o.order), dim_(o.phase ? kDim : kBase) {
    for (int i = 0; i < kDim; ++i) cf_[i] = _arb_vec_init(N_ + 1);
    S_ = _arb_vec_init(N_ + 1);
    C_ = _arb_vec_init(N_ + 1);
    PW_ = _arb_vec_init(N_ + 1);
    PQ_ = _arb_vec_init(N_ + 1);
    if (o_.field == NlField::sine) sin_cos(c_.theta_reset, s_reset_, c_reset_);
    else s_reset_ = c_.theta_reset, c_reset_ = Ball(1);
  }
  ~Engine() {
    for (int i = 0; i < kDim; ++i) _arb_vec_clear(cf_[i], N_ + 1);
    _arb_vec_clear(S_, N_ + 1);
    _arb_vec_clear(C_, N_ + 1);
    _arb_vec_clear(PW_, N_ + 1);
    _arb_vec_clear(PQ_, N_ + 1);
  }
  int dim() const { return dim_; }
  /// sin(theta_reset), cos(theta_reset) of the field (theta_reset, 1 on the small-angle field)
  const Ball& s_reset() const { return s_reset_; }
  const Ball& c_reset() const { return c_reset_; }
  /// dG/dt at a time ball: A W1 cos(W1 t + phi) - B W2 cos(W2 t)
  Ball dforcing(const Ball& t) const {
    Ball s1, c1, s2, c2;
    sin_cos(c_.W1 * t + c_.phi, s1, c1);
    sin_cos(c_.W2 * t, s2, c2);
    return c_.A * c_.W1 * c1 - c_.B * c_.W2 * c2;
  }
  /// dG/dphi at a time ball: A cos(W1 t + phi)
  Ball forcing_phi(const Ball& t) const {
    Ball s1, c1;
    sin_cos(c_.W1 * t + c_.phi, s1, c1);
    return c_.A * c1;
  }
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  /// The forcing G(t) = A (sin(W1 t + phi) + 1) - B (sin(W2 t) + 1) at a time ball.
  Ball forcing(const Ball& t) const {
    Ball s1, c1, s2, c2;
    sin_cos(c_.W1 * t + c_.phi, s1, c1);
    sin_cos(c_.W2 * t, s2, c2);
    return c_.A * (s1 + Ball(1)) - c_.B * (s2 + Ball(1));
  }
  /// omega' at a crossing (theta = theta_reset exactly) at the time ball T.
  Ball domega_at_reset(const Ball& T) const {
    Ball s = o_.field == NlField::sine ? s_reset_ : c_.theta_reset;
    return c_.k2 * s + forcing(T);
  }
  /// omega' = k^2 sin(theta) + G(t) over balls theta, t.
  Ball domega(const Ball& th, const Ball& t) const {
    Ball s = th, co;
    if (o_.field == NlField::sine) sin_cos(th, s, co);
    return c_.k2 * s + forcing(t);
  }
  /// The field F(t, X) (dim() components) over balls.
  void field(const Ball& t, const Ball* X, Ball* F) const {
    Ball s, co;
    if (o_.field == NlField::sine) sin_cos(X[0], s, co);
    else s = X[0], co = Ball(1);
    F[0] = X[1];
    F[1] = c_.k2 * s + forcing(t);
    F[2] = X[3];
    F[3] = c_.k2 * (co * X[2]);
    if (dim_ == kBase) return;
    // phase: omega_phi' = k^2 cos(theta) theta_phi + A cos(W1 t + phi); second derivatives:
    // omega_ww' = k^2 (cos(theta) theta_ww - sin(theta) theta_w^2),
    // omega_wphi' = k^2 (cos(theta) theta_wphi - sin(theta) theta_w theta_phi)
    F[4] = X[5];
    F[5] = c_.k2 * (co * X[4]) + forcing_phi(t);
    F[6] = X[7];
    F[7] = c_.k2 * (co * X[6] - s * (X[2] * X[2]));
    F[8] = X[9];
    F[9] = c_.k2 * (co * X[8] - s * (X[2] * X[4]));
    if (o_.field == NlField::linear) F[7] = c_.k2 * X[6], F[9] = c_.k2 * X[8];
  }

  /// Taylor coefficients 0..n of the solution through (t0, X) into cf_[i][0..n].
  void coeffs(const Ball& t0, const Ball* X, slong n) {
    const slong p = prec();
    arb_ptr th = cf_[0], om = cf_[1], thw = cf_[2], omw = cf_[3];
    for (int i = 0; i < dim_; ++i) arb_set(cf_[i], X[i].get());
    const bool sine = o_.field == NlField::sine;
    const bool ph = dim_ == kDim;
    if (sine) arb_sin_cos(S_, C_, th, p);
    Ball s1, c1, s2, c2;
    sin_cos(c_.W1 * t0 + c_.phi, s1, c1);
    sin_cos(c_.W2 * t0, s2, c2);
    Ball p1(1), p2(1), G, t, u;
    for (slong k = 0; k < n; ++k) {
      // G_k = A W1^k/k! sin^(k)(a1) - B W2^k/k! sin^(k)(a2) (plus A - B at k = 0)
      if (k == 0) {
        G = c_.A * (s1 + Ball(1)) - c_.B * (s2 + Ball(1));
      } else {
        p1 = p1 * c_.W1;
        arb_div_ui(p1.get(), p1.get(), ulong(k), p);
        p2 = p2 * c_.W2;
        arb_div_ui(p2.get(), p2.get(), ulong(k), p);
        const int q = int(k % 4);
        const Ball& a = (q == 0 || q == 2) ? s1 : c1;
        const Ball& b = (q == 0 || q == 2) ? s2 : c2;
        G = c_.A * p1 * a - c_.B * p2 * b;
        if (q >= 2) G = -G;
      }
      const ulong k1 = ulong(k + 1);
      if (ph) {
        // [A cos(W1 (t0 + s) + phi)]_k = A W1^k/k! cos^(k)(a1): cos, -sin, -cos, sin
        const int q = int(k % 4);
        Ball H = c_.A * p1 * ((q == 0 || q == 2) ? c1 : s1);
        if (q == 1 || q == 2) H = -H;
        arb_ptr thp = cf_[4], omp = cf_[5], thww = cf_[6], omww = cf_[7], thwp = cf_[8], omwp = cf_[9];
        for (int i = 4; i < kDim; i += 2) arb_div_ui(cf_[i] + k + 1, cf_[i + 1] + k, k1, p);
        // products theta_w^2 and theta_w theta_phi to order k (their order-k coefficients need only
        // theta_w, theta_phi to order k, known here)
        arb_dot(PW_ + k, nullptr, 0, thw, 1, thw + k, -1, k + 1, p);
        arb_dot(PQ_ + k, nullptr, 0, thw, 1, thp + k, -1, k + 1, p);
        Ball v;
        if (sine) arb_dot(t.get(), nullptr, 0, C_, 1, thp + k, -1, k + 1, p);
        else arb_set(t.get(), thp + k);
        arb_mul(t.get(), t.get(), c_.k2.get(), p);
        arb_add(t.get(), t.get(), H.get(), p);
        arb_div_ui(omp + k + 1, t.get(), k1, p);
        if (sine) {
          arb_dot(t.get(), nullptr, 0, C_, 1, thww + k, -1, k + 1, p);
          arb_dot(t.get(), t.get(), 1, S_, 1, PW_ + k, -1, k + 1, p);
        } else {
          arb_set(t.get(), thww + k);
        }
        arb_mul(t.get(), t.get(), c_.k2.get(), p);
        arb_div_ui(omww + k + 1, t.get(), k1, p);
        if (sine) {
          arb_dot(t.get(), nullptr, 0, C_, 1, thwp + k, -1, k + 1, p);
          arb_dot(t.get(), t.get(), 1, S_, 1, PQ_ + k, -1, k + 1, p);
        } else {
          arb_set(t.get(), thwp + k);
        }
        arb_mul(t.get(), t.get(), c_.k2.get(), p);
        arb_div_ui(omwp + k + 1, t.get(), k1, p);
      }
      arb_div_ui(th + k + 1, om + k, k1, p);
      arb_mul(t.get(), c_.k2.get(), sine ? S_ + k : th + k, p);
      arb_add(t.get(), t.get(), G.get(), p);
      arb_div_ui(om + k + 1, t.get(), k1, p);
      arb_div_ui(thw + k + 1, omw + k, k1, p);
      if (sine) arb_dot(t.get(), nullptr, 0, C_, 1, thw + k, -1, k + 1, p);  // (C * theta_w)_k
      else arb_set(t.get(), thw + k);
      arb_mul(t.get(), t.get(), c_.k2.get(), p);
      arb_div_ui(omw + k + 1, t.get(), k1, p);
      if (sine && k + 1 < n) {
        // (k+1) S_{k+1} = (omega * C)_k, (k+1) C_{k+1} = -(omega * S)_k
        arb_dot(t.get(), nullptr, 0, om, 1, C_ + k, -1, k + 1, p);
        arb_dot(u.get(), nullptr, 1, om, 1, S_ + k, -1, k + 1, p);
        arb_div_ui(S_ + k + 1, t.get(), k1, p);
        arb_div_ui(C_ + k + 1, u.get(), k1, p);
      }
    }
  }

  /// One validated step from (t0, X): the Taylor model P (orders 0..N-1 at the point t0) and R
  /// (order N over [t0, t0 + h] x B) of each component, its end value and the enclosure over the
  /// step. h = 2^-hl; false if the Picard-Lindelof test fails.
  struct Step {
    Ball t0, h, H;  ///< H = [0, h]
    std::vector<Ball> P[kDim];
    Ball R[kDim], X1[kDim], E[kDim];
  };
  bool step(const Ball& t0, const Ball* X, slong hl, Step& st) {
    st.t0 = t0;
    st.h = Ball(1);
    arb_mul_2exp_si(st.h.get(), st.h.get(), -hl);
    st.H = zero_to_pow2(hl);
    const Ball Tr = t0 + st.H;
    Ball F[kDim], B[kDim], Bn[kDim];
    field(Tr, X, F);
    for (int i = 0; i < dim_; ++i) {
      B[i] = X[i] + st.H * F[i];
      inflate(B[i]);
    }
    bool ok = false;
    for (int it = 0; it < 12 && !ok; ++it) {
      field(Tr, B, F);
      ok = true;
      for (int i = 0; i < dim_; ++i) {
        Bn[i] = X[i] + st.H * F[i];
        if (!Bn[i].finite()) {
          if (debug_enabled()) std::fprintf(stderr, "nl picard 2^-%ld: component %d not finite: B %s F %s\n", long(hl), i, B[i].str(6).c_str(), F[i].str(6).c_str());
          return false;
        }
        ok = ok && B[i].contains(Bn[i]);
      }
      // only the components whose image is not inside are widened: inflating all of them keeps the
      // ratio of coupled components (theta_ww, omega_ww) fixed, and the test never passes
      if (!ok)
        for (int i = 0; i < dim_; ++i) {
          if (B[i].contains(Bn[i])) continue;
          if (debug_enabled() && it >= 10)
            std::fprintf(stderr, "nl picard 2^-%ld it %d: component %d: B %s Bn %s\n", long(hl), it, i, B[i].str(6).c_str(), Bn[i].str(6).c_str());
          B[i] = union_of(B[i], Bn[i]);
          inflate(B[i]);
        }
    }
    if (!ok) return false;
    // the solution stays in Bn (inside B) on [t0, t0 + h]: remainder coefficients over it
    coeffs(Tr, Bn, N_);
    for (int i = 0; i < dim_; ++i) arb_set(st.R[i].get(), cf_[i] + N_);
    coeffs(t0, X, N_ - 1);
    for (int i = 0; i < dim_; ++i) {
      st.P[i].resize(size_t(N_));
      for (slong k = 0; k < N_; ++k) arb_set(st.P[i][size_t(k)].get(), cf_[i] + k);
    }
    for (int i = 0; i < dim_; ++i) {
      st.X1[i] = eval(st, i, st.h);
      Ball e = eval(st, i, st.H), tmp;
      st.E[i] = intersect(e, Bn[i], tmp) ? tmp : Bn[i];
      Ball x1;
      if (intersect(st.X1[i], st.E[i], x1)) st.X1[i] = x1;
    }
    return true;
  }
  /// The sign of omega on the sub-interval S of [0, h] of a step, by bisection (depth-limited) with
  /// the mean-value form omega(S) in omega(m) + omega'(S) (S - m), omega' = k^2 sin(theta(S)) + G:
  /// -1 = omega < 0 on all of S; +1 = omega > 0 at the point pos_at (the earliest found, left halves
  /// first); 0 = undecided. Near a step with omega almost 0 (w next to the freezing boundary) the
  /// Horner range over a whole step is far too wide for either.
  int sign_search(const Step& st, const Ball& S, int depth, int& budget, Ball& pos_at) const {
    if (--budget < 0) return 0;
    const Ball m = S.mid();
    const Ball vm = eval(st, 1, m);
    Ball v = vm + domega(eval(st, 0, S), st.t0 + S) * (S - m), tmp;
    if (intersect(v, eval(st, 1, S), tmp)) v = tmp;
    if (v.neg()) return -1;
    if (depth == 0) return vm.pos() ? (pos_at = m, 1) : 0;
    arf_t lo, hi;
    arf_init(lo);
    arf_init(hi);
    arb_get_lbound_arf(lo, S.get(), prec());
    arb_get_ubound_arf(hi, S.get(), prec());
    const Ball L = union_of(Ball::exact(lo), m), U = union_of(m, Ball::exact(hi));
    arf_clear(lo);
    arf_clear(hi);
    const int a = sign_search(st, L, depth - 1, budget, pos_at);
    if (a > 0) return 1;
    if (vm.pos()) return pos_at = m, 1;
    const int b = sign_search(st, U, depth - 1, budget, pos_at);
    if (b > 0) return 1;
    return a < 0 && b < 0 ? -1 : 0;
  }
  /// sum_{k<N} P_k s^k + R s^N (Horner) at a ball s inside [0, h].
  Ball eval(const Step& st, int i, const Ball& s) const {
    Ball v = st.R[i];
    for (slong k = N_ - 1; k >= 0; --k) v = v * s + st.P[i][size_t(k)];
    return v;
  }

 private:
  const Consts& c_;
  NlOptions o_;
  slong N_;
  int dim_;
  arb_ptr cf_[kDim];
  arb_ptr S_, C_, PW_, PQ_;  ///< sin, cos of theta; theta_w^2, theta_w theta_phi
  Ball s_reset_, c_reset_;
};

/// One trajectory's march to the first crossing or the freeze.
struct March {
  StepStatus status = StepStatus::undecided;
  std::string why;
  std::vector<Ball> tg, thg, omg;  ///< grid times and (theta, omega) there (for the mean-value form of a box)
  Ball T, omT, f, df, dT, t_freeze;
  Ball Tphi, fphi, fww, fwphi;  ///< with the phase (NlOptions::phase): dT/dphi, df/dphi, d2f/dw2, d2f/dw dphi
};

March march(const Consts& c, const NlOptions& o, const Ball& W, const March* mid, const Ball& wm) {
  March r;
  Engine eng(c, o);
  if (!W.neg()) {
    r.why = "w not certainly < 0";
    return r;
  }
  if (!gt(c.theta0, c.theta_reset)) {
    r.why = "theta0 = -theta_reset not certainly > theta_reset";
    return r;
  }
  Ball X[kDim] = {c.theta0, W, Ball(0), Ball(1), Ball(0), Ball(0), Ball(0), Ball(0), Ball(0), Ball(0)};
  Ball t(0);
  const Ball dW = W - wm;
  long jfirst = -1, jzero = -1;  // first step that may contain the crossing / a zero of omega
  Ball t_first, t_zero, hullE[kDim];  // hulls of the step enclosures from jfirst on
  std::vector<Engine::Step> keep;  // the steps from jfirst on (for the crossing)
  Engine::Step st;
  for (long j = 0;; ++j) {
    if (t.mid_d() > o.t_max) {
      r.why = "no crossing or freeze proven within t_max = " + std::to_string(o.t_max) + " s";
      return r;
    }
    // the mean-value form of the box state at the grid time (same grid as the midpoint's march)
    if (mid && size_t(j) < mid->tg.size() && arb_equal(mid->tg[size_t(j)].get(), t.get())) {
      Ball a = mid->thg[size_t(j)] + X[2] * dW, b = mid->omg[size_t(j)] + X[3] * dW, tmp;
      if (intersect(a, X[0], tmp)) X[0] = tmp;
      if (intersect(b, X[1], tmp)) X[1] = tmp;
    }
    r.tg.push_back(t);
    r.thg.push_back(X[0]);
    r.omg.push_back(X[1]);
    slong hl = o.h_log2;
    bool ok = false;
    for (; hl <= o.h_log2 + 8 && !ok; ++hl) ok = eng.step(t, X, hl, st);
    if (!ok) {
      r.why = "Picard-Lindelof test failed at t = " + t.str(8) + " (step 2^-" + std::to_string(hl - 1) + ")";
      return r;
    }
    const Ball t1 = t + st.h;
    if (debug_enabled())
      std::fprintf(stderr, "nl march: t %s h 2^-%ld theta %s omega %s rad R %.3g %.3g E %.3g\n", t.str(6).c_str(), long(hl - 1),
                   st.X1[0].str(20).c_str(), st.X1[1].str(20).c_str(), st.R[0].rad_d(), st.R[1].rad_d(), st.E[1].rad_d());
    for (int i = 0; i < eng.dim(); ++i)
      if (!st.E[i].finite()) {
        r.why = "non-finite enclosure at t = " + t.str(8);
        return r;
      }
    bool om_neg = st.E[1].neg();
    // omega's range over the whole step is too wide to decide (an extremum of omega close to 0):
    // bisect the step's time interval (omega < 0 on all of it, or a time where omega > 0)
    Ball s_pos;
    int sg = 0;
    if (!om_neg) {
      int budget = 400;
      sg = eng.sign_search(st, st.H, 40, budget, s_pos);
      if (sg < 0) om_neg = true;
    }
    const bool above = gt(st.E[0], c.theta_reset);
    if (!om_neg) {
      if (jfirst >= 0) {
        r.why = "omega not proven < 0 before every crossing (t in " + t.str(8) + " + [0, h])";
        return r;
      }
      if (!above) {
        r.why = "omega may vanish where theta may reach theta_reset (t = " + t.str(8) + ")";
        return r;
      }
      if (jzero < 0) {
        jzero = j;
        t_zero = t;
      }
      if (st.X1[1].pos() || sg > 0) {  // omega > 0 for every w, theta > theta_reset all along: a freeze
        r.status = StepStatus::freeze;
        const Ball send = sg > 0 ? s_pos : st.h;  // omega > 0 at t_j + send
        r.t_freeze = union_of(t_zero, t + send);
        if (jzero == j) {
          // omega < 0 at t_j, > 0 at t_j + send: interval Newton on the step's Taylor model of omega
          // over [0, send] encloses every zero there (while omega' = k^2 sin(theta) + G > 0 on it)
          Ball S = union_of(Ball(0), send);
          for (int it = 0; it < 60; ++it) {
            Ball m = S.mid();
            Ball g = eng.eval(st, 1, m);
            Ball d = eng.domega(eng.eval(st, 0, S), t + S);
            if (!d.pos()) break;
            Ball Nw = m - g / d, Sn;
            if (!intersect(Nw, S, Sn)) {
              r.status = StepStatus::undecided;
              r.why = "internal: interval Newton image (zero of omega) disjoint from the step";
              return r;
            }
            const bool stalled = !(Sn.rad_d() < 0.95 * S.rad_d());
            S = Sn;
            if (stalled) break;
          }
          Ball tz = t + S, tmp;
          if (intersect(tz, r.t_freeze, tmp)) r.t_freeze = tmp;
        }
        r.why = "omega reaches 0 while theta > theta_reset";
        return r;
      }
    } else {
      if (jzero >= 0) {
        r.why = "omega may have vanished before (t = " + t_zero.str(8) + ") and is negative again";
        return r;
      }
      if (!above) {
        if (jfirst < 0) {
          jfirst = j;
          t_first = t;
          for (int i = 0; i < eng.dim(); ++i) hullE[i] = st.E[i];
        } else {
          for (int i = 0; i < eng.dim(); ++i) hullE[i] = union_of(hullE[i], st.E[i]);
        }
        if (lt(st.X1[0], c.theta_reset)) {
          // every w crosses once in [t_first, t1] (omega < 0 on [0, t1]: theta strictly decreasing)
          Ball XT[kDim], T;  // the state at the crossing
          if (jfirst == j) {
            Ball S = st.H;
            for (int it = 0; it < 60; ++it) {
              Ball m = S.mid();
              Ball g = eng.eval(st, 0, m) - c.theta_reset;
              Ball d = eng.eval(st, 1, S);
              if (!d.neg()) break;
              Ball Nw = m - g / d, Sn;
              if (!intersect(Nw, S, Sn)) {
                r.why = "internal: interval Newton image disjoint from the step";
                return r;
              }
              const bool stalled = !(Sn.rad_d() < 0.95 * S.rad_d());
              if (debug_enabled())
                std::fprintf(stderr, "nl newton %d: S rad %.3g -> %.3g, g rad %.3g, d %s\n", it, S.rad_d(), Sn.rad_d(), g.rad_d(), d.str(8).c_str());
              S = Sn;
              if (stalled) break;
            }
            T = t + S;
            for (int i = 1; i < eng.dim(); ++i) {
              Ball tmp;
              XT[i] = eng.eval(st, i, S);
              if (intersect(XT[i], st.E[i], tmp)) XT[i] = tmp;
            }
          } else {
            T = union_of(t_first, t1);
            for (int i = 1; i < eng.dim(); ++i) XT[i] = hullE[i];
          }
          const Ball &omT = XT[1], &thwT = XT[2], &omwT = XT[3];
          if (!omT.neg()) {
            r.why = "omega(T) not proven < 0";
            return r;
          }
          r.status = StepStatus::step;
          r.T = T;
          r.omT = omT;
          r.dT = -thwT / omT;
          r.df = c.cos_th * (omwT + eng.domega_at_reset(T) * r.dT);
          r.f = c.cos_th * omT;
          if (eng.dim() == kDim) {
            // phase and second derivatives by the implicit function theorem on theta(T) = theta_reset
            // (theta' = omega, theta'' = alpha = k^2 sin(theta_reset) + G(T), all at t = T):
            //   T_phi = -theta_phi/omega,
            //   T_ww = -(theta_ww + 2 omega_w T_w + alpha T_w^2)/omega,
            //   T_wphi = -(theta_wphi + omega_w T_phi + omega_phi T_w + alpha T_w T_phi)/omega,
            // and d/dq of omega(T(w, phi); w, phi) with omega'_w = k^2 cos(theta) theta_w,
            // omega'_phi = k^2 cos(theta) theta_phi + A cos(W1 T + phi), omega'' = k^2 cos(theta) omega + G'(T):
            //   f_phi = c (omega_phi + alpha T_phi),
            //   f_ww = c (omega_ww + 2 omega'_w T_w + omega'' T_w^2 + alpha T_ww),
            //   f_wphi = c (omega_wphi + omega'_w T_phi + omega'_phi T_w + omega'' T_w T_phi + alpha T_wphi)
            const Ball &thpT = XT[4], &ompT = XT[5], &thwwT = XT[6], &omwwT = XT[7], &thwpT = XT[8], &omwpT = XT[9];
            const Ball alpha = eng.domega_at_reset(T), Tw = r.dT;
            const Ball Tp = -thpT / omT;
            const Ball Tww = -(thwwT + Ball(2) * omwT * Tw + alpha * Tw * Tw) / omT;
            const Ball Twp = -(thwpT + omwT * Tp + ompT * Tw + alpha * Tw * Tp) / omT;
            const Ball kc = c.k2 * eng.c_reset();
            const Ball dom_w = kc * thwT, dom_p = kc * thpT + eng.forcing_phi(T), ddom = kc * omT + eng.dforcing(T);
            r.Tphi = Tp;
            r.fphi = c.cos_th * (ompT + alpha * Tp);
            r.fww = c.cos_th * (omwwT + Ball(2) * dom_w * Tw + ddom * Tw * Tw + alpha * Tww);
            r.fwphi = c.cos_th * (omwpT + dom_w * Tp + dom_p * Tw + ddom * Tw * Tp + alpha * Twp);
          }
          r.why = "omega < 0 on [0, T], theta_reset crossed once (Taylor order " + std::to_string(o.order) + ")";
          if (mid && mid->status == StepStatus::step) {
            Ball tmp;
            Ball Tm = mid->T + r.dT * dW, fm = mid->f + r.df * dW;
            if (intersect(Tm, r.T, tmp)) r.T = tmp;
            if (intersect(fm, r.f, tmp)) r.f = tmp;
            Ball om_mv = mid->omT + (r.df / c.cos_th) * dW;
            if (intersect(om_mv, r.omT, tmp)) r.omT = tmp;
          }
          return r;
        }
      }
    }
    for (int i = 0; i < eng.dim(); ++i) X[i] = st.X1[i];
    t = t1;
  }
}

/// The march over the w ball W: for a ball wider than 2^-30 a second march from the midpoint feeds
/// the mean-value form (4-D: it needs only theta, omega, T, f); a narrower ball's direct box
/// enclosure wraps little (and f' over the box, what the orbit checks use, comes from the box march).
March box_march(const Consts& c, const Ball& W, const NlOptions& o) {
  if (!W.finite()) {
    March r;
    r.why = "w is not finite";
    return r;
  }
  if (!(W.rad_d() > 0x1p-30)) return march(c, o, W, nullptr, W);
  const Ball wm = W.mid();
  NlOptions o4 = o;
  o4.phase = false;
  const March m = march(c, o4, wm, nullptr, wm);
  return march(c, o, W, &m, wm);
}

/// The step's part of a march.
StepBox step_of(const March& r) {
  StepBox b;
  b.status = r.status;
  b.why = r.why;
  b.T = r.T;
  b.f = r.f;
  b.df = r.df;
  b.dT = r.dT;
  b.t_freeze = r.t_freeze;
  return b;
}

}  // namespace

StepBox nl_step_box(const Consts& c, const Ball& W, const NlOptions& o) { return step_of(box_march(c, W, o)); }

NlDerivs nl_step_derivs(const Consts& c, const Ball& W, NlOptions o) {
  o.phase = true;
  const March r = box_march(c, W, o);
  NlDerivs d;
  d.step = step_of(r);
  d.Tphi = r.Tphi;
  d.fphi = r.fphi;
  d.fww = r.fww;
  d.fwphi = r.fwphi;
  return d;
}

StepProof nl_prove_step(const Consts& c, const Ball& W, const NlOptions& o) {
  StepBox b = nl_step_box(c, W, o);
  StepProof p;
  p.status = b.status;
  p.why = b.why;
  p.T = b.T;
  p.omT = b.status == StepStatus::step ? b.f / c.cos_th : Ball();
  p.t_freeze = b.t_freeze;
  return p;
}

Jet nl_step_jet(const Consts& c, const Ball& W, slong n, int dir) {
  Jet J;
  J.T = Ser(n);
  J.f = Ser(n);
  J.fp = Ser(n);
  StepBox b = nl_step_box(c, W);
  for (slong i = 0; i < n; ++i) {
    J.T.set_coeff(i, whole_line());
    J.f.set_coeff(i, whole_line());
    J.fp.set_coeff(i, whole_line());
  }
  if (b.status != StepStatus::step) return J;
  J.T.set_coeff(0, b.T);
  J.f.set_coeff(0, b.f);
  J.fp.set_coeff(0, b.df);
  if (dir == 0 && n > 1) {
    J.T.set_coeff(1, b.dT);
    J.f.set_coeff(1, b.df);
  }
  return J;
}

Model model_of_inputs(const nlohmann::json& inputs, const std::string& where) {
  if (!inputs.contains("model")) return Model::ip;
  if (!inputs["model"].is_string()) throw BadInput(where + ".model: must be a string (\"ip\" or \"ip-nonlinear\")");
  const std::string m = inputs["model"].get<std::string>();
  if (m == "ip") return Model::ip;
  if (m == "ip-nonlinear") return Model::ip_nonlinear;
  throw BadInput(where + ".model: \"" + m + "\" (known: \"ip\", \"ip-nonlinear\")");
}

int nl_self_test() {
  int bad = 0;
  nlohmann::json pj = {{"g", "9.8"}, {"l", "0.6"}, {"m", "70"}, {"theta_reset", "-0.1"}, {"f1", "1"}, {"f2", "1"},
                       {"tau_l", "5"}, {"tau_r", "35"}, {"phi", "-pi/2"}, {"hip_rule", "twice_step"}, {"clock", "per_step"}};
  auto report = [&](bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "pass" : "FAIL", what.c_str());
    if (!ok) ++bad;
  };
  // (a) the integrator on the small-angle field against the closed form (model.hpp)
  NlOptions lin;
  lin.field = NlField::linear;
  for (const char* ph : {"-pi/2", "0.3"}) {
    pj["phi"] = ph;
    Params P = params_from_json(pj, true);
    Consts c = make_consts(P);
    struct Case {
      const char* lo;
      const char* hi;
    };
    for (Case w : {Case{"-0.42", "-0.42"}, Case{"-0.8", "-0.8"}, Case{"-1.5", "-1.5"}, Case{ph[0] == '-' ? "-0.421" : "-0.8001", ph[0] == '-' ? "-0.42" : "-0.8"},
                   Case{"-0.25", "-0.25"}}) {
      Ball W = union_of(parse_value(w.lo, "w"), parse_value(w.hi, "w"));
      StepBox a = step_box(c, W), b = nl_step_box(c, W, lin);
      std::string tag = std::string("linear field, phi = ") + ph + ", w = [" + w.lo + ", " + w.hi + "]";
      if (a.status != b.status) {
        report(false, tag + ": status " + to_string(a.status) + " (closed form) vs " + to_string(b.status) + " (Taylor): " + b.why);
        continue;
      }
      if (a.status == StepStatus::freeze) {
        report(a.t_freeze.overlaps(b.t_freeze) && (W.rad_d() > 0 || b.t_freeze.rad_d() < 1e-18), tag + ": both freeze, windows " + a.t_freeze.str(10) + " / " + b.t_freeze.str(10));
        continue;
      }
      if (a.status != StepStatus::step) {
        report(false, tag + ": undecided: " + a.why);
        continue;
      }
      const bool point = W.rad_d() == 0;
      bool ok = true;
      std::string d;
      const Ball* pa[4] = {&a.T, &a.f, &a.df, &a.dT};
      const Ball* pb[4] = {&b.T, &b.f, &b.df, &b.dT};
      const char* nm[4] = {"T", "f", "f'", "T'"};
      for (int i = 0; i < 4; ++i) {
        const double ra = pa[i]->rad_d(), rb = pb[i]->rad_d();
        // tight: points to 1e-18 (order 28, h = 1/8: the remainder is about 1e-22 per step); over a
        // box T and f no wider than twice the closed form's (mean-value forms); f' and T' over a
        // box only have to intersect (no second-order form here: they are up to ~150x looser)
        const bool tight = point ? rb < 1e-18 : (i >= 2 || rb < 2 * ra + 1e-18);
        ok = ok && pa[i]->overlaps(*pb[i]) && tight;
        char buf[200];
        std::snprintf(buf, sizeof buf, " %s rad %.2g/%.2g%s", nm[i], ra, rb, pa[i]->overlaps(*pb[i]) ? "" : " DISJOINT");
        d += buf;
      }
      report(ok, tag + ": T " + b.T.str(20) + " f " + b.f.str(20) + " (closed form/Taylor:" + d + ")");
    }
  }
  // (b) the sine field at w = -0.42 against mpmath (odefun, mp.dps = 50, findroot on theta(T) =
  // theta_reset, variational equation integrated alongside; script in checker/tests/nonlinear_ref.py)
  {
    pj["phi"] = "-pi/2";
    Params P = params_from_json(pj, true);
    Consts c = make_consts(P);
    StepBox b = nl_step_box(c, parse_value("-0.42", "w"));
    struct Ref {
      const char* name;
      const Ball* mine;
      const char* val;
    };
    const Ref refs[] = {{"T", &b.T, "0.738440807988724244970437581516205489558379"},
                        {"f", &b.f, "-0.396191361524650077259620810037053875223541"},
                        {"f'", &b.df, "1.31180575118826401322606148159361374732033"},
                        {"T'", &b.dT, "6.03104240826759509288026382593087390430833"}};
    if (b.status != StepStatus::step) report(false, "sine field, w = -0.42: " + to_string(b.status) + ": " + b.why);
    else
      for (const Ref& x : refs) {
        Ball v = parse_value(x.val, "reference");
        arb_add_error_2exp_si(v.get(), -125);  // the reference's own accuracy (about 40 digits)
        const bool ok = x.mine->overlaps(v) && x.mine->rad_d() < 1e-18;
        char buf[64];
        std::snprintf(buf, sizeof buf, " (radius %.2g)", x.mine->rad_d());
        report(ok, std::string("sine field, w = -0.42: ") + x.name + " " + x.mine->str(17) + buf + " contains mpmath's " + x.val);
      }
  }
  // (d) the phase-augmented integrator (nl_step_derivs) on the small-angle field against the closed
  // form's power series in w and in phi (model.cpp's step_jet): T_phi, f_phi, f_ww, f_wphi
  {
    NlOptions lin2;
    lin2.field = NlField::linear;
    for (const char* ph : {"-pi/2", "-0.82", "0.3"})
      for (const char* ws : {"-0.42", "-0.8"}) {
        pj["phi"] = ph;
        Params P = params_from_json(pj, true);
        Consts c = make_consts(P);
        const Ball W = parse_value(ws, "w");
        StepProof sp = prove_step(c, W);
        NlDerivs d = nl_step_derivs(c, W, lin2);
        const std::string tag = std::string("phase jet, linear field, phi = ") + ph + ", w = " + ws;
        if (sp.status != StepStatus::step || d.step.status != StepStatus::step) {
          report(false, tag + ": not both steps (" + d.step.why + ")");
          continue;
        }
        Jet Jw = step_jet(c, W, sp, 3, 0), Jp = step_jet(c, W, sp, 2, 1);
        const Ball cf[4] = {Jp.T.coeff(1), Jp.f.coeff(1), Jw.fp.coeff(1), Jp.fp.coeff(1)};
        const Ball* mine[4] = {&d.Tphi, &d.fphi, &d.fww, &d.fwphi};
        const char* nm[4] = {"T_phi", "f_phi", "f_ww", "f_wphi"};
        bool ok = true;
        std::string txt;
        for (int i = 0; i < 4; ++i) {
          const bool o1 = mine[i]->overlaps(cf[i]) && mine[i]->rad_d() < 1e-15;
          ok = ok && o1;
          char buf[160];
          std::snprintf(buf, sizeof buf, " %s %s (rad %.2g/%.2g)%s", nm[i], mine[i]->str(12).c_str(), cf[i].rad_d(), mine[i]->rad_d(), o1 ? "" : " MISMATCH");
          txt += buf;
        }
        report(ok, tag + ":" + txt);
      }
  }
  // (e) the same on the sine field against central differences (step 2^-26; at 2^-16, 2^-20, 2^-24 the f_ww quotient was off by 8e-4, 3e-6, 1.2e-8: O(h^2), f'''' ~ 1e7 here) of the 4-D integrator's
  // own point enclosures of f and f' in w and in phi
  {
    pj["phi"] = "-0.82";
    Params P = params_from_json(pj, true);
    const Ball W = parse_value("-0.41", "w");
    const Ball h = Ball::exact_d(0x1p-26);
    NlDerivs d = nl_step_derivs(make_consts(P), W);
    auto at = [&](const Ball& dw, const Ball& dphi) {
      Params Q = P;
      Q.phi = P.phi + dphi;
      return nl_step_box(make_consts(Q), W + dw);
    };
    StepBox wp = at(h, Ball(0)), wm = at(-h, Ball(0)), pp = at(Ball(0), h), pm = at(Ball(0), -h);
    if (d.step.status != StepStatus::step || wp.status != StepStatus::step || wm.status != StepStatus::step ||
        pp.status != StepStatus::step || pm.status != StepStatus::step) {
      report(false, "phase jet, sine field: a step not proven (" + d.step.why + ")");
    } else {
      const Ball two_h = Ball(2) * h;
      const Ball q[4] = {(pp.T - pm.T) / two_h, (pp.f - pm.f) / two_h, (wp.df - wm.df) / two_h, (pp.df - pm.df) / two_h};
      const Ball* mine[4] = {&d.Tphi, &d.fphi, &d.fww, &d.fwphi};
      const char* nm[4] = {"T_phi", "f_phi", "f_ww", "f_wphi"};
      for (int i = 0; i < 4; ++i) {
        const double e = std::fabs(mine[i]->mid_d() - q[i].mid_d());
        char buf[200];
        std::snprintf(buf, sizeof buf, "phase jet, sine field, phi = -0.82, w = -0.41: %s %s (radius %.2g), central difference %.15g, |diff| %.2g < 1e-8",
                      nm[i], mine[i]->str(15).c_str(), mine[i]->rad_d(), q[i].mid_d(), e);
        report(e < 1e-8 && mine[i]->rad_d() < 1e-15, buf);
      }
    }
  }
  // (c) a freeze on the sine field: from w = -0.1 the first zero of omega (mpmath, same script)
  {
    pj["phi"] = "-pi/2";
    Params P = params_from_json(pj, true);
    Consts c = make_consts(P);
    StepBox b = nl_step_box(c, parse_value("-0.1", "w"));
    Ball v = parse_value("0.0715988004651494853420239655163272933045047", "reference");
    arb_add_error_2exp_si(v.get(), -125);
    char buf[64];
    std::snprintf(buf, sizeof buf, " (radius %.2g)", b.t_freeze.rad_d());
    report(b.status == StepStatus::freeze && b.t_freeze.overlaps(v) && b.t_freeze.rad_d() < 1e-18,
           "sine field, w = -0.1: " + to_string(b.status) + ", first zero of omega in " + b.t_freeze.str(17) + buf +
               " contains mpmath's 0.0715988004651494853420239655163272933045047");
  }
  std::printf("self-test-nonlinear: %s (%d failure(s))\n", bad ? "FAILED" : "passed", bad);
  return bad ? 1 : 0;
}

}  // namespace fogcheck
