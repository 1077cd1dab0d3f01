#include "fog/dynamics_runs.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "fog/io.hpp"

namespace fog::dyn {

void parallel_for(long n, int threads, const std::function<void(long)>& f) {
  int nt = std::max(1, std::min<int>(sweep::resolve_threads(threads), static_cast<int>(std::max(1L, n))));
  std::atomic<long> next{0};
  std::exception_ptr err;
  std::mutex mu;
  auto work = [&] {
    while (true) {
      long i = next.fetch_add(1);
      if (i >= n) return;
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lk(mu);
        if (!err) err = std::current_exception();
        next.store(n);
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < nt; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (err) std::rethrow_exception(err);
}

std::vector<std::string> parallel_map(long n, int threads, const std::function<std::string(long)>& f) {
  std::vector<std::string> out(static_cast<size_t>(std::max(0L, n)));
  parallel_for(n, threads, [&](long i) { out[static_cast<size_t>(i)] = f(i); });
  return out;
}

namespace {

// Shortest round-trip decimal text (std::to_chars), for the large sweep outputs.
std::string num(double x) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string opt_num(bool defined, double x) { return defined && std::isfinite(x) ? num(x) : ""; }

void mark_swept(ParamList& pl, const std::string& name) {
  for (auto& kv : pl)
    if (kv.first == name) kv.second = "swept";
}

Regime parse_regime(const std::string& s) {
  for (Regime r : {Regime::periodic, Regime::chaotic, Regime::undetected, Regime::freezing, Regime::no_event})
    if (to_string(r) == s) return r;
  throw std::runtime_error("unknown regime '" + s + "' in bifurcation CSV");
}

std::vector<double> linspace(double a, double b, long n) {
  sweep::Axis ax{a, b, n};
  std::vector<double> v(static_cast<size_t>(n));
  for (long i = 0; i < n; ++i) v[static_cast<size_t>(i)] = ax.at(i);
  return v;
}

void require_map_clock(const IPParams& p) {
  if (p.clock != ForcingClock::per_step)
    throw ParamError("clock", "per_step (the 1D step map restarts the forcing clock at every heel strike)",
                     to_string(p.clock));
}

}  // namespace

void add_diagram_params(ParamList& pl, const DiagramOptions& d) {
  pl.push_back({"w0", fmt_double(d.w0)});
  pl.push_back({"iterations", std::to_string(d.iterations)});
  pl.push_back({"keep", std::to_string(d.keep)});
  pl.push_back({"max_period", std::to_string(d.max_period)});
  pl.push_back({"period_tol", fmt_double(d.period_tol) + " (|w_{i+p} - w_i| <= tol (1 + |w_i|))"});
  pl.push_back({"lyap_steps", std::to_string(d.lyap_steps)});
  pl.push_back({"lyap_chaos_min", fmt_double(d.lyap_chaos_min)});
  pl.push_back({"t_max", fmt_double(d.step.t_max)});
  pl.push_back({"cell", fmt_double(d.step.h)});
  pl.push_back({"stepper", to_string(d.stepper)});
  if (d.step.model != StepModel::small_angle) pl.push_back({"step_model", to_string(d.step.model)});  // ("model" is the system)
}


// ---- Fig. 9 ---------------------------------------------------------------------------------

Attractor bifurcation_point(const BifurcationConfig& cfg, long index, double* q_out) {
  sweep::Axis ax{cfg.from, cfg.to, cfg.steps};
  double q = ax.at(index);
  if (q_out) *q_out = q;
  return bifurcation_at(cfg, q);
}

Attractor bifurcation_at(const BifurcationConfig& cfg, double q) {
  DiagramOptions d = cfg.diag;
  IPParams p = cfg.base;
  if (cfg.axis == "w0") {
    d.w0 = q;
    check_initial_velocity(q, "w0");
  } else {
    set_param(p, parse_param(cfg.axis), q);
    p.validate();
  }
  return attractor(ip_constants<double>(p), d);
}

namespace {

// Everything of a bifurcation run except the axis values.
void check_bifurcation_config(const BifurcationConfig& cfg) {
  if (cfg.axis != "w0") parse_param(cfg.axis);  // validates the name
  cfg.diag.validate();
  cfg.base.validate();
  require_map_clock(cfg.base);
}

// One axis value; a bad one is reported under `label` with the axis' allowed range.
void check_axis_value(const BifurcationConfig& cfg, double q, const std::string& label) {
  if (cfg.axis == "w0") {
    check_initial_velocity(q, (label + " (w0 axis)").c_str());
    return;
  }
  if (!std::isfinite(q)) throw ParamError(label, "finite", "non-finite");
  IPParams p = cfg.base;
  set_param(p, parse_param(cfg.axis), q);
  try {
    p.validate();
  } catch (const ParamError& e) {
    std::string w = e.what();
    auto pos = w.find("allowed ");
    throw ParamError(label, cfg.axis + " in " + (pos == std::string::npos ? w : w.substr(pos + 8)), fmt_double(q));
  }
}

}  // namespace

std::vector<Attractor> bifurcation_values(const BifurcationConfig& cfg, const std::vector<double>& values,
                                          int threads) {
  check_bifurcation_config(cfg);
  for (double q : values) check_axis_value(cfg, q, "values");
  std::vector<Attractor> out(values.size());
  parallel_for(static_cast<long>(values.size()), threads,
               [&](long i) { out[static_cast<size_t>(i)] = bifurcation_at(cfg, values[static_cast<size_t>(i)]); });
  return out;
}

sweep::SweepSpec bifurcation_spec(const BifurcationConfig& cfg, const std::string& command) {
  if (cfg.axis != "w0") parse_param(cfg.axis);  // validates the name
  if (cfg.steps < 1 || cfg.steps > 100000000) throw ParamError("steps", "[1, 1e8]", std::to_string(cfg.steps));
  if (!std::isfinite(cfg.from) || !std::isfinite(cfg.to)) throw ParamError("from/to", "finite", "non-finite");
  check_bifurcation_config(cfg);
  for (double q : {cfg.from, cfg.to}) check_axis_value(cfg, q, "from/to");  // both ends, before starting
  ParamList pl = param_list(cfg.base);
  add_diagram_params(pl, cfg.diag);
  mark_swept(pl, cfg.axis);
  pl.push_back({"axis", cfg.axis});
  pl.push_back({"from", fmt_double(cfg.from)});
  pl.push_back({"to", fmt_double(cfg.to)});
  pl.push_back({"steps", std::to_string(cfg.steps)});
  pl.push_back({"period_codes", "period >= 1 detected; 0 chaotic or undetected; -1 freeze (row holds the last w)"});
  sweep::SweepSpec s;
  s.n_points = cfg.steps;
  s.comments = csv_param_header(command, pl);
  s.columns = "index," + cfg.axis + ",k,w,period,regime,freeze_step,lyapunov,residual\n";
  s.label = command;
  BifurcationConfig c = cfg;
  s.point = [c](long i) {
    double q;
    Attractor a = bifurcation_point(c, i, &q);
    std::string head = std::to_string(i) + "," + num(q) + ",";
    std::string tail = "," + std::to_string(a.period) + "," + to_string(a.regime) + "," + std::to_string(a.freeze_step) +
                       "," + opt_num(a.lyapunov_defined, a.lyapunov) + "," +
                       opt_num(a.regime != Regime::freezing && a.regime != Regime::no_event, a.residual) + "\n";
    std::string rows;
    const int k0 = a.first_kept_step();
    for (size_t j = 0; j < a.points.size(); ++j)
      rows += head + std::to_string(k0 + static_cast<int>(j)) + "," + num(a.points[j]) + tail;
    return rows;
  };
  return s;
}

std::vector<RegimeRun> regime_runs_from_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool columns_seen = false;
  long last_index = -1;
  std::vector<double> q;
  std::vector<Attractor> a;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!columns_seen) {
      columns_seen = true;
      continue;
    }
    auto f = split_csv_line(line);
    if (f.size() < 6) throw std::runtime_error("bifurcation CSV: short row: " + line);
    long idx = std::stol(f[0]);
    if (idx == last_index) continue;
    last_index = idx;
    q.push_back(std::stod(f[1]));
    Attractor at;
    at.period = std::stoi(f[4]);
    at.regime = parse_regime(f[5]);
    a.push_back(at);
  }
  return regime_runs(q, a);
}

