#include "fog/clinical.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "fog/dynamics_runs.hpp"
#include "fog/io.hpp"
#include "fog/simulate.hpp"
#include "fog/step_map.hpp"

namespace fog::dyn {

namespace {

std::string opt(bool defined, double x) { return defined && std::isfinite(x) ? fmt_double(x) : ""; }

void axis_params(ParamList& pl, const std::string& name, const sweep::Axis& a) {
  pl.push_back({name + "_from", fmt_double(a.from)});
  pl.push_back({name + "_to", fmt_double(a.to)});
  pl.push_back({name + "_steps", std::to_string(a.steps)});
}

void check_axis(const std::string& flag, const sweep::Axis& a, long max_steps = 100000) {
  if (!std::isfinite(a.from) || !std::isfinite(a.to)) throw ParamError(flag + "-from/to", "finite", "non-finite");
  if (a.steps < 1 || a.steps > max_steps)
    throw ParamError(flag + "-steps", "[1, " + std::to_string(max_steps) + "]", std::to_string(a.steps));
}

// Validates a parameter axis (flags --<flag>-from/-to/-steps): both ends give a valid parameter set.
void check_param_axis(const IPParams& base, const std::string& name, const sweep::Axis& a, const std::string& flag) {
  Param q = parse_param(name);
  check_axis(flag, a);
  for (double x : {a.from, a.to}) {
    IPParams p = base;
    set_param(p, q, x);
    try {
      p.validate();
    } catch (const ParamError& e) {
      std::string w = e.what();
      auto pos = w.find("allowed ");
      throw ParamError(flag + "-from/" + flag + "-to", name + " in " + (pos == std::string::npos ? w : w.substr(pos + 8)),
                       fmt_double(x));
    }
  }
}

void mark_swept(ParamList& pl, const std::string& name) {
  for (auto& kv : pl)
    if (kv.first == name) kv.second = "swept";
}

// Rows of a CSV text (header/comment lines skipped) as fields, with the column names.
std::vector<std::vector<std::string>> csv_rows(const std::string& text, std::vector<std::string>& columns) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  columns.clear();
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (columns.empty()) {
      columns = split_csv_line(line);
      continue;
    }
    rows.push_back(split_csv_line(line));
  }
  return rows;
}

size_t column(const std::vector<std::string>& cols, const std::string& name) {
  auto it = std::find(cols.begin(), cols.end(), name);
  if (it == cols.end()) throw std::invalid_argument("CSV has no column '" + name + "'");
  return static_cast<size_t>(it - cols.begin());
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  double pos = q * static_cast<double>(v.size() - 1);
  size_t i = static_cast<size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : s / static_cast<double>(v.size());
}

std::string nan_empty(double x) { return std::isfinite(x) ? fmt_double(x) : ""; }

}  // namespace

// ---- variability ------------------------------------------------------------------------------

double coefficient_of_variation(const std::vector<double>& x) {
  if (x.size() < 2) return 0;
  double m = mean(x);
  double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size())) / std::fabs(m);
}

StepStats step_stats(const Attractor& a) {
  StepStats s;
  if (a.regime == Regime::freezing || a.regime == Regime::no_event || a.times.empty() ||
      a.times.size() != a.points.size())
    return s;
  size_t n = a.points.size();
  if (a.period > 0) n = (n / static_cast<size_t>(a.period)) * static_cast<size_t>(a.period);
  std::vector<double> T(a.times.end() - static_cast<long>(n), a.times.end());
  std::vector<double> w;
  for (size_t j = a.points.size() - n; j < a.points.size(); ++j) w.push_back(std::fabs(a.points[j]));
  s.defined = true;
  s.n = static_cast<int>(n);
  s.mean_T = mean(T);
  s.cv_T = coefficient_of_variation(T);
  s.mean_speed = mean(w);
  s.cv_speed = coefficient_of_variation(w);
  std::vector<double> stride;
  const size_t ns = a.period > 0 ? n : n - 1;
  for (size_t j = 0; j < ns; ++j) stride.push_back(T[j] + T[(j + 1) % n]);
  s.cv_stride = coefficient_of_variation(stride);
  return s;
}

