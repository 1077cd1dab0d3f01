#include "fog/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fog/io.hpp"
#include "../model/first_crossing.hpp"

namespace fog::dyn {

// ------------------------------------------------------------------------------------------
// Parameters
// ------------------------------------------------------------------------------------------

Param parse_param(const std::string& s0) {
  std::string s = s0;
  std::replace(s.begin(), s.end(), '-', '_');
  if (s == "tau_l") return Param::tau_l;
  if (s == "tau_r") return Param::tau_r;
  if (s == "phi") return Param::phi;
  if (s == "theta_reset") return Param::theta_reset;
  if (s == "g") return Param::g;
  if (s == "l") return Param::l;
  if (s == "m") return Param::m;
  if (s == "f1") return Param::f1;
  if (s == "f2") return Param::f2;
  throw ParamError("param", "one of {tau_l, tau_r, phi, theta_reset, g, l, m, f1, f2}", s0);
}

std::string to_string(Param q) {
  switch (q) {
    case Param::tau_l: return "tau_l";
    case Param::tau_r: return "tau_r";
    case Param::phi: return "phi";
    case Param::theta_reset: return "theta_reset";
    case Param::g: return "g";
    case Param::l: return "l";
    case Param::m: return "m";
    case Param::f1: return "f1";
    case Param::f2: return "f2";
  }
  return "?";
}

std::string param_units(Param q) {
  switch (q) {
    case Param::tau_l: return "N m";
    case Param::tau_r: return "N";
    case Param::phi: return "rad";
    case Param::theta_reset: return "rad";
    case Param::g: return "m/s^2";
    case Param::l: return "m";
    case Param::m: return "kg";
    case Param::f1:
    case Param::f2: return "Hz";
  }
  return "";
}

void set_param(IPParams& p, Param q, double x) {
  Value v = Value::from_double(x);
  switch (q) {
    case Param::tau_l: p.tau_l = v; break;
    case Param::tau_r: p.tau_r = v; break;
    case Param::phi: p.phi = v; break;
    case Param::theta_reset: p.theta_reset = v; break;
    case Param::g: p.g = v; break;
    case Param::l: p.l = v; break;
    case Param::m: p.m = v; break;
    case Param::f1: p.f1 = v; break;
    case Param::f2: p.f2 = v; break;
  }
}

double get_param(const IPParams& p, Param q) {
  switch (q) {
    case Param::tau_l: return p.tau_l.approx();
    case Param::tau_r: return p.tau_r.approx();
    case Param::phi: return p.phi.approx();
    case Param::theta_reset: return p.theta_reset.approx();
    case Param::g: return p.g.approx();
    case Param::l: return p.l.approx();
    case Param::m: return p.m.approx();
    case Param::f1: return p.f1.approx();
    case Param::f2: return p.f2.approx();
  }
  return 0;
}

// ------------------------------------------------------------------------------------------
// Tabulated stepper
// ------------------------------------------------------------------------------------------

std::string to_string(Stepper s) { return s == Stepper::tabulated ? "tabulated" : "reference"; }
Stepper parse_stepper(const std::string& s) {
  if (s == "tabulated") return Stepper::tabulated;
  if (s == "reference") return Stepper::reference;
  throw ParamError("stepper", "one of {tabulated, reference}", s);
}

TabulatedStepper::TabulatedStepper(const IPConstants<double>& c, const StepOptions& opt)
    : c_(c), opt_(opt), inverses_(c_, opt_.h) {
  detail::ClosedFormFlow f(c_);
  a1_ = f.a1;
  b2_ = f.b2;
  pconst_ = f.pconst;
  a_ = f.a;
  dp0_ = f.dp0;
  n_cells_ = static_cast<int>(std::ceil(opt_.t_max / opt_.h));
  rows_.reserve(64);
  base_sin_phi_ = std::sin(c_.phi);
  base_cos_phi_ = std::cos(c_.phi);
}

const TabulatedStepper::Row& TabulatedStepper::row(int i) {
  while (static_cast<int>(rows_.size()) <= i) {
    double t = static_cast<double>(rows_.size()) * opt_.h;
    Row r;
    Math<double>::sinhcosh(c_.k * t, r.sh, r.ch);
    double s1 = std::sin(c_.W1 * t + c_.phi), c1 = std::cos(c_.W1 * t + c_.phi);
    double s2 = std::sin(c_.W2 * t), c2 = std::cos(c_.W2 * t);
    double W1 = c_.W1, W2 = c_.W2;
    r.p = pconst_ - a1_ * s1 + b2_ * s2;
    r.dp = -a1_ * W1 * c1 + b2_ * W2 * c2;
    r.ddp = a1_ * W1 * W1 * s1 - b2_ * W2 * W2 * s2;
    r.dddp = a1_ * W1 * W1 * W1 * c1 - b2_ * W2 * W2 * W2 * c2;
    rows_.push_back(r);
  }
  return rows_[static_cast<size_t>(i)];
}

StepResult TabulatedStepper::step(double w) {
  // the table holds the closed-form (small-angle) flow; another stance equation is stepped by
  // fog::step, which dispatches on the model
  if (opt_.model != StepModel::small_angle) return fog::step(c_, w, opt_);
  check_initial_velocity(w);
  detail::ClosedFormFlow f(c_, a1_, b2_, pconst_, a_, dp0_);
  f.set_velocity(w);
  // cell ends from the table: theta(t_i; w) = a ch_i + b(w) sh_i + p_i and its derivatives
  const double a = a_, b = f.b, k = c_.k, k2 = c_.k2;
  auto cell = [&](int i) {
    const Row& q = row(i);
    double hom = a * q.ch + b * q.sh, dhom = k * (a * q.sh + b * q.ch);
    return detail::FlowPoint{hom + q.p, dhom + q.dp, k2 * hom + q.ddp, k2 * dhom + q.dddp};
  };
  return detail::first_crossing(f, cell, opt_, n_cells_);
}

ForcingScale forcing_scale(const IPParams& p) {
  IPParams u = p;
  u.tau_l = Value("1");
  u.tau_r = Value("1");
  auto c = ip_constants<double>(u);
  return ForcingScale{c.A, c.B};
}

void TabulatedStepper::grow_basis(int i) {
  while (static_cast<int>(basis_.size()) <= i)
    basis_.push_back(detail::basis_row(c_, static_cast<double>(basis_.size()) * opt_.h));
}

void TabulatedStepper::grow_to(double t) { grow_basis(std::min(n_cells_, static_cast<int>(t * inverses_.h + 0.5) + 1)); }

void TabulatedStepper::phase_sincos(double phi, double& s, double& c) const {
  // a phase jittered around the base phase (|d| <= 0.5): sin, cos by the addition theorems and
  // small_sincos(d) (to an ulp or two, no libm call), else by libm
  const double d = phi - c_.phi;
  if (std::fabs(d) <= 0.5) {
    double sd, cd;
    detail::small_sincos(d, sd, cd);
    s = base_sin_phi_ * cd + base_cos_phi_ * sd;
    c = base_cos_phi_ * cd - base_sin_phi_ * sd;
  } else {
    s = std::sin(phi);
    c = std::cos(phi);
  }
}

void TabulatedStepper::check_forcing(double w, const StepForcing& q) {
  // one test on the path every step takes; the calls below only throw (and name what is wrong)
  if (std::isfinite(w) && w < 0 && std::isfinite(q.phi) && std::isfinite(q.A) && std::isfinite(q.B)) [[likely]]
    return;
  check_initial_velocity(w);
  if (!std::isfinite(q.phi)) throw ParamError("phi", "finite", fmt_double(q.phi));
  if (!std::isfinite(q.A)) throw ParamError("tau_l", "finite", fmt_double(q.A));
  if (!std::isfinite(q.B)) throw ParamError("tau_r", "finite", fmt_double(q.B));
}

StepResult TabulatedStepper::step(double w, const StepForcing& q) {
  check_forcing(w, q);
  if (basis_.empty() || q.phi != last_phi_) {
    last_phi_ = q.phi;
    phase_sincos(q.phi, sin_phi_, cos_phi_);
  }
  grow_basis(0);
  detail::BasisFlow f(c_, basis_, opt_.h, inverses_, sin_phi_, cos_phi_, q.A, q.B);
  f.set_velocity(w);
  auto cell = [&](int i) {
    if (i >= static_cast<int>(basis_.size())) grow_basis(i);
    return f.cell(i);
  };
  // a speed whose omega provably stays < 0: one crossing, found without the walk
  {
    StepResult r;
    auto grow = [&](double t) { grow_to(t); };
    if (detail::monotone_crossing(f, opt_.t_max, opt_.max_newton, grow, r)) return r;
  }
  // Skip blocks of 16, then 4 cells that are provably quiet for the walk (same decisions, same
  // result as visiting every cell; BasisFlow::quiet_block). Once a block of 4 is not quiet the
  // walk is near an event: the remaining cells are visited one by one.
  bool skipping = true;
  auto skip = [&](int& j, detail::FlowPoint& prev) {
    if (!skipping) return false;
    bool moved = false;
    for (int m : {16, 4}) {
      while (j + m < n_cells_) {
        detail::FlowPoint e = cell(j + m);
        if (!f.quiet_block(prev, e, basis_[static_cast<size_t>(j)], basis_[static_cast<size_t>(j + m)], m * opt_.h)) break;
        j += m;
        prev = e;
        moved = true;
      }
    }
    skipping = false;
    return moved;
  };
  return detail::first_crossing(f, cell, opt_, n_cells_, skip);
}

void TabulatedStepper::step2(const double w[2], const StepForcing q[2], StepResult out[2], bool derivs) {
  check_forcing(w[0], q[0]);
  check_forcing(w[1], q[1]);
  grow_basis(0);
  double sp[2], cp[2];
  phase_sincos(q[0].phi, sp[0], cp[0]);
  phase_sincos(q[1].phi, sp[1], cp[1]);
  detail::BasisFlow f0(c_, basis_, opt_.h, inverses_, sp[0], cp[0], q[0].A, q[0].B);
  detail::BasisFlow f1(c_, basis_, opt_.h, inverses_, sp[1], cp[1], q[1].A, q[1].B);
  f0.set_velocity(w[0]);
  f1.set_velocity(w[1]);
  auto grow = [&](double t) { grow_to(t); };
  // the two searches, one iteration of each in turn (independent: their latencies overlap; a
  // generic n-lane loop measured slower than this unrolled pair, and 4 lanes slower than 2);
  // state 0 = searching, 1 = found, -1 = the walk of step(w, q) decides
  detail::MonotoneSearch m0, m1;
  int s0 = detail::monotone_start(f0, opt_.t_max, m0) ? 0 : -1;
  int s1 = detail::monotone_start(f1, opt_.t_max, m1) ? 0 : -1;
  StepResult r0, r1;
  while (s0 == 0 || s1 == 0) {
    if (s0 == 0) s0 = detail::monotone_iterate(f0, opt_.t_max, opt_.max_newton, grow, m0, r0, derivs);
    if (s1 == 0) s1 = detail::monotone_iterate(f1, opt_.t_max, opt_.max_newton, grow, m1, r1, derivs);
  }
  out[0] = s0 > 0 ? r0 : step(w[0], q[0]);
  out[1] = s1 > 0 ? r1 : step(w[1], q[1]);
}

// ------------------------------------------------------------------------------------------
// Orbit diagram
// ------------------------------------------------------------------------------------------

std::string to_string(Regime r) {
  switch (r) {
    case Regime::periodic: return "periodic";
    case Regime::chaotic: return "chaotic";
    case Regime::undetected: return "undetected";
    case Regime::freezing: return "freezing";
    case Regime::no_event: return "no_event";
  }
  return "?";
}

int Attractor::first_kept_step() const {
  if (regime == Regime::freezing || regime == Regime::no_event) return steps_taken;
  return steps_taken - static_cast<int>(points.size()) + 1;
}

void DiagramOptions::validate() const {
  check_initial_velocity(w0, "w0");
  if (iterations < 1 || iterations > 100000000) throw ParamError("iterations", "[1, 1e8]", std::to_string(iterations));
  if (keep < 1 || keep > iterations)
    throw ParamError("keep", "[1, iterations = " + std::to_string(iterations) + "]", std::to_string(keep));
  if (max_period < 1 || 2 * max_period > keep)
    throw ParamError("max-period", "[1, keep/2 = " + std::to_string(keep / 2) + "]", std::to_string(max_period));
  if (!(period_tol > 0 && period_tol < 1)) throw ParamError("period-tol", "(0, 1)", fmt_double(period_tol));
  if (lyap_steps < 1 || lyap_steps > iterations)
    throw ParamError("lyap-steps", "[1, iterations]", std::to_string(lyap_steps));
  if (!std::isfinite(lyap_chaos_min)) throw ParamError("lyap-chaos-min", "finite", "non-finite");
  check_step_options(step);
}

int detect_period(const std::vector<double>& w, int max_period, double tol, double* residual, int* best_period) {
  const int L = static_cast<int>(w.size());
  double best = std::numeric_limits<double>::infinity();
  int bestp = 0;
  for (int p = 1; p <= max_period && 2 * p <= L; ++p) {
    double r = 0;
    for (int i = 0; i + p < L; ++i) r = std::max(r, std::fabs(w[i + p] - w[i]) / (1.0 + std::fabs(w[i])));
    if (r < best) {
      best = r;
      bestp = p;
    }
    if (r <= tol) {
      if (residual) *residual = r;
      if (best_period) *best_period = p;
      return p;
    }
  }
  if (residual) *residual = std::isfinite(best) ? best : 0.0;
  if (best_period) *best_period = bestp;
  return 0;
}

Attractor attractor(const IPConstants<double>& c, const DiagramOptions& opt) {
  Attractor a;
  std::vector<double> w;
  w.reserve(opt.keep);
  a.times.reserve(opt.keep);
  double lsum = 0;
  int lcount = 0;
  double x = opt.w0;
  const int n = opt.iterations;
  const int keep_from = n - opt.keep + 1;  // iterates w_k, k >= keep_from, are kept (w_n is the last)
  const int lyap_from = n - opt.lyap_steps;
  TabulatedStepper st(c, opt.step);
  for (int i = 0; i < n; ++i) {
    StepResult r = opt.stepper == Stepper::tabulated ? st.step(x) : step(c, x, opt.step);
    if (r.root_iteration_limit) a.root_iteration_limit = true;
    if (r.status != StepStatus::step) {
      a.steps_taken = i;
      a.points = {x};
      a.times.clear();
      if (r.status == StepStatus::freeze) {
        a.period = -1;
        a.freeze_step = i + 1;
        a.regime = Regime::freezing;
      } else {
        a.period = 0;
        a.regime = Regime::no_event;
      }
      return a;
    }
    if (i >= lyap_from) {
      lsum += std::log(std::max(std::fabs(r.df_dw), 1e-300));
      ++lcount;
    }
    x = r.w_next;
    if (i + 1 >= keep_from) {
      w.push_back(x);
      a.times.push_back(r.T);
    }
    if (!(x < 0)) {  // cannot happen for cos(theta_h) > 0; treat as a freeze
      a.steps_taken = i + 1;
      a.points = {x};
      a.times.clear();
      a.period = -1;
      a.freeze_step = i + 2;
      a.regime = Regime::freezing;
      return a;
    }
  }
  a.steps_taken = n;
  a.lyapunov = lcount ? lsum / lcount : 0.0;
  a.lyapunov_defined = lcount > 0;
  a.period = detect_period(w, opt.max_period, opt.period_tol, &a.residual, &a.best_period);
  a.points = std::move(w);
  if (a.period > 0)
    a.regime = Regime::periodic;
  else
    a.regime = (a.lyapunov > opt.lyap_chaos_min) ? Regime::chaotic : Regime::undetected;
  return a;
}

std::vector<RegimeRun> regime_runs(const std::vector<double>& q, const std::vector<Attractor>& a) {
  std::vector<RegimeRun> runs;
  for (size_t i = 0; i < q.size() && i < a.size(); ++i) {
    if (runs.empty() || runs.back().regime != a[i].regime) {
      runs.push_back({a[i].regime, q[i], q[i], 0, a[i].period, a[i].period});
    }
    RegimeRun& r = runs.back();
    r.to = q[i];
    ++r.count;
    r.min_period = std::min(r.min_period, a[i].period);
    r.max_period = std::max(r.max_period, a[i].period);
  }
  return runs;
}

// ------------------------------------------------------------------------------------------
// Map iterates
// ------------------------------------------------------------------------------------------

ParamJet make_param_jet(const IPParams& p, Param q) {
  using D = Dual<double>;
  IPRaw<D> raw = ip_raw<D>(p);
  switch (q) {
    case Param::tau_l: raw.tau_l.d = 1; break;
    case Param::tau_r: raw.tau_r.d = 1; break;
    case Param::phi: raw.phi.d = 1; break;
    case Param::theta_reset:
      raw.theta_reset.d = 1;
      if (p.hip_rule != HipAngleRule::fixed) raw.theta_h = -(raw.theta_reset + raw.theta_reset);
      break;
    case Param::g: raw.g.d = 1; break;
    case Param::l: raw.l.d = 1; break;
    case Param::m: raw.m.d = 1; break;
    case Param::f1: raw.f1.d = 1; break;
    case Param::f2: raw.f2.d = 1; break;
  }
  return {q, ip_constants(raw)};
}

double step_dparam(const ParamJet& j, double w, double T) {
  using D = Dual<double>;
  MapJet<D> mj = ip_map_jet(j.cd, D(w), D(T));
  double omega = mj.at_T.omega.v, alpha = mj.at_T.alpha.v;
  // theta(T(q); q) = theta_reset(q)  =>  dT/dq = -(d_q theta - d_q theta_reset) / omega(T)
  double dT = -(mj.at_T.theta.d - j.cd.theta_reset.d) / omega;
  return mj.f.d + j.cd.cos_th.v * alpha * dT;
}

Iterate map_iterate(TabulatedStepper& st, double w, int n, const ParamJet* jet) {
  Iterate it;
  it.orbit.reserve(n + 1);
  it.orbit.push_back(w);
  double x = w, dx = 1, dq = 0;
  for (int i = 0; i < n; ++i) {
    if (!(x < 0)) {
      it.freeze_at = i + 1;
      return it;
    }
    StepResult r = st.step(x);
    if (r.status == StepStatus::freeze) {
      it.freeze_at = i + 1;
      return it;
    }
    if (r.status != StepStatus::step) {
      it.no_event = true;
      return it;
    }
    if (jet) dq = r.df_dw * dq + step_dparam(*jet, x, r.T);
    dx *= r.df_dw;
    x = r.w_next;
    it.orbit.push_back(x);
  }
  it.defined = true;
  it.x = x;
  it.dx = dx;
  it.dq = dq;
  return it;
}

Iterate map_iterate(const IPConstants<double>& c, double w, int n, const StepOptions& so, const ParamJet* jet) {
  TabulatedStepper st(c, so);
  return map_iterate(st, w, n, jet);
}

namespace {

int least_period(TabulatedStepper& st, double w, int n) {
  Iterate it = map_iterate(st, w, n);
  if (!it.defined) return n;
  for (int p = 1; p < n; ++p)
    if (n % p == 0 && std::fabs(it.orbit[p] - w) <= 1e-7 * (1 + std::fabs(w))) return p;
  return n;
}

// Root of g(w) = f^n(w) - w in [a, b] with g(a) g(b) <= 0 (Illinois regula falsi, bisection
// safeguarded). Returns false if f^n is undefined somewhere on the way or the limit is a jump.
bool refine_root(TabulatedStepper& st, int n, double a, double ga, double b, double gb, double& root) {
  if (ga == 0) {
    root = a;
    return true;
  }
  if (gb == 0) {
    root = b;
    return true;
  }
  int side = 0;
  for (int it = 0; it < 200; ++it) {
    double m = (a * gb - b * ga) / (gb - ga);
    if (!(m > a && m < b) || it % 3 == 2) m = 0.5 * (a + b);
    Iterate e = map_iterate(st, m, n);
    if (!e.defined) return false;
    double gm = e.x - m;
    if (gm == 0) {
      root = m;
      return true;
    }
    if ((gm > 0) == (ga > 0)) {
      a = m;
      ga = gm;
      if (side == -1) gb *= 0.5;
      side = -1;
    } else {
      b = m;
      gb = gm;
      if (side == 1) ga *= 0.5;
      side = 1;
    }
    if (b - a <= 4e-16 * std::fabs(a)) break;
  }
  root = (std::fabs(ga) < std::fabs(gb)) ? a : b;
  Iterate e = map_iterate(st, root, n);
  if (!e.defined) return false;
  // a continuous sign change ends with a tiny residual; a jump of f^n does not
  return std::fabs(e.x - root) <= 1e-9 * (1 + std::fabs(root));
}

}  // namespace

std::vector<Crossing> diagonal_crossings(const IPConstants<double>& c, int n, const std::vector<double>& w_grid,
                                         const StepOptions& so) {
  std::vector<Crossing> out;
  const size_t N = w_grid.size();
  std::vector<double> g(N, 0);
  std::vector<char> def(N, 0);
  TabulatedStepper st(c, so);
  for (size_t i = 0; i < N; ++i) {
    if (!(w_grid[i] < 0)) continue;
    Iterate e = map_iterate(st, w_grid[i], n);
    if (e.defined) {
      def[i] = 1;
      g[i] = e.x - w_grid[i];
    }
  }
  for (size_t i = 0; i + 1 < N; ++i) {
    if (!def[i] || !def[i + 1]) continue;
    bool change = (g[i] == 0) || (g[i] < 0) != (g[i + 1] < 0);
    if (!change || g[i + 1] == 0) continue;  // a zero at i+1 is handled as the left end of the next pair
    double a = w_grid[i], b = w_grid[i + 1], ga = g[i], gb = g[i + 1];
    if (a > b) {
      std::swap(a, b);
      std::swap(ga, gb);
    }
    double r;
    if (!refine_root(st, n, a, ga, b, gb, r)) continue;
    Iterate e = map_iterate(st, r, n);
    Crossing x;
    x.n = n;
    x.w = r;
    x.multiplier = e.dx;
    x.stable = std::fabs(e.dx) < 1;
    x.residual = std::fabs(e.x - r);
    x.min_period = least_period(st, r, n);
    out.push_back(x);
  }
  std::sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) { return a.w < b.w; });
  return out;
}