std::string regime_runs_csv(const std::vector<RegimeRun>& runs, const std::string& axis) {
  std::string s = "regime," + axis + "_from," + axis + "_to,count,min_period,max_period\n";
  for (const auto& r : runs)
    s += to_string(r.regime) + "," + fmt_double(r.from) + "," + fmt_double(r.to) + "," + std::to_string(r.count) + "," +
         std::to_string(r.min_period) + "," + std::to_string(r.max_period) + "\n";
  return s;
}

std::string regime_summary(const std::vector<RegimeRun>& runs, const std::string& axis) {
  std::map<std::string, std::pair<double, double>> extent;
  std::map<std::string, long> count;
  std::set<int> periods;
  for (const auto& r : runs) {
    std::string k = to_string(r.regime);
    double lo = std::min(r.from, r.to), hi = std::max(r.from, r.to);
    if (!extent.count(k)) extent[k] = {lo, hi};
    extent[k].first = std::min(extent[k].first, lo);
    extent[k].second = std::max(extent[k].second, hi);
    count[k] += r.count;
    if (r.regime == Regime::periodic)
      for (int p = r.min_period; p <= r.max_period; ++p) periods.insert(p);
  }
  std::ostringstream o;
  for (auto& kv : count)
    o << kv.first << ": " << kv.second << " values, " << axis << " in [" << fmt_double(extent[kv.first].first) << ", "
      << fmt_double(extent[kv.first].second) << "]\n";
  o << "runs (maximal intervals of one regime): " << runs.size() << "\n";
  if (!periods.empty()) {
    o << "periods seen in periodic runs (range per run, listed as min..max): ";
    bool first = true;
    for (const auto& r : runs)
      if (r.regime == Regime::periodic && r.count >= 3) {
        o << (first ? "" : ", ") << "[" << fmt_double(r.from) << ", " << fmt_double(r.to) << "]: " << r.min_period
          << (r.max_period != r.min_period ? ".." + std::to_string(r.max_period) : "");
        first = false;
      }
    o << "\n";
  }
  return o.str();
}