CascadeMarks parse_cascade_certificate(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw std::invalid_argument("cascade certificate " + source + ": not JSON (" + e.what() + ")");
  }
  CascadeMarks m;
  m.source = source;
  if (!j.contains("levels") || !j["levels"].is_array())
    throw std::invalid_argument("cascade certificate " + source + ": no 'levels' array");
  auto num = [&](const nlohmann::json& x) {
    if (!x.is_string()) throw std::invalid_argument("cascade certificate " + source + ": phi bound is not a string");
    const std::string s = x.get<std::string>();
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);  // hex floats are exact
    if (end == s.c_str() || !std::isfinite(v))
      throw std::invalid_argument("cascade certificate " + source + ": bad number '" + s + "'");
    return v;
  };
  for (const auto& L : j["levels"]) {
    if (!L.value("proven", false)) continue;
    if (!L.contains("phi") || !L["phi"].is_array() || L["phi"].size() != 2)
      throw std::invalid_argument("cascade certificate " + source + ": a level has no phi enclosure");
    m.k.push_back(L.value("k", 0));
    m.lo.push_back(num(L["phi"][0]));
    m.hi.push_back(num(L["phi"][1]));
  }
  if (j.contains("phi_inf_estimate") && j["phi_inf_estimate"].contains("with_feigenbaum_delta")) {
    m.phi_inf = num(j["phi_inf_estimate"]["with_feigenbaum_delta"]);
    m.has_phi_inf = true;
  }
  if (m.empty()) throw std::invalid_argument("cascade certificate " + source + ": no proven level");
  return m;
}

DiagramOptions VariabilityConfig::default_diag() {
  DiagramOptions d;
  d.iterations = 2000;
  d.keep = 500;
  d.max_period = 64;
  d.lyap_steps = 1000;
  return d;
}

namespace {

IPParams variability_params(const VariabilityConfig& cfg, long index, double& q1, double& q2) {
  IPParams p = cfg.base;
  long n2 = cfg.axis2.empty() ? 1 : cfg.a2.steps;
  q1 = cfg.a1.at(index / n2);
  set_param(p, parse_param(cfg.axis1), q1);
  q2 = 0;
  if (!cfg.axis2.empty()) {
    q2 = cfg.a2.at(index % n2);
    set_param(p, parse_param(cfg.axis2), q2);
  }
  return p;
}

}  // namespace

StepStats variability_point(const VariabilityConfig& cfg, long index, Attractor* a_out) {
  double q1, q2;
  IPParams p = variability_params(cfg, index, q1, q2);
  Attractor a = attractor(ip_constants<double>(p), cfg.diag);
  StepStats s = step_stats(a);
  if (a_out) *a_out = std::move(a);
  return s;
}

