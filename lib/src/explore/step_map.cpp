#include "fog/step_map.hpp"

#include "fog/io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fog {

std::string to_string(StepStatus s) {
  switch (s) {
    case StepStatus::step: return "step";
    case StepStatus::freeze: return "freeze";
    case StepStatus::no_event: return "no_event";
  }
  return "?";
}
std::string to_string(OrbitEnd e) {
  switch (e) {
    case OrbitEnd::completed: return "completed";
    case OrbitEnd::freeze: return "freeze";
    case OrbitEnd::no_event: return "no_event";
  }
  return "?";
}

void check_initial_velocity(double w, const char* name) {
  if (!std::isfinite(w) || !(w < 0.0))
    throw ParamError(name, "finite and < 0 rad/s (walking forward)", std::isfinite(w) ? fmt_double(w) : "non-finite");
}

namespace {

// Direct evaluation of theta, omega, alpha = omega', jerk = omega'' at time t.
struct Point {
  double theta, omega, alpha, jerk;
};

struct Segment {
  const IPConstants<double>& c;
  double a, b, a1, b2, pconst;
  Segment(const IPConstants<double>& cst, double theta0, double omega0) : c(cst) {
    a1 = c.A / c.D1;
    b2 = c.B / c.D2;
    pconst = -c.c / c.k2;
    double s1 = std::sin(c.phi), c1 = std::cos(c.phi);
    double p0 = pconst - a1 * s1;                 // sin(0) = 0
    double dp0 = -a1 * c.W1 * c1 + b2 * c.W2;     // cos(0) = 1
    a = theta0 - p0;
    b = (omega0 - dp0) / c.k;
  }
  Point at(double t) const {
    double sh, ch;
    Math<double>::sinhcosh(c.k * t, sh, ch);
    double s1 = std::sin(c.W1 * t + c.phi), c1 = std::cos(c.W1 * t + c.phi);
    double s2 = std::sin(c.W2 * t), c2 = std::cos(c.W2 * t);
    return from(sh, ch, s1, c1, s2, c2);
  }
  Point from(double sh, double ch, double s1, double c1, double s2, double c2) const {
    double hom = a * ch + b * sh;
    double dhom = c.k * (a * sh + b * ch);
    double W1 = c.W1, W2 = c.W2;
    Point p;
    p.theta = hom + pconst - a1 * s1 + b2 * s2;
    p.omega = dhom - a1 * W1 * c1 + b2 * W2 * c2;
    p.alpha = c.k2 * hom + a1 * W1 * W1 * s1 - b2 * W2 * W2 * s2;
    p.jerk = c.k2 * dhom + a1 * W1 * W1 * W1 * c1 - b2 * W2 * W2 * W2 * c2;
    return p;
  }
};

// Bracketed Newton: g(lo) and g(hi) have opposite signs (or one is 0); returns a root in [lo, hi].
template <class F>
double polish(F&& g_dg, double lo, double hi, double glo, int max_it, int& evals, bool& limit) {
  if (glo == 0.0) return lo;
  const double eps = std::numeric_limits<double>::epsilon();
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < max_it; ++it) {
    double g, dg;
    g_dg(x, g, dg);
    ++evals;
    if (g == 0.0) return x;
    if ((g > 0) == (glo > 0)) lo = x; else hi = x;
    double xn = (dg != 0.0 && std::isfinite(dg)) ? x - g / dg : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (std::fabs(xn - x) <= 2 * eps * std::fabs(x) || hi - lo <= 4 * eps * std::fabs(x)) return xn;
    x = xn;
  }
  limit = true;
  return 0.5 * (lo + hi);
}

}  // namespace

