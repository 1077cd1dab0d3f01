// Shooting solvers for the IP and biped boundary value problems; see fog/bvp.hpp for the method.
#include "fog/bvp.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "fog/io.hpp"
#include "fog/simulate.hpp"

namespace fog {

std::string to_string(BvpStatus s) {
  switch (s) {
    case BvpStatus::converged: return "converged";
    case BvpStatus::max_iterations: return "max_iterations";
    case BvpStatus::singular_jacobian: return "singular_jacobian";
    case BvpStatus::line_search_failed: return "line_search_failed";
    case BvpStatus::evaluation_failed: return "evaluation_failed";
    case BvpStatus::no_solution: return "no_solution";
    case BvpStatus::strike_inside: return "strike_inside";
  }
  return "?";
}

std::string to_string(HybridStatus s) {
  switch (s) {
    case HybridStatus::ok: return "ok";
    case HybridStatus::grazing: return "grazing";
    case HybridStatus::too_many_strikes: return "too_many_strikes";
    case HybridStatus::nonfinite: return "nonfinite";
    case HybridStatus::event_iteration_limit: return "event_iteration_limit";
  }
  return "?";
}

// ================================================================================================
// Newton
// ================================================================================================

namespace {

double max_norm(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }
bool all_finite(const Eigen::VectorXd& v) { return v.allFinite(); }

struct NloptData {
  const ResidualFn* fn;
  int evals = 0;
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  auto* d = static_cast<NloptData*>(data);
  Eigen::VectorXd X = Eigen::Map<const Eigen::VectorXd>(x, n), F(n);
  Eigen::MatrixXd J(n, n);
  std::string why;
  ++d->evals;
  if (!(*d->fn)(X, F, grad ? &J : nullptr, why) || !F.allFinite()) {
    if (grad)
      for (unsigned i = 0; i < n; ++i) grad[i] = 0;
    return 1e300;  // keeps the optimiser away from points where the residual is undefined
  }
  if (grad) {
    Eigen::VectorXd g = J.transpose() * F;
    for (unsigned i = 0; i < n; ++i) grad[i] = g[i];
  }
  return 0.5 * F.squaredNorm();
}

}  // namespace

namespace {

NewtonResult newton_core(const ResidualFn& fn, const Eigen::VectorXd& x0, const NewtonOptions& opt) {
  NewtonResult r;
  const long n = x0.size();
  r.x = x0;
  r.F.resize(n);
  Eigen::MatrixXd J(n, n);
  std::string why;
  ++r.evaluations;
  if (!fn(r.x, r.F, &J, why) || !all_finite(r.F) || !J.allFinite()) {
    r.status = BvpStatus::evaluation_failed;
    r.reason = "residual undefined at the initial guess: " + (why.empty() ? std::string("non-finite") : why);
    return r;
  }
  r.residual = max_norm(r.F);
  for (r.iterations = 0; r.iterations < opt.max_iterations; ++r.iterations) {
    if (r.residual <= opt.tol_residual) {
      r.status = BvpStatus::converged;
      return r;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
    double rc = lu.rcond();
    if (!(rc > opt.rcond_min) || lu.rank() < n) {
      r.status = BvpStatus::singular_jacobian;
      std::ostringstream o;
      o << "singular Jacobian of the shooting function (reciprocal condition " << rc << ") at iteration "
        << r.iterations;
      r.reason = o.str();
      return r;
    }
    Eigen::VectorXd dx = -lu.solve(r.F);
    double merit = 0.5 * r.F.squaredNorm();
    double lambda = 1.0;
    bool accepted = false;
    Eigen::VectorXd xt(n), Ft(n);
    Eigen::MatrixXd Jt(n, n);
    for (int b = 0; b <= opt.max_backtracks; ++b, lambda *= 0.5) {
      xt = r.x + lambda * dx;
      ++r.evaluations;
      std::string w2;
      if (!fn(xt, Ft, &Jt, w2) || !all_finite(Ft) || !Jt.allFinite()) continue;
      double mt = 0.5 * Ft.squaredNorm();
      // Armijo condition with the Newton direction: d/dlambda merit = -2 merit.
      if (mt <= (1.0 - 1e-4 * lambda) * merit || max_norm(Ft) <= opt.tol_residual) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      r.status = BvpStatus::line_search_failed;
      std::ostringstream o;
      o << "line search failed at iteration " << r.iterations << " (|F| = " << r.residual
        << "): no step along the Newton direction reduces the residual (discontinuity of the shooting"
           " function, e.g. a heel strike entering the window, or a local minimum of |F|)";
      r.reason = o.str();
      return r;
    }
    r.x = xt;
    r.F = Ft;
    J = Jt;
    r.residual = max_norm(r.F);
  }
  if (r.residual <= opt.tol_residual) {
    r.status = BvpStatus::converged;
    return r;
  }
  r.status = BvpStatus::max_iterations;
  r.reason = "Newton hit the iteration bound " + std::to_string(opt.max_iterations) +
             " with |F| = " + fmt_double(r.residual);
  return r;
}

}  // namespace

NewtonResult newton_solve(const ResidualFn& fn, const Eigen::VectorXd& x0, const NewtonOptions& opt) {
  NewtonResult r = newton_core(fn, x0, opt);
  if (r.status == BvpStatus::converged || !opt.nlopt_fallback) return r;
  const unsigned n = unsigned(x0.size());
  if (opt.lower.size() != x0.size() || opt.upper.size() != x0.size())
    throw std::invalid_argument("newton_solve: nlopt_fallback needs lower/upper bounds of the unknowns' size");
  nlopt_opt o = nlopt_create(NLOPT_LD_SLSQP, n);
  NloptData data{&fn};
  nlopt_set_lower_bounds(o, opt.lower.data());
  nlopt_set_upper_bounds(o, opt.upper.data());
  nlopt_set_min_objective(o, nlopt_objective, &data);
  nlopt_set_maxeval(o, opt.nlopt_max_evals);
  nlopt_set_ftol_abs(o, 1e-30);
  nlopt_set_xtol_rel(o, 1e-15);
  Eigen::VectorXd x = x0.cwiseMax(opt.lower).cwiseMin(opt.upper);
  double fmin = 0;
  nlopt_result nr = nlopt_optimize(o, x.data(), &fmin);
  nlopt_destroy(o);
  std::string first = r.reason;
  int evals = r.evaluations + data.evals;
  if (nr < 0 || !x.allFinite()) {
    r.reason = first + "; NLopt fallback failed (code " + std::to_string(int(nr)) + ")";
    r.evaluations = evals;
    return r;
  }
  NewtonResult p = newton_core(fn, x, opt);
  p.used_fallback = true;
  p.evaluations += evals;
  p.iterations += r.iterations;
  if (p.status != BvpStatus::converged) {
    if (fmin > 0.5 * opt.tol_residual * opt.tol_residual) {
      p.status = BvpStatus::no_solution;
      p.reason = first + "; NLopt fallback: minimum of 0.5|F|^2 in the box is " + fmt_double(fmin) +
                 " > 0, no solution found there";
    } else {
      p.reason = first + "; after the NLopt fallback: " + p.reason;
    }
  }
  return p;
}

// ================================================================================================
// IP
// ================================================================================================

void check_ip_bvp_spec(const IPConstants<double>& c, const IPBvpSpec& s) {
  if (!(std::isfinite(s.T) && s.T > 0 && s.T <= 100))
    throw ParamError("T", "(0, 100] s (a positive boundary time; T = 0 makes the Jacobian sinh(kT)/k vanish)",
                     fmt_double(s.T));
  if (!std::isfinite(s.theta0) || !(s.theta0 > c.theta_reset) || s.theta0 > 1.5)
    throw ParamError("theta0", "(theta_reset, 1.5] rad = (" + fmt_double(c.theta_reset) + ", 1.5]",
                     fmt_double(s.theta0));
  if (!std::isfinite(s.theta_T) || !(s.theta_T >= c.theta_reset) || s.theta_T > 1.5)
    throw ParamError("theta-T",
                     "[theta_reset, 1.5] rad = [" + fmt_double(c.theta_reset) +
                         ", 1.5]: the stance angle never goes below theta_reset (the heel strike resets it)",
                     fmt_double(s.theta_T));
}

IPBvpResult solve_ip_bvp(const IPConstants<double>& c, const IPBvpSpec& spec, const NewtonOptions& opt,
                         double omega_guess) {
  check_ip_bvp_spec(c, spec);
  IPBvpResult res;
  ResidualFn fn = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F, Eigen::MatrixXd* J, std::string& why) {
    IPFlow<double> fl(c, spec.theta0, x[0], 0.0);
    FlowState<double> s = fl.at(spec.T);
    F[0] = s.theta - spec.theta_T;
    if (J) {
      double dth, dom;
      IPFlow<double>::d_omega0(c, s, dth, dom);
      (*J)(0, 0) = dth;
    }
    if (!std::isfinite(F[0])) {
      why = "non-finite theta(T)";
      return false;
    }
    return true;
  };
  Eigen::VectorXd x0(1);
  x0[0] = omega_guess;
  NewtonResult nr = newton_solve(fn, x0, opt);
  res.status = nr.status;
  res.reason = nr.reason;
  res.iterations = nr.iterations;
  res.residual = nr.residual;
  if (nr.status != BvpStatus::converged) return res;
  res.omega0 = nr.x[0];
  IPFlow<double> fl(c, spec.theta0, res.omega0, 0.0);
  res.omegaT = fl.at(spec.T).omega;
  res.speed_diff = std::fabs(res.omega0) - std::fabs(res.omegaT);
  // Sampling check (exploration): walking forward throughout, and no earlier arrival at theta_reset.
  const int N = 256;  // exploration check; the verified solver proves monotonicity
  res.monotone = true;
  for (int i = 0; i <= N; ++i) {
    double t = spec.T * i / N;
    FlowState<double> s = fl.at(t);
    if (!(s.omega < 0)) res.monotone = false;
    if (i < N && i > 0 && s.theta <= c.theta_reset && res.t_first_reset < 0) res.t_first_reset = t;
  }
  if (res.t_first_reset >= 0) {
    res.status = BvpStatus::strike_inside;
    res.reason = "the solution reaches theta_reset = " + fmt_double(c.theta_reset) + " at t ~ " +
                 fmt_double(res.t_first_reset) + " s < T: a heel strike would reset it inside the window";
  }
  return res;
}

// ================================================================================================
// Biped hybrid flow (RK4 on a generic scalar, events on duals)
// ================================================================================================

namespace {

inline double val(double x) { return x; }
inline double val(const Dual<double>& x) { return x.v; }

template <class S>
BipedState<S> axpy(const BipedState<S>& x, const S& h, const BipedState<S>& k) {
  return {x[0] + h * k[0], x[1] + h * k[1], x[2] + h * k[2], x[3] + h * k[3]};
}

/// One classical RK4 step of length h from x at forcing-clock time clk.
template <class S>
BipedState<S> rk4(const BipedConstants<S>& c, const S& clk, const BipedState<S>& x, const S& h) {
  S half = h * S(0.5);
  BipedState<S> k1 = biped_field(c, clk, x);
  BipedState<S> k2 = biped_field(c, clk + half, axpy(x, half, k1));
  BipedState<S> k3 = biped_field(c, clk + half, axpy(x, half, k2));
  BipedState<S> k4 = biped_field(c, clk + h, axpy(x, h, k3));
  S sixth = h / S(6.0);
  BipedState<S> y;
  for (int i = 0; i < 4; ++i) y[i] = x[i] + sixth * (k1[i] + S(2.0) * (k2[i] + k3[i]) + k4[i]);
  return y;
}

/// Forcing Gamma on the half-step grid tau_m = base + m h/2 of one segment, by rotation recurrences
/// (sin/cos of W tau advanced by the angle W h/2; re-synchronised with direct sin/cos every
/// `resync` half-steps to bound the drift at ~resync ulps). Works on duals (h, base may be duals).
template <class S>
struct ForcingGrid {
  const IPConstants<S>& c;
  S base, half;
  S s1, c1, s2, c2;    // at the current half-step index m
  S sr1, cr1, sr2, cr2;  // rotation by W h / 2
  long m = 0;
  static constexpr long resync = 64;
  ForcingGrid(const IPConstants<S>& cst, const S& b, const S& h) : c(cst), base(b), half(h * S(0.5)) {
    Math<S>::sincos(c.W1 * half, sr1, cr1);
    Math<S>::sincos(c.W2 * half, sr2, cr2);
    sync();
  }
  void sync() {
    S tau = base + half * S(double(m));
    Math<S>::sincos(c.W1 * tau + c.phi, s1, c1);
    Math<S>::sincos(c.W2 * tau, s2, c2);
  }
  S value() const { return ip_forcing_from(c, s1, s2); }
  void advance() {
    ++m;
    if (m % resync == 0) {
      sync();
      return;
    }
    S a = s1 * cr1 + c1 * sr1, b = c1 * cr1 - s1 * sr1;
    s1 = a;
    c1 = b;
    a = s2 * cr2 + c2 * sr2;
    b = c2 * cr2 - s2 * sr2;
    s2 = a;
    c2 = b;
  }
};

/// RK4 step of length h with the forcing values at the start, middle and end given.
template <class S>
BipedState<S> rk4_forced(const BipedConstants<S>& c, const S& G0, const S& Gm, const S& G1,
                         const BipedState<S>& x, const S& h) {
  S half = h * S(0.5);
  BipedState<S> k1 = biped_field_forced(c, G0, x);
  BipedState<S> k2 = biped_field_forced(c, Gm, axpy(x, half, k1));
  BipedState<S> k3 = biped_field_forced(c, Gm, axpy(x, half, k2));
  BipedState<S> k4 = biped_field_forced(c, G1, axpy(x, h, k3));
  S sixth = h / S(6.0);
  BipedState<S> y;
  for (int i = 0; i < 4; ++i) y[i] = x[i] + sixth * (k1[i] + S(2.0) * (k2[i] + k3[i]) + k4[i]);
  return y;
}

BipedConstants<double> values_of(const BipedConstants<double>& c) { return c; }
BipedConstants<double> values_of(const BipedConstants<Dual<double>>& c) {
  return map_biped_constants(c, [](const Dual<double>& d) { return d.v; });
}
BipedState<double> values_of(const BipedState<double>& x) { return x; }
BipedState<double> values_of(const BipedState<Dual<double>>& x) { return {x[0].v, x[1].v, x[2].v, x[3].v}; }

/// The event step length as an S: for duals, the implicit-function-theorem derivative
/// ds/dp = -(dG/dp at fixed s) / (dG/ds).
double event_step(double, double s, double) { return s; }
Dual<double> event_step(const Dual<double>& G_at_s, double s, double dG_ds) {
  return Dual<double>(s, -G_at_s.d / dG_ds);
}

template <class S>
HybridResult<S> hybrid_flow(const BipedConstants<S>& c, ForcingClock clock, const BipedState<S>& x0, double T,
                            const HybridOptions& opt) {
  const BipedConstants<double> cd = values_of(c);
  HybridResult<S> r;
  BipedState<S> x = x0;
  S ts = S(0.0);  // start time of the current segment (a dual after a strike)
  const S Tend = S(T);
  for (;;) {
    double rem = T - val(ts);
    if (rem <= 0) break;
    long n = std::max(1L, long(std::ceil(rem / opt.h - 1e-9)));
    S hh = (Tend - ts) / S(double(n));
    bool armed = val(biped_reset_function(c, x)) > opt.arm;
    bool struck = false;
    ForcingGrid<S> fg(c.ip, clock == ForcingClock::per_step ? S(0.0) : ts, hh);
    S G_next = fg.value();
    for (long i = 0; i < n; ++i) {
      S tloc = hh * S(double(i));  // time since the segment start
      S clk = clock == ForcingClock::per_step ? tloc : S(ts + tloc);
      double g_prev = val(biped_reset_function(c, x));
      S G0 = G_next;
      fg.advance();
      S Gm = fg.value();
      fg.advance();
      G_next = fg.value();
      BipedState<S> xn = rk4_forced(c, G0, Gm, G_next, x, hh);
      double g_new = val(biped_reset_function(c, xn));
      if (!std::isfinite(g_new) || !std::isfinite(val(xn[2])) || !std::isfinite(val(xn[3]))) {
        r.status = HybridStatus::nonfinite;
        r.reason = "non-finite state at t = " + fmt_double(val(ts + tloc));
        return r;
      }
      if (armed && g_prev > 0 && g_new <= 0) {
        // Locate s in (0, hh] with G(s) = g(Phi(s; x)) = 0 on the values (bracketed Newton with duals in s).
        const BipedState<double> xv = values_of(x);
        const double clkv = val(clk);
        auto G = [&](double s, double& dG) {
          Dual<double> sd(s, 1.0);
          BipedState<Dual<double>> xd{Dual<double>(xv[0]), Dual<double>(xv[1]), Dual<double>(xv[2]),
                                      Dual<double>(xv[3])};
          // constants as duals with zero derivative
          const BipedConstants<Dual<double>> cdd = map_biped_constants(cd, [](double v) { return Dual<double>(v); });
          Dual<double> g = biped_reset_function(cdd, rk4(cdd, Dual<double>(clkv), xd, sd));
          dG = g.d;
          return g.v;
        };
        double lo = 0, hi = val(hh), s = hi * g_prev / (g_prev - g_new), dG = 0;
        bool done = false;
        for (int it = 0; it < opt.max_event_iterations; ++it) {
          double Gs = G(s, dG);
          if (Gs > 0) lo = s; else hi = s;
          if (Gs == 0 || hi - lo <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, val(ts) + hi)) {
            done = true;
            break;
          }
          double sn = s - Gs / dG;
          if (!(sn > lo && sn < hi) || !std::isfinite(sn)) sn = 0.5 * (lo + hi);
          if (std::fabs(sn - s) <= 1e-16 * std::max(1.0, s)) {
            s = sn;
            done = true;
            break;
          }
          s = sn;
        }
        if (!done) {
          r.status = HybridStatus::event_iteration_limit;
          r.reason = "heel-strike time not resolved within " + std::to_string(opt.max_event_iterations) +
                     " iterations near t = " + fmt_double(val(ts + tloc) + s);
          return r;
        }
        G(s, dG);
        BipedState<S> xs_trial = rk4(c, clk, x, S(s));
        if (!(val(xs_trial[0]) < 0)) {  // g crossed zero with theta1 >= 0: not a heel strike
          x = xn;
          continue;
        }
        double scale = std::fabs(val(c.ip.k)) * 1.0 + 1e-300;
        if (!(std::fabs(dG) > 1e-9 * scale)) {
          r.status = HybridStatus::grazing;
          r.reason = "grazing heel strike at t = " + fmt_double(val(ts + tloc) + s) +
                     " s (d g_reset/dt ~ 0): the event time is not differentiable";
          return r;
        }
        S G_at_s = biped_reset_function(c, rk4(c, clk, x, S(s)));  // value ~ 0, dual part = dG/dp at fixed s
        S sd = event_step(G_at_s, s, dG);
        BipedState<S> xs = rk4(c, clk, x, sd);
        S tstrike = ts + tloc + sd;
        r.strike_times.push_back(val(tstrike));
        if (int(r.strike_times.size()) > opt.max_strikes) {
          r.status = HybridStatus::too_many_strikes;
          r.reason = "more than " + std::to_string(opt.max_strikes) + " heel strikes in [0, " + fmt_double(T) + "]";
          return r;
        }
        x = biped_reset(c, xs);
        ts = tstrike;
        struck = true;
        break;
      }
      if (g_new > opt.arm) armed = true;
      x = xn;
    }
    if (!struck) break;
  }
  r.x = x;
  return r;
}

}  // namespace

