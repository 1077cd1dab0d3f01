// fog_module.cpp -- the Python module `fog` (pybind11): the toolkit's library with numpy arrays in
// and out and the CLI's parameter names as keywords (`fog step --help`: tau_l, tau_r, phi, g, l,
// m, theta_reset, f1, f2, hip_rule, theta_h, clock). Nothing here computes: every function calls
// the library (fog_explore for exploration in double precision, fog_rigorous for proofs).
//
// Errors: fog::ParamError / std::invalid_argument (bad input) become ValueError with the one-line
// message naming the parameter and its allowed range; any other C++ exception becomes
// RuntimeError. No exception crosses the module boundary unconverted.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "fog/bvp.hpp"
#include "fog/dynamics.hpp"
#include "fog/dynamics_runs.hpp"
#include "fog/io.hpp"
#include "fog/params.hpp"
#include "fog/rigorous/bvp_verified.hpp"
#include "fog/rigorous/certificate.hpp"
#include "fog/rigorous/krawczyk.hpp"
#include "fog/rigorous/verified_step.hpp"
#include "fog/simulate.hpp"
#include "fog/step_map.hpp"
#include "guess_search.hpp"  // proofs/common: the proofs' (untrusted) periodic-orbit guess

namespace py = pybind11;
using namespace fog;
namespace fr = fog::rigorous;

