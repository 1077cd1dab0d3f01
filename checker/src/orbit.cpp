// checker/src/orbit.cpp -- see orbit.hpp.
#include "orbit.hpp"

#include "nonlinear.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fogcheck {

namespace {

using DM = std::vector<std::vector<double>>;

/// Untrusted inverse by Gauss-Jordan with partial pivoting (a preconditioner only).
bool invert(DM A, DM& inv) {
  const size_t n = A.size();
  inv.assign(n, std::vector<double>(n, 0.0));
  for (size_t i = 0; i < n; ++i) inv[i][i] = 1;
  for (size_t col = 0; col < n; ++col) {
    size_t piv = col;
    for (size_t r = col + 1; r < n; ++r)
      if (std::fabs(A[r][col]) > std::fabs(A[piv][col])) piv = r;
    if (!(std::fabs(A[piv][col]) > 0)) return false;
    std::swap(A[piv], A[col]);
    std::swap(inv[piv], inv[col]);
    double d = A[col][col];
    for (size_t j = 0; j < n; ++j) {
      A[col][j] /= d;
      inv[col][j] /= d;
    }
    for (size_t r = 0; r < n; ++r) {
      if (r == col) continue;
      double f = A[r][col];
      if (f == 0) continue;
      for (size_t j = 0; j < n; ++j) {
        A[r][j] -= f * A[col][j];
        inv[r][j] -= f * inv[col][j];
      }
    }
  }
  for (auto& row : inv)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

/// Per orbit point: f, f_x (and with phi: f_phi, f_xx, f'_phi) enclosed over (x, phase).
struct PointDerivs {
  Ball f, fx, fp, fxx, fphi, fpphi;
  Ball fq[4];  ///< derivatives of f along phi (1), tau_l (2), tau_r (3) over the parameter box
};

bool derivs(const Params& P, const Ball& x, const Ball& phase, bool with_phi, PointDerivs& d, std::string& why) {
  Params Q = P;
  Q.phi = phase;
  Consts c = make_consts(Q);
  if (c.model == Model::ip_nonlinear) {
    if (with_phi) {
      // the extended system: the integrator with the phase-augmented state and second derivatives
      NlDerivs n = nl_step_derivs(c, x);
      if (n.step.status != StepStatus::step) {
        why = "step from " + x.str(10) + " not verified (" + to_string(n.step.status) + ": " + n.step.why + ")";
        return false;
      }
      d.f = n.step.f;
      d.fx = d.fp = n.step.df;
      d.fxx = n.fww;
      d.fphi = n.fphi;
      d.fpphi = n.fwphi;
      return true;
    }
    // the plain system: f and f' (no f'': the centred Jacobian form is skipped)
    StepBox s = step_box(c, x, true, true);
    if (s.status != StepStatus::step) {
      why = "step from " + x.str(10) + " not verified (" + to_string(s.status) + ": " + s.why + ")";
      return false;
    }
    d.f = s.f;
    d.fx = d.fp = s.df;
    arb_zero_pm_inf(d.fxx.get());
    return true;
  }
  StepProof sp = prove_step(c, x);
  if (sp.status != StepStatus::step) {
    why = "step from " + x.str(10) + " not verified (" + to_string(sp.status) + ": " + sp.why + ")";
    return false;
  }
  Jet J = step_jet(c, x, sp, 2);
  d.f = J.f.coeff(0);
  d.fx = J.f.coeff(1);
  d.fp = J.fp.coeff(0);
  Ball tmp;
  if (intersect(d.fx, d.fp, tmp)) d.fx = tmp;  // two enclosures of f'(x)
  d.fp = d.fx;
  d.fxx = J.fp.coeff(1);
  if (with_phi) {
    Jet Jp = step_jet(c, x, sp, 2, 1);
    d.fphi = Jp.f.coeff(1);
    d.fpphi = Jp.fp.coeff(1);
  }
  return true;
}

/// f(x; q) over the parameter box Q of P (point x) by the mean-value form around the box centre:
/// f(x; q_c) + sum_k df/dq_k(x; Q) (Q_k - q_c,k), intersected with the naive enclosure f(x; Q).
bool f_param_mv(const Params& P, const Ball& x, Ball& out, Ball& fx_out, std::string& why) {
  if (P.model == Model::ip_nonlinear) {
    // no parameter derivatives here: f(x; Q) directly over the parameter balls (valid, loose for wide boxes)
    StepBox s = step_box(make_consts(P), x, true, true);
    if (s.status != StepStatus::step) {
      why = "step from " + x.str(10) + " not verified over the parameter box (" + to_string(s.status) + ": " + s.why + ")";
      return false;
    }
    out = s.f;
    fx_out = s.df;
    return true;
  }
  const Params Pc = box_centre(P);
  Consts cc = make_consts(Pc), cb = make_consts(P);
  StepProof sc = prove_step(cc, x), sb = prove_step(cb, x);
  if (sc.status != StepStatus::step || sb.status != StepStatus::step) {
    why = "step from " + x.str(10) + " not verified over the parameter box";
    return false;
  }
  Ball naive = cb.cos_th * sb.omT;
  fx_out = step_jet(cb, x, sb, 2).fp.coeff(0);  // f'(x) over the parameter box
  Ball r = cc.cos_th * sc.omT + param_mv_terms(P, Pc, cb, x, sb).f;
  Ball t;
  out = intersect(r, naive, t) ? t : r;
  return true;
}

}  // namespace

KrawczykResult krawczyk(const Params& P, const std::vector<Ball>& X, bool extended) {
  KrawczykResult r;
  const size_t n = X.size();
  const size_t p = extended ? n - 1 : n;
  if (p < 1) {
    r.why = "empty box";
    return r;
  }
  const Ball phaseX = extended ? X[p] : P.phi;
  std::vector<Ball> m(n);
  for (size_t i = 0; i < n; ++i) m[i] = X[i].mid();
  const Ball phase_m = extended ? m[p] : P.phi;
  // F(m) and the point Jacobian (for Y)
  // with a parameter box (plain system), F(m) comes from the parameter mean-value form and the
  // preconditioner from the midpoint of J(X): no separate step at m with the boxed parameters
  const bool pbox = !extended && boxed_params(P);
  std::vector<PointDerivs> dm(p), dX(p);
  for (size_t i = 0; i < p; ++i) {
    if (!pbox && !derivs(P, m[i], phase_m, extended, dm[i], r.why)) return r;
    if (!derivs(P, X[i], phaseX, extended, dX[i], r.why)) return r;
  }
  auto jac = [&](const std::vector<PointDerivs>& d, std::vector<std::vector<Ball>>& J) {
    J.assign(n, std::vector<Ball>(n, Ball(0)));
    for (size_t i = 0; i < p; ++i) {
      J[i][i] = d[i].fx;
      J[i][(i + 1) % p] = J[i][(i + 1) % p] - Ball(1);
      if (extended) J[i][p] = d[i].fphi;
    }
    if (extended) {
      // F_p = prod f'(x_i) + 1
      Ball dphi(0);
      for (size_t i = 0; i < p; ++i) {
        Ball others(1);
        for (size_t j = 0; j < p; ++j)
          if (j != i) others = others * d[j].fp;
        J[p][i] = d[i].fxx * others;
        dphi = dphi + d[i].fpphi * others;
      }
      J[p][p] = dphi;
    }
  };
  std::vector<Ball> F(n);
  std::vector<Ball> fx_m(p);
  for (size_t i = 0; i < p; ++i) {
    if (pbox) {
      Ball fm;
      if (!f_param_mv(P, m[i], fm, fx_m[i], r.why)) return r;
      F[i] = fm - m[(i + 1) % p];
    } else {
      F[i] = dm[i].f - m[(i + 1) % p];
      fx_m[i] = dm[i].fx;
    }
  }
  // centred form of the Jacobian's diagonal: f'(X) in f'(m) + f''(X) (X - m)
  if (!extended)
    for (size_t i = 0; i < p; ++i) {
      if (!dX[i].fxx.finite()) continue;  // no f'' (nonlinear model): the direct f'(X)
      Ball cf = fx_m[i] + dX[i].fxx * (X[i] - m[i]), t;
      if (intersect(cf, dX[i].fx, t)) dX[i].fx = dX[i].fp = t;
    }
  if (extended) {
    Ball prod(1);
    for (size_t i = 0; i < p; ++i) prod = prod * dm[i].fp;
    F[p] = prod + Ball(1);
  }
  std::vector<std::vector<Ball>> Jm, JX;
  jac(dX, JX);
  if (pbox) Jm = JX;
  else jac(dm, Jm);
  DM Jd(n, std::vector<double>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) Jd[i][j] = Jm[i][j].mid_d();
  DM Yd;
  if (!invert(Jd, Yd)) {
    r.why = "singular Jacobian at the midpoint";
    return r;
  }
  std::vector<std::vector<Ball>> Y(n, std::vector<Ball>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) Y[i][j] = Ball::exact_d(Yd[i][j]);
  // J(X) is sparse: column j < p holds f'(X_j) (row j), -1 (row j - 1 mod p) and, extended, the
  // multiplier row; only the phase column is full. (Y J(X))_{ij} sums over the column's entries
  // that are not the exact zero ball (skipping an exact zero changes nothing): O(n^2) ball
  // operations instead of O(n^3), which decides the cost at periods 512..2048.
  std::vector<std::vector<size_t>> nz(n);
  for (size_t l = 0; l < n; ++l)
    for (size_t j = 0; j < n; ++j)
      if (!arb_is_zero(JX[l][j].get())) nz[j].push_back(l);
  std::vector<Ball> dxm(n);
  for (size_t j = 0; j < n; ++j) dxm[j] = X[j] - m[j];
  r.K.assign(n, Ball(0));
  for (size_t i = 0; i < n; ++i) {
    Ball yf(0);
    for (size_t j = 0; j < n; ++j) yf += Y[i][j] * F[j];
    Ball acc = m[i] - yf;
    for (size_t j = 0; j < n; ++j) {
      // (I - Y J(X))_{ij}
      Ball s = (i == j) ? Ball(1) : Ball(0);
      for (size_t l : nz[j]) s -= Y[i][l] * JX[l][j];
      acc += s * dxm[j];
    }
    r.K[i] = acc;
  }
  for (auto& k : r.K)
    if (!k.finite()) {
      r.why = "non-finite Krawczyk image";
      return r;
    }
  r.ok = true;
  return r;
}

void tighten(const Params& P, std::vector<Ball>& Z, bool extended, int rounds) {
  for (int it = 0; it < rounds; ++it) {
    KrawczykResult k = krawczyk(P, Z, extended);
    if (!k.ok) return;
    std::vector<Ball> N(Z.size());
    for (size_t i = 0; i < Z.size(); ++i)
      if (!intersect(k.K[i], Z[i], N[i])) return;
    Z = N;
  }
}

bool multiplier(const Params& P, const std::vector<Ball>& Z, Ball& out, std::string& why) {
  Consts c = make_consts(P);
  // over a parameter box also the centred form around (mid Z_i, box centre):
  //   f'(Z_i; q) in f'(mid Z_i; centre) + f''(Z_i; box) (Z_i - mid Z_i) + sum_k df'/dq_k (q_k - centre_k)
  const bool pbox = boxed_params(P) && c.model == Model::ip;
  const Params Pc = pbox ? box_centre(P) : P;
  const Consts cc = make_consts(Pc);
  out = Ball(1);
  for (size_t i = 0; i < Z.size(); ++i) {
    StepBox s = step_box(c, Z[i], true);
    if (s.status != StepStatus::step) {
      why = "step from orbit box " + std::to_string(i) + " not verified: " + s.why;
      return false;
    }
    if (pbox) {
      const Ball zm = Z[i].mid();
      StepBox sm = step_box(cc, zm, true);
      StepProof sb = prove_step(c, Z[i]);
      if (sm.status == StepStatus::step && sb.status == StepStatus::step) {
        const Ball fxx = step_jet(c, Z[i], sb, 2).fp.coeff(1);
        Ball mv = sm.df + fxx * (Z[i] - zm) + param_mv_terms(P, Pc, c, Z[i], sb).fp, t;
        if (intersect(mv, s.df, t)) s.df = t;
      }
    }
    out = out * s.df;
  }
  return true;
}

bool minimal_period(const std::vector<Ball>& Z, int p, std::string& why) {
  for (int q = 1; q < p; ++q) {
    if (p % q != 0) continue;
    bool separated = false;
    for (int i = 0; i < p && !separated; ++i) separated = !Z[size_t(i)].overlaps(Z[size_t((i + q) % p)]);
    if (!separated) {
      why = "the orbit boxes do not exclude period " + std::to_string(q) + " (Z_i and Z_{i+" + std::to_string(q) +
            "} overlap for every i)";
      return false;
    }
  }
  return true;
}

bool flip_slope(const Params& P, const std::vector<Ball>& Z, Ball& slope, std::string& why) {
  const size_t p = Z.size() - 1;
  std::vector<PointDerivs> d(p);
  for (size_t i = 0; i < p; ++i)
    if (!derivs(P, Z[i], Z[p], true, d[i], why)) return false;
  // bordered Jacobian [A b; c' e]: A_ii = a_i = f_x(x_i), A_{i,i+1} = -1, b_i = f_phi(x_i),
  // c_i = f_xx(x_i) prod_{j != i} f'(x_j), e = sum_i f'_phi(x_i) prod_{j != i} f'(x_j)
  std::vector<Ball> cc(p);
  Ball e(0);
  for (size_t i = 0; i < p; ++i) {
    Ball others(1);
    for (size_t j = 0; j < p; ++j)
      if (j != i) others = others * d[j].fp;
    cc[i] = d[i].fxx * others;
    e += d[i].fpphi * others;
  }
  // A y = b: a_i y_i - y_{i+1} = b_i, i.e. y_{i+1} = a_i y_i - b_i; cyclic: y_p = y_0 gives
  // y_0 (Pi - 1) = sum_m b_m prod_{l > m} a_l  (Pi = prod a_i)
  Ball Pi(1), S(0);
  for (size_t m = 0; m < p; ++m) {
    S = S * d[m].fx + d[m].fphi;  // Horner: sum_m b_m prod_{l = m+1}^{p-1} a_l
    Pi = Pi * d[m].fx;
  }
  Ball den = Pi - Ball(1);
  if (den.has_zero()) {
    why = "Pi - 1 may vanish";
    return false;
  }
  std::vector<Ball> y(p);
  y[0] = S / den;
  for (size_t i = 0; i + 1 < p; ++i) y[i + 1] = d[i].fx * y[i] - d[i].fphi;
  slope = e;
  for (size_t i = 0; i < p; ++i) slope -= cc[i] * y[i];
  return slope.finite();
}

bool flip_normal_form(const Params& P, const std::vector<Ball>& Z, Ball& g1, Ball& g2, Ball& g3, Ball& cnf,
                      std::string& why) {
  const size_t p = Z.size() - 1;
  Params Q = P;
  Q.phi = Z[p];
  Consts c = make_consts(Q);
  const slong n = 4;
  // h(e) = f^i(x_0* + e) - f^i(x_0*) as a series with zero constant term
  Ser h(n);
  h.set_coeff(1, Ball(1));
  for (size_t i = 0; i < p; ++i) {
    StepProof sp = prove_step(c, Z[i]);
    if (sp.status != StepStatus::step) {
      why = "step from orbit box " + std::to_string(i) + " not verified";
      return false;
    }
    Jet J = step_jet(c, Z[i], sp, n);  // f(x_i* + u) = sum f_k u^k
    Ser Fk = J.f;
    Fk.set_coeff(0, Ball(0));
    Ser comp(n);
    arb_poly_compose_series(comp.get(), Fk.get(), h.get(), n, prec());
    h = comp;
  }
  g1 = h.coeff(1);
  g2 = Ball(2) * h.coeff(2);
  g3 = Ball(6) * h.coeff(3);
  Ball a = h.coeff(2), b = h.coeff(3);
  cnf = a * a + b;
  return cnf.finite();
}

bool iterate(const Consts& c, Ball w, int n, Ball& out, std::string& why) {
  for (int j = 0; j < n; ++j) {
    if (!w.neg()) {
      why = "iterate " + std::to_string(j) + " " + w.str(10) + " not certainly < 0";
      return false;
    }
    StepBox s = step_box(c, w, true, false, false);
    if (s.status != StepStatus::step) {
      why = "iterate " + std::to_string(j) + " from " + w.str(10) + ": " + to_string(s.status) + ": " + s.why;
      return false;
    }
    if (debug_enabled()) std::fprintf(stderr, "  iterate %d: %s -> %s (T %s, df %s)\n", j, w.str(10).c_str(), s.f.str(10).c_str(), s.T.str(10).c_str(), s.df.str(10).c_str());
    w = s.f;
  }
  out = w;
  return true;
}

bool prove_all_freeze(const Consts& c, std::vector<Ball> start, int max_steps, int max_splits, int min_steps,
                      int& steps, std::string& why) {
  struct Item {
    Ball w;
    int s;  // steps taken to reach w
  };
  std::vector<Item> work;
  for (auto it = start.rbegin(); it != start.rend(); ++it) work.push_back({*it, 0});
  int splits = 0;
  steps = 0;
  auto halves = [&](const Ball& w, Ball& a, Ball& b) {
    if (++splits > max_splits) return false;
    arf_t lo, hi;
    arf_init(lo);
    arf_init(hi);
    arb_get_lbound_arf(lo, w.get(), prec());
    arb_get_ubound_arf(hi, w.get(), prec());
    Ball m = w.mid();
    a = union_of(Ball::exact(lo), m);
    b = union_of(m, Ball::exact(hi));
    arf_clear(lo);
    arf_clear(hi);
    return true;
  };
  auto froze_at = [&](int s) {
    if (s < min_steps) {
      why = "a speed freezes after " + std::to_string(s) + " steps, fewer than the stated " + std::to_string(min_steps);
      return false;
    }
    steps = std::max(steps, s + 1);
    return true;
  };
  while (!work.empty()) {
    Item it = work.back();
    work.pop_back();
    if (it.s >= max_steps) {
      why = "no freeze within " + std::to_string(max_steps) + " steps from " + it.w.str(12);
      return false;
    }
    if (!it.w.neg()) {
      why = "iterate " + std::to_string(it.s) + " " + it.w.str(12) + " not certainly < 0";
      return false;
    }
    StepBox b = step_box(c, it.w, true, false, false);
    if (b.status == StepStatus::freeze) {
      if (!froze_at(it.s)) return false;
      continue;
    }
    const double wx = 2 * it.w.rad_d();
    if (b.status == StepStatus::step) {
      const double wy = 2 * b.f.rad_d();
      Ball a, d;
      // an expanding image is not followed as one ball: the halves are (split budget permitting)
      if (wy > 1e-3 && wy > 1.5 * wx && wx > 1e-14 && halves(it.w, a, d)) {
        work.push_back({d, it.s});
        work.push_back({a, it.s});
        continue;
      }
      work.push_back({b.f, it.s + 1});
      continue;
    }
    if (wx < 1e-5) {
      StraddleBox sb = straddle_box(c, it.w);
      if (sb.ok) {
        if (!froze_at(it.s)) return false;
        if (!sb.all_freeze) work.push_back({sb.f, it.s + 1});
        continue;
      }
      if (wx < 1e-13) {
        why = "step " + std::to_string(it.s + 1) + " from " + it.w.str(17) + ": " + b.why + "; straddle: " + sb.why;
        return false;
      }
    }
    Ball a, d;
    if (!halves(it.w, a, d)) {
      why = "split limit " + std::to_string(max_splits) + " reached at step " + std::to_string(it.s + 1) + " from " +
            it.w.str(12) + ": " + b.why;
      return false;
    }
    work.push_back({d, it.s});
    work.push_back({a, it.s});
  }
  return true;
}

}  // namespace fogcheck