HybridResult<double> biped_hybrid_flow(const BipedConstants<double>& c, ForcingClock clock,
                                       const BipedState<double>& x0, double T, const HybridOptions& opt) {
  return hybrid_flow(c, clock, x0, T, opt);
}
HybridResult<Dual<double>> biped_hybrid_flow(const BipedConstants<Dual<double>>& c, ForcingClock clock,
                                             const BipedState<Dual<double>>& x0, double T,
                                             const HybridOptions& opt) {
  return hybrid_flow(c, clock, x0, T, opt);
}

// ================================================================================================
// Biped BVP
// ================================================================================================

void check_biped_bvp_spec(const BipedBvpSpec& s, const HybridOptions& h) {
  if (!(std::isfinite(s.T) && s.T > 0 && s.T <= 20)) throw ParamError("T", "(0, 20] s", fmt_double(s.T));
  auto angle = [](const char* name, double v) {
    if (!std::isfinite(v) || std::fabs(v) > 1.5) throw ParamError(name, "[-1.5, 1.5] rad", fmt_double(v));
  };
  angle("theta1-0", s.theta1_0);
  angle("theta2-0", s.theta2_0);
  angle("theta1-T", s.theta1_T);
  angle("theta2-T", s.theta2_T);
  if (!std::isnan(s.omega1_guess) && !(std::isfinite(s.omega1_guess) && std::fabs(s.omega1_guess) <= 100))
    throw ParamError("omega1-guess", "[-100, 100] rad/s", fmt_double(s.omega1_guess));
  if (!std::isfinite(s.omega2_0) || std::fabs(s.omega2_0) > 100)
    throw ParamError("omega2-init", "[-100, 100] rad/s", fmt_double(s.omega2_0));
  if (!(std::isfinite(s.w_lo) && std::isfinite(s.w_hi) && s.w_lo < s.w_hi && s.w_lo >= -100 && s.w_hi <= 100))
    throw ParamError("w-range", "w_lo < w_hi within [-100, 100] rad/s", fmt_double(s.w_lo) + ".." + fmt_double(s.w_hi));
  if (s.scan_points < 3 || s.scan_points > 100000)
    throw ParamError("scan-points", "[3, 100000]", std::to_string(s.scan_points));
  if (!(std::isfinite(h.h) && h.h >= 1e-5 && h.h <= 0.05)) throw ParamError("rk-step", "[1e-5, 0.05] s", fmt_double(h.h));
  if (h.max_strikes < 0 || h.max_strikes > 10000)
    throw ParamError("max-strikes", "[0, 10000]", std::to_string(h.max_strikes));
}