StepResult step(const IPConstants<double>& c, double w, const StepOptions& opt) {
  check_initial_velocity(w);
  StepResult r;
  const double th_r = c.theta_reset;
  Segment seg(c, -th_r, w);

  auto theta_fn = [&](double t, double& g, double& dg) {
    Point p = seg.at(t);
    g = p.theta - th_r;
    dg = p.omega;
  };
  auto omega_fn = [&](double t, double& g, double& dg) {
    Point p = seg.at(t);
    g = p.omega;
    dg = p.alpha;
  };
  auto alpha_fn = [&](double t, double& g, double& dg) {
    Point p = seg.at(t);
    g = p.alpha;
    dg = p.jerk;
  };

  const double h = opt.h;
  const int n_cells = static_cast<int>(std::ceil(opt.t_max / h));
  // incremental rotation / growth factors over one cell
  const double eh = std::exp(c.k * h), ehi = 1.0 / eh;
  const double sW1 = std::sin(c.W1 * h), cW1 = std::cos(c.W1 * h);
  const double sW2 = std::sin(c.W2 * h), cW2 = std::cos(c.W2 * h);
  double E = 1.0, Ei = 1.0;
  double s1 = std::sin(c.phi), c1 = std::cos(c.phi), s2 = 0.0, c2 = 1.0;
  Point prev = seg.from(0.0, 1.0, s1, c1, s2, c2);
  double t_prev = 0.0;

  for (int i = 1; i <= n_cells; ++i) {
    double t = i * h;
    Point cur;
    if ((i & 15) == 0) {
      cur = seg.at(t);  // resynchronise the recurrences
      E = std::exp(c.k * t);
      Ei = 1.0 / E;
      s1 = std::sin(c.W1 * t + c.phi);
      c1 = std::cos(c.W1 * t + c.phi);
      s2 = std::sin(c.W2 * t);
      c2 = std::cos(c.W2 * t);
    } else {
      E *= eh;
      Ei *= ehi;
      double ns1 = s1 * cW1 + c1 * sW1, nc1 = c1 * cW1 - s1 * sW1;
      double ns2 = s2 * cW2 + c2 * sW2, nc2 = c2 * cW2 - s2 * sW2;
      s1 = ns1; c1 = nc1; s2 = ns2; c2 = nc2;
      cur = seg.from(0.5 * (E - Ei), 0.5 * (E + Ei), s1, c1, s2, c2);
    }
    if (!std::isfinite(cur.theta) || !std::isfinite(cur.omega) || !std::isfinite(cur.alpha)) {
      r.status = StepStatus::no_event;  // overflow of exp(k t): horizon too long for these parameters
      r.overflow = true;
      return r;
    }

    // Split the cell at an interior maximum of omega (alpha from + to -), so that omega is
    // monotone on each piece; a maximum >= 0 inside the cell is a freeze without a sign change
    // of omega at the cell ends.
    double pieces[3] = {t_prev, t, t};
    int np = 1;
    // Only worth locating when the tangent-line bound on the maximum (exact upper bound when
    // omega is concave on the cell, which it is near such a maximum) does not exclude 0.
    bool interior_max = prev.alpha > 0 && cur.alpha < 0;
    if (interior_max) {
      double tl = (cur.omega - prev.omega + prev.alpha * t_prev - cur.alpha * t) / (prev.alpha - cur.alpha);
      double bound = prev.omega + prev.alpha * (tl - t_prev);
      interior_max = !(bound < 0.0);
    }
    if (interior_max) {
      double tm = polish(alpha_fn, t_prev, t, prev.alpha, opt.max_newton, r.evaluations, r.root_iteration_limit);
      pieces[1] = tm;
      pieces[2] = t;
      np = 2;
    }
    Point left = prev;
    for (int k = 0; k < np; ++k) {
      double lo = pieces[k], hi = pieces[k + 1];
      Point right = (k + 1 == np) ? cur : seg.at(hi);
      double t_end = hi;
      bool freezes = false;
      if (right.omega >= 0.0) {
        // omega monotone on [lo, hi] and changes sign: unique root t_z
        t_end = polish(omega_fn, lo, hi, left.omega, opt.max_newton, r.evaluations, r.root_iteration_limit);
        freezes = true;
      }
      Point end = freezes ? seg.at(t_end) : right;
      if (end.theta <= th_r) {
        // theta strictly decreasing on [lo, t_end] (omega < 0 there): unique first crossing
        double T = polish(theta_fn, lo, t_end, left.theta - th_r, opt.max_newton, r.evaluations,
                          r.root_iteration_limit);
        // f, T', f' by the implicit-function formulas of ip_map_jet, from one evaluation at T
        Point pT = seg.at(T);
        double shT, chT;
        Math<double>::sinhcosh(c.k * T, shT, chT);
        ++r.evaluations;
        r.status = StepStatus::step;
        r.T = T;
        r.w_next = pT.omega * c.cos_th;
        r.dT_dw = -shT / (c.k * pT.omega);
        r.df_dw = c.cos_th * (chT + pT.alpha * r.dT_dw);
        return r;
      }
      if (freezes) {
        r.status = StepStatus::freeze;
        r.t_freeze = t_end;
        r.theta_freeze = end.theta;
        return r;
      }
      left = right;
    }
    prev = cur;
    t_prev = t;
  }
  r.status = StepStatus::no_event;
  return r;
}

double Orbit::walking_time() const {
  double s = 0;
  for (double t : T) s += t;
  return s;
}

Orbit iterate(const IPConstants<double>& c, double w0, int n, const StepOptions& opt) {
  check_initial_velocity(w0, "w0");
  Orbit o;
  o.w.reserve(n + 1);
  o.w.push_back(w0);
  double w = w0;
  for (int i = 0; i < n; ++i) {
    StepResult r = step(c, w, opt);
    if (r.status == StepStatus::freeze) {
      o.end = OrbitEnd::freeze;
      o.t_freeze = r.t_freeze;
      return o;
    }
    if (r.status != StepStatus::step) {
      o.end = OrbitEnd::no_event;
      return o;
    }
    o.T.push_back(r.T);
    o.df_dw.push_back(r.df_dw);
    w = r.w_next;
    o.w.push_back(w);
    if (!(w < 0.0)) {  // cannot happen for cos(theta_h) > 0, guard anyway
      o.end = OrbitEnd::freeze;
      o.t_freeze = 0;
      return o;
    }
  }
  return o;
}

}  // namespace fog