// ---- Figs. 10-12 ----------------------------------------------------------------------------

void MapsConfig::validate() const {
  base.validate();
  require_map_clock(base);
  if (!(w_from < w_to) || !(w_to < 0)) throw ParamError("w-from/w-to", "w-from < w-to < 0", fmt_double(w_from) + ", " + fmt_double(w_to));
  if (w_steps < 2 || w_steps > 10000000) throw ParamError("w-steps", "[2, 1e7]", std::to_string(w_steps));
  if (max_n < 1 || max_n > 16) throw ParamError("max-n", "[1, 16]", std::to_string(max_n));
  if (!family.empty()) {
    Param q = parse_param(family);
    if (values.empty()) throw ParamError("values", "a non-empty list for --family", "empty");
    for (double v : values) {
      IPParams p = base;
      set_param(p, q, v);
      p.validate();
    }
  }
}

namespace {
struct Panel {
  double value;
  IPParams p;
};
std::vector<Panel> panels(const MapsConfig& cfg) {
  std::vector<Panel> out;
  if (cfg.family.empty()) {
    out.push_back({0.0, cfg.base});
  } else {
    Param q = parse_param(cfg.family);
    for (double v : cfg.values) {
      IPParams p = cfg.base;
      set_param(p, q, v);
      out.push_back({v, p});
    }
  }
  return out;
}
std::string maps_header(const MapsConfig& cfg, const std::string& command, const std::string& what) {
  ParamList pl = param_list(cfg.base);
  if (!cfg.family.empty()) {
    mark_swept(pl, cfg.family);
    std::string vals;
    for (double v : cfg.values) vals += (vals.empty() ? "" : " ") + fmt_double(v);
    pl.push_back({"family", cfg.family});
    pl.push_back({"values", vals});
  }
  pl.push_back({"w_from", fmt_double(cfg.w_from)});
  pl.push_back({"w_to", fmt_double(cfg.w_to)});
  pl.push_back({"w_steps", std::to_string(cfg.w_steps)});
  pl.push_back({"max_n", std::to_string(cfg.max_n)});
  pl.push_back({"t_max", fmt_double(cfg.step.t_max)});
  pl.push_back({"cell", fmt_double(cfg.step.h)});
  if (cfg.step.model != StepModel::small_angle) pl.push_back({"step_model", to_string(cfg.step.model)});
  pl.push_back({"content", what});
  return csv_param_header(command, pl);
}
}  // namespace