namespace {

// ---- parameters ---------------------------------------------------------------------------------

/// The keyword names are the CLI flags without "--" and with '_' for '-'; ParamError names them
/// with '-' (as the CLI does). Python users see the keyword they typed.
std::string py_name(std::string s) {
  for (char& ch : s)
    if (ch == '-') ch = '_';
  return s;
}

/// Python number or text -> exact Value. A float is the exact double it is (Value::from_double);
/// an int is that integer; a str is parsed exactly (decimal, hex float, multiple of pi).
Value to_value(const py::handle& o, const std::string& name) {
  if (py::isinstance<py::bool_>(o)) throw py::type_error(name + ": a number or a str such as '-pi/2', not a bool");
  if (py::isinstance<py::str>(o)) {
    std::string s = o.cast<std::string>();
    try {
      return Value(s);
    } catch (const std::invalid_argument&) {
      throw ParamError(name, "a decimal, hex float or multiple of pi such as '-pi/2'", "'" + s + "'");
    }
  }
  if (PyIndex_Check(o.ptr()) && !PyFloat_Check(o.ptr())) return Value(py::str(py::int_(py::reinterpret_borrow<py::object>(o))).cast<std::string>());
  double x;
  try {
    x = py::float_(py::reinterpret_borrow<py::object>(o)).cast<double>();
  } catch (const py::error_already_set&) {
    throw py::type_error(name + ": a number or a str such as '-pi/2'");
  }
  if (!std::isfinite(x)) throw ParamError(name, "a finite number", std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf"));
  return Value::from_double(x);
}

int to_int(long x, const char* name, long lo, long hi) {
  if (x < lo || x > hi) throw ParamError(name, "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]", std::to_string(x));
  return static_cast<int>(x);
}

double to_finite(double x, const char* name) {
  if (!std::isfinite(x)) throw ParamError(name, "a finite number", std::isnan(x) ? "nan" : "inf");
  return x;
}

/// fog.Params: validated IP parameters with the double constants of the step map cached.
struct PyParams {
  IPParams p;
  IPConstants<double> c;
  void refresh() {
    p.validate();
    c = ip_constants<double>(p);
  }
};

const std::vector<std::string>& value_names() {
  static const std::vector<std::string> v = {"g", "l", "m", "theta_reset", "f1", "f2", "tau_l", "tau_r", "phi", "theta_h"};
  return v;
}

template <class Params>  // IPParams or const IPParams
auto value_field(Params& p, const std::string& k) -> decltype(&p.g) {
  if (k == "g") return &p.g;
  if (k == "l") return &p.l;
  if (k == "m") return &p.m;
  if (k == "theta_reset") return &p.theta_reset;
  if (k == "f1") return &p.f1;
  if (k == "f2") return &p.f2;
  if (k == "tau_l") return &p.tau_l;
  if (k == "tau_r") return &p.tau_r;
  if (k == "phi") return &p.phi;
  if (k == "theta_h") return &p.theta_h;
  return nullptr;
}

void apply_kwargs(IPParams& p, const py::kwargs& kw) {
  for (auto item : kw) {
    const std::string k = item.first.cast<std::string>();
    if (Value* v = value_field(p, k)) {
      *v = to_value(item.second, k);
    } else if (k == "hip_rule") {
      p.hip_rule = parse_hip_angle_rule(item.second.cast<std::string>());
    } else if (k == "clock") {
      p.clock = parse_forcing_clock(item.second.cast<std::string>());
    } else {
      throw py::type_error("Params: unknown parameter '" + k +
                           "' (known: g, l, m, theta_reset, f1, f2, tau_l, tau_r, phi, hip_rule, theta_h, clock)");
    }
  }
}

py::dict params_dict(const IPParams& p) {
  py::dict d;
  for (auto& kv : param_list(p))
    if (kv.first != "model") d[py::str(kv.first)] = kv.second;
  return d;
}

// ---- helpers ------------------------------------------------------------------------------------

py::array_t<double> array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

template <class I>
py::tuple enclosure(const I& x) {
  return py::make_tuple(fr::IV<I>::lo_d(x), fr::IV<I>::hi_d(x));
}

/// The stance equation: 'ip' (small angle, closed form; the default) or 'ip-nonlinear' (sin(theta),
/// Taylor integration), the values of the CLI's --model.
StepModel step_model(const std::string& model) {
  std::string m = model;
  for (char& ch : m)
    if (ch == '_') ch = '-';
  return parse_step_model(m);  // ParamError naming "model" and its values
}

StepOptions step_options(double t_max, double cell, const std::string& model = "ip") {
  StepOptions so;
  so.t_max = t_max;
  so.h = cell;
  so.model = step_model(model);
  check_step_options(so);
  return so;
}

void require_map_clock(const IPParams& p) {
  if (p.clock != ForcingClock::per_step)
    throw ParamError("clock", "per_step (the step map restarts the forcing clock at heel strike)", to_string(p.clock));
}

// ---- exploration ---------------------------------------------------------------------------------

py::dict py_step(const PyParams& P, double w, double t_max, double cell, const std::string& model) {
  const StepOptions so = step_options(t_max, cell, model);
  check_initial_velocity(w);
  const StepResult r = step(P.c, w, so);
  if (r.status == StepStatus::no_event)
    throw std::runtime_error("no heel strike and no freeze within t_max = " + fmt_double(so.t_max) + " s");
  py::dict d;
  d["status"] = to_string(r.status);
  d["w"] = w;
  if (r.status == StepStatus::step) {
    d["T"] = r.T;
    d["w_next"] = r.w_next;
    d["dT_dw"] = r.dT_dw;
    d["df_dw"] = r.df_dw;
  } else {
    d["t_freeze"] = r.t_freeze;
    d["theta_freeze"] = r.theta_freeze;
  }
  d["rigorous"] = false;
  if (so.model != StepModel::small_angle) d["model"] = to_string(so.model);
  return d;
}

py::dict py_orbit(const PyParams& P, double w0, long n, double t_max, double cell, const std::string& model) {
  const StepOptions so = step_options(t_max, cell, model);
  check_initial_velocity(w0, "w0");
  const int steps = to_int(n, "n", 1, 10000000);
  Orbit o;
  {
    py::gil_scoped_release nogil;
    o = iterate(P.c, w0, steps, so);
  }
  py::dict d;
  d["end"] = to_string(o.end);
  d["steps"] = o.T.size();
  d["w"] = array(o.w);
  d["T"] = array(o.T);
  d["df_dw"] = array(o.df_dw);
  d["walking_time"] = o.walking_time();
  if (o.end == OrbitEnd::freeze) d["t_freeze"] = o.t_freeze;
  return d;
}

dyn::DiagramOptions diagram_options(double w0, long n, long keep, std::optional<long> max_period, double period_tol,
                                    std::optional<long> lyap_steps, double t_max, double cell,
                                    const std::string& model) {
  dyn::DiagramOptions d;
  d.w0 = w0;
  d.iterations = to_int(n, "n", 1, 100000000);
  d.keep = to_int(keep, "keep", 1, n);
  d.max_period = max_period ? to_int(*max_period, "max_period", 1, keep / 2) : std::max(1, std::min(d.max_period, d.keep / 2));
  d.period_tol = period_tol;
  d.lyap_steps = lyap_steps ? to_int(*lyap_steps, "lyap_steps", 1, n) : std::min(d.lyap_steps, d.iterations);
  d.step = step_options(t_max, cell, model);
  d.validate();
  return d;
}

py::dict py_orbit_diagram(const PyParams& P, const std::string& param, py::array_t<double, py::array::c_style | py::array::forcecast> values,
                          double w0, long n, long keep, std::optional<long> max_period, double period_tol,
                          std::optional<long> lyap_steps, int threads, double t_max, double cell,
                          const std::string& model) {
  if (values.ndim() != 1) throw ParamError("values", "a 1-D array of axis values", std::to_string(values.ndim()) + "-D");
  if (threads < 0 || threads > 4096) throw ParamError("threads", "[0, 4096]", std::to_string(threads));
  dyn::BifurcationConfig cfg;
  cfg.base = P.p;
  cfg.axis = param;
  for (char& ch : cfg.axis)
    if (ch == '-') ch = '_';
  cfg.diag = diagram_options(w0, n, keep, max_period, period_tol, lyap_steps, t_max, cell, model);
  std::vector<double> q(values.data(), values.data() + values.size());
  std::vector<dyn::Attractor> a;
  {
    py::gil_scoped_release nogil;  // the library runs the values on `threads` threads
    a = dyn::bifurcation_values(cfg, q, threads);
  }
  // per point (the rows of `fog bifurcation`): index, k, w; per value: period, regime, ...
  std::vector<long> index, k;
  std::vector<double> w, qp, lyap, resid;
  std::vector<int> period, freeze_step;
  std::vector<bool> lyap_def;
  py::list regime;
  for (size_t i = 0; i < a.size(); ++i) {
    const int k0 = a[i].first_kept_step();
    for (size_t j = 0; j < a[i].points.size(); ++j) {
      index.push_back(static_cast<long>(i));
      k.push_back(k0 + static_cast<long>(j));
      w.push_back(a[i].points[j]);
      qp.push_back(q[i]);
    }
    period.push_back(a[i].period);
    freeze_step.push_back(a[i].freeze_step);
    regime.append(dyn::to_string(a[i].regime));
    lyap.push_back(a[i].lyapunov_defined ? a[i].lyapunov : std::nan(""));
    const bool walked = a[i].regime != dyn::Regime::freezing && a[i].regime != dyn::Regime::no_event;
    resid.push_back(walked ? a[i].residual : std::nan(""));
  }
  py::dict d;
  d["param"] = cfg.axis;
  d["values"] = array(q);
  d["index"] = array_of(index);
  d["x"] = array(qp);
  d["k"] = array_of(k);
  d["w"] = array(w);
  d["period"] = array_of(period);
  d["regime"] = regime;
  d["freeze_step"] = array_of(freeze_step);
  d["lyapunov"] = array(lyap);
  d["residual"] = array(resid);
  return d;
}

py::object py_lyapunov(const PyParams& P, double w0, long n, std::optional<long> lyap_steps, double t_max, double cell,
                       const std::string& model) {
  require_map_clock(P.p);
  to_int(n, "n", 2, 100000000);
  const dyn::DiagramOptions d = diagram_options(w0, n, std::min(50L, n), std::nullopt, 1e-6, lyap_steps, t_max, cell, model);
  dyn::Attractor a;
  {
    py::gil_scoped_release nogil;
    a = dyn::attractor(P.c, d);
  }
  if (!a.lyapunov_defined) return py::none();
  return py::float_(a.lyapunov);
}

py::dict py_simulate(const PyParams& P, const std::string& model, std::optional<double> theta0, double omega0,
                     std::optional<std::vector<double>> x0, const py::object& omega2_0, const std::string& swing_angle,
                     double t_end, double dt, std::optional<std::string> method, double rtol, double atol,
                     int max_events, const std::string& reset_factor, bool stop_at_freeze,
                     const std::string& stance_model) {
  SimOptions so;
  so.t_end = t_end;
  so.sample_dt = dt;
  so.rtol = rtol;
  so.atol = atol;
  so.max_events = max_events;
  so.stop_at_freeze = stop_at_freeze;
  so.reset_factor = parse_reset_factor(reset_factor);
  try {
    so.stance = step_model(stance_model);
  } catch (const ParamError&) {
    throw ParamError("stance_model", "ip or ip-nonlinear", stance_model);
  }
  validate(so);
  if (model != "ip" && model != "biped") throw ParamError("model", "ip or biped", model);
  const bool biped = model == "biped";
  std::string m = method ? *method : "integrator";  // the CLI's default
  for (char& ch : m)
    if (ch == '-') ch = '_';
  if (m != "closed_form" && m != "integrator") throw ParamError("method", "closed_form or integrator", m);
  if (biped && m == "closed_form") throw ParamError("method", "integrator for model='biped' (closed_form is IP only)", m);
  if (so.stance != StepModel::small_angle && m == "closed_form")
    throw ParamError("method", "integrator for stance_model='ip-nonlinear' (it has no closed form)", m);
  SimResult r;
  if (biped) {
    BipedParams bp;
    bp.ip = P.p;
    bp.omega2_0 = to_value(omega2_0, "omega2_0");
    bp.swing = parse_swing_angle(swing_angle);
    bp.stance = so.stance;
    bp.validate();
    const std::vector<double> s = x0 ? *x0 : std::vector<double>{0.1, -0.1, -0.6};  // fog simulate's defaults
    if (s.size() != 3) throw ParamError("x0", "(theta1, theta2, omega1): 3 numbers", std::to_string(s.size()) + " numbers");
    for (double v : s) to_finite(v, "x0");
    const BipedState<double> xs = {s[0], s[1], s[2], bp.omega2_0.approx()};
    py::gil_scoped_release nogil;
    r = simulate_biped(bp, xs, so);
  } else {
    const double th0 = to_finite(theta0 ? *theta0 : -P.p.theta_reset.approx(), "theta0");
    to_finite(omega0, "omega0");
    py::gil_scoped_release nogil;
    r = m == "closed_form" ? simulate_ip_closed_form(P.p, th0, omega0, so) : simulate_ip(P.p, th0, omega0, so);
  }
  const size_t dim = biped ? 4 : 2;
  py::array_t<double> x({static_cast<py::ssize_t>(r.x.size()), static_cast<py::ssize_t>(dim)});
  auto xm = x.mutable_unchecked<2>();
  for (size_t i = 0; i < r.x.size(); ++i)
    for (size_t j = 0; j < dim; ++j) xm(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = r.x[i].at(j);
  py::list ev;
  for (const SimEvent& e : r.events) {
    py::dict de;
    de["t"] = e.t;
    de["kind"] = e.kind;
    de["before"] = py::tuple(py::cast(e.before));
    de["after"] = py::tuple(py::cast(e.after));
    ev.append(de);
  }
  py::dict d;
  d["t"] = array(r.t);
  d["x"] = x;
  d["events"] = ev;
  d["end"] = to_string(r.end);
  d["walking_time"] = r.walking_time;
  d["heel_strikes"] = r.heel_strikes();
  d["t_final"] = r.t_final;
  d["x_final"] = array(r.x_final);
  d["model"] = model;
  d["method"] = m;
  d["stance_model"] = to_string(so.stance);
  d["rigorous"] = false;
  return d;
}

py::dict py_bvp(const PyParams& P, const py::object& theta0, const py::object& theta_T, const py::object& T,
                bool verified) {
  fr::VerifiedIPBvpSpec vs;
  vs.theta0 = to_value(theta0, "theta0");
  vs.theta_T = to_value(theta_T, "theta_T");
  vs.T = to_value(T, "T");
  IPBvpSpec spec;
  spec.theta0 = vs.theta0.approx();
  spec.theta_T = vs.theta_T.approx();
  spec.T = vs.T.approx();
  IPBvpResult r;
  fr::VerifiedIPBvp v;
  {
    py::gil_scoped_release nogil;
    r = solve_ip_bvp(P.c, spec);  // validates the spec (ParamError)
    if (verified) v = fr::verified_ip_bvp(P.p, vs);
  }
  py::dict d;
  d["status"] = to_string(r.status);
  d["reason"] = r.reason;
  d["omega0"] = r.omega0;
  d["omegaT"] = r.omegaT;
  d["speed_diff"] = r.speed_diff;
  d["residual"] = r.residual;
  d["iterations"] = r.iterations;
  d["monotone"] = r.monotone;
  if (verified) {
    py::dict dv;
    dv["status"] = fr::to_string(v.status);
    dv["reason"] = v.reason;
    dv["omega0"] = enclosure(v.omega0);
    dv["omegaT"] = enclosure(v.omegaT);
    dv["speed_diff"] = enclosure(v.speed_diff);
    d["verified"] = dv;
  }
  d["rigorous"] = verified && v.status == fr::BvpVerdict::verified;
  return d;
}

// ---- rigorous -----------------------------------------------------------------------------------

void check_rigorous_params(const IPParams& p) {
  require_map_clock(p);
  if (p.hip_rule == HipAngleRule::actual_at_strike)
    throw ParamError("hip-rule", "twice_step or fixed (actual_at_strike is a biped rule)", "actual_at_strike");
}

template <class I>
py::dict verified_step_dict(const IPParams& p, const Value& lo, const Value& hi, const fr::VerifiedStepOptions& vo) {
  using V = fr::IV<I>;
  const IPConstants<I> c = ip_constants<I>(p);  // parameters enclosed from their exact text
  const I w = V::hull(Math<I>::from_value(lo), Math<I>::from_value(hi));
  fr::VerifiedStep<I> r;
  {
    py::gil_scoped_release nogil;
    r = fr::verified_step<I>(c, w, vo);
  }
  py::dict d;
  d["status"] = fr::to_string(r.status);
  d["reason"] = r.reason;
  d["w"] = enclosure(w);
  if (r.status == fr::VStatus::verified) {
    d["T"] = enclosure(r.T);
    d["f"] = enclosure(r.f);
    d["df_dw"] = enclosure(r.df_dw);
    d["dT_dw"] = enclosure(r.dT_dw);
  } else if (r.status == fr::VStatus::freezes) {
    d["t_freeze_window"] = enclosure(r.t_freeze_bound);
  }
  d["cells"] = r.cells;
  d["newton_iterations"] = r.newton_iterations;
  d["rigorous"] = r.status == fr::VStatus::verified || r.status == fr::VStatus::freezes;
  return d;
}

py::dict py_verified_step(const PyParams& P, const py::object& w_lo, const py::object& w_hi, unsigned precision,
                          int max_subdivisions, double t_max, const std::string& model) {
  check_rigorous_params(P.p);
  const Value lo = to_value(w_lo, "w_lo");
  const Value hi = w_hi.is_none() ? lo : to_value(w_hi, "w_hi");
  if (!(lo.compare(0) < 0)) throw ParamError("w_lo", "< 0 rad/s (walking forward)", lo.text());
  if (!(hi.compare(0) < 0)) throw ParamError("w_hi", "< 0 rad/s (walking forward)", hi.text());
  if (hi.approx() < lo.approx()) throw ParamError("w_hi", ">= w_lo (" + lo.text() + ")", hi.text());
  if (max_subdivisions < 1 || max_subdivisions > 10000000)
    throw ParamError("max_subdivisions", "[1, 10000000]", std::to_string(max_subdivisions));
  if (!(t_max > 0 && t_max <= 1000)) throw ParamError("t_max", "(0, 1000] s", fmt_double(t_max));
  if (precision != 0 && (precision < 24 || precision > 100000))
    throw ParamError("precision", "0 (binary64 intervals) or [24, 100000] bits (MPFI)", std::to_string(precision));
  fr::VerifiedStepOptions vo;
  vo.max_subdivisions = max_subdivisions;
  vo.t_max = t_max;
  vo.model = step_model(model);
  if (vo.model != StepModel::small_angle && precision != 0)
    throw ParamError("precision", "0 for model='ip-nonlinear' (its validated integrator runs in binary64 intervals)",
                     std::to_string(precision));
  if (precision == 0) {
    py::dict d = verified_step_dict<fr::IntervalD>(P.p, lo, hi, vo);
    d["arithmetic"] = "IntervalD";
    if (vo.model != StepModel::small_angle) d["model"] = to_string(vo.model);
    return d;
  }
  // the MPFI working precision is a process setting as far as this module knows: one MP proof at a
  // time (the GIL is released inside, so another Python thread could otherwise change it)
  static std::mutex mp_mutex;
  py::dict d;
  {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mp_mutex);
    py::gil_scoped_acquire gil;
    fr::ScopedMpPrecision prec(precision);
    d = verified_step_dict<fr::IntervalMP>(P.p, lo, hi, vo);
  }
  d["arithmetic"] = "IntervalMP " + std::to_string(precision) + " bits";
  return d;
}

py::list enclosures(const std::vector<fr::IntervalD>& v) {
  py::list l;
  for (const auto& x : v) l.append(enclosure(x));
  return l;
}

py::dict py_prove_periodic_orbit(const PyParams& P, int period, std::optional<std::vector<double>> guess, double w0,
                                 int transient, int max_inflation, const std::string& model) {
  check_rigorous_params(P.p);
  if (period < 1 || period > 64) throw ParamError("period", "[1, 64]", std::to_string(period));
  check_initial_velocity(w0, "w0");
  if (transient < 0 || transient > 100000) throw ParamError("transient", "[0, 100000]", std::to_string(transient));
  if (max_inflation < 1 || max_inflation > 1000)
    throw ParamError("max_inflation", "[1, 1000]", std::to_string(max_inflation));
  std::vector<double> g;
  std::string guess_note = "given (untrusted)";
  if (guess) {
    g = *guess;
    if (static_cast<int>(g.size()) != period)
      throw ParamError("guess", std::to_string(period) + " values (the period)", std::to_string(g.size()) + " values");
    for (double x : g)
      if (!(std::isfinite(x) && x < 0)) throw ParamError("guess", "finite numbers < 0", fmt_double(x));
  }
  fr::OrbitOptions kopt;
  kopt.max_iterations = max_inflation;
  kopt.step.model = step_model(model);
  fr::PeriodicOrbitProof<fr::IntervalD> r;
  {
    py::gil_scoped_release nogil;
    if (!guess) g = proofs::periodic_guess(P.c, period, w0, transient, guess_note, kopt.step.model);
    if (!g.empty()) {
      std::vector<fr::IntervalD> gi(g.begin(), g.end());
      r = fr::prove_periodic_orbit<fr::IntervalD>(P.p, gi, kopt);
    } else {
      r.reason = guess_note;
    }
  }
  py::dict d;
  d["status"] = fr::to_string(r.status);
  d["reason"] = r.reason;
  d["period"] = period;
  d["guess"] = array(g);
  d["guess_note"] = guess_note;
  const bool unique = r.status == fr::ProofStatus::verified;
  d["proven"] = unique && r.minimal_period_proven();
  if (unique) {
    d["box"] = enclosures(r.box);
    d["enclosure"] = enclosures(r.x);
    d["minimal_period"] = r.minimal_period;
    d["period_reason"] = r.period_reason;
    d["multiplier"] = enclosure(r.multiplier);
    d["stability"] = fr::to_string(r.stability);
  }
  if (!g.empty()) {
    // the certificate prove-periodic-orbit writes (no parameter box), for check-certificate / fog-check
    nlohmann::json cert = fr::periodic_orbit_certificate(P.p, r, g);
    cert["inputs"]["param_box"] = nlohmann::json::object();
    if (kopt.step.model != StepModel::small_angle) cert["inputs"]["model"] = to_string(kopt.step.model);  // absent: "ip"
    d["certificate"] = cert.dump(2);
  }
  return d;
}

}  // namespace

PYBIND11_MODULE(fog, m) {
  m.doc() =
      "fog: the forced inverted-pendulum model of freezing of gait (Parakkal Unni et al. 2020).\n\n"
      "Exploration in double precision (step, orbit, orbit_diagram, lyapunov, simulate, bvp) and\n"
      "rigorous interval proofs (verified_step, prove_periodic_orbit). Parameters are keywords named\n"
      "as the flags of the `fog` program. Bad input raises ValueError naming the parameter and its\n"
      "allowed range.";

  // one-line messages naming the keyword (ParamError's names use '-', the CLI flag spelling)
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const ParamError& x) {
      std::string msg = x.what();
      const std::string from = "invalid " + x.name(), to = "invalid " + py_name(x.name());
      if (msg.compare(0, from.size(), from) == 0) msg = to + msg.substr(from.size());
      PyErr_SetString(PyExc_ValueError, msg.c_str());
    }
  });

  py::class_<PyParams> cls(m, "Params", R"doc(
Params(**kw): validated parameters of the inverted pendulum (docs/MODEL.md).

Keywords (defaults as `fog step --help`): g=9.8, l=0.6, m=70, theta_reset=-0.1, f1=1, f2=1,
tau_l=5, tau_r=35, phi='-pi/2', hip_rule='twice_step' | 'fixed' | 'actual_at_strike',
theta_h=0.2 (used with hip_rule='fixed'), clock='per_step' | 'global'.

A number may be a float, an int or a str. A float is taken as the exact double it is
(phi=-math.pi/2 is the double nearest -pi/2, not -pi/2); a str is the exact number it denotes
(phi='-pi/2', tau_l='0.1'), which the rigorous functions enclose exactly. Out-of-range values raise
ValueError naming the parameter and its range; unknown keywords raise TypeError.
Attributes read as floats (p.phi); p.text('phi') and p.as_dict() give the exact texts;
p.replace(**kw) returns a modified copy.)doc");
  cls.def(py::init([](const py::kwargs& kw) {
             PyParams P;
             apply_kwargs(P.p, kw);
             P.refresh();
             return P;
           }))
      .def("replace",
           [](const PyParams& self, const py::kwargs& kw) {
             PyParams P = self;
             apply_kwargs(P.p, kw);
             P.refresh();
             return P;
           },
           "a copy with the given parameters changed (validated)")
      .def("text",
           [](const PyParams& self, const std::string& k) {
             if (const Value* v = value_field(self.p, k)) return v->text();
             if (k == "hip_rule") return to_string(self.p.hip_rule);
             if (k == "clock") return to_string(self.p.clock);
             throw py::key_error(k);
           },
           "the exact text of a parameter ('-pi/2', '0x1.921fb54442d18p+0' for a float, ...)")
      .def("as_dict", [](const PyParams& self) { return params_dict(self.p); },
           "every parameter as its exact text (the 'params' of `fog step --json`)")
      .def("__repr__", [](const PyParams& self) {
        std::string s = "fog.Params(";
        bool first = true;
        for (auto& kv : param_list(self.p)) {
          if (kv.first == "model") continue;
          s += (first ? "" : ", ") + kv.first + "='" + kv.second + "'";
          first = false;
        }
        return s + ")";
      });
  for (const std::string& k : value_names())
    cls.def_property_readonly(k.c_str(), [k](const PyParams& self) { return value_field(self.p, k)->approx(); });
  cls.def_property_readonly("hip_rule", [](const PyParams& s) { return to_string(s.p.hip_rule); })
      .def_property_readonly("clock", [](const PyParams& s) { return to_string(s.p.clock); });

  m.def("step", &py_step, py::arg("p"), py::arg("w"), py::kw_only(), py::arg("t_max") = 30.0, py::arg("cell") = 0.02,
        py::arg("model") = "ip", R"doc(
step(p, w, *, t_max=30, cell=0.02, model='ip') -> dict: one step of the map (double precision, exploration),
the contract of `fog step --json`: status 'step' with T, w_next, dT_dw, df_dw, or status 'freeze'
with t_freeze, theta_freeze; also w and rigorous=False. w must be finite and < 0. RuntimeError if
neither event happens within t_max. model='ip-nonlinear': the stance equation with sin(theta)
(Eq. 10, Taylor integration; `fog step --model ip-nonlinear`), and the dict gets model='ip-nonlinear'.)doc");
  m.def("orbit", &py_orbit, py::arg("p"), py::arg("w0"), py::arg("n"), py::kw_only(), py::arg("t_max") = 30.0,
        py::arg("cell") = 0.02, py::arg("model") = "ip", R"doc(
orbit(p, w0, n, *, model='ip') -> dict: iterate the map n steps from w0 (stops at a freeze), as `fog orbit --json`:
end ('completed' | 'freeze'), steps, w (numpy, w_0..w_steps), T and df_dw (numpy, one per step),
walking_time, and t_freeze after a freeze.)doc");
  m.def("orbit_diagram", &py_orbit_diagram, py::arg("p"), py::arg("param"), py::arg("values"), py::kw_only(),
        py::arg("w0") = -0.433, py::arg("n") = 500, py::arg("keep") = 50, py::arg("max_period") = py::none(),
        py::arg("period_tol") = 1e-6, py::arg("lyap_steps") = py::none(), py::arg("threads") = 0,
        py::arg("t_max") = 30.0, py::arg("cell") = 0.02, py::arg("model") = "ip", R"doc(
orbit_diagram(p, param, values, *, w0=-0.433, n=500, keep=50, model='ip', ...) -> dict of numpy arrays: the
attractor from w0 after n map iterations at every value of the axis `param` ('phi', 'tau_l',
'tau_r', 'theta_reset', 'g', 'l', 'm', 'f1', 'f2' or 'w0'), the last `keep` points kept (Fig. 9:
param='phi', n=500, keep=50). Runs on `threads` threads (0 = all cores) without the GIL; the
library code of `fog bifurcation`, whose CSV rows are the per-point arrays:
  per point: index (into values), x (the axis value), k (step number), w
  per value: values, period (>= 1; 0 chaotic/undetected; -1 freeze), regime (list of str),
             freeze_step, lyapunov and residual (NaN where undefined: freezing orbits).
max_period defaults to min(25, keep // 2), lyap_steps to min(250, n) (the CLI's defaults when they fit).)doc");
  m.def("lyapunov", &py_lyapunov, py::arg("p"), py::kw_only(), py::arg("w0") = -0.433, py::arg("n") = 500,
        py::arg("lyap_steps") = py::none(), py::arg("t_max") = 30.0, py::arg("cell") = 0.02, py::arg("model") = "ip",
        R"doc(
lyapunov(p, *, w0=-0.433, n=500, lyap_steps=min(250, n), model='ip') -> float or None: the Lyapunov exponent
of the map, mean log|f'(w_i)| over the last lyap_steps of n iterations from w0 (the column of
`fog bifurcation`); None if the orbit freezes.)doc");
  m.def("simulate", &py_simulate, py::arg("p"), py::kw_only(), py::arg("model") = "ip",
        py::arg("theta0") = py::none(), py::arg("omega0") = -1.0, py::arg("x0") = py::none(),
        py::arg("omega2_0") = "1", py::arg("swing_angle") = "inertial", py::arg("t_end") = 10.0,
        py::arg("dt") = 0.01, py::arg("method") = py::none(), py::arg("rtol") = 1e-10, py::arg("atol") = 1e-12,
        py::arg("max_events") = 100000, py::arg("reset_factor") = "hip_angle", py::arg("stop_at_freeze") = true,
        py::arg("stance_model") = "ip", R"doc(
simulate(p, *, model='ip', theta0=-theta_reset, omega0=-1, t_end=10, dt=0.01, method='integrator' |
'closed_form', ...) -> dict: hybrid time-domain simulation (`fog simulate`): t (N,), x (N, 2) =
(theta, omega) samples (heel strikes twice: before and after the reset), events (list of dicts t,
kind, before, after), end, walking_time, heel_strikes, t_final, x_final.
model='biped': x0=(theta1, theta2, omega1) (default (0.1, -0.1, -0.6)), omega2_0 (the swing velocity
at t = 0 and restored at every heel strike, default 1), swing_angle='inertial' | 'relative';
x is (N, 4) = (theta1, theta2, omega1, omega2); method 'integrator' only.
The forcing clock follows p.clock. stance_model='ip-nonlinear': the stance equation with
sin(theta) (of the IP, or of the biped's stance leg; `fog simulate --stance-model ip-nonlinear`).)doc");
  m.def("bvp", &py_bvp, py::arg("p"), py::kw_only(), py::arg("theta0") = "0", py::arg("theta_T") = "-0.1",
        py::arg("T") = "0.5", py::arg("verified") = false, R"doc(
bvp(p, *, theta0=0, theta_T=-0.1, T=0.5, verified=False) -> dict: the IP boundary value problem
theta(0) = theta0, theta(T) = theta_T (`fog bvp --model ip`): status, omega0, omegaT, speed_diff
(|omega(0)| - |omega(T)|), residual, iterations, monotone. verified=True adds the interval
enclosures {status, reason, omega0, omegaT, speed_diff} as (lo, hi) of the exact boundary data.)doc");
  m.def("verified_step", &py_verified_step, py::arg("p"), py::arg("w_lo"), py::arg("w_hi") = py::none(),
        py::kw_only(), py::arg("precision") = 0u, py::arg("max_subdivisions") = fr::VerifiedStepOptions{}.max_subdivisions,
        py::arg("t_max") = fr::VerifiedStepOptions{}.t_max, py::arg("model") = "ip", R"doc(
verified_step(p, w_lo, w_hi=None, *, precision=0, model='ip') -> dict: one step PROVEN for every w in
[w_lo, w_hi] (`prove-step`), in outward-rounded interval arithmetic (precision 0: binary64
intervals; else MPFI at that many bits). w_lo, w_hi as floats (exact doubles) or str (exact
decimals, enclosed). status 'verified' with enclosures T, f, df_dw, dT_dw as (lo, hi); 'freezes'
with t_freeze_window; 'not_verified' / 'domain_error' with the reason. model='ip-nonlinear': the
validated interval Taylor integrator of the sin(theta) stance equation (binary64 intervals only).)doc");
  m.def("prove_periodic_orbit", &py_prove_periodic_orbit, py::arg("p"), py::arg("period"),
        py::arg("guess") = py::none(), py::kw_only(), py::arg("w0") = -0.433, py::arg("transient") = 500,
        py::arg("max_inflation") = fr::OrbitOptions{}.max_iterations, py::arg("model") = "ip", R"doc(
prove_periodic_orbit(p, period, guess=None, *, model='ip') -> dict: existence and uniqueness of a period-p orbit
near the (untrusted) guess by the Krawczyk operator (`prove-periodic-orbit`, IntervalD). Without a
guess, the proofs' double search (transient steps from w0). Keys: status ('verified' |
'not_verified' | 'domain_error'), reason, proven (existence + uniqueness + minimal period), and
when verified: box (verification boxes) and enclosure (orbit points) as lists of (lo, hi),
minimal_period, period_reason, multiplier (lo, hi), stability; certificate: the JSON text that
`prove-periodic-orbit --certificate` writes (check it with check-certificate or fog-check).
model='ip-nonlinear': the sin(theta) model (`prove-periodic-orbit --model ip-nonlinear`).)doc");
}
