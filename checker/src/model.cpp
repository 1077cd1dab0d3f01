// checker/src/model.cpp -- see model.hpp.
#include "model.hpp"

#include "nonlinear.hpp"

#include <algorithm>
#include <cmath>

namespace fogcheck {

using nlohmann::json;

std::string to_string(StepStatus s) {
  switch (s) {
    case StepStatus::step: return "step";
    case StepStatus::freeze: return "freeze";
    case StepStatus::undecided: return "undecided";
  }
  return "?";
}

// ------------------------------------------------------------------ parameters

Params params_from_json(const json& j, bool phi_required, const std::string& field) {
  if (!j.is_object()) throw BadInput(field + ": not an object");
  if (j.contains("model") && j["model"] != "inverted_pendulum")
    throw BadInput(field + ".model: must be \"inverted_pendulum\"");
  auto text = [&](const char* k) -> std::string {
    if (!j.contains(k)) throw BadInput(field + "." + k + ": missing");
    if (!j[k].is_string()) throw BadInput(field + "." + k + ": must be exact text (a JSON string)");
    return j[k].get<std::string>();
  };
  auto value = [&](const char* k) -> Ball {
    Ball b = parse_value(text(k), field + "." + k);
    std::string hk = std::string(k) + "_hi";
    if (j.contains(hk)) {
      if (!j[hk].is_string()) throw BadInput(field + "." + hk + ": must be exact text");
      Ball hi = parse_value(j[hk].get<std::string>(), field + "." + hk);
      if (gt(b, hi)) throw BadInput(field + "." + hk + ": below " + k);
      b = union_of(b, hi);
    }
    return b;
  };
  for (auto it = j.begin(); it != j.end(); ++it) {
    static const char* known[] = {"model", "g", "l", "m", "theta_reset", "f1", "f2", "tau_l", "tau_r", "phi", "hip_rule",
                                  "theta_h", "clock", "g_hi", "l_hi", "m_hi", "theta_reset_hi", "f1_hi", "f2_hi",
                                  "tau_l_hi", "tau_r_hi", "phi_hi"};
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) throw BadInput(field + "." + it.key() + ": unknown parameter");
  }
  Params p;
  p.g = value("g");
  p.l = value("l");
  p.m = value("m");
  p.theta_reset = value("theta_reset");
  p.f1 = value("f1");
  p.f2 = value("f2");
  p.tau_l = value("tau_l");
  p.tau_r = value("tau_r");
  if (j.contains("phi")) {
    if (!phi_required) throw BadInput(field + ".phi: must not be fixed (phi is the unknown here)");
    p.phi = value("phi");
    p.has_phi = true;
  } else if (phi_required) {
    throw BadInput(field + ".phi: missing");
  }
  std::string hip = j.contains("hip_rule") ? text("hip_rule") : std::string("twice_step");
  if (hip == "twice_step") {
    p.theta_h = Ball(-2) * p.theta_reset;
    p.theta_h_from_reset = true;
  } else if (hip == "fixed") {
    p.theta_h = value("theta_h");
  } else {
    throw BadInput(field + ".hip_rule: \"" + hip + "\" (the step map knows twice_step and fixed)");
  }
  std::string clock = j.contains("clock") ? text("clock") : std::string("per_step");
  if (clock != "per_step") throw BadInput(field + ".clock: \"" + clock + "\" (the step map needs per_step)");
  auto positive = [&](const Ball& b, const char* k) {
    if (!b.pos()) throw BadInput(field + "." + k + ": must be > 0");
  };
  positive(p.g, "g");
  positive(p.l, "l");
  positive(p.m, "m");
  positive(p.f1, "f1");
  positive(p.f2, "f2");
  if (!p.theta_reset.neg()) throw BadInput(field + ".theta_reset: must be < 0");
  if (p.tau_l.neg()) throw BadInput(field + ".tau_l: must be >= 0");
  if (p.tau_r.neg()) throw BadInput(field + ".tau_r: must be >= 0");
  p.text = "tau_l=" + text("tau_l") + " tau_r=" + text("tau_r") + (p.has_phi ? " phi=" + text("phi") : "");
  return p;
}

Consts make_consts(const Params& p) {
  Consts c;
  c.model = p.model;
  c.k2 = p.g / p.l;
  c.k = sqrt(c.k2);
  Ball sth, cth;
  sin_cos(p.theta_h, sth, cth);
  c.cos_th = cth;
  c.A = p.tau_l / (p.m * p.l * p.l);
  c.B = p.tau_r * sth / (p.m * p.l);
  Ball two_pi = Ball(2) * pi_ball();
  c.W1 = two_pi * p.f1;
  c.W2 = two_pi * p.f2;
  c.D1 = c.k2 + c.W1 * c.W1;
  c.D2 = c.k2 + c.W2 * c.W2;
  c.a1 = c.A / c.D1;
  c.b2 = c.B / c.D2;
  c.dA = Ball(1) / (p.m * p.l * p.l);
  c.dB = sth / (p.m * p.l);
  const Ball slope(p.theta_h_from_reset ? -2 : 0);
  c.dB_reset = slope * p.tau_r * cth / (p.m * p.l);
  c.dcos_reset = Ball(-1) * slope * sth;
  c.c_over_k2 = (c.A - c.B) / c.k2;
  c.phi = p.phi;
  c.theta_reset = p.theta_reset;
  c.theta0 = -p.theta_reset;
  Ball s10, c10;
  sin_cos(c.phi, s10, c10);
  c.a_hom = c.theta0 - (-c.c_over_k2 - c.a1 * s10);
  c.dp0 = c.b2 * c.W2 - c.a1 * c.W1 * c10;
  return c;
}

// ------------------------------------------------------------------ series

Ser operator+(const Ser& a, const Ser& b) {
  Ser r(std::max(a.n(), b.n()));
  arb_poly_add(r.get(), a.get(), b.get(), prec());
  return r;
}
Ser operator-(const Ser& a, const Ser& b) {
  Ser r(std::max(a.n(), b.n()));
  arb_poly_sub(r.get(), a.get(), b.get(), prec());
  return r;
}
Ser operator*(const Ser& a, const Ser& b) {
  Ser r(std::max(a.n(), b.n()));
  arb_poly_mullow(r.get(), a.get(), b.get(), r.n(), prec());
  return r;
}
Ser operator*(const Ball& s, const Ser& a) {
  Ser r(a.n());
  arb_poly_scalar_mul(r.get(), a.get(), s.get(), prec());
  return r;
}
Ser operator/(const Ser& a, const Ser& b) {
  Ser r(std::max(a.n(), b.n()));
  arb_poly_div_series(r.get(), a.get(), b.get(), r.n(), prec());
  return r;
}