namespace {

struct BipedShooter {
  const BipedParams& p;
  const BipedBvpSpec& spec;
  const HybridOptions& hopt;
  BipedConstants<double> cd;
  BipedConstants<Dual<double>> cdual;
  int evaluations = 0;

  BipedShooter(const BipedParams& pp, const BipedBvpSpec& s, const HybridOptions& h)
      : p(pp), spec(s), hopt(h), cd(biped_constants<double>(pp)), cdual(biped_constants<Dual<double>>(pp)) {}

  BipedState<double> x0(double w1, double w2) const { return {spec.theta1_0, spec.theta2_0, w1, w2}; }

  /// Value-only evaluation: theta1(T) - target (and the strike count).
  bool value(double w1, double w2, double& F1, double& F2, HybridResult<double>& hr) {
    ++evaluations;
    hr = biped_hybrid_flow(cd, p.ip.clock, x0(w1, w2), spec.T, hopt);
    if (hr.status != HybridStatus::ok) return false;
    F1 = hr.x[0] - spec.theta1_T;
    F2 = hr.x[1] - spec.theta2_T;
    return std::isfinite(F1) && std::isfinite(F2);
  }

  ResidualFn residual() {
    return [this](const Eigen::VectorXd& x, Eigen::VectorXd& F, Eigen::MatrixXd* J, std::string& why) {
      const long n = x.size();
      double w2 = n == 2 ? x[1] : spec.omega2_0;
      for (long k = 0; k < n; ++k) {
        using D = Dual<double>;
        BipedState<D> xs{D(spec.theta1_0), D(spec.theta2_0), D(x[0], k == 0 ? 1.0 : 0.0), D(w2, k == 1 ? 1.0 : 0.0)};
        ++evaluations;
        HybridResult<D> hr = biped_hybrid_flow(cdual, p.ip.clock, xs, spec.T, hopt);
        if (hr.status != HybridStatus::ok) {
          why = hr.reason;
          return false;
        }
        if (k == 0) {
          F[0] = hr.x[0].v - spec.theta1_T;
          if (n == 2) F[1] = hr.x[1].v - spec.theta2_T;
        }
        if (J) {
          (*J)(0, k) = hr.x[0].d;
          if (n == 2) (*J)(1, k) = hr.x[1].d;
        }
        if (!J) break;
      }
      return true;
    };
  }
};

}  // namespace