// ------------------------------------------------------------------------------------------
// Continuation
// ------------------------------------------------------------------------------------------

std::string to_string(EventType e) {
  switch (e) {
    case EventType::fold: return "fold";
    case EventType::flip: return "flip";
    case EventType::end_box: return "end_box";
    case EventType::end_undefined: return "end_undefined";
    case EventType::end_closed: return "end_closed";
    case EventType::end_max_points: return "end_max_points";
    case EventType::end_no_convergence: return "end_no_convergence";
  }
  return "?";
}

void ContinuationOptions::validate() const {
  if (n < 1 || n > 64) throw ParamError("n", "[1, 64]", std::to_string(n));
  if (!(q_max > q_min)) throw ParamError("q-max", "> q-min = " + fmt_double(q_min), fmt_double(q_max));
  if (!(x_max > x_min) || !(x_max < 0)) throw ParamError("x-max", "(x-min, 0)", fmt_double(x_max));
  if (seed_q < 1 || seed_q > 10000) throw ParamError("seed-q", "[1, 10000]", std::to_string(seed_q));
  if (seed_x < 2 || seed_x > 1000000) throw ParamError("seed-x", "[2, 1e6]", std::to_string(seed_x));
  if (!(ds_min > 0 && ds_min <= ds && ds <= ds_max && ds_max <= 0.5))
    throw ParamError("ds", "0 < ds-min <= ds <= ds-max <= 0.5", fmt_double(ds));
  if (max_points < 2 || max_points > 10000000) throw ParamError("max-points", "[2, 1e7]", std::to_string(max_points));
  if (max_newton < 1 || max_newton > 100) throw ParamError("max-newton", "[1, 100]", std::to_string(max_newton));
  if (!(tol > 0 && tol < 1e-3)) throw ParamError("tol", "(0, 1e-3)", fmt_double(tol));
}