std::string maps_csv(const MapsConfig& cfg, const std::string& command, int threads) {
  cfg.validate();
  auto pans = panels(cfg);
  std::vector<IPConstants<double>> cs;
  for (auto& p : pans) cs.push_back(ip_constants<double>(p.p));
  std::vector<double> ws = linspace(cfg.w_from, cfg.w_to, cfg.w_steps);
  std::string fam = cfg.family.empty() ? "value" : cfg.family;
  const long chunk = 64, per_panel = (cfg.w_steps + chunk - 1) / chunk;
  long total = static_cast<long>(pans.size()) * per_panel;
  auto rows = parallel_map(total, threads, [&](long id) {
    size_t pi = static_cast<size_t>(id / per_panel);
    long j0 = (id % per_panel) * chunk, j1 = std::min(cfg.w_steps, j0 + chunk);
    TabulatedStepper st(cs[pi], cfg.step);
    std::string s;
    for (long j = j0; j < j1; ++j) {
      double w = ws[static_cast<size_t>(j)];
      std::string pre = std::to_string(pi) + "," + fmt_double(pans[pi].value) + "," + fmt_double(w) + ",";
      double x = w, dx = 1;
      int freeze_at = 0;
      bool dead = false;
      for (int n = 1; n <= cfg.max_n; ++n) {
        if (!dead) {
          StepResult r = st.step(x);
          if (r.status == StepStatus::step) {
            dx *= r.df_dw;
            x = r.w_next;
            if (!(x < 0)) dead = true, freeze_at = n + 1;
          } else {
            dead = true;
            freeze_at = (r.status == StepStatus::freeze) ? n : -1;
          }
        }
        if (dead && freeze_at <= n)
          s += pre + std::to_string(n) + ",,," + std::to_string(freeze_at) + "\n";
        else
          s += pre + std::to_string(n) + "," + fmt_double(x) + "," + fmt_double(dx) + ",0\n";
      }
    }
    return s;
  });
  std::string out = maps_header(cfg, command, "f^n(w) with (f^n)'(w); empty where undefined; freeze_at = step that froze (-1 no event)");
  out += "panel," + fam + ",w,n,fn,dfn,freeze_at\n";
  for (auto& r : rows) out += r;
  return out;
}

std::string crossings_csv(const MapsConfig& cfg, const std::string& command, int threads) {
  cfg.validate();
  auto pans = panels(cfg);
  std::vector<double> ws = linspace(cfg.w_from, cfg.w_to, cfg.w_steps);
  std::string fam = cfg.family.empty() ? "value" : cfg.family;
  long total = static_cast<long>(pans.size()) * cfg.max_n;
  auto rows = parallel_map(total, threads, [&](long id) {
    size_t pi = static_cast<size_t>(id / cfg.max_n);
    int n = static_cast<int>(id % cfg.max_n) + 1;
    auto c = ip_constants<double>(pans[pi].p);
    std::string s;
    for (const Crossing& x : diagonal_crossings(c, n, ws, cfg.step))
      s += std::to_string(pi) + "," + fmt_double(pans[pi].value) + "," + std::to_string(n) + "," + fmt_double(x.w) + "," +
           fmt_double(x.multiplier) + "," + (x.stable ? "1" : "0") + "," + std::to_string(x.min_period) + "," +
           fmt_double(x.residual) + "\n";
    return s;
  });
  std::string out = maps_header(cfg, command, "points where f^n crosses the diagonal (f^n(w) = w), refined; jumps rejected");
  out += "panel," + fam + ",n,w,multiplier,stable,min_period,residual\n";
  for (auto& r : rows) out += r;
  return out;
}