namespace {
Ser cst(const Ball& b, slong n) { return Ser(b, n); }
void sincos_ser(const Ser& x, Ser& s, Ser& c) {
  s = Ser(x.n());
  c = Ser(x.n());
  arb_poly_sin_cos_series(s.get(), c.get(), x.get(), x.n(), prec());
}
}  // namespace

// The homogeneous part in exponential form a cosh(kt) + b sinh(kt) = cp e^{kt} + cm e^{-kt},
// cp = (a + b)/2, cm = (a - b)/2: on a bounded trajectory cp is small, so the growing exponential
// is multiplied by a small number and interval wrapping over long time cells stays small
// (cosh and sinh separately would cancel).
FlowSer flow(const Consts& c, const Ser& w, const Ser& phi, const Ser& t, int pdir) {
  const slong n = std::max(w.n(), std::max(phi.n(), t.n()));
  FlowSer F;
  Ser kt = c.k * t;
  Ser E(n), Ei(n);
  arb_poly_exp_series(E.get(), kt.get(), n, prec());
  Ser mkt = Ball(-1) * kt;
  arb_poly_exp_series(Ei.get(), mkt.get(), n, prec());
  const Ball half = Ball(1) / Ball(2);
  F.sh = half * (E - Ei);
  F.ch = half * (E + Ei);
  Ser s1, c1, s2, c2, s10, c10;
  sincos_ser(c.W1 * t + phi, s1, c1);
  sincos_ser(c.W2 * t, s2, c2);
  sincos_ser(phi, s10, c10);  // the forcing phase at t = 0
  // the forcing amplitudes as series (they move with e when pdir names tau_l or tau_r)
  Ser a1 = cst(c.a1, n), b2 = cst(c.b2, n), ck2 = cst(c.c_over_k2, n);
  if (pdir == 2) {
    a1.set_coeff(1, c.dA / c.D1);
    ck2.set_coeff(1, c.dA / c.k2);
  } else if (pdir == 3) {
    b2.set_coeff(1, c.dB / c.D2);
    ck2.set_coeff(1, -c.dB / c.k2);
  } else if (pdir == 4) {
    b2.set_coeff(1, c.dB_reset / c.D2);
    ck2.set_coeff(1, -c.dB_reset / c.k2);
  }
  const Ser minus_ck2 = Ball(-1) * ck2;
  // particular solution and its derivatives at t, and at 0
  Ser a1s1 = a1 * s1, b2s2 = b2 * s2;
  Ser p = minus_ck2 - a1s1 + b2s2;
  Ser dp = c.W2 * (b2 * c2) - c.W1 * (a1 * c1);
  Ser ddp = (c.W1 * c.W1) * a1s1 - (c.W2 * c.W2) * b2s2;
  Ser p0 = minus_ck2 - a1 * s10;
  Ser dp0 = c.W2 * b2 - c.W1 * (a1 * c10);
  Ser th0 = cst(c.theta0, n);
  if (pdir == 4) th0.set_coeff(1, Ball(-1));  // theta0 = -theta_reset
  Ser a = th0 - p0;
  Ser b = (Ball(1) / c.k) * (w - dp0);
  Ser cp = half * (a + b), cm = half * (a - b);
  Ser up = cp * E, dn = cm * Ei;
  Ser hom = up + dn;
  F.theta = hom + p;
  F.omega = c.k * (up - dn) + dp;
  F.alpha = c.k2 * hom + ddp;
  F.b = b;
  F.dp = dp;
  F.ddp = ddp;
  return F;
}

FlowAt flow_at(const Consts& c, const Ball& w, const Ball& t) {
  // scalar version of flow() (same formulas, no series overhead)
  Ball s1, c1, s2, c2, E;
  arb_exp(E.get(), (c.k * t).get(), prec());
  Ball Ei = Ball(1) / E;
  sin_cos(c.W1 * t + c.phi, s1, c1);
  sin_cos(c.W2 * t, s2, c2);
  Ball p = -c.c_over_k2 - c.a1 * s1 + c.b2 * s2;
  Ball dp = c.b2 * c.W2 * c2 - c.a1 * c.W1 * c1;
  Ball ddp = c.a1 * c.W1 * c.W1 * s1 - c.b2 * c.W2 * c.W2 * s2;
  Ball b = (w - c.dp0) / c.k;
  const Ball half = Ball(1) / Ball(2);
  Ball up = half * (c.a_hom + b) * E, dn = half * (c.a_hom - b) * Ei;
  Ball hom = up + dn;
  FlowAt F;
  F.theta = hom + p;
  F.omega = c.k * (up - dn) + dp;
  F.alpha = c.k2 * hom + ddp;
  return F;
}

// ------------------------------------------------------------------ the step proof

Ball cell_ball(double a, double b) {
  arf_t x, y;
  arf_init(x);
  arf_init(y);
  arf_set_d(x, a);
  arf_set_d(y, b);
  Ball r = Ball::hull(x, y);
  arf_clear(x);
  arf_clear(y);
  return r;
}

namespace {

/// omega over the cell (mean-value form around the exact midpoint, with the naive alpha).
Ball omega_cell(const Consts& c, const Ball& W, const Ball& cell, FlowAt* at_cell = nullptr, FlowAt* at_mid = nullptr) {
  Ball m = cell.mid();
  FlowAt fm = flow_at(c, W, m);
  FlowAt fc = flow_at(c, W, cell);
  if (at_cell) *at_cell = fc;
  if (at_mid) *at_mid = fm;
  Ball mv = fm.omega + fc.alpha * (cell - m), r;
  if (intersect(mv, fc.omega, r)) return r;
  return mv;
}

/// theta over the cell (mean-value form with the given omega enclosure on the cell).
Ball theta_cell(const Consts& c, const Ball& W, const Ball& cell, const Ball& om_cell) {
  Ball m = cell.mid();
  FlowAt fm = flow_at(c, W, m);
  return fm.theta + om_cell * (cell - m);
}

}  // namespace