sweep::SweepSpec variability_spec(const VariabilityConfig& cfg, const std::string& command) {
  cfg.diag.validate();
  cfg.base.validate();
  if (cfg.base.clock != ForcingClock::per_step)
    throw ParamError("clock", "per_step (the step map restarts the forcing clock at every heel strike)",
                     to_string(cfg.base.clock));
  check_param_axis(cfg.base, cfg.axis1, cfg.a1, "q");
  if (!cfg.axis2.empty()) {
    if (cfg.axis2 == cfg.axis1) throw ParamError("param2", "a parameter other than --param", cfg.axis2);
    check_param_axis(cfg.base, cfg.axis2, cfg.a2, "q2");
  }
  const long n = cfg.a1.steps * (cfg.axis2.empty() ? 1 : cfg.a2.steps);
  ParamList pl = param_list(cfg.base);
  add_diagram_params(pl, cfg.diag);
  mark_swept(pl, cfg.axis1);
  pl.push_back({"axis1", cfg.axis1});
  axis_params(pl, "axis1", cfg.a1);
  if (!cfg.axis2.empty()) {
    mark_swept(pl, cfg.axis2);
    pl.push_back({"axis2", cfg.axis2});
    axis_params(pl, "axis2", cfg.a2);
  }
  pl.push_back({"statistics", "over the last `keep` steps (whole periods for a periodic attractor); cv = population "
                              "sd / mean; speed = |w_n|; frozen walkers have no statistics"});
  if (cfg.marks.empty()) {
    pl.push_back({"phi_k", "none given (dist columns empty)"});
  } else {
    pl.push_back({"phi_k_source", cfg.marks.source});
    for (size_t i = 0; i < cfg.marks.k.size(); ++i)
      pl.push_back({"phi_" + std::to_string(cfg.marks.k[i]),
                    "[" + fmt_double(cfg.marks.lo[i]) + ", " + fmt_double(cfg.marks.hi[i]) + "] (proven enclosure)"});
    if (cfg.marks.has_phi_inf) pl.push_back({"phi_inf", fmt_double(cfg.marks.phi_inf) + " (estimate, not proven)"});
  }
  sweep::SweepSpec s;
  s.n_points = n;
  s.comments = csv_param_header(command, pl);
  s.columns = "index," + cfg.axis1 + (cfg.axis2.empty() ? "" : "," + cfg.axis2) +
              ",regime,period,freeze_step,steps,mean_T,cv_T,mean_speed,cv_speed,cv_stride,lyapunov,nearest_k,dist_phi_k,"
              "dist_phi_inf\n";
  s.label = command;
  VariabilityConfig c = cfg;
  s.point = [c](long i) {
    double q1, q2;
    IPParams p = variability_params(c, i, q1, q2);
    Attractor a = attractor(ip_constants<double>(p), c.diag);
    StepStats st = step_stats(a);
    std::string row = std::to_string(i) + "," + fmt_double(q1) + (c.axis2.empty() ? "" : "," + fmt_double(q2)) + "," +
                      to_string(a.regime) + "," + std::to_string(a.period) + "," + std::to_string(a.freeze_step) + "," +
                      std::to_string(a.steps_taken) + "," + opt(st.defined, st.mean_T) + "," + opt(st.defined, st.cv_T) +
                      "," + opt(st.defined, st.mean_speed) + "," + opt(st.defined, st.cv_speed) + "," +
                      opt(st.defined, st.cv_stride) + "," + opt(a.lyapunov_defined, a.lyapunov) + ",";
    const double phi = get_param(p, Param::phi);
    if (!c.marks.k.empty()) {
      size_t best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (size_t j = 0; j < c.marks.k.size(); ++j) {
        double d = phi - 0.5 * (c.marks.lo[j] + c.marks.hi[j]);
        if (std::fabs(d) < std::fabs(bd)) {
          bd = d;
          best = j;
        }
      }
      row += std::to_string(c.marks.k[best]) + "," + fmt_double(bd) + ",";
    } else {
      row += ",,";
    }
    row += c.marks.has_phi_inf ? fmt_double(phi - c.marks.phi_inf) : "";
    return row + "\n";
  };
  return s;
}

// ---- predictability ---------------------------------------------------------------------------

void PredictabilityConfig::validate() const {
  base.validate();
  if (base.clock != ForcingClock::per_step)
    throw ParamError("clock", "per_step (the step map restarts the forcing clock at every heel strike)",
                     to_string(base.clock));
  check_initial_velocity(w_from, "w-from");
  check_initial_velocity(w_to, "w-to");
  if (w_count < 1 || w_count > 1000000) throw ParamError("w-count", "[1, 1e6]", std::to_string(w_count));
  for (auto [name, e] : {std::pair<const char*, double>{"eps-from", eps_from}, {"eps-to", eps_to}})
    if (!(e >= 1e-15 && e <= 0.1)) throw ParamError(name, "[1e-15, 0.1] rad/s", fmt_double(e));
  if (eps_steps < 1 || eps_steps > 1000) throw ParamError("eps-steps", "[1, 1000]", std::to_string(eps_steps));
  if (members < 2 || members > 1000) throw ParamError("members", "[2, 1000]", std::to_string(members));
  if (max_steps < 1 || max_steps > 10000000) throw ParamError("max-steps", "[1, 1e7]", std::to_string(max_steps));
  const double wmax = std::max(w_from, w_to) + std::max(eps_from, eps_to);
  if (!(wmax < 0)) throw ParamError("w-from/w-to", "w0 + eps < 0 for every member", fmt_double(wmax));
  check_step_options(step);
}