BipedBvpResult solve_biped_bvp(const BipedParams& p, const BipedBvpSpec& spec, const NewtonOptions& nopt,
                               const HybridOptions& hopt) {
  check_biped_bvp_spec(spec, hopt);
  BipedShooter sh(p, spec, hopt);
  BipedBvpResult res;
  // Initial guess: the IP closed form (exact when no heel strike occurs in the window).
  IPBvpClosed<double> guess = ip_bvp_closed_form(sh.cd.ip, spec.theta1_0, spec.theta1_T, spec.T);
  const int n = spec.solve_omega2 ? 2 : 1;
  Eigen::VectorXd x0(n);
  x0[0] = std::isnan(spec.omega1_guess) ? guess.omega0 : spec.omega1_guess;
  if (n == 2) x0[1] = spec.omega2_0;
  ResidualFn fn = sh.residual();
  NewtonOptions no = nopt;
  if (n == 2 && spec.nlopt_fallback) {
    no.nlopt_fallback = true;
    no.lower.resize(2);
    no.upper.resize(2);
    no.lower << spec.w_lo, -20.0;
    no.upper << spec.w_hi, 20.0;
  }
  NewtonResult nr = newton_solve(fn, x0, no);
  res.method = nr.used_fallback ? "newton+nlopt" : "newton";
  if (nr.status != BvpStatus::converged && n == 1 && spec.scan_fallback) {
    // Scan omega1(0) for sign changes of F on continuous pieces (same strike count at both ends).
    std::vector<double> w(spec.scan_points), F(spec.scan_points);
    std::vector<int> strikes(spec.scan_points);
    std::vector<bool> ok(spec.scan_points);
    for (int i = 0; i < spec.scan_points; ++i) {
      w[i] = spec.w_lo + (spec.w_hi - spec.w_lo) * i / (spec.scan_points - 1);
      double F2;
      HybridResult<double> hr;
      ok[i] = sh.value(w[i], spec.omega2_0, F[i], F2, hr);
      strikes[i] = int(hr.strike_times.size());
    }
    int jumps = 0;
    double best = std::numeric_limits<double>::infinity();
    NewtonResult best_r;
    for (int i = 0; i + 1 < spec.scan_points; ++i) {
      if (!ok[i] || !ok[i + 1] || (F[i] > 0) == (F[i + 1] > 0)) continue;
      if (strikes[i] != strikes[i + 1]) {
        ++jumps;
        continue;
      }
      // Safeguarded Newton on this bracket: start from the secant point; bisection if Newton leaves it.
      double lo = w[i], hi = w[i + 1], Flo = F[i];
      double x = lo - Flo * (hi - lo) / (F[i + 1] - Flo);
      NewtonResult br;
      br.x.resize(1);
      br.F.resize(1);
      br.status = BvpStatus::max_iterations;
      Eigen::VectorXd X(1), FF(1);
      Eigen::MatrixXd JJ(1, 1);
      for (int it = 0; it < 100; ++it) {
        X[0] = x;
        std::string why;
        ++br.iterations;
        if (!fn(X, FF, &JJ, why)) {
          x = 0.5 * (lo + hi);
          continue;
        }
        if (std::fabs(FF[0]) <= nopt.tol_residual) {
          br.status = BvpStatus::converged;
          break;
        }
        if ((FF[0] > 0) == (Flo > 0)) lo = x; else hi = x;
        double xn = x - FF[0] / JJ(0, 0);
        if (!(xn > lo && xn < hi) || !std::isfinite(xn)) xn = 0.5 * (lo + hi);
        if (hi - lo < 1e-15 * std::max(1.0, std::fabs(x))) break;
        x = xn;
      }
      br.x[0] = x;
      br.F[0] = FF[0];
      br.residual = std::fabs(FF[0]);
      if (br.status == BvpStatus::converged && std::fabs(x - x0[0]) < best) {
        best = std::fabs(x - x0[0]);
        best_r = br;
      }
    }
    if (std::isfinite(best)) {
      best_r.iterations += nr.iterations;
      nr = best_r;
      res.method = "newton+scan";
    } else {
      std::ostringstream o;
      o << nr.reason << "; scan of omega1(0) in [" << spec.w_lo << ", " << spec.w_hi << "] (" << spec.scan_points
        << " points) found no continuous sign change of theta1(T) - theta1_T";
      if (jumps) o << " (" << jumps << " sign change(s) only across a heel-strike discontinuity)";
      nr.status = BvpStatus::no_solution;
      nr.reason = o.str();
    }
  }
  res.status = nr.status;
  res.reason = nr.reason;
  res.iterations = nr.iterations;
  res.residual = nr.residual;
  if (nr.status != BvpStatus::converged) {
    res.evaluations = sh.evaluations;
    return res;
  }
  res.omega1_0 = nr.x[0];
  res.omega2_0 = n == 2 ? nr.x[1] : spec.omega2_0;
  double F1, F2;
  HybridResult<double> hr;
  if (!sh.value(res.omega1_0, res.omega2_0, F1, F2, hr)) {
    res.status = BvpStatus::evaluation_failed;
    res.reason = "final trajectory could not be evaluated: " + hr.reason;
    return res;
  }
  res.residual = std::max(std::fabs(F1), n == 2 ? std::fabs(F2) : 0.0);
  res.xT = hr.x;
  res.strike_times = hr.strike_times;
  res.speed_diff = std::fabs(res.omega1_0) - std::fabs(hr.x[2]);
  res.evaluations = sh.evaluations;
  return res;
}