namespace {

struct Tracer {
  const IPParams& base;
  const ContinuationOptions& o;
  double Lq, Lx;

  struct Eval {
    bool defined = false;
    double F = 0, a = 0, b = 0;  // scaled residual and its gradient (d/ds_q, d/ds_x)
    double mult = 0;
  };
  Tracer(const IPParams& p, const ContinuationOptions& opt) : base(p), o(opt) {
    Lq = o.q_max - o.q_min;
    Lx = o.x_max - o.x_min;
  }
  double q_of(double sq) const { return o.q_min + sq * Lq; }
  double x_of(double sx) const { return o.x_min + sx * Lx; }

  Eval eval(double sq, double sx) const {
    Eval e;
    double q = q_of(sq), x = x_of(sx);
    if (!(x < 0) || !std::isfinite(q)) return e;
    IPParams p = base;
    set_param(p, o.q, q);
    try {
      p.validate();
    } catch (const ParamError&) {
      return e;
    }
    auto c = ip_constants<double>(p);
    Iterate it;
    if (o.step.model == StepModel::small_angle) {
      ParamJet j = make_param_jet(p, o.q);
      it = map_iterate(c, x, o.n, o.step, &j);
    } else {
      // the integrated stance equation has no closed-form parameter jet: d f^n / d q by a central
      // difference of f^n in q (h = 1e-6 (1 + |q|): truncation ~1e-12, rounding ~1e-10, enough
      // for the predictor and the corrector's Jacobian; the residual itself is exact)
      it = map_iterate(c, x, o.n, o.step);
      if (!it.defined) return e;
      const double h = 1e-6 * (1 + std::fabs(q));
      double fq[2];
      for (int k = 0; k < 2; ++k) {
        IPParams ph = base;
        set_param(ph, o.q, q + (k == 0 ? h : -h));
        try {
          ph.validate();
        } catch (const ParamError&) {
          return e;
        }
        Iterate ik = map_iterate(ip_constants<double>(ph), x, o.n, o.step);
        if (!ik.defined) return e;
        fq[k] = ik.x;
      }
      it.dq = (fq[0] - fq[1]) / (2 * h);
    }
    if (!it.defined) return e;
    e.defined = true;
    e.F = (it.x - x) / Lx;
    e.a = it.dq * Lq / Lx;
    e.b = it.dx - 1.0;
    e.mult = it.dx;
    return e;
  }