namespace {

/// T(W) for a wide w ball W whose every w crosses theta_reset exactly once in the bracket T, with
/// omega < 0 there. theta(t; w) increases in w (w enters only through b = (w - p'(0))/k, with the
/// coefficient sinh(kt)/k > 0 for t > 0), so T(w) increases in w: theta(a; W.lo) > theta_reset
/// puts every T(w) after a, and theta(b; W.hi) < theta_reset puts every T(w) before b (theta
/// decreases in t on the bracket). a and b come from a few Newton steps on the midpoints at the
/// two ends of W, moved outward by the residual's radius; only the two sign tests prove anything.
/// Where a test fails, that end is found by bisection on the ball W (theta(t; W) > theta_reset for
/// every w means t < every T(w)).
Ball crossing_bracket(const Consts& c, const Ball& W, const Ball& T0) {
  arf_t x;
  arf_init(x);
  arb_get_lbound_arf(x, T0.get(), prec());
  const double tlo = arf_get_d(x, ARF_RND_CEIL);
  arb_get_ubound_arf(x, T0.get(), prec());
  const double thi = arf_get_d(x, ARF_RND_FLOOR);
  Ball ends[2];
  for (int side = 0; side < 2; ++side) {
    if (side == 0) arb_get_lbound_arf(x, W.get(), prec());
    else arb_get_ubound_arf(x, W.get(), prec());
    const Ball e = Ball::exact(x);
    double t = 0.5 * (tlo + thi);
    for (int it = 0; it < 12; ++it) {
      FlowAt F = flow_at(c, e, Ball::exact_d(t));
      const double om = F.omega.mid_d();
      if (!(om < 0)) break;
      const double dt = (F.theta - c.theta_reset).mid_d() / om;
      const double tn = std::min(std::max(t - dt, tlo), thi);
      const bool done = std::fabs(tn - t) <= 1e-15 * std::fabs(t);
      t = tn;
      if (done) break;
    }
    bool found = false;
    double step = std::fabs(t) * 0x1p-50;
    for (int tr = 0; tr < 4 && !found; ++tr) {
      FlowAt F = flow_at(c, e, Ball::exact_d(t));
      const Ball g = F.theta - c.theta_reset;
      const double om = std::fabs(F.omega.mid_d());
      const double d = om > 0 ? 2 * (std::fabs(g.mid_d()) + g.rad_d()) / om + step : 0;
      const double te = side == 0 ? std::max(t - d, tlo) : std::min(t + d, thi);
      const Ball ge = flow_at(c, e, Ball::exact_d(te)).theta - c.theta_reset;
      if (side == 0 ? ge.pos() : ge.neg()) {
        ends[side] = Ball::exact_d(te);
        found = true;
      }
      step *= 1024;
    }
    if (found) continue;
    // bisection on the ball W (14 halvings of the bracket, from its exact ends)
    arb_get_lbound_arf(x, T0.get(), prec());
    Ball a = Ball::exact(x);
    arb_get_ubound_arf(x, T0.get(), prec());
    Ball b = Ball::exact(x);
    for (int it = 0; it < 14; ++it) {
      Ball m = ((a + b) / Ball(2)).mid();
      Ball g = flow_at(c, W, m).theta - c.theta_reset;
      const bool out = side == 0 ? g.pos() : g.neg();
      if (side == 0) (out ? a : b) = m;
      else (out ? b : a) = m;
    }
    ends[side] = side == 0 ? a : b;
  }
  arf_clear(x);
  Ball T = union_of(ends[0], ends[1]), r;
  return intersect(T, T0, r) ? r : T0;
}

}  // namespace