// ---- Fig. 13 --------------------------------------------------------------------------------

void continuation_csv(const IPParams& base, const ContinuationOptions& opt, const std::string& command,
                      std::string& curves_csv, std::string& events_csv, ContinuationResult* result) {
  base.validate();
  require_map_clock(base);
  ContinuationResult r = continue_fixed_points(base, opt);
  ParamList pl = param_list(base);
  std::string qn = to_string(opt.q);
  mark_swept(pl, qn);
  pl.push_back({"n", std::to_string(opt.n)});
  pl.push_back({"param", qn});
  pl.push_back({"q_min", fmt_double(opt.q_min)});
  pl.push_back({"q_max", fmt_double(opt.q_max)});
  pl.push_back({"x_min", fmt_double(opt.x_min)});
  pl.push_back({"x_max", fmt_double(opt.x_max)});
  pl.push_back({"seed_q", std::to_string(opt.seed_q)});
  pl.push_back({"seed_x", std::to_string(opt.seed_x)});
  pl.push_back({"ds_max", fmt_double(opt.ds_max)});
  pl.push_back({"tol", fmt_double(opt.tol)});
  pl.push_back({"method", "pseudo-arclength continuation of f^n(x; q) = x, seeds from grid sign changes"});
  if (opt.step.model != StepModel::small_angle) {
    pl.push_back({"step_model", to_string(opt.step.model)});
    pl.push_back({"dq_method", "central difference of f^n in q, h = 1e-6 (1 + |q|)"});
  }
  pl.push_back({"seeds", std::to_string(r.seeds)});
  pl.push_back({"seeds_on_traced_curves", std::to_string(r.seeds_on_curves)});
  std::string h = csv_param_header(command, pl);
  curves_csv = h + "curve,i," + qn + ",x,multiplier,stable,min_period\n";
  events_csv = h + "curve,event," + qn + ",x,multiplier\n";
  for (size_t k = 0; k < r.curves.size(); ++k) {
    const Curve& cv = r.curves[k];
    for (size_t i = 0; i < cv.points.size(); ++i) {
      const CurvePoint& p = cv.points[i];
      curves_csv += std::to_string(k) + "," + std::to_string(i) + "," + fmt_double(p.q) + "," + fmt_double(p.x) + "," +
                    fmt_double(p.multiplier) + "," + (p.stable ? "1" : "0") + "," + std::to_string(p.min_period) + "\n";
    }
    for (const CurveEvent& e : cv.events)
      events_csv += std::to_string(k) + "," + to_string(e.type) + "," + fmt_double(e.q) + "," + fmt_double(e.x) + "," +
                    fmt_double(e.multiplier) + "\n";
  }
  if (result) *result = std::move(r);
}

// ---- Fig. 14 --------------------------------------------------------------------------------