  int min_period(double q, double x) const {
    IPParams p = base;
    set_param(p, o.q, q);
    TabulatedStepper st(ip_constants<double>(p), o.step);
    return least_period(st, x, o.n);
  }

  CurvePoint point(double sq, double sx, double mult) const {
    CurvePoint cp;
    cp.q = q_of(sq);
    cp.x = x_of(sx);
    cp.multiplier = mult;
    cp.stable = std::fabs(mult) < 1;
    cp.min_period = min_period(cp.q, cp.x);
    return cp;
  }

  // Traces from a converged point (sq, sx) in direction dir; appends points after the seed.
  void trace(double sq, double sx, const Eval& e0, int dir, std::vector<CurvePoint>& pts,
             std::vector<CurveEvent>& ev) const {
    auto tangent = [](const Eval& e, double& tq, double& tx) {
      double nrm = std::hypot(e.a, e.b);
      tq = -e.b / nrm;
      tx = e.a / nrm;
    };
    double tq, tx;
    tangent(e0, tq, tx);
    tq *= dir;
    tx *= dir;
    double uq = sq, ux = sx, mult = e0.mult;
    const double sq0 = sq, sx0 = sx;
    double ds = o.ds;
    EventType last_fail = EventType::end_no_convergence;
    int count = 0;
    while (true) {
      if (count >= o.max_points) {
        ev.push_back({EventType::end_max_points, q_of(uq), x_of(ux), mult});
        return;
      }
      double pq = uq + ds * tq, px = ux + ds * tx;
      double vq = pq, vx = px;
      bool ok = false;
      Eval e;
      int iters = 0;
      for (int k = 0; k < o.max_newton; ++k) {
        e = eval(vq, vx);
        ++iters;
        if (!e.defined) {
          last_fail = EventType::end_undefined;
          break;
        }
        double r1 = e.F, r2 = tq * (vq - uq) + tx * (vx - ux) - ds;
        double det = e.a * tx - e.b * tq;
        if (!(std::fabs(det) > 1e-300)) {
          last_fail = EventType::end_no_convergence;
          break;
        }
        double dq = (r1 * tx - e.b * r2) / det;
        double dx = (e.a * r2 - r1 * tq) / det;
        vq -= dq;
        vx -= dx;
        if (std::hypot(dq, dx) < 1e-12 && std::fabs(e.F) * Lx < o.tol) {
          e = eval(vq, vx);
          ok = e.defined && std::fabs(e.F) * Lx < 10 * o.tol;
          if (!ok) last_fail = e.defined ? EventType::end_no_convergence : EventType::end_undefined;
          break;
        }
        if (std::hypot(vq - pq, vx - px) > 0.5 * ds) {  // drifting to another branch
          last_fail = EventType::end_no_convergence;
          break;
        }
      }
      double nq = 0, nx = 0;
      if (ok) {
        tangent(e, nq, nx);
        if (nq * tq + nx * tx < 0) {
          nq = -nq;
          nx = -nx;
        }
        if (nq * tq + nx * tx < 0.95) ok = false;  // turning too fast: smaller step
        else last_fail = EventType::end_no_convergence;
      }
      if (!ok) {
        ds *= 0.5;
        if (ds < o.ds_min) {
          ev.push_back({last_fail, q_of(uq), x_of(ux), mult});
          return;
        }
        continue;
      }
      // events between (uq, ux) and (vq, vx)
      if ((tq > 0) != (nq > 0) && tq != 0 && nq != 0) {
        double s = tq / (tq - nq);
        ev.push_back({EventType::fold, q_of(uq + s * (vq - uq)), x_of(ux + s * (vx - ux)), mult + s * (e.mult - mult)});
      }
      if ((mult + 1) * (e.mult + 1) < 0) {
        double s = (mult + 1) / (mult - e.mult);
        ev.push_back({EventType::flip, q_of(uq + s * (vq - uq)), x_of(ux + s * (vx - ux)), -1.0});
      }
      const double slack = 1e-9;
      if (vq < -slack || vq > 1 + slack || vx < -slack || vx > 1 + slack) {
        ev.push_back({EventType::end_box, q_of(uq), x_of(ux), mult});
        return;
      }
      uq = vq;
      ux = vx;
      tq = nq;
      tx = nx;
      mult = e.mult;
      pts.push_back(point(uq, ux, mult));
      ++count;
      if (count > 10 && std::hypot(uq - sq0, ux - sx0) < 0.75 * ds) {
        ev.push_back({EventType::end_closed, q_of(uq), x_of(ux), mult});
        return;
      }
      if (iters <= 3) ds = std::min(ds * 1.5, o.ds_max);
    }
  }
};

}  // namespace