StepProof prove_step(const Consts& c, const Ball& W, double t_max, bool freeze_window) {
  if (c.model == Model::ip_nonlinear) {
    NlOptions o;
    o.t_max = t_max;
    return nl_prove_step(c, W, o);
  }
  StepProof r;
  if (!W.finite()) {
    r.why = "w is not finite";
    return r;
  }
  double tA = 0, tP = 0;  // omega < 0 on [0, tA] for all w; theta > theta_reset on [0, tP]
  double h = 1.0 / 8;
  const double h_min = std::ldexp(1.0, -40), h_max = 1.0 / 4;
  Ball om_hull;  // hull of omega over [tP, tA] (cells after the last certain theta > theta_reset)
  bool have_hull = false;
  long evals = 0;
  // freeze probes already found without omega > 0 at this tA (the probes of a halved cell repeat
  // most of the previous ones)
  std::vector<double> no_probe;
  double probed_at = -1;
  while (tA < t_max && evals < 200000) {
    double tB = tA + h;
    Ball cell = cell_ball(tA, tB);
    FlowAt fc, fm;
    Ball om = omega_cell(c, W, cell, &fc, &fm);
    evals += 3;
    if (om.neg()) {
      Ball gB = flow_at(c, W, Ball::exact_d(tB)).theta - c.theta_reset;
      ++evals;
      have_hull = have_hull ? true : true;
      om_hull = (tP == tA) ? om : union_of(om_hull, om);
      if (gB.pos()) {
        tA = tP = tB;
        h = std::min(2 * h, h_max);
        continue;
      }
      tA = tB;
      if (!gB.neg()) continue;  // the crossings of the w ball are not all before tB yet
      // every w crosses in (tP, tB], omega < 0 (in om_hull) there: interval Newton on theta - theta_reset
      Ball T = cell_ball(tP, tB);
      // (a wide w ball goes straight to crossing_bracket: interval Newton over it stalls at once)
      for (int it = 0; it < 200 && W.rad_d() <= 1e-9; ++it) {
        Ball m = T.mid();
        Ball g = flow_at(c, W, m).theta - c.theta_reset;
        Ball d = om_hull, d2;
        Ball omT = omega_cell(c, W, T);
        if (omT.neg() && intersect(d, omT, d2)) d = d2;
        Ball N = m - g / d, Tn;
        if (!intersect(N, T, Tn)) {
          r.why = "internal: Newton image disjoint from the bracket";
          return r;
        }
        if (Tn.rad_d() < 0.9 * T.rad_d()) {
          T = Tn;
          continue;
        }
        // Newton stalled (omega over the bracket not tight): bisect on the sign of theta - theta_reset
        arf_t lo, hi;
        arf_init(lo);
        arf_init(hi);
        arb_get_lbound_arf(lo, T.get(), prec());
        arb_get_ubound_arf(hi, T.get(), prec());
        bool moved = true;
        if (g.pos()) T = union_of(m, Ball::exact(hi));       // every crossing is after m
        else if (g.neg()) T = union_of(Ball::exact(lo), m);  // every crossing is before m
        else moved = false;
        arf_clear(lo);
        arf_clear(hi);
        if (!moved) {
          T = Tn;
          break;
        }
      }
      if (T.rad_d() > 1e-9) T = crossing_bracket(c, W, T);
      Ball omT = omega_cell(c, W, T), tmp;
      if (intersect(omT, om_hull, tmp)) omT = tmp;
      if (!omT.neg()) {
        r.why = "omega(T) not proven < 0";
        return r;
      }
      r.status = StepStatus::step;
      r.T = T;
      r.omT = omT;
      r.why = "omega < 0 on [0, " + std::to_string(tB) + "], unique first crossing";
      return r;
    }
    // omega not certainly < 0 on the cell: a freeze (omega > 0 somewhere, theta > theta_reset up to there)?
    // (only for w < 0: then omega(0) = w < 0 and omega has a first zero before the probe)
    if (tP == tA && W.neg()) {
      double probes[8];
      int np = 0;
      if (probed_at != tA) no_probe.clear(), probed_at = tA;
      double om_m = fm.omega.mid_d(), al_m = fm.alpha.mid_d(), tm = cell.mid().mid_d();
      if (al_m > 0 && om_m < 0) {
        probes[np++] = tm - 1.05 * om_m / al_m;
        probes[np++] = tm - 2.0 * om_m / al_m;
      }
      for (double mult : {0.5, 1.0, 2.0, 4.0, 8.0}) probes[np++] = tA + h * mult;
      for (int ip = 0; ip < np; ++ip) {
        double ts = probes[ip];
        if (!(ts > tA) || !(ts <= tA + 1.0)) continue;
        if (std::find(no_probe.begin(), no_probe.end(), ts) != no_probe.end()) continue;
        FlowAt fs = flow_at(c, W, Ball::exact_d(ts));
        ++evals;
        if (!fs.omega.pos()) {
          no_probe.push_back(ts);
          continue;
        }
        Ball sub = cell_ball(tA, ts);
        FlowAt fsub = flow_at(c, W, sub);
        Ball omsub = fsub.omega;
        Ball th = theta_cell(c, W, sub, omsub), tmp;
        if (intersect(th, fsub.theta, tmp)) th = tmp;
        if (!(th - c.theta_reset).pos()) break;
        if (!freeze_window) {  // the freeze is proven; its first zero of omega lies in (tA, ts)
          r.status = StepStatus::freeze;
          r.t_freeze = sub;
          r.why = "omega < 0 on [0, " + std::to_string(tA) + "], omega(" + std::to_string(ts) +
                  ") > 0, theta > theta_reset on [0, " + std::to_string(ts) + "]";
          return r;
        }
        // tighten the window of the first zero of omega: the smallest probe with omega > 0 (bisection on
        // [tA, ts]), and omega < 0 proven on [tA, t'] for the largest t' found by bisection
        {
          double lo = tA, hi = ts;
          for (int it = 0; it < 40 && hi - lo > 1e-12; ++it) {
            double mid = 0.5 * (lo + hi);
            if (flow_at(c, W, Ball::exact_d(mid)).omega.pos()) hi = mid;
            else lo = mid;
          }
          ts = hi;
          double a = tA, b = ts;
          for (int it = 0; it < 40 && b - a > 1e-12; ++it) {
            double mid = 0.5 * (a + b);
            if (omega_cell(c, W, cell_ball(tA, mid)).neg()) a = mid;  // omega < 0 on [tA, mid]
            else b = mid;
          }
          tA = a;
          sub = cell_ball(tA, ts);
          fsub = flow_at(c, W, sub);
        }
        // the first zero of omega: interval Newton on omega over [tA, ts] when alpha > 0 there
        Ball Z = sub;
        if (fsub.alpha.pos()) {
          for (int it = 0; it < 80; ++it) {
            Ball zm = Z.mid();
            Ball om_z = flow_at(c, W, zm).omega;
            Ball al = flow_at(c, W, Z).alpha;
            Ball N = zm - om_z / al, Zn;
            if (!intersect(N, Z, Zn)) break;
            bool stalled = !(Zn.rad_d() < 0.9 * Z.rad_d());
            Z = Zn;
            if (stalled) break;
          }
        }
        r.status = StepStatus::freeze;
        r.t_freeze = Z;
        r.why = "omega < 0 on [0, " + std::to_string(tA) + "], omega(" + std::to_string(ts) +
                ") > 0, theta > theta_reset on [0, " + std::to_string(ts) + "]";
        return r;
      }
      // No probe proves a freeze of every w, and at the cell's midpoint no w has crossed yet while
      // omega over W (exact in w up to rounding: its w coefficient is cosh(kt) > 0) takes both
      // signs: some w of W freeze there, so no march proves a step for all of W (a finer cell
      // only creeps up to that point). The fastest speed W.lo decides: if it steps, W straddles
      // the freezing boundary (undecided now; the caller splits W, instead of halving the cell
      // down to h_min); if it freezes, every w of W freezes by the monotone-freeze lemma
      // (theta and omega increase in w: omega(t*; w) > 0 at W.lo's first zero t*, with theta above
      // theta_reset up to t*, so omega(.; w) has its first zero in (0, t*)). Where the caller wants
      // a tight freeze window, or W.lo is undecided, the march goes on.
      if (W.rad_d() > 0 && W.neg() && fm.omega.has_zero() && (fm.theta - c.theta_reset).pos()) {
        arf_t x;
        arf_init(x);
        arb_get_lbound_arf(x, W.get(), prec());
        const StepProof lo = prove_step(c, Ball::exact(x), t_max, false);
        arf_clear(x);
        if (lo.status == StepStatus::step) {
          r.why = "the w ball straddles the freezing boundary: omega over it takes both signs at t = " + std::to_string(tm) +
                  " before any w crosses, and its lower end steps";
          return r;
        }
        if (lo.status == StepStatus::freeze && !freeze_window) {
          r.status = StepStatus::freeze;
          r.t_freeze = union_of(Ball(0), lo.t_freeze);  // every w's first zero of omega: in (0, t*]
          r.why = "the lower end of the w ball freezes (" + lo.why + "); every w above it freezes (monotone-freeze lemma)";
          return r;
        }
        if (lo.status != StepStatus::step && lo.status != StepStatus::freeze) {
          r.why = "the lower end of the w ball is undecided (" + lo.why + ")";
          return r;
        }
      }
      // A point w whose omega enclosure at the point time tm contains 0 before any crossing: at
      // exact parameters that enclosure is a few ulps wide (w sits on the freezing boundary to
      // the working precision); over a parameter box it is the box's spread (some parameters
      // freeze there). Finer cells only creep towards tm, so the march stops: undecided, the
      // caller splits W or the box.
      if (W.rad_d() == 0 && W.neg() && fm.omega.has_zero() && (fm.theta - c.theta_reset).pos()) {
        r.why = "omega takes both signs at t = " + std::to_string(tm) + " before any crossing (on the freezing boundary, or a parameter box straddling it)";
        return r;
      }
    }
    if (h * 0.5 >= h_min) {
      h *= 0.5;
      continue;
    }
    r.why = "cannot decide near t = " + std::to_string(tA) + " (omega may vanish while theta may cross)";
    return r;
  }
  r.why = "no decision before t_max";
  return r;
}