Prediction predict_point(const PredictabilityConfig& cfg, long index) {
  Prediction r;
  const long e_i = index / cfg.w_count, w_i = index % cfg.w_count;
  const double le0 = std::log10(cfg.eps_from), le1 = std::log10(cfg.eps_to);
  r.eps = cfg.eps_steps == 1 ? cfg.eps_from : std::pow(10.0, sweep::Axis{le0, le1, cfg.eps_steps}.at(e_i));
  r.w0 = sweep::Axis{cfg.w_from, cfg.w_to, cfg.w_count}.at(w_i);
  IPConstants<double> c = ip_constants<double>(cfg.base);
  TabulatedStepper st(c, cfg.step);
  auto step = [&](double w) { return cfg.stepper == Stepper::tabulated ? st.step(w) : fog::step(c, w, cfg.step); };
  // freeze step of each member (0 = none within max_steps); the centre also gives its FTLE sums
  const int m = cfg.members;
  std::vector<int> F(static_cast<size_t>(m), 0);
  std::vector<double> logd;  // log|f'| along the centre orbit
  for (int j = 0; j < m; ++j) {
    double u = -1.0 + 2.0 * j / (m - 1);
    double w = r.w0 + r.eps * u;
    for (int n = 1; n <= cfg.max_steps; ++n) {
      StepResult s = step(w);
      if (s.status != StepStatus::step || !(s.w_next < 0)) {  // no_event counts as "not walking"
        F[static_cast<size_t>(j)] = n;
        break;
      }
      w = s.w_next;
    }
  }
  {
    double w = r.w0;
    for (int n = 1; n <= cfg.max_steps; ++n) {
      StepResult s = step(w);
      if (s.status != StepStatus::step || !(s.w_next < 0)) {
        r.centre_freeze = n;
        break;
      }
      logd.push_back(std::log(std::max(std::fabs(s.df_dw), 1e-300)));
      w = s.w_next;
    }
  }
  int first = 0;
  bool all_same = true;
  for (int f : F) {
    if (f != F[0]) all_same = false;
    if (f > 0 && (first == 0 || f < first)) first = f;
  }
  r.first_freeze = first;
  if (all_same) {
    r.censored = true;
    r.horizon = cfg.max_steps;
  } else {
    r.horizon = first - 1;  // steps 1..first-1: nobody frozen yet; at `first` some are, some not
  }
  const int nf = std::min<int>(r.horizon, static_cast<int>(logd.size()));
  if (nf > 0) {
    double s = 0;
    for (int i = 0; i < nf; ++i) s += logd[static_cast<size_t>(i)];
    r.ftle = s / nf;
    r.ftle_defined = true;
  }
  return r;
}

sweep::SweepSpec predictability_spec(const PredictabilityConfig& cfg, const std::string& command) {
  cfg.validate();
  ParamList pl = param_list(cfg.base);
  pl.push_back({"w_from", fmt_double(cfg.w_from)});
  pl.push_back({"w_to", fmt_double(cfg.w_to)});
  pl.push_back({"w_count", std::to_string(cfg.w_count)});
  pl.push_back({"eps_from", fmt_double(cfg.eps_from)});
  pl.push_back({"eps_to", fmt_double(cfg.eps_to)});
  pl.push_back({"eps_steps", std::to_string(cfg.eps_steps) + " (log grid)"});
  pl.push_back({"members", std::to_string(cfg.members) + " (w0 + eps u, u evenly spaced in [-1, 1])"});
  pl.push_back({"max_steps", std::to_string(cfg.max_steps)});
  pl.push_back({"t_max", fmt_double(cfg.step.t_max)});
  pl.push_back({"cell", fmt_double(cfg.step.h)});
  pl.push_back({"stepper", to_string(cfg.stepper)});
  pl.push_back({"horizon", "steps 1..horizon: all members agree on 'frozen by step n'; censored = no disagreement "
                           "within max_steps; ftle = mean log|f'| of the centre orbit over the horizon"});
  sweep::SweepSpec s;
  s.n_points = cfg.eps_steps * cfg.w_count;
  s.comments = csv_param_header(command, pl);
  s.columns = "index,eps,w0,horizon,censored,first_freeze,centre_freeze,ftle,log_inv_eps\n";
  s.label = command;
  PredictabilityConfig c = cfg;
  s.point = [c](long i) {
    Prediction r = predict_point(c, i);
    return std::to_string(i) + "," + fmt_double(r.eps) + "," + fmt_double(r.w0) + "," + std::to_string(r.horizon) + "," +
           (r.censored ? "1" : "0") + "," + std::to_string(r.first_freeze) + "," + std::to_string(r.centre_freeze) + "," +
           opt(r.ftle_defined, r.ftle) + "," + fmt_double(std::log(1.0 / r.eps)) + "\n";
  };
  return s;
}

