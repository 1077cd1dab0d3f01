// Hybrid time-domain simulation (see fog/simulate.hpp for the event semantics).
#include "fog/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

// Boost 1.74 odeint's copy of a default-constructed runge_kutta_fehlberg78 triggers a false
// -Wmaybe-uninitialized (its scratch buffers are resized before use).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

#include "fog/io.hpp"

namespace fog {

std::string to_string(SimEnd e) {
  switch (e) {
    case SimEnd::time_limit: return "time_limit";
    case SimEnd::freeze: return "freeze";
    case SimEnd::max_events: return "max_events";
    case SimEnd::diverged: return "diverged";
  }
  return "?";
}

std::string to_string(ResetFactor f) { return f == ResetFactor::hip_angle ? "hip_angle" : "strike_angle"; }
ResetFactor parse_reset_factor(const std::string& s) {
  if (s == "hip_angle") return ResetFactor::hip_angle;
  if (s == "strike_angle") return ResetFactor::strike_angle;
  throw ParamError("reset-factor", "one of {hip_angle, strike_angle}", s);
}

int SimResult::heel_strikes() const {
  int n = 0;
  for (const auto& e : events) n += e.kind == "heel_strike";
  return n;
}

void validate(const SimOptions& o) {
  auto bad = [](double x) { return !std::isfinite(x); };
  if (bad(o.t_end) || !(o.t_end > 0) || o.t_end > 1e6) throw ParamError("t-end", "(0, 1e6] s", fmt_double(o.t_end));
  if (bad(o.sample_dt) || !(o.sample_dt > 0) || o.sample_dt > o.t_end)
    throw ParamError("dt", "(0, t-end] s", fmt_double(o.sample_dt));
  if (o.t_end / o.sample_dt > 1e8) throw ParamError("dt", ">= t-end / 1e8 (at most 1e8 samples)", fmt_double(o.sample_dt));
  if (bad(o.rtol) || !(o.rtol >= 1e-15 && o.rtol <= 1e-2)) throw ParamError("rtol", "[1e-15, 1e-2]", fmt_double(o.rtol));
  if (bad(o.atol) || !(o.atol >= 1e-18 && o.atol <= 1e-2)) throw ParamError("atol", "[1e-18, 1e-2]", fmt_double(o.atol));
  if (o.max_events < 1) throw ParamError("max-events", ">= 1", std::to_string(o.max_events));
  if (o.max_steps < 1) throw ParamError("max-steps", ">= 1", std::to_string(o.max_steps));
  if (bad(o.max_dt) || !(o.max_dt > 0)) throw ParamError("max-dt", "> 0 s", fmt_double(o.max_dt));
  if (o.scan_points < 1 || o.scan_points > 1000) throw ParamError("scan-points", "[1, 1000]", std::to_string(o.scan_points));
  if (bad(o.event_tol) || !(o.event_tol > 0)) throw ParamError("event-tol", "> 0 s", fmt_double(o.event_tol));
  if (o.max_root_iterations < 10) throw ParamError("max-root-iterations", ">= 10", std::to_string(o.max_root_iterations));
  if (bad(o.arm_eps) || !(o.arm_eps >= 0)) throw ParamError("arm-eps", ">= 0", fmt_double(o.arm_eps));
  if (bad(o.max_abs_state) || !(o.max_abs_state > 0)) throw ParamError("max-abs-state", "> 0", fmt_double(o.max_abs_state));
  if (bad(o.closed_form_cell) || !(o.closed_form_cell >= 1e-5 && o.closed_form_cell <= 0.1))
    throw ParamError("closed-form-cell", "[1e-5, 0.1] s", fmt_double(o.closed_form_cell));
}

namespace {

// Root of h on [lo, hi] with h(lo) > 0 >= h(hi): Illinois regula falsi with a bisection every
// fourth iteration. Returns the right end of the final bracket (h <= 0 there), width <= tol.
template <class H>
double crossing(H&& h, double lo, double hi, double hlo, double hhi, double tol, int max_it) {
  if (hhi == 0.0) return hi;
  int side = 0;
  for (int it = 0; it < max_it; ++it) {
    double mid = 0.5 * (lo + hi);
    if (hi - lo <= tol || mid <= lo || mid >= hi) return hi;
    double x = (it % 4 == 3) ? mid : (lo * hhi - hi * hlo) / (hhi - hlo);
    if (!(x > lo && x < hi)) x = mid;
    double hx = h(x);
    if (hx > 0) {
      lo = x;
      hlo = hx;
      if (side == 1) hhi *= 0.5;
      side = 1;
    } else {
      hi = x;
      hhi = hx;
      if (hx == 0.0) return hi;
      if (side == -1) hlo *= 0.5;
      side = -1;
    }
  }
  throw SimError("event location did not converge in " + std::to_string(max_it) + " iterations");
}

// Global sample grid t_k = k * dt, k = 0, 1, ..., with t_k <= t_end (the last clamped to t_end).
struct SampleGrid {
  double dt, t_end;
  long next = 0;
  double time(long k) const { return std::min(double(k) * dt, t_end); }
  long last() const { return long(std::floor(t_end / dt * (1 + 1e-12))); }
};

void push_row(SimResult& r, double t, const double* x, size_t n) {
  r.t.push_back(t);
  r.x.emplace_back(x, x + n);
}

// ---------------------------------------------------------------------------------------------
// Numerical integrator for a hybrid system. Model provides:
//   void field(double clock, const State&, State&) const;  double strike(const State&) const;
//   bool strike_ok(const State&) const;  double speed(const State&) const;
//   State reset(const State&) const;  ForcingClock clock;
template <size_t N, class Model>
SimResult run_integrator(const Model& m, const std::array<double, N>& x0, const SimOptions& o) {
  namespace ode = boost::numeric::odeint;
  using State = std::array<double, N>;
  validate(o);
  for (double v : x0)
    if (!std::isfinite(v)) throw ParamError("initial state", "finite numbers", "non-finite");

  SimResult r;
  SampleGrid grid{o.sample_dt, o.t_end};
  double t_seg = 0, clock0 = 0;
  State x = x0;
  auto sys = [&](const State& s, State& d, double tau) { m.field(clock0 + tau, s, d); };
  auto dense = ode::make_dense_output(o.atol, o.rtol, o.max_dt, ode::runge_kutta_dopri5<State>());
  auto fine = ode::make_controlled(o.atol, o.rtol, ode::runge_kutta_fehlberg78<State>());
  const double dt0 = std::min(o.max_dt, 1e-3);

  auto diverged = [&](const State& s) {
    for (double v : s)
      if (!(std::fabs(v) <= o.max_abs_state)) return true;
    return false;
  };
  bool armed_s = m.strike(x) > o.arm_eps;
  bool armed_f = m.speed(x) < 0;
  int n_strikes = 0;
  if (o.store_samples) {
    push_row(r, 0.0, x.data(), N);
    grid.next = 1;
  }
  dense.initialize(x, 0.0, dt0);
  const long last_k = grid.last();

  while (true) {
    const double tau0 = dense.current_time();
    const double tau_end = o.t_end - t_seg;
    if (++r.integrator_steps > o.max_steps)
      throw SimError("integrator step limit max_steps = " + std::to_string(o.max_steps) + " reached at t = " +
                     fmt_double(t_seg + tau0));
    dense.do_step(sys);
    const double tau1 = dense.current_time();
    const double tau_hi = std::min(tau1, tau_end);
    const State x_prev = dense.previous_state();
    // accurate state at local time tau in [tau0, tau1]: RKF78 from the last step point
    auto refine = [&](double tau) {
      State s = x_prev;
      double t = tau0, h = tau - tau0;
      for (int it = 0; t < tau; ++it) {
        if (it > 100000) throw SimError("fine integration did not reach the target time");
        if (t + h > tau) h = tau - t;
        if (h <= 0) break;
        double t_before = t;
        fine.try_step(sys, s, t, h);
        if (t != t_before && tau - t < 1e-15 * std::max(1.0, std::fabs(tau))) break;
      }
      return s;
    };

    // ---- scan [tau0, tau_hi] for the first armed event ----
    enum { none, strike, freeze } kind = none;
    double tau_ev = 0;
    State x_ev{};
    State xa = x_prev;
    double a = tau0;
    bool div = false;
    double tau_div = 0;
    for (int j = 1; j <= o.scan_points; ++j) {
      double b = (j == o.scan_points) ? tau_hi : tau0 + (tau_hi - tau0) * j / o.scan_points;
      State xb;
      if (b == tau1) xb = dense.current_state(); else dense.calc_state(b, xb);
      double best = std::numeric_limits<double>::infinity();
      auto try_event = [&](auto h, int which) {
        // accurate bracket: refined endpoint values, falling back to the whole step
        double lo = a, hi = b;
        double hlo = h(a == tau0 ? x_prev : refine(a)), hhi = h(refine(b));
        if (!(hlo > 0 && hhi <= 0)) {
          lo = tau0;
          hi = tau_hi;
          hlo = h(x_prev);
          hhi = h(refine(tau_hi));
          if (!(hlo > 0 && hhi <= 0)) return;  // grazing contact only
        }
        double tr = crossing([&](double t) { return h(refine(t)); }, lo, hi, hlo, hhi, o.event_tol,
                             o.max_root_iterations);
        if (tr < best) {
          best = tr;
          tau_ev = tr;
          kind = which == 0 ? strike : freeze;
        }
      };
      auto hs = [&](const State& s) { return m.strike(s); };
      auto hf = [&](const State& s) { return -m.speed(s); };
      bool s_cross = m.strike(xa) > 0 && m.strike(xb) <= 0;
      if (armed_s && s_cross && m.strike_ok(xb)) try_event(hs, 0);
      if (armed_f && m.speed(xa) < 0 && m.speed(xb) >= 0) try_event(hf, 1);
      if (kind != none) {
        x_ev = refine(tau_ev);
        break;
      }
      if (s_cross && !m.strike_ok(xb)) armed_s = false;  // crossing without theta1 < 0: not a strike
      if (m.strike(xb) > o.arm_eps) armed_s = true;
      if (m.speed(xb) < 0) armed_f = true;
      if (diverged(xb)) {
        div = true;
        tau_div = b;
        break;
      }
      a = b;
      xa = xb;
    }

    // ---- samples strictly before the event (or up to tau_hi) ----
    double tau_stop = kind != none ? tau_ev : div ? tau_div : tau_hi;
    if (o.store_samples) {
      while (grid.next <= last_k) {
        double tk = grid.time(grid.next);
        double tau_k = tk - t_seg;
        if (kind != none ? !(tau_k < tau_stop) : !(tau_k <= tau_stop)) break;
        State s = (tau_k == tau1) ? dense.current_state() : refine(std::max(tau_k, tau0));
        push_row(r, tk, s.data(), N);
        ++grid.next;
      }
    }

    if (div) {
      State s = refine(tau_div);
      r.end = SimEnd::diverged;
      r.t_final = t_seg + tau_div;
      r.x_final.assign(s.begin(), s.end());
      if (o.store_samples && (r.t.empty() || r.t.back() < r.t_final)) push_row(r, r.t_final, s.data(), N);
      return r;
    }
    if (kind == strike) {
      double t_ev = t_seg + tau_ev;
      State y = m.reset(x_ev);
      r.events.push_back({t_ev, "heel_strike", {x_ev.begin(), x_ev.end()}, {y.begin(), y.end()}});
      r.walking_time = t_ev;
      if (o.store_samples) {
        push_row(r, t_ev, x_ev.data(), N);
        push_row(r, t_ev, y.data(), N);
      }
      x = y;
      t_seg = t_ev;
      clock0 = (m.clock == ForcingClock::global) ? t_seg : 0.0;
      armed_s = m.strike(x) > o.arm_eps;
      armed_f = m.speed(x) < 0;
      if (++n_strikes >= o.max_events) {
        r.end = SimEnd::max_events;
        r.t_final = t_ev;
        r.x_final.assign(y.begin(), y.end());
        return r;
      }
      dense.initialize(x, 0.0, dt0);
      continue;
    }
    if (kind == freeze) {
      double t_ev = t_seg + tau_ev;
      r.events.push_back({t_ev, "freeze", {x_ev.begin(), x_ev.end()}, {x_ev.begin(), x_ev.end()}});
      if (o.store_samples) push_row(r, t_ev, x_ev.data(), N);
      if (o.stop_at_freeze) {
        r.end = SimEnd::freeze;
        r.t_final = t_ev;
        r.x_final.assign(x_ev.begin(), x_ev.end());
        return r;
      }
      armed_f = false;
      dense.initialize(x_ev, tau_ev, dt0);  // same segment, same clock
      continue;
    }
    if (tau1 >= tau_end) {
      State s = refine(tau_end);
      r.end = SimEnd::time_limit;
      r.t_final = o.t_end;
      r.x_final.assign(s.begin(), s.end());
      if (o.store_samples && (r.t.empty() || r.t.back() < o.t_end)) push_row(r, o.t_end, s.data(), N);
      return r;
    }
  }
}

struct IPModel {
  IPConstants<double> c;
  ForcingClock clock;
  ResetFactor rf;
  StepModel stance;
  void field(double tc, const std::array<double, 2>& x, std::array<double, 2>& d) const {
    d[0] = x[1];
    d[1] = c.k2 * (stance == StepModel::nonlinear ? std::sin(x[0]) : x[0]) + ip_forcing(c, tc);
  }
  double strike(const std::array<double, 2>& x) const { return x[0] - c.theta_reset; }
  bool strike_ok(const std::array<double, 2>&) const { return true; }
  double speed(const std::array<double, 2>& x) const { return x[1]; }
  std::array<double, 2> reset(const std::array<double, 2>& x) const {
    return {-x[0], x[1] * (rf == ResetFactor::hip_angle ? c.cos_th : std::cos(x[0]))};
  }
};

struct BipedModel {
  BipedConstants<double> c;
  ForcingClock clock;
  ResetFactor rf;
  void field(double tc, const BipedState<double>& x, BipedState<double>& d) const { d = biped_field(c, tc, x); }
  double strike(const BipedState<double>& x) const { return biped_reset_function(c, x); }
  bool strike_ok(const BipedState<double>& x) const { return x[0] < 0; }
  double speed(const BipedState<double>& x) const { return x[2]; }
  BipedState<double> reset(const BipedState<double>& x) const {
    BipedState<double> y = biped_reset(c, x);
    if (rf == ResetFactor::strike_angle) y[2] = x[2] * std::cos(x[0]);
    return y;
  }
};

}  // namespace

SimResult simulate_ip(const IPParams& p, double theta0, double omega0, const SimOptions& o) {
  p.validate();
  if (!std::isfinite(theta0)) throw ParamError("theta0", "finite", "non-finite");
  if (!std::isfinite(omega0)) throw ParamError("omega0", "finite", "non-finite");
  IPModel m{ip_constants<double>(p), p.clock, o.reset_factor, o.stance};
  return run_integrator<2>(m, {theta0, omega0}, o);
}

SimResult simulate_biped(const BipedParams& p, const BipedState<double>& x0, const SimOptions& o) {
  p.validate();
  const char* names[4] = {"theta1-0", "theta2-0", "omega1-0", "omega2-0"};
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(x0[i])) throw ParamError(names[i], "finite", "non-finite");
  BipedModel m{biped_constants<double>(p), p.ip.clock, o.reset_factor};
  return run_integrator<4>(m, x0, o);
}