Jet step_jet(const Consts& c, const Ball& W, const StepProof& sp, slong n, int dir) {
  if (c.model == Model::ip_nonlinear) return nl_step_jet(c, W, n, dir);
  Ser w(W, n), ph(c.phi, n);
  if (dir == 1) ph.set_coeff(1, Ball(1));
  else if (dir == 0) w.set_coeff(1, Ball(1));
  const int pdir = dir >= 2 ? dir : 0;
  // the crossing level and cos(theta_h) as series (they move along theta_reset)
  Ser level(c.theta_reset, n), cth(c.cos_th, n);
  if (dir == 4 && n > 1) {
    level.set_coeff(1, Ball(1));
    cth.set_coeff(1, c.dcos_reset);
  }
  Ser T(sp.T, n);
  for (slong j = 1; j < n; ++j) {
    FlowSer F = flow(c, w, ph, T, pdir);
    Ball R = (F.theta - level).coeff(j);
    T.set_coeff(j, -R / sp.omT);
  }
  FlowSer F = flow(c, w, ph, T, pdir);
  // omega(T(e)): its constant term is also enclosed by the proof's omT
  Ball o0 = F.omega.coeff(0), tmp;
  if (intersect(o0, sp.omT, tmp)) F.omega.set_coeff(0, tmp);
  Jet J;
  J.T = T;
  J.f = cth * F.omega;
  // f' = cos_th [cosh(kT) + alpha T'], T' = -sinh(kT)/(k omega); with the exponential form the
  // numerator k omega cosh - alpha sinh is exactly k^2 b + k p'(T) cosh(kT) - p''(T) sinh(kT)
  // (the homogeneous parts cancel identically), which avoids the cancellation of two large terms.
  Ser num = c.k2 * F.b + c.k * (F.dp * F.ch) - F.ddp * F.sh;
  J.fp = cth * (num / (c.k * F.omega));
  return J;
}

bool boxed_params(const Params& q) {
  return q.phi.rad_d() > 0 || q.tau_l.rad_d() > 0 || q.tau_r.rad_d() > 0 || q.theta_reset.rad_d() > 0;
}

Params box_centre(const Params& q) {
  Params c = q;
  c.phi = q.phi.mid();
  c.tau_l = q.tau_l.mid();
  c.tau_r = q.tau_r.mid();
  c.theta_reset = q.theta_reset.mid();
  if (q.theta_h_from_reset) c.theta_h = Ball(-2) * c.theta_reset;
  return c;
}

ParamTerms param_mv_terms(const Params& q, const Params& qc, const Consts& cb, const Ball& W, const StepProof& sb) {
  ParamTerms s{Ball(0), Ball(0)};
  const std::pair<Ball Params::*, int> dirs[] = {
      {&Params::phi, 1}, {&Params::tau_l, 2}, {&Params::tau_r, 3}, {&Params::theta_reset, 4}};
  for (const auto& [f, dir] : dirs)
    if ((q.*f).rad_d() > 0) {
      const Jet J = step_jet(cb, W, sb, 2, dir);
      const Ball d = q.*f - qc.*f;
      s.f += J.f.coeff(1) * d;
      s.fp += J.fp.coeff(1) * d;
    }
  return s;
}

StepProof refine_point(const Consts& c, const Ball& m, const StepProof& sp) {
  if (c.model == Model::ip_nonlinear) return nl_prove_step(c, m);
  StepProof r;
  Ball T = sp.T;
  for (int it = 0; it < 80; ++it) {
    Ball tm = T.mid();
    Ball g = flow_at(c, m, tm).theta - c.theta_reset;
    Ball N = tm - g / sp.omT, Tn;
    if (!intersect(N, T, Tn)) {
      r.why = "internal: point Newton image disjoint from the bracket";
      return r;
    }
    bool stalled = !(Tn.rad_d() < 0.9 * T.rad_d());
    T = Tn;
    if (stalled) break;
  }
  Ball omT = omega_cell(c, m, T), tmp;
  if (intersect(omT, sp.omT, tmp)) omT = tmp;
  if (!omT.neg()) {
    r.why = "omega(T) not proven < 0 at the point";
    return r;
  }
  r.status = StepStatus::step;
  r.T = T;
  r.omT = omT;
  r.why = sp.why;
  return r;
}

StepBox step_box(const Consts& c, const Ball& W, bool tight, bool derivs, bool freeze_window) {
  if (c.model == Model::ip_nonlinear) return nl_step_box(c, W);  // always tight, always with derivatives
  StepBox b;
  StepProof sp = prove_step(c, W, 30.0, freeze_window);
  b.status = sp.status;
  b.why = sp.why;
  if (sp.status == StepStatus::freeze) {
    b.t_freeze = sp.t_freeze;
    return b;
  }
  if (sp.status != StepStatus::step) return b;
  const bool point = W.rad_d() == 0;
  const bool mv = tight && !point;
  Jet J = step_jet(c, W, sp, (mv && derivs) ? 3 : 2);
  b.T = sp.T;
  b.omT = sp.omT;
  b.f = J.f.coeff(0);
  b.df = J.fp.coeff(0);
  b.dT = J.T.coeff(1);
  if (mv && derivs) {
    b.d2f = Ball(2) * J.f.coeff(2);
    b.has_d2f = true;
  }
  if (!mv) return b;
  Ball m = W.mid();
  StepProof sm = refine_point(c, m, sp);
  if (sm.status != StepStatus::step) return b;
  Ball dW = W - m, tmp;
  // mean-value forms: f(W) in f(m) + f'(W)(W - m); f'(W) in f'(m) + f''(W)(W - m), f'' = 2 f_2
  Ball fm = c.cos_th * sm.omT;
  Ball f_mv = fm + J.fp.coeff(0) * dW;
  if (intersect(f_mv, b.f, tmp)) b.f = tmp;
  Ball T_mv = sm.T + J.T.coeff(1) * dW;
  if (intersect(T_mv, b.T, tmp)) b.T = tmp;
  if (!derivs) return b;
  Jet Jm = step_jet(c, m, sm, 2);
  Ball df_mv = Jm.fp.coeff(0) + Ball(2) * J.f.coeff(2) * dW;
  Ball df_mv2 = Jm.fp.coeff(0) + J.fp.coeff(1) * dW;  // fp's first coefficient is f'' too
  if (intersect(df_mv, b.df, tmp)) b.df = tmp;
  if (intersect(df_mv2, b.df, tmp)) b.df = tmp;
  Ball dT_mv = Jm.T.coeff(1) + Ball(2) * J.T.coeff(2) * dW;
  if (intersect(dT_mv, b.dT, tmp)) b.dT = tmp;
  return b;
}