sweep::SweepSpec period3_spec(const Period3Config& cfg, const std::string& command) {
  cfg.base.validate();
  require_map_clock(cfg.base);
  DiagramOptions d = cfg.diag;
  d.w0 = cfg.w0;
  d.validate();
  if (!(cfg.w_from < cfg.w_to && cfg.w_to < 0)) throw ParamError("w-from/w-to", "w-from < w-to < 0", fmt_double(cfg.w_from));
  if (cfg.w_steps < 2) throw ParamError("w-steps", ">= 2", std::to_string(cfg.w_steps));
  for (auto* ax : {&cfg.tau_l, &cfg.tau_r})
    if (ax->steps < 1 || !(ax->from >= 0) || !(ax->to >= 0)) throw ParamError("tau axis", "steps >= 1, values >= 0", fmt_double(ax->from));
  sweep::Grid2D g{cfg.tau_l, cfg.tau_r};
  ParamList pl = param_list(cfg.base);
  add_diagram_params(pl, d);
  mark_swept(pl, "tau_l");
  mark_swept(pl, "tau_r");
  pl.push_back({"tau_l_axis", fmt_double(cfg.tau_l.from) + ":" + fmt_double(cfg.tau_l.to) + ":" + std::to_string(cfg.tau_l.steps)});
  pl.push_back({"tau_r_axis", fmt_double(cfg.tau_r.from) + ":" + fmt_double(cfg.tau_r.to) + ":" + std::to_string(cfg.tau_r.steps)});
  pl.push_back({"w_grid", fmt_double(cfg.w_from) + ":" + fmt_double(cfg.w_to) + ":" + std::to_string(cfg.w_steps)});
  pl.push_back({"p3_points", "roots of f^3(x) = x of least period 3 on the w grid (3 per orbit inside the window)"});
  sweep::SweepSpec s;
  s.n_points = g.size();
  s.comments = csv_param_header(command, pl);
  s.columns = "index,tau_l,tau_r,attractor_period,regime,p3_points,p3_stable,p1_points,p1_stable\n";
  s.label = command;
  std::vector<double> ws = linspace(cfg.w_from, cfg.w_to, cfg.w_steps);
  IPParams base = cfg.base;
  s.point = [g, d, ws, base](long i) {
    auto [tl, tr] = g.at(i);
    IPParams p = base;
    set_param(p, Param::tau_l, tl);
    set_param(p, Param::tau_r, tr);
    auto c = ip_constants<double>(p);
    Attractor a = attractor(c, d);
    int p3 = 0, p3s = 0, p1 = 0, p1s = 0;
    for (const Crossing& x : diagonal_crossings(c, 3, ws, d.step)) {
      if (x.min_period == 3) {
        ++p3;
        p3s += x.stable;
      } else if (x.min_period == 1) {
        ++p1;
        p1s += x.stable;
      }
    }
    return std::to_string(i) + "," + fmt_double(tl) + "," + fmt_double(tr) + "," + std::to_string(a.period) + "," +
           to_string(a.regime) + "," + std::to_string(p3) + "," + std::to_string(p3s) + "," + std::to_string(p1) + "," +
           std::to_string(p1s) + "\n";
  };
  return s;
}

// ---- Table 1 --------------------------------------------------------------------------------

Table1Config Table1Config::paper() {
  Table1Config c;
  IPParams f10;  // Fig. 10: tau_r = 35, phi = -1.57, theta_reset = -0.1
  f10.phi = "-1.57";
  IPParams f11;  // Fig. 11: tau_r = 35, tau_l = 5, theta_reset = -0.1
  IPParams f12a = f10;  // Fig. 12A: tau_l = 5, phi = -1.57
  IPParams f12b = f10;  // Fig. 12B: tau_r = 35, phi = -1.57, tau_l = 0.5
  f12b.tau_l = "0.5";
  c.rows = {{"tau_l", 0, 5, "Figure 10", f10, false},
            {"phi", -6.28, -1.28, "Figure 11", f11, false},
            {"tau_r", 30, 55, "Figure 12A", f12a, false},
            {"theta_reset", -0.05, -0.15, "Figure 12B", f12b, true}};
  return c;
}

namespace {
struct T1Sample {
  double q;
  int n[4] = {0, 0, 0, 0}, ns[4] = {0, 0, 0, 0};  // least-period 1..3 points in the window, stable ones
  double freeze_speed = 0;   // largest |w| on the grid whose first step freezes (0: none)
  double freeze_fraction = 0;
  Attractor a;
};

std::string short_num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

std::string trend_word(double first, double last) {
  if (last > first) return "rises";
  if (last < first) return "falls";
  return "does not change";
}

std::string seq_attractor(const std::vector<T1Sample>& s, bool magnitude) {
  std::string out, prev;
  for (const auto& x : s) {
    std::string k = x.a.regime == Regime::periodic ? "period " + std::to_string(x.a.period) : to_string(x.a.regime);
    if (k != prev) out += (out.empty() ? "" : " -> ") + k + " (from " + short_num(magnitude ? std::fabs(x.q) : x.q) + ")";
    prev = k;
  }
  return out;
}
}  // namespace