// ================================================================================================
// Landscape rows
// ================================================================================================

std::string ip_speed_diff_columns() { return "status,omega0,omegaT,speed_diff,monotone"; }
std::string biped_speed_diff_columns() { return "status,omega1_0,omega1_T,speed_diff,strikes,iterations"; }

std::string ip_speed_diff_row(IPParams p, const IPBvpSpec& spec, double tau_l, double tau_r) {
  p.tau_l = Value::from_double(tau_l);
  p.tau_r = Value::from_double(tau_r);
  auto c = ip_constants<double>(p);
  IPBvpResult r = solve_ip_bvp(c, spec);
  std::ostringstream o;
  o << to_string(r.status) << ",";
  if (r.status == BvpStatus::converged || r.status == BvpStatus::strike_inside)
    o << fmt_double(r.omega0) << "," << fmt_double(r.omegaT) << "," << fmt_double(r.speed_diff) << ","
      << (r.monotone ? 1 : 0);
  else
    o << ",,,";
  return o.str();
}

std::string biped_speed_diff_row(BipedParams p, const BipedBvpSpec& spec, const HybridOptions& h, double tau_l,
                                 double tau_r) {
  p.ip.tau_l = Value::from_double(tau_l);
  p.ip.tau_r = Value::from_double(tau_r);
  NewtonOptions nopt;
  nopt.tol_residual = 1e-12;  // the RK4 discretisation error is ~1e-13 rad at the default step
  BipedBvpResult r = solve_biped_bvp(p, spec, nopt, h);
  std::ostringstream o;
  o << to_string(r.status) << ",";
  if (r.status == BvpStatus::converged)
    o << fmt_double(r.omega1_0) << "," << fmt_double(r.xT[2]) << "," << fmt_double(r.speed_diff) << ","
      << r.strike_times.size() << "," << r.iterations;
  else
    o << ",,,," << r.iterations;
  return o.str();
}