void tighten_by_ends(const Consts& c, const Ball& lo, const Ball& hi, StepBox& b) {
  if (c.model == Model::ip_nonlinear || b.status != StepStatus::step) return;
  const bool f_mono = b.df.pos() || b.df.neg();
  const bool df_mono = b.has_d2f && (b.d2f.pos() || b.d2f.neg());
  if (!f_mono && !df_mono) return;
  StepProof sp;
  sp.status = StepStatus::step;
  sp.T = b.T;
  sp.omT = b.omT;
  Ball fe[2], dfe[2];
  for (int side = 0; side < 2; ++side) {
    const Ball& e = side == 0 ? lo : hi;
    const StepProof se = refine_point(c, e, sp);
    if (se.status != StepStatus::step) return;
    fe[side] = c.cos_th * se.omT;
    if (df_mono) dfe[side] = step_jet(c, e, se, 2).fp.coeff(0);
  }
  Ball t;
  if (f_mono && intersect(union_of(fe[0], fe[1]), b.f, t)) b.f = t;
  if (df_mono && intersect(union_of(dfe[0], dfe[1]), b.df, t)) b.df = t;
}

bool step_tiling(const Consts& c, const std::vector<double>& x, std::vector<StepBox>& out) {
  const size_t n = x.size() < 2 ? 0 : x.size() - 1;
  out.assign(n, StepBox{});
  if (n == 0 || c.model == Model::ip_nonlinear) return false;
  for (size_t k = 0; k < n; ++k)
    if (!(x[k] < x[k + 1])) return false;
  const StepProof su = prove_step(c, cell_ball(x.front(), x.back()), 30.0, false);
  if (su.status != StepStatus::step) return false;
  // the tile points' steps: T, f = cos_th omega(T), f' (Newton inside the march's bracket)
  struct Pt {
    bool ok = false;
    Ball T, f, df;
  };
  std::vector<Pt> pt(n + 1);
  for (size_t k = 0; k <= n; ++k) {
    const Ball e = Ball::exact_d(x[k]);
    // interval Newton on theta(t; e) - theta_reset in the march's bracket, with omega over the
    // bracket as the derivative (the march's enclosure first, then the point's over the current
    // bracket: quadratic), until the bracket is 2^-80 (relative) or stops shrinking
    StepProof se;
    {
      Ball T = su.T, d = su.omT;
      bool ok = true;
      for (int it = 0; it < 40; ++it) {
        if (it >= 2) {
          Ball dn = omega_cell(c, e, T), t;
          if (dn.neg() && intersect(dn, su.omT, t)) d = t;
        }
        const Ball m = T.mid();
        const Ball N = m - (flow_at(c, e, m).theta - c.theta_reset) / d;
        Ball Tn;
        if (!intersect(N, T, Tn)) {
          ok = false;
          break;
        }
        const bool stalled = !(Tn.rad_d() < 0.9 * T.rad_d());
        T = Tn;
        if (stalled || T.rad_d() < 0x1p-80 * std::fabs(T.mid_d())) break;
      }
      if (!ok) continue;
      Ball om = omega_cell(c, e, T), t;
      if (intersect(om, su.omT, t)) om = t;
      if (!om.neg()) continue;
      se.status = StepStatus::step;
      se.T = T;
      se.omT = om;
    }
    pt[k].ok = true;
    pt[k].T = se.T;
    pt[k].f = c.cos_th * se.omT;
    pt[k].df = step_jet(c, e, se, 2).fp.coeff(0);
  }
  for (size_t k = 0; k < n; ++k) {
    StepBox& b = out[k];
    if (!pt[k].ok || !pt[k + 1].ok) {
      b.why = "no point step at a tile point";
      continue;
    }
    const Ball W = cell_ball(x[k], x[k + 1]);
    StepProof sp;
    sp.status = StepStatus::step;
    sp.T = union_of(pt[k].T, pt[k + 1].T);  // T increases in w
    Ball om = omega_cell(c, W, sp.T), t;
    if (intersect(om, su.omT, t)) om = t;
    if (!om.neg()) {
      b.why = "omega(T) over the piece not proven < 0";
      continue;
    }
    sp.omT = om;
    const Jet J = step_jet(c, W, sp, 3);
    const Ball d2f = Ball(2) * J.f.coeff(2);
    const Ball& df = J.fp.coeff(0);
    if (!(df.pos() || df.neg()) || !(d2f.pos() || d2f.neg())) {
      b.why = "f' or f'' not of one sign on the piece";
      continue;
    }
    b.status = StepStatus::step;
    b.T = sp.T;
    b.omT = om;
    b.f = union_of(pt[k].f, pt[k + 1].f);
    if (intersect(b.f, J.f.coeff(0), t)) b.f = t;
    b.df = union_of(pt[k].df, pt[k + 1].df);
    if (intersect(b.df, df, t)) b.df = t;
    b.dT = J.T.coeff(1);
    b.d2f = d2f;
    b.has_d2f = true;
    b.why = su.why;
  }
  return true;
}

bool omega_negative_on(const Consts& c, const Ball& W, double a, double b) {
  if (c.model == Model::ip_nonlinear) return false;  // closed form only: nothing is claimed
  double t = a, h = std::min(1.0 / 64, b - a);
  long cells = 0;
  while (t < b) {
    if (++cells > 200000) return false;
    const double tb = std::min(b, t + h);
    if (omega_cell(c, W, cell_ball(t, tb)).neg()) {
      t = tb;
      h *= 2;
      continue;
    }
    if (h < std::ldexp(1.0, -24)) return false;
    h *= 0.5;
  }
  return true;
}