void table1(const Table1Config& cfg, const std::string& command, std::string& data_csv, std::string& statements,
            int threads) {
  if (cfg.samples < 2 || cfg.samples > 100000) throw ParamError("samples", "[2, 100000]", std::to_string(cfg.samples));
  if (!(cfg.low_from < cfg.low_to && cfg.low_to < 0)) throw ParamError("low window", "low_from < low_to < 0", fmt_double(cfg.low_from));
  if (!(cfg.freeze_from < -0.01)) throw ParamError("freeze-from", "< -0.01", fmt_double(cfg.freeze_from));
  if (cfg.w_steps < 2) throw ParamError("w-steps", ">= 2", std::to_string(cfg.w_steps));
  cfg.diag.validate();
  std::vector<double> wl = linspace(cfg.low_from, cfg.low_to, cfg.w_steps);
  std::vector<double> wf = linspace(cfg.freeze_from, -0.01, cfg.w_steps);
  ParamList pl;
  pl.push_back({"samples", std::to_string(cfg.samples)});
  pl.push_back({"low_speed_window", "[" + fmt_double(cfg.low_from) + ", " + fmt_double(cfg.low_to) + "] rad/s"});
  pl.push_back({"freeze_grid", "[" + fmt_double(cfg.freeze_from) + ", -0.01] rad/s"});
  pl.push_back({"w_steps", std::to_string(cfg.w_steps)});
  add_diagram_params(pl, cfg.diag);
  for (size_t r = 0; r < cfg.rows.size(); ++r) {
    const auto& row = cfg.rows[r];
    std::string pre = "row" + std::to_string(r + 1) + "_";
    pl.push_back({pre + "param", row.param + " over [" + fmt_double(row.from) + ", " + fmt_double(row.to) + "] (" + row.figure + ")"});
    for (auto& kv : param_list(row.base))
      if (kv.first != row.param && kv.first != "model") pl.push_back({pre + kv.first, kv.second});
  }
  data_csv = csv_param_header(command, pl);
  data_csv +=
      "row,param,value,p1_points,p1_stable,p2_points,p2_stable,p3_points,p3_stable,freeze_speed,freeze_fraction,"
      "attractor_period,attractor_regime\n";
  statements.clear();
  const long S = cfg.samples;
  long total = static_cast<long>(cfg.rows.size()) * S;
  std::vector<T1Sample> all(static_cast<size_t>(total));
  parallel_map(total, threads, [&](long id) {
    const auto& row = cfg.rows[static_cast<size_t>(id / S)];
    long k = id % S;
    T1Sample& s = all[static_cast<size_t>(id)];
    s.q = sweep::Axis{row.from, row.to, S}.at(k);
    IPParams p = row.base;
    set_param(p, parse_param(row.param), s.q);
    p.validate();
    auto c = ip_constants<double>(p);
    for (int n = 1; n <= 3; ++n)
      for (const Crossing& x : diagonal_crossings(c, n, wl, cfg.diag.step))
        if (x.min_period == n) {
          ++s.n[n];
          s.ns[n] += x.stable;
        }
    long fr = 0;
    TabulatedStepper stepper(c, cfg.diag.step);
    for (double w : wf) {
      StepResult st = stepper.step(w);
      if (st.status == StepStatus::freeze) {
        ++fr;
        s.freeze_speed = std::max(s.freeze_speed, std::fabs(w));
      }
    }
    s.freeze_fraction = static_cast<double>(fr) / static_cast<double>(wf.size());
    s.a = attractor(c, cfg.diag);
    return std::string();
  });
  for (size_t r = 0; r < cfg.rows.size(); ++r) {
    const auto& row = cfg.rows[r];
    std::vector<T1Sample> s(all.begin() + static_cast<long>(r) * S, all.begin() + static_cast<long>(r + 1) * S);
    for (const auto& x : s)
      data_csv += std::to_string(r + 1) + "," + row.param + "," + fmt_double(x.q) + "," + std::to_string(x.n[1]) + "," +
                  std::to_string(x.ns[1]) + "," + std::to_string(x.n[2]) + "," + std::to_string(x.ns[2]) + "," +
                  std::to_string(x.n[3]) + "," + std::to_string(x.ns[3]) + "," + fmt_double(x.freeze_speed) + "," +
                  fmt_double(x.freeze_fraction) + "," + std::to_string(x.a.period) + "," + to_string(x.a.regime) + "\n";
    // order by the raised quantity
    if (row.magnitude)
      std::sort(s.begin(), s.end(), [](const T1Sample& a, const T1Sample& b) { return std::fabs(a.q) < std::fabs(b.q); });
    else
      std::sort(s.begin(), s.end(), [](const T1Sample& a, const T1Sample& b) { return a.q < b.q; });
    std::string name = row.magnitude ? "|" + row.param + "|" : row.param;
    auto val = [&](double q) {
      char b[32];
      std::snprintf(b, sizeof b, "%.4g", row.magnitude ? std::fabs(q) : q);
      return std::string(b);
    };
    std::ostringstream o;
    o << row.figure << ": raising " << name << " from " << val(s.front().q) << " to " << val(s.back().q) << ":\n";
    const char* names[4] = {"", "period-1", "period-2", "period-3"};
    for (int n = 1; n <= 3; ++n) {
      int first = s.front().n[n], last = s.back().n[n], mx = 0;
      for (auto& x : s) mx = std::max(mx, x.n[n]);
      o << "  - " << names[n] << " points in the low-speed window: " << first << " -> " << last;
      if (mx == 0) {
        o << " (none anywhere in the range)";
      } else {
        if (first == 0) {
          for (auto& x : s)
            if (x.n[n] > 0) {
              o << "; they appear at " << name << " = " << val(x.q);
              break;
            }
        }
        if (last == 0) {
          for (auto it = s.rbegin(); it != s.rend(); ++it)
            if (it->n[n] > 0) {
              o << "; they disappear after " << name << " = " << val(it->q);
              break;
            }
        }
        if (first > 0 && last > 0) o << " (the count " << trend_word(first, last) << ", max " << mx << ")";
        int st = 0, tot = 0;
        for (auto& x : s) st += x.ns[n], tot += x.n[n];
        o << "; stable: " << st << " of " << tot << " points summed over the samples";
      }
      o << "\n";
    }
    {  // saddle-node (fold) and period-doubling (flip) points of f(x) = x by continuation
      ContinuationOptions co;
      co.n = 1;
      co.q = parse_param(row.param);
      co.q_min = std::min(row.from, row.to);
      co.q_max = std::max(row.from, row.to);
      co.x_min = cfg.low_from;
      co.x_max = cfg.low_to;
      co.seed_q = 11;
      co.seed_x = 200;
      co.step = cfg.diag.step;
      ContinuationResult cr = continue_fixed_points(row.base, co);
      std::vector<double> folds, flips;
      for (const auto& cv : cr.curves)
        for (const auto& e : cv.events) {
          if (e.type == EventType::fold) folds.push_back(e.q);
          if (e.type == EventType::flip) flips.push_back(e.q);
        }
      auto list = [&](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        std::string t;
        for (double x : v) t += (t.empty() ? "" : ", ") + val(x);
        return t.empty() ? std::string("none") : t;
      };
      o << "  - continuation of f(x) = x in the low-speed window: folds (a pair of fixed points "
           "is born or dies) at "
        << name << " = " << list(folds) << "; flips (f' = -1, period doubling) at " << name << " = " << list(flips)
        << "\n";
    }
    double f0 = s.front().freeze_speed, f1 = s.back().freeze_speed;
    char fb[96];
    std::snprintf(fb, sizeof fb, "%.4f -> %.4f", f0, f1);
    o << "  - freezing boundary (largest |w| on the grid whose first step freezes): " << fb
      << " rad/s: it " << trend_word(f0, f1);
    if (f1 > f0) o << " (freezing starts at higher speeds)";
    if (f1 < f0) o << " (freezing only at lower speeds)";
    o << "\n  - attractor from w0 = " << fmt_double(cfg.diag.w0) << ": " << seq_attractor(s, row.magnitude) << "\n";
    statements += o.str();
  }
}

}  // namespace fog::dyn