std::string predictability_summary(const std::string& text, double lambda) {
  std::vector<std::string> cols;
  auto rows = csv_rows(text, cols);
  const size_t ie = column(cols, "eps"), ih = column(cols, "horizon"), ic = column(cols, "censored"),
               il = column(cols, "ftle");
  std::map<double, std::vector<size_t>> by_eps;  // descending order below
  std::vector<double> all_ftle;
  for (size_t r = 0; r < rows.size(); ++r) {
    by_eps[std::stod(rows[r][ie])].push_back(r);
    if (rows[r][ic] == "0" && !rows[r][il].empty()) {
      double f = std::stod(rows[r][il]);
      if (f > 0) all_ftle.push_back(f);
    }
  }
  const double lam = lambda > 0 ? lambda : quantile(all_ftle, 0.5);
  std::string out = "eps,n,uncertain,frac_uncertain,median,q1,q3,mean_ftle,lambda,predicted\n";
  for (auto it = by_eps.rbegin(); it != by_eps.rend(); ++it) {
    std::vector<double> h, f;
    for (size_t r : it->second) {
      if (rows[r][ic] == "1") continue;
      h.push_back(std::stod(rows[r][ih]));
      if (!rows[r][il].empty()) f.push_back(std::stod(rows[r][il]));
    }
    const double n = static_cast<double>(it->second.size());
    out += fmt_double(it->first) + "," + std::to_string(it->second.size()) + "," + std::to_string(h.size()) + "," +
           fmt_double(static_cast<double>(h.size()) / n) + "," + nan_empty(quantile(h, 0.5)) + "," +
           nan_empty(quantile(h, 0.25)) + "," + nan_empty(quantile(h, 0.75)) + "," + nan_empty(mean(f)) + "," +
           nan_empty(lam) + "," +
           nan_empty(lam > 0 ? std::log(1.0 / it->first) / lam : std::numeric_limits<double>::quiet_NaN()) + "\n";
  }
  return out;
}

// ---- shrinking steps --------------------------------------------------------------------------

std::string to_string(WalkModel m) { return m == WalkModel::ip ? "ip" : "biped"; }

WalkModel parse_walk_model(const std::string& s) {
  if (s == "ip") return WalkModel::ip;
  if (s == "biped") return WalkModel::biped;
  throw ParamError("model", "ip or biped", s);
}

double ls_slope(const std::vector<double>& y) {
  const size_t n = y.size();
  if (n < 2) return 0;
  const double xm = 0.5 * static_cast<double>(n - 1);
  const double ym = mean(y);
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < n; ++i) {
    sxy += (static_cast<double>(i) - xm) * (y[i] - ym);
    sxx += (static_cast<double>(i) - xm) * (static_cast<double>(i) - xm);
  }
  return sxy / sxx;
}

ShrinkingConfig ShrinkingConfig::fig5() {
  ShrinkingConfig c;
  c.model = WalkModel::biped;
  c.base.ip.tau_l = "2.3";
  c.base.ip.tau_r = "15.74";
  c.base.ip.phi = "-pi/2";
  c.base.ip.theta_reset = "-0.1";
  c.base.omega2_0 = "2";
  c.tau_l = {1.5, 3.5, 5};
  c.tau_r = {12, 20, 5};
  c.w0 = {-1.0, -0.4, 12};
  c.max_steps = 200;
  return c;
}

void ShrinkingConfig::validate() const {
  base.validate();
  check_axis("tl", tau_l);
  check_axis("tr", tau_r);
  check_axis("w0", w0);
  for (double x : {w0.from, w0.to}) check_initial_velocity(x, "w0-from/w0-to");
  for (auto [name, a] : {std::pair<const char*, sweep::Axis>{"tl", tau_l}, {"tr", tau_r}}) {
    for (double x : {a.from, a.to}) {
      BipedParams p = base;
      set_param(p.ip, std::string(name) == "tl" ? Param::tau_l : Param::tau_r, x);
      try {
        p.validate();
      } catch (const ParamError&) {
        throw ParamError(std::string(name) + "-from/to", ">= 0", fmt_double(x));
      }
    }
  }
  if (k < 2 || k > 1000) throw ParamError("k", "[2, 1000]", std::to_string(k));
  if (max_steps < 1 || max_steps > 1000000) throw ParamError("max-steps", "[1, 1e6]", std::to_string(max_steps));
  if (!(t_end > 0 && t_end <= 100000)) throw ParamError("t-end", "(0, 1e5] s", fmt_double(t_end));
  if (!(std::isfinite(theta1_0) && std::isfinite(theta2_0) && std::fabs(theta1_0) < 1.5 && std::fabs(theta2_0) < 1.5))
    throw ParamError("theta1-0/theta2-0", "(-1.5, 1.5) rad", fmt_double(theta1_0) + ", " + fmt_double(theta2_0));
  if (model == WalkModel::ip && base.ip.clock != ForcingClock::per_step)
    throw ParamError("clock", "per_step for the IP map", to_string(base.ip.clock));
  check_step_options(step);
}