namespace {

/// omega and theta over W x the time cell (mean-value forms, intersected with the direct ones).
void flow_on_cell(const Consts& c, const Ball& W, const Ball& cell, Ball& om, Ball& th) {
  FlowAt fc;
  om = omega_cell(c, W, cell, &fc);
  th = theta_cell(c, W, cell, om);
  Ball tmp;
  if (intersect(th, fc.theta, tmp)) th = tmp;
}

/// k sub-balls covering the ball W (for tests that fail on the whole of W).
std::vector<Ball> sub_balls(const Ball& W, int k) {
  // the ends rounded outward (floor / ceiling): the sub-balls cover W (ARF_RND_DOWN / UP round
  // towards / away from zero, which for w < 0 cut a sliver off the lower end)
  std::vector<Ball> sub;
  const double da = W.lo_d(), db = W.hi_d();
  for (int i = 0; i < k; ++i) {
    const double u = i == 0 ? da : da + (db - da) * i / k, v = i + 1 == k ? db : da + (db - da) * (i + 1) / k;
    sub.push_back(cell_ball(u, v));
  }
  return sub;
}

/// At time s every w of W has crossed theta_reset (theta(s) < theta_reset) or has omega(s) > 0 (a
/// zero of omega before s, with theta > theta_reset up to it unless it crossed before); with
/// `split` the test may hold on each of the sub-balls `sub` instead of on W.
bool settled_at(const Consts& c, const Ball& W, const std::vector<Ball>& sub, double s, bool split) {
  const FlowAt F = flow_at(c, W, Ball::exact_d(s));
  if ((F.theta - c.theta_reset).neg() || F.omega.pos()) return true;
  if (!split) return false;
  for (const Ball& q : sub) {
    const FlowAt G = flow_at(c, q, Ball::exact_d(s));
    if (!(G.theta - c.theta_reset).neg() && !G.omega.pos()) return false;
  }
  return true;
}
}  // namespace

StraddleBox straddle_box(const Consts& c, const Ball& W, double t_max) {
  StraddleBox sb;
  if (c.model == Model::ip_nonlinear) {
    sb.why = "straddle_box: closed-form (small-angle) model only";
    return sb;
  }
  if (!W.neg()) {
    sb.why = "w not certainly < 0";
    return sb;
  }
  const double h_max = 1.0 / 16, h_min = std::ldexp(1.0, -16), h_cross = std::ldexp(1.0, -12);
  double t = 0, h = 1.0 / 64;
  bool any = false;
  arf_t lo, hi, x;
  arf_init(lo);
  arf_init(hi);
  arf_init(x);
  const std::vector<Ball> sub = sub_balls(W, 16);  // for the end test (each must have crossed or frozen)
  auto settled = [&](double s, bool split) { return settled_at(c, W, sub, s, split); };
  long cells = 0;
  while (true) {
    if (t >= t_max || ++cells > 400000) {
      sb.why = "the ball is not settled (crossed or frozen) by t = " + std::to_string(t);
      break;
    }
    const double tb = t + h;
    const Ball cell = cell_ball(t, tb);
    Ball om, th;
    flow_on_cell(c, W, cell, om, th);
    const Ball g = th - c.theta_reset;
    if (!g.pos() && !om.pos()) {  // a crossing with omega <= 0 (a step) is possible in the cell
      if (h > h_cross) {  // finer cells where a crossing is possible: the hull of their omega is the image
        h *= 0.5;
        continue;
      }
      if (!om.neg()) {
        if (h > h_min) {  // omega near 0 at a possible crossing: finer cells
          h *= 0.5;
          continue;
        }
        sb.why = "a crossing with omega of both signs at t in [" + std::to_string(t) + ", " + std::to_string(tb) + "]";
        break;
      }
      arb_get_lbound_arf(x, om.get(), prec());
      if (!any || arf_cmp(x, lo) < 0) arf_set(lo, x);
      arb_get_ubound_arf(x, om.get(), prec());
      if (!any || arf_cmp(x, hi) > 0) arf_set(hi, x);
      any = true;
    } else {
      h = std::min(2 * h, h_max);
    }
    t = tb;
    if (settled(tb, cells % 8 == 0)) {
      sb.ok = true;
      sb.all_freeze = !any;
      if (any) {
        sb.f = c.cos_th * Ball::hull(lo, hi);
        if (!sb.f.neg()) {
          sb.ok = false;
          sb.why = "image not certainly < 0";
        }
      }
      break;
    }
  }
  arf_clear(lo);
  arf_clear(hi);
  arf_clear(x);
  return sb;
}