std::string to_string(IPSimMethod m) { return m == IPSimMethod::integrator ? "integrator" : "closed_form"; }
IPSimMethod parse_ip_sim_method(const std::string& s) {
  if (s == "integrator") return IPSimMethod::integrator;
  if (s == "closed_form") return IPSimMethod::closed_form;
  throw ParamError("method", "integrator or closed_form", s);
}

std::string walking_time_columns() { return "end,walking_time,heel_strikes,t_final"; }

namespace {
std::string walking_row(const SimResult& r) {
  std::ostringstream o;
  o << to_string(r.end) << "," << fmt_double(r.walking_time) << "," << r.heel_strikes() << ","
    << fmt_double(r.t_final);
  return o.str();
}
SimOptions walking_options(const WalkingTimeSpec& s) {
  SimOptions o;
  o.t_end = s.window;
  o.sample_dt = s.window;
  o.store_samples = false;
  o.reset_factor = s.reset_factor;
  return o;
}
}  // namespace

std::string ip_walking_time_row(IPParams p, const WalkingTimeSpec& spec, double tau_l, double tau_r) {
  p.tau_l = Value::from_double(tau_l);
  p.tau_r = Value::from_double(tau_r);
  SimOptions o = walking_options(spec);
  try {
    SimResult r = spec.ip_method == IPSimMethod::integrator ? simulate_ip(p, spec.theta0, spec.omega0, o)
                                                            : simulate_ip_closed_form(p, spec.theta0, spec.omega0, o);
    return walking_row(r);
  } catch (const SimError&) {
    return "sim_error,,,";
  }
}