namespace {

struct Walk {
  std::vector<double> len, T, speed;  ///< per completed step
  bool froze = false;
};

Walk walk_ip(const ShrinkingConfig& cfg, const IPParams& p, double w0) {
  Orbit o = iterate(ip_constants<double>(p), w0, cfg.max_steps, cfg.step);
  Walk w;
  w.froze = o.end == OrbitEnd::freeze;
  const double len = 2 * std::fabs(p.theta_reset.approx());
  for (size_t i = 0; i < o.T.size(); ++i) {
    w.len.push_back(len);
    w.T.push_back(o.T[i]);
    w.speed.push_back(std::fabs(o.w[i + 1]));
  }
  return w;
}

Walk walk_biped(const ShrinkingConfig& cfg, const BipedParams& p, double omega1_0) {
  SimOptions so;
  so.t_end = cfg.t_end;
  so.sample_dt = cfg.t_end;
  so.store_samples = false;
  so.max_events = cfg.max_steps;
  SimResult r = simulate_biped(p, {cfg.theta1_0, cfg.theta2_0, omega1_0, p.omega2_0.approx()}, so);
  Walk w;
  w.froze = r.end == SimEnd::freeze;
  double t_prev = 0;
  for (const auto& e : r.events) {
    if (e.kind != "heel_strike") continue;
    w.len.push_back(std::fabs(e.before[0]));
    w.T.push_back(e.t - t_prev);
    w.speed.push_back(std::fabs(e.before[2]));
    t_prev = e.t;
  }
  return w;
}

}  // namespace

sweep::SweepSpec shrinking_spec(const ShrinkingConfig& cfg, const std::string& command) {
  cfg.validate();
  ParamList pl = param_list(cfg.base);
  mark_swept(pl, "tau_l");
  mark_swept(pl, "tau_r");
  pl.push_back({"model", to_string(cfg.model)});
  axis_params(pl, "tau_l", cfg.tau_l);
  axis_params(pl, "tau_r", cfg.tau_r);
  axis_params(pl, cfg.model == WalkModel::ip ? "w0" : "omega1_0", cfg.w0);
  if (cfg.model == WalkModel::biped) {
    pl.push_back({"theta1_0", fmt_double(cfg.theta1_0)});
    pl.push_back({"theta2_0", fmt_double(cfg.theta2_0)});
    pl.push_back({"omega2_0_init", "omega2^0"});
    pl.push_back({"t_end", fmt_double(cfg.t_end)});
    pl.push_back({"simulation", "simulate_biped (dopri5, rtol 1e-10, atol 1e-12), stop at freeze"});
  } else {
    pl.push_back({"t_max", fmt_double(cfg.step.t_max)});
    pl.push_back({"cell", fmt_double(cfg.step.h)});
  }
  pl.push_back({"k", std::to_string(cfg.k)});
  pl.push_back({"max_steps", std::to_string(cfg.max_steps)});
  pl.push_back({"step_length", cfg.model == WalkModel::ip
                                   ? "2 |theta_reset| on every step (fixed by the model): slope_len = 0"
                                   : "|theta1| just before each heel strike (Fig. 5's step length)"});
  pl.push_back({"slopes", "least squares per step over the last `used` completed steps before the freeze"});
  sweep::SweepSpec s;
  const long n = cfg.tau_l.steps * cfg.tau_r.steps * cfg.w0.steps;
  s.n_points = n;
  s.comments = csv_param_header(command, pl);
  s.columns = std::string("index,tau_l,tau_r,") + (cfg.model == WalkModel::ip ? "w0" : "omega1_0") +
              ",steps,froze,used,slope_len,slope_T,slope_speed,len_last,len_first,T_last,T_first,speed_last,speed_first\n";
  s.label = command;
  ShrinkingConfig c = cfg;
  s.point = [c](long i) {
    const long nw = c.w0.steps, nr = c.tau_r.steps;
    const double tl = c.tau_l.at(i / (nw * nr)), tr = c.tau_r.at((i / nw) % nr), w0 = c.w0.at(i % nw);
    BipedParams p = c.base;
    set_param(p.ip, Param::tau_l, tl);
    set_param(p.ip, Param::tau_r, tr);
    Walk w = c.model == WalkModel::ip ? walk_ip(c, p.ip, w0) : walk_biped(c, p, w0);
    const int steps = static_cast<int>(w.T.size());
    std::string row = std::to_string(i) + "," + fmt_double(tl) + "," + fmt_double(tr) + "," + fmt_double(w0) + "," +
                      std::to_string(steps) + "," + (w.froze ? "1" : "0") + ",";
    const int used = std::min(c.k, steps);
    if (!w.froze || used < 2) return row + std::to_string(w.froze ? used : 0) + ",,,,,,,,,\n";
    auto tail = [&](const std::vector<double>& v) { return std::vector<double>(v.end() - used, v.end()); };
    auto L = tail(w.len), T = tail(w.T), S = tail(w.speed);
    return row + std::to_string(used) + "," + fmt_double(ls_slope(L)) + "," + fmt_double(ls_slope(T)) + "," +
           fmt_double(ls_slope(S)) + "," + fmt_double(L.back()) + "," + fmt_double(L.front()) + "," +
           fmt_double(T.back()) + "," + fmt_double(T.front()) + "," + fmt_double(S.back()) + "," +
           fmt_double(S.front()) + "\n";
  };
  return s;
}