// ---------------------------------------------------------------------------------------------
// Closed form: exact flow per segment, first event by a monotone-piece search.
SimResult simulate_ip_closed_form(const IPParams& p, double theta0, double omega0, const SimOptions& o) {
  p.validate();
  validate(o);
  if (o.stance != StepModel::small_angle)
    throw ParamError("method", "integrator for the ip-nonlinear stance equation (it has no closed form)", "closed-form");
  if (!std::isfinite(theta0)) throw ParamError("theta0", "finite", "non-finite");
  if (!std::isfinite(omega0)) throw ParamError("omega0", "finite", "non-finite");
  const IPConstants<double> c = ip_constants<double>(p);
  const double th_r = c.theta_reset;
  SimResult r;
  SampleGrid grid{o.sample_dt, o.t_end};
  const long last_k = grid.last();
  double t_seg = 0;
  std::array<double, 2> x = {theta0, omega0};
  if (o.store_samples) {
    push_row(r, 0.0, x.data(), 2);
    grid.next = 1;
  }
  struct Pt {
    double theta, omega, alpha, jerk;
  };
  bool armed_s = x[0] - th_r > o.arm_eps;
  bool armed_f = x[1] < 0;
  int n_strikes = 0;
  const long max_cells = long(std::ceil(o.t_end / o.closed_form_cell)) + 4;

  double clock0 = 0;  // forcing-clock time at the origin of the current flow segment
  while (true) {
    IPFlow<double> fl(c, x[0], x[1], clock0);
    auto at = [&](double tau) {
      FlowState<double> s = fl.at(tau);
      double tc = clock0 + tau;
      double dG = c.A * c.W1 * std::cos(c.W1 * tc + c.phi) - c.B * c.W2 * std::cos(c.W2 * tc);
      return Pt{s.theta, s.omega, s.alpha, c.k2 * s.omega + dG};
    };
    const double H = o.t_end - t_seg;
    const double h = o.closed_form_cell;
    enum { none, strike, freeze, div } kind = none;
    double tau_ev = 0;
    Pt prev = at(0.0);
    double tp = 0;
    for (long i = 1; kind == none; ++i) {
      if (i > max_cells) throw SimError("closed-form cell limit reached");
      double tq = std::min(double(i) * h, H);
      Pt cur = at(tq);
      // breakpoints: extremum of omega (alpha sign change), then zeros of omega on each piece
      double bp[4];
      int nb = 0;
      bp[nb++] = tp;
      double tm = -1;
      if ((prev.alpha > 0 && cur.alpha < 0) || (prev.alpha < 0 && cur.alpha > 0)) {
        double sgn = prev.alpha > 0 ? 1.0 : -1.0;
        tm = crossing([&](double t) { return sgn * at(t).alpha; }, tp, tq, sgn * prev.alpha, sgn * cur.alpha,
                      1e-15, o.max_root_iterations);
      }
      auto add_omega_root = [&](double lo, double hi, const Pt& plo, const Pt& phi_) {
        if ((plo.omega < 0 && phi_.omega > 0) || (plo.omega > 0 && phi_.omega < 0)) {
          double sgn = plo.omega < 0 ? -1.0 : 1.0;  // h = sgn*omega > 0 at lo
          double tz = crossing([&](double t) { return sgn * at(t).omega; }, lo, hi, sgn * plo.omega,
                               sgn * phi_.omega, 1e-15, o.max_root_iterations);
          if (tz > lo && tz < hi) bp[nb++] = tz;
        }
      };
      if (tm > tp && tm < tq) {
        Pt pm = at(tm);
        add_omega_root(tp, tm, prev, pm);
        bp[nb++] = tm;
        add_omega_root(tm, tq, pm, cur);
      } else {
        add_omega_root(tp, tq, prev, cur);
      }
      bp[nb++] = tq;
      Pt pu = prev;
      for (int k = 0; k + 1 < nb && kind == none; ++k) {
        double u = bp[k], v = bp[k + 1];
        Pt pv = (k + 2 == nb) ? cur : at(v);
        double gu = pu.theta - th_r, gv = pv.theta - th_r;
        if (armed_s && gu > 0 && gv <= 0) {
          tau_ev = crossing([&](double t) { return at(t).theta - th_r; }, u, v, gu, gv, 1e-15,
                            o.max_root_iterations);
          kind = strike;
          break;
        }
        if (gv > o.arm_eps) armed_s = true;
        if (armed_f && pu.omega < 0 && pv.omega >= 0) {
          // omega monotone on [u, v]: its zero is v (a breakpoint) or inside when omega(v) > 0
          tau_ev = (pv.omega == 0.0 || k + 2 < nb)
                       ? v
                       : crossing([&](double t) { return -at(t).omega; }, u, v, -pu.omega, -pv.omega, 1e-15,
                                  o.max_root_iterations);
          kind = freeze;
          break;
        }
        if (pv.omega < 0) armed_f = true;
        pu = pv;
      }
      if (kind != none) break;
      if (!(std::fabs(cur.theta) <= o.max_abs_state && std::fabs(cur.omega) <= o.max_abs_state)) {
        kind = div;
        tau_ev = tq;
        break;
      }
      if (tq >= H) break;
      prev = cur;
      tp = tq;
    }
    double tau_stop = kind != none ? tau_ev : H;
    if (o.store_samples) {
      while (grid.next <= last_k) {
        double tk = grid.time(grid.next);
        double tau_k = tk - t_seg;
        if ((kind == strike || kind == freeze) ? !(tau_k < tau_stop) : !(tau_k <= tau_stop)) break;
        Pt s = at(std::max(tau_k, 0.0));
        double row[2] = {s.theta, s.omega};
        push_row(r, tk, row, 2);
        ++grid.next;
      }
    }
    Pt e = at(tau_stop);
    std::array<double, 2> xe = {e.theta, e.omega};
    double t_ev = t_seg + tau_stop;
    if (kind == strike) {
      std::array<double, 2> y = {-xe[0], xe[1] * (o.reset_factor == ResetFactor::hip_angle ? c.cos_th : std::cos(xe[0]))};
      r.events.push_back({t_ev, "heel_strike", {xe.begin(), xe.end()}, {y.begin(), y.end()}});
      r.walking_time = t_ev;
      if (o.store_samples) {
        push_row(r, t_ev, xe.data(), 2);
        push_row(r, t_ev, y.data(), 2);
      }
      x = y;
      t_seg = t_ev;
      clock0 = (p.clock == ForcingClock::global) ? t_seg : 0.0;
      armed_s = x[0] - th_r > o.arm_eps;
      armed_f = x[1] < 0;
      if (++n_strikes >= o.max_events) {
        r.end = SimEnd::max_events;
        r.t_final = t_ev;
        r.x_final.assign(y.begin(), y.end());
        return r;
      }
      continue;
    }
    if (kind == freeze) {
      r.events.push_back({t_ev, "freeze", {xe.begin(), xe.end()}, {xe.begin(), xe.end()}});
      if (o.store_samples) push_row(r, t_ev, xe.data(), 2);
      if (o.stop_at_freeze) {
        r.end = SimEnd::freeze;
        r.t_final = t_ev;
        r.x_final.assign(xe.begin(), xe.end());
        return r;
      }
      // continue after the freeze with the flow restarted at the freeze state, same clock
      x = xe;
      t_seg = t_ev;
      clock0 += tau_stop;
      armed_f = false;
      armed_s = x[0] - th_r > o.arm_eps;
      continue;
    }
    r.end = kind == div ? SimEnd::diverged : SimEnd::time_limit;
    r.t_final = t_ev;
    r.x_final.assign(xe.begin(), xe.end());
    if (o.store_samples && (r.t.empty() || r.t.back() < t_ev)) push_row(r, t_ev, xe.data(), 2);
    return r;
  }
}

}  // namespace fog