std::string biped_walking_time_row(BipedParams p, const WalkingTimeSpec& spec, double tau_l, double tau_r) {
  p.ip.tau_l = Value::from_double(tau_l);
  p.ip.tau_r = Value::from_double(tau_r);
  SimOptions o = walking_options(spec);
  try {
    return walking_row(simulate_biped(p, spec.x0, o));
  } catch (const SimError&) {
    return "sim_error,,,";
  }
}

// ================================================================================================
// Landscape sweeps
// ================================================================================================

std::string to_string(LandscapeModel m) { return m == LandscapeModel::ip ? "ip" : "biped"; }
LandscapeModel parse_landscape_model(const std::string& s) {
  if (s == "ip") return LandscapeModel::ip;
  if (s == "biped") return LandscapeModel::biped;
  throw ParamError("model", "ip or biped", s);
}

void LandscapeGrid::validate() const {
  auto range = [](const char* name, double lo, double hi) {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo >= 0 && hi <= 1e6 && lo <= hi))
      throw ParamError(name, "0 <= min <= max <= 1e6", fmt_double(lo) + ".." + fmt_double(hi));
  };
  range("tau-l range", tau_l_min, tau_l_max);
  range("tau-r range", tau_r_min, tau_r_max);
  if (n_tau_l < 1 || n_tau_l > 100000) throw ParamError("n-tau-l", "[1, 100000]", std::to_string(n_tau_l));
  if (n_tau_r < 1 || n_tau_r > 100000) throw ParamError("n-tau-r", "[1, 100000]", std::to_string(n_tau_r));
}

namespace {

std::string grid_comments(const std::string& command, const LandscapeJob& j) {
  ParamList pl = j.model == LandscapeModel::ip ? param_list(j.p.ip) : param_list(j.p);
  pl.push_back({"model", to_string(j.model)});
  pl.push_back({"tau_l_range", fmt_double(j.grid.tau_l_min) + ":" + fmt_double(j.grid.tau_l_max) + " N m, " +
                                   std::to_string(j.grid.n_tau_l) + " values"});
  pl.push_back({"tau_r_range", fmt_double(j.grid.tau_r_min) + ":" + fmt_double(j.grid.tau_r_max) + " N, " +
                                   std::to_string(j.grid.n_tau_r) + " values"});
  pl.push_back({"tau_ranges_reading",
                "[reading] the paper does not state the tau ranges of Figs. 6/8; default tau_l 0..30, tau_r 0..80"
                " contains the paper's parameter points, the freezing boundary and the speed-difference zero"
                " contour (m = 70 kg)"});
  return csv_param_header(command, pl);
}

sweep::Grid2D to_sweep_grid(const LandscapeGrid& g) {
  sweep::Grid2D sg;
  sg.a1 = {g.tau_l_min, g.tau_l_max, g.n_tau_l};
  sg.a2 = {g.tau_r_min, g.tau_r_max, g.n_tau_r};
  return sg;
}

}  // namespace