std::string shrinking_summary(const std::string& text, const std::string& model) {
  std::vector<std::string> cols;
  auto rows = csv_rows(text, cols);
  const size_t ifz = column(cols, "froze"), iu = column(cols, "used"), il = column(cols, "slope_len"),
               it = column(cols, "slope_T"), is = column(cols, "slope_speed");
  long walkers = 0, froze = 0, n = 0, shrink = 0, longer = 0, slower = 0;
  std::vector<double> sl, st, ss;
  for (const auto& r : rows) {
    ++walkers;
    if (r[ifz] != "1") continue;
    ++froze;
    if (r[il].empty() || std::stoi(r[iu]) < 2) continue;
    ++n;
    double a = std::stod(r[il]), b = std::stod(r[it]), c = std::stod(r[is]);
    sl.push_back(a);
    st.push_back(b);
    ss.push_back(c);
    shrink += a < 0;
    longer += b > 0;
    slower += c < 0;
  }
  auto frac = [&](long x) { return n ? fmt_double(static_cast<double>(x) / static_cast<double>(n)) : std::string(); };
  return "model,walkers,froze,analysed,frac_len_shrinking,frac_T_lengthening,frac_slowing,mean_slope_len,mean_slope_T,"
         "mean_slope_speed\n" +
         model + "," + std::to_string(walkers) + "," + std::to_string(froze) + "," + std::to_string(n) + "," +
         frac(shrink) + "," + frac(longer) + "," + frac(slower) + "," + nan_empty(mean(sl)) + "," + nan_empty(mean(st)) +
         "," + nan_empty(mean(ss)) + "\n";
}

// ---- interventions ------------------------------------------------------------------------------

SpeedCensus speed_census(const IPConstants<double>& c, double lo, double hi, int n, int max_steps, double fast_below) {
  SpeedCensus s;
  s.n = n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double w0 = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
    double w = w0;
    int k = 0;
    bool frozen = false, fast = false;
    for (; k < max_steps; ++k) {
      if (w < fast_below) {
        fast = true;
        break;
      }
      const StepResult r = step(c, w);
      if (r.status != StepStatus::step) {
        frozen = true;
        break;
      }
      w = r.w_next;
    }
    if (frozen) {
      ++s.frozen;
      sum += k;
    } else if (fast || w < fast_below) {
      ++s.fast;
    } else {
      ++s.slow;
    }
  }
  s.mean_freeze_steps = s.frozen ? sum / s.frozen : 0;
  return s;
}

}  // namespace fog::dyn