CrossingImages crossing_images(const Consts& c, const Ball& W, double f_tol, double t_max) {
  CrossingImages ci;
  if (c.model == Model::ip_nonlinear) {
    ci.why = "crossing_images: closed-form (small-angle) model only";
    return ci;
  }
  if (!W.neg()) {
    ci.why = "w not certainly < 0";
    return ci;
  }
  const double h_max = 1.0 / 16, h_min = std::ldexp(1.0, -20);
  const Ball half = Ball(1) / Ball(2);
  // w_c and Omega at the series t0 + e (length 2): value and t-derivative
  auto curve = [&](const Ball& t0, Ball& wc, Ball& dwc, Ball& Om, Ball& dOm) {
    Ser t(t0, 2);
    t.set_coeff(1, Ball(1));
    Ser kt = c.k * t, E(2), Ei(2);
    arb_poly_exp_series(E.get(), kt.get(), 2, prec());
    Ser mkt = Ball(-1) * kt;
    arb_poly_exp_series(Ei.get(), mkt.get(), 2, prec());
    Ser sh = half * (E - Ei), ch = half * (E + Ei);
    Ser s1, c1, s2, c2;
    sincos_ser(c.W1 * t + cst(c.phi, 2), s1, c1);
    sincos_ser(c.W2 * t, s2, c2);
    Ser p = Ball(-1) * cst(c.c_over_k2, 2) - c.a1 * s1 + c.b2 * s2;
    Ser dp = (c.b2 * c.W2) * c2 - (c.a1 * c.W1) * c1;
    Ser gap = cst(c.theta_reset, 2) - p;
    Ser w = cst(c.dp0, 2) + c.k * ((gap - c.a_hom * ch) / sh);
    Ser om = dp + c.k * ((ch * gap - cst(c.a_hom, 2)) / sh);
    wc = w.coeff(0);
    dwc = w.coeff(1);
    Om = om.coeff(0);
    dOm = om.coeff(1);
  };
  std::vector<std::pair<double, double>> out;
  auto record = [&](const Ball& Om, double t0, double t1) {
    const double lo = Om.lo_d(), hi = std::min(Om.hi_d(), 0.0);
    if (!std::isfinite(lo)) {
      ci.why = "Omega not finite on the cell [" + std::to_string(t0) + ", " + std::to_string(t1) + "]";
      return false;
    }
    const Ball img = c.cos_th * cell_ball(lo, hi);
    out.push_back({img.lo_d(), img.hi_d()});
    return true;
  };
  // For t >= te: coth(kt) in [1, coth(k te)], 1/sinh(kt) in [0, 1/sinh(k te)], and with P >=
  // |theta_reset - p(t)| = |theta_reset + c/k^2 + a1 sin(W1 t + phi) - b2 sin(W2 t)| the crossing
  // speed w_c(t) lies in p'(0) - k a [1, coth(k te)] + k [-P, P] / sinh(k te). When that misses W,
  // no w of W crosses after te (a stepping w is w_c(T)): the cells up to te hold every image.
  const Ball Pmax = abs(c.theta_reset + c.c_over_k2) + abs(c.a1) + abs(c.b2);
  auto hyp = [&](double te, Ball& coth_r, Ball& ish_r) {
    Ball E, kte = c.k * Ball::exact_d(te);
    arb_exp(E.get(), kte.get(), prec());
    const Ball Ei = Ball(1) / E, sh = half * (E - Ei), ch = half * (E + Ei);
    coth_r = union_of(Ball(1), ch / sh);
    ish_r = union_of(Ball(0), Ball(1) / sh);
  };
  double te = 4;
  bool tail_meets = false;
  for (;;) {
    Ball cr, ir, tmp;
    hyp(te, cr, ir);
    const Ball tail = c.dp0 - c.k * c.a_hom * cr + c.k * union_of(-Pmax, Pmax) * ir;
    if (!intersect(tail, W, tmp)) break;
    if (2 * te > std::min(8.0, t_max)) {
      tail_meets = true;
      break;
    }
    te *= 2;
  }
  // [0, te]: time cells
  double t = 0, h = 1.0 / 64;
  while (t < te) {
    if (++ci.cells > 400000) {
      ci.why = "cell limit reached";
      return ci;
    }
    const double tb = std::min(t + h, te);
    const Ball cell = cell_ball(t, tb);
    Ball om, th, tmp;
    flow_on_cell(c, W, cell, om, th);
    bool keep = !(th - c.theta_reset).pos() && !om.pos();
    if (keep && t > 0) {
      const Ball m = cell.mid();
      Ball wm, dwm, Omm, dOmm, wC, dwC, OmC, dOmC;
      curve(m, wm, dwm, Omm, dOmm);
      curve(cell, wC, dwC, OmC, dOmC);
      Ball wcell = wm + dwC * (cell - m), Ocell = Omm + dOmC * (cell - m);
      if (intersect(wcell, wC, tmp)) wcell = tmp;
      if (intersect(Ocell, OmC, tmp)) Ocell = tmp;
      if (!intersect(wcell, W, tmp) || Ocell.pos()) keep = false;
      else if (2 * Ocell.rad_d() > f_tol && Ocell.rad_d() > 2 * Omm.rad_d() && h > h_min) {
        // halved only while the cell's time width dominates (the parameter box's spread stays)
        h *= 0.5;
        continue;
      } else if (!record(Ocell, t, tb)) {
        return ci;
      }
    } else if (keep) {  // the first cell, t = 0 (w_c is singular there): no crossing may start at 0
      h *= 0.5;
      if (h < h_min) {
        ci.why = "a crossing is not excluded near t = 0";
        return ci;
      }
      continue;
    }
    if (!keep) h = std::min(2 * h, h_max);
    t = tb;
  }
  if (tail_meets) {
    // Speeds of W may cross after te (they linger near the bounded solution). With f1 = f2, p is
    // periodic with period Pd = 2 pi / W1, and t >= te is s + n Pd with s in [te, te + Pd]: p(t) =
    // p(s), p'(t) = p'(s), and coth, 1/sinh as above. Each phase cell S gives the crossing speeds
    // w_c in p'(0) + k (theta_reset - p(S)) [0, 1/sinh(k te)] - k a [1, coth(k te)] and their
    // Omega in p'(S) + k [1, coth(k te)] (theta_reset - p(S)) - k a [0, 1/sinh(k te)].
    if (!arb_equal(c.W1.get(), c.W2.get())) {
      ci.why = "speeds of the ball may cross after t = " + std::to_string(te) + " (the tail meets it) and f1 != f2 (no period)";
      return ci;
    }
    Ball cr, ir;
    hyp(te, cr, ir);
    const double s_hi = (Ball::exact_d(te) + Ball(2) * pi_ball() / c.W1).hi_d();
    auto at = [&](const Ball& S, Ball& wc, Ball& Om) {
      Ball s1, c1, s2, c2;
      sin_cos(c.W1 * S + c.phi, s1, c1);
      sin_cos(c.W2 * S, s2, c2);
      const Ball p = -c.c_over_k2 - c.a1 * s1 + c.b2 * s2, dp = c.b2 * c.W2 * c2 - c.a1 * c.W1 * c1;
      const Ball gap = c.theta_reset - p;
      wc = c.dp0 + c.k * gap * ir - c.k * c.a_hom * cr;
      Om = dp + c.k * cr * gap - c.k * c.a_hom * ir;
    };
    double s = te, hs = 1.0 / 64;
    while (s < s_hi) {
      if (++ci.cells > 400000) {
        ci.why = "cell limit reached in the tail";
        return ci;
      }
      const double sb = std::min(s + hs, s_hi);
      const Ball S = cell_ball(s, sb);
      Ball wc, Om, wm, Omm, tmp;
      at(S, wc, Om);
      if (!intersect(wc, W, tmp) || Om.pos()) {
        hs = std::min(2 * hs, h_max);
        s = sb;
        continue;
      }
      at(S.mid(), wm, Omm);
      if (2 * Om.rad_d() > f_tol && Om.rad_d() > 2 * Omm.rad_d() && hs > h_min) {
        hs *= 0.5;
        continue;
      }
      if (!record(Om, s, sb)) return ci;
      s = sb;
    }
  }
  std::sort(out.begin(), out.end());
  for (auto& iv : out) {
    if (!ci.f.empty() && iv.first <= ci.f.back().second) ci.f.back().second = std::max(ci.f.back().second, iv.second);
    else ci.f.push_back(iv);
  }
  if (!ci.f.empty() && !(ci.f.back().second < 0)) {
    ci.why = "image not certainly < 0";
    return ci;
  }
  ci.ok = true;
  return ci;
}

}  // namespace fogcheck