ContinuationResult continue_fixed_points(const IPParams& base, const ContinuationOptions& o) {
  o.validate();
  ContinuationResult res;
  Tracer tr(base, o);
  // 1) seeds: sign changes of f^n(x) - x along x at a few parameter values
  std::vector<std::pair<double, double>> seeds;  // scaled (sq, sx)
  std::vector<double> xs(o.seed_x);
  for (int i = 0; i < o.seed_x; ++i) xs[i] = o.x_min + (o.x_max - o.x_min) * i / (o.seed_x - 1);
  for (int k = 0; k < o.seed_q; ++k) {
    double sq = (o.seed_q == 1) ? 0.5 : static_cast<double>(k) / (o.seed_q - 1);
    IPParams p = base;
    set_param(p, o.q, tr.q_of(sq));
    try {
      p.validate();
    } catch (const ParamError&) {
      continue;
    }
    auto c = ip_constants<double>(p);
    for (const Crossing& x : diagonal_crossings(c, o.n, xs, o.step)) seeds.push_back({sq, (x.w - o.x_min) / tr.Lx});
  }
  res.seeds = static_cast<long>(seeds.size());
  // 2) continuation from every seed not already on a traced curve
  for (auto [sq, sx] : seeds) {
    bool covered = false;
    for (const Curve& cv : res.curves) {
      for (const CurvePoint& p : cv.points) {
        double dq = (p.q - tr.q_of(sq)) / tr.Lq, dx = (p.x - tr.x_of(sx)) / tr.Lx;
        if (std::hypot(dq, dx) < 2 * o.ds_max) {
          covered = true;
          break;
        }
      }
      if (covered) break;
    }
    if (covered) {
      ++res.seeds_on_curves;
      continue;
    }
    Tracer::Eval e0 = tr.eval(sq, sx);
    if (!e0.defined) continue;
    std::vector<CurvePoint> fwd, bwd;
    std::vector<CurveEvent> efwd, ebwd;
    tr.trace(sq, sx, e0, +1, fwd, efwd);
    bool closed = !efwd.empty() && efwd.back().type == EventType::end_closed;
    if (!closed) tr.trace(sq, sx, e0, -1, bwd, ebwd);
    Curve cv;
    for (auto it = bwd.rbegin(); it != bwd.rend(); ++it) cv.points.push_back(*it);
    cv.points.push_back(tr.point(sq, sx, e0.mult));
    for (auto& p : fwd) cv.points.push_back(p);
    for (auto it = ebwd.rbegin(); it != ebwd.rend(); ++it) cv.events.push_back(*it);
    for (auto& e : efwd) cv.events.push_back(e);
    res.curves.push_back(std::move(cv));
  }
  return res;
}

}  // namespace fog::dyn