sweep::SweepSpec speed_diff_sweep(const LandscapeJob& job) {
  job.grid.validate();
  if (job.model == LandscapeModel::ip) job.p.ip.validate(); else job.p.validate();
  auto j = std::make_shared<LandscapeJob>(job);
  if (j->model == LandscapeModel::ip) {
    check_ip_bvp_spec(ip_constants<double>(j->p.ip), j->ip_bvp);
  } else {
    check_biped_bvp_spec(j->biped_bvp, j->hybrid);
  }
  sweep::SweepSpec s;
  sweep::Grid2D g = to_sweep_grid(j->grid);
  s.n_points = g.size();
  std::string c = grid_comments("speed-diff", *j);
  std::ostringstream bc;
  if (j->model == LandscapeModel::ip) {
    bc << "# bvp = theta(0) = " << fmt_double(j->ip_bvp.theta0) << ", theta(T) = " << fmt_double(j->ip_bvp.theta_T)
       << ", T = " << fmt_double(j->ip_bvp.T) << " s, unknown omega(0); closed-form flow, Newton\n"
       << "# speed_diff = |omega(0)| - |omega(T)| (rad/s); monotone = omega < 0 on [0, T] (sampled)\n";
  } else {
    const auto& b = j->biped_bvp;
    bc << "# bvp = theta1(0) = " << fmt_double(b.theta1_0) << ", theta2(0) = " << fmt_double(b.theta2_0)
       << ", omega2(0) = " << fmt_double(b.omega2_0) << ", theta1(T) = " << fmt_double(b.theta1_T)
       << ", T = " << fmt_double(b.T) << " s, unknown omega1(0); hybrid shooting, RK4 step "
       << fmt_double(j->hybrid.h) << " s, Newton with dual-number Jacobian\n"
       << "# speed_diff = |omega1(0)| - |omega1(T)| (rad/s), omega1(T) after the reset if a heel strike"
          " occurred in (0, T] (strikes column)\n";
  }
  s.comments = c + bc.str();
  s.columns = "index,tau_l,tau_r," +
              (j->model == LandscapeModel::ip ? ip_speed_diff_columns() : biped_speed_diff_columns()) + "\n";
  s.point = [j, g](long i) {
    auto [tl, tr] = g.at(i);
    std::string row = j->model == LandscapeModel::ip
                          ? ip_speed_diff_row(j->p.ip, j->ip_bvp, tl, tr)
                          : biped_speed_diff_row(j->p, j->biped_bvp, j->hybrid, tl, tr);
    return std::to_string(i) + "," + fmt_double(tl) + "," + fmt_double(tr) + "," + row + "\n";
  };
  s.label = "speed-diff " + to_string(j->model);
  return s;
}

sweep::SweepSpec walking_time_sweep(const LandscapeJob& job) {
  job.grid.validate();
  if (job.model == LandscapeModel::ip) job.p.ip.validate(); else job.p.validate();
  if (!(std::isfinite(job.walking.window) && job.walking.window > 0 && job.walking.window <= 1000))
    throw ParamError("window", "(0, 1000] s", fmt_double(job.walking.window));
  auto j = std::make_shared<LandscapeJob>(job);
  sweep::SweepSpec s;
  sweep::Grid2D g = to_sweep_grid(j->grid);
  s.n_points = g.size();
  std::ostringstream ic;
  ic << "# window = " << fmt_double(j->walking.window) << " s; walking_time = time of the last heel strike"
     << " before the window ends or the walk freezes (end = freeze)\n";
  if (j->model == LandscapeModel::ip)
    ic << "# initial state = theta0 " << fmt_double(j->walking.theta0) << ", omega0 " << fmt_double(j->walking.omega0)
       << " ([reading] Fig. 8A gives none: Fig. 7's omega0 = -1, theta0 = -theta_reset); simulation "
       << to_string(j->walking.ip_method) << "\n";
  else
    ic << "# initial state = theta1 " << fmt_double(j->walking.x0[0]) << ", theta2 " << fmt_double(j->walking.x0[1])
       << ", omega1 " << fmt_double(j->walking.x0[2]) << ", omega2 " << fmt_double(j->walking.x0[3])
       << " (Fig. 6A caption)\n";
  ic << "# reset_factor = " << to_string(j->walking.reset_factor) << " ([reading] velocity reset factor)\n";
  s.comments = grid_comments("walking-time", *j) + ic.str();
  s.columns = "index,tau_l,tau_r," + walking_time_columns() + "\n";
  s.point = [j, g](long i) {
    auto [tl, tr] = g.at(i);
    std::string row = j->model == LandscapeModel::ip ? ip_walking_time_row(j->p.ip, j->walking, tl, tr)
                                                      : biped_walking_time_row(j->p, j->walking, tl, tr);
    return std::to_string(i) + "," + fmt_double(tl) + "," + fmt_double(tr) + "," + row + "\n";
  };
  s.label = "walking-time " + to_string(j->model);
  return s;
}

}  // namespace fog
