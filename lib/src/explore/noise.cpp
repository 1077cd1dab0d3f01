#include "fog/noise.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fog/io.hpp"

namespace fog::noise {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

namespace {

constexpr double kTwo53 = 1.0 / 9007199254740992.0;

/// sin(2 pi u), cos(2 pi u) for u in [0, 1), within 4 ulps (tests/test_noise.cpp, against long
/// double): u = q/4 + r with q = round(4u) and r = u - q/4 exact (|r| <= 1/8), x = 2 pi r with 2 pi
/// as a sum of two doubles, Taylor polynomials of sin x (to x^17) and cos x (to x^18) on
/// |x| <= pi/4 (truncation below 1e-19) in Estrin's scheme, and the quadrant by an index, not a
/// branch. Faster than libm's sin and cos of the rounded 2 pi u (whose argument reduction serves
/// any x), and more accurate near the zeros, where 2 pi u rounded loses the small difference.
inline void sincos_turn(double u, double& s, double& c) {
  const int q = static_cast<int>(4 * u + 0.5);
  const double r = u - 0.25 * q;
  const double x = r * 6.283185307179586 + r * 2.4492935982947064e-16;
  const double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  const double s0 = 1 - x2 * (1.0 / 6), s1 = 1.0 / 120 - x2 * (1.0 / 5040), s2 = 1.0 / 362880 - x2 * (1.0 / 39916800),
               s3 = 1.0 / 6227020800 - x2 * (1.0 / 1307674368000), s4 = 1.0 / 355687428096000;
  const double c0 = 1 - x2 * 0.5, c1 = 1.0 / 24 - x2 * (1.0 / 720), c2 = 1.0 / 40320 - x2 * (1.0 / 3628800),
               c3 = 1.0 / 479001600 - x2 * (1.0 / 87178291200), c4 = 1.0 / 20922789888000 - x2 * (1.0 / 6402373705728000);
  const double v[2] = {x * ((s0 + x4 * s1) + x8 * ((s2 + x4 * s3) + x8 * s4)),  // sin x
                       (c0 + x4 * c1) + x8 * ((c2 + x4 * c3) + x8 * c4)};       // cos x
  static constexpr double sign[2] = {1.0, -1.0};
  const int swap = q & 1;
  s = sign[(q >> 1) & 1] * v[swap];
  c = sign[((q + 1) >> 1) & 1] * v[swap ^ 1];
}

/// The Box-Muller pair `pair` (0 or 1) of step `step` of the walker whose key is
/// splitmix64(splitmix64(seed) ^ walker).
inline void normal_pair_keyed(std::uint64_t key, std::uint64_t step, int pair, double& z0, double& z1) {
  std::uint64_t h1 = splitmix64(key ^ (step * 2 + static_cast<std::uint64_t>(pair)));
  std::uint64_t h2 = splitmix64(h1);
  double u1 = (static_cast<double>(h1 >> 11) + 0.5) * kTwo53;  // (0, 1)
  double u2 = static_cast<double>(h2 >> 11) * kTwo53;          // [0, 1)
  double r = std::sqrt(-2.0 * std::log(u1)), s, c;
  sincos_turn(u2, s, c);
  z0 = r * c;
  z1 = r * s;
}

/// The Box-Muller pair `pair` (0 or 1) of step `step` of walker `walker`.
inline void normal_pair(std::uint64_t seed, std::uint64_t walker, std::uint64_t step, int pair, double& z0,
                        double& z1) {
  normal_pair_keyed(splitmix64(splitmix64(seed) ^ walker), step, pair, z0, z1);
}

std::string num(double x) { return fmt_double(x); }

/// sigma of `flag` in its range [0, 3.2] rad, [0, 100] N m, [0, 1000] N; the error names
/// `name` (the flag itself, or "sweep" for a sweep end).
void check_sigma(const std::string& flag, double s, const std::string& name = "") {
  double hi = flag == "sigma-phi" ? 3.2 : flag == "sigma-tau-l" ? 100.0 : 1000.0;
  std::string unit = flag == "sigma-phi" ? " rad" : flag == "sigma-tau-l" ? " N m" : " N";
  if (!(s >= 0 && s <= hi))
    throw ParamError(name.empty() ? flag : name, (name.empty() ? "" : flag + " in ") + "[0, " + fmt_double(hi) + "]" + unit,
                     fmt_double(s));
}

std::string flag_of(const std::string& axis) {
  if (axis == "sigma_phi") return "sigma-phi";
  if (axis == "sigma_tau_l") return "sigma-tau-l";
  return "sigma-tau-r";
}

}  // namespace

double normal(std::uint64_t seed, std::uint64_t walker, std::uint64_t step, int component) {
  if (component < 0 || component > 2) throw ParamError("component", "{0, 1, 2}", std::to_string(component));
  double z0, z1;
  normal_pair(seed, walker, step, component / 2, z0, z1);
  return component == 1 ? z1 : z0;
}

std::string to_string(Outcome o) {
  switch (o) {
    case Outcome::survived: return "survived";
    case Outcome::frozen: return "frozen";
    case Outcome::no_event: return "no_event";
  }
  return "?";
}

void Config::validate() const {
  base.validate();
  check_step_options(step);
  if (step.model != StepModel::small_angle) throw ParamError("model", "ip (the closed-form small-angle map)", to_string(step.model));
  check_initial_velocity(w0, "w0");
  if (walkers < 1 || walkers > 100000000) throw ParamError("walkers", "[1, 1e8]", std::to_string(walkers));
  if (steps < 1 || steps > 10000000) throw ParamError("steps", "[1, 1e7]", std::to_string(steps));
  if (transient < 0 || transient >= steps)
    throw ParamError("transient", "[0, steps - 1 = " + std::to_string(steps - 1) + "]", std::to_string(transient));
  if (chunk < 1 || chunk > 1000000) throw ParamError("chunk", "[1, 1e6]", std::to_string(chunk));
  check_sigma("sigma-phi", level.sigma_phi);
  check_sigma("sigma-tau-l", level.sigma_tau_l);
  check_sigma("sigma-tau-r", level.sigma_tau_r);
  if (!sweep.empty()) {
    if (sweep != "sigma_phi" && sweep != "sigma_tau_l" && sweep != "sigma_tau_r")
      throw ParamError("sweep", "one of {sigma-phi, sigma-tau-l, sigma-tau-r}", sweep);
    if (sweep_n < 2 || sweep_n > 10000) throw ParamError("sweep", "lo:hi:n with n in [2, 10000]", std::to_string(sweep_n));
    check_sigma(flag_of(sweep), sweep_from, "sweep");
    check_sigma(flag_of(sweep), sweep_to, "sweep");
  }
}

Level Config::level_at(long j) const {
  Level lv = level;
  if (sweep.empty()) return lv;
  double s = sweep::Axis{sweep_from, sweep_to, sweep_n}.at(j);
  if (sweep == "sigma_phi") lv.sigma_phi = s;
  else if (sweep == "sigma_tau_l") lv.sigma_tau_l = s;
  else lv.sigma_tau_r = s;
  return lv;
}

namespace {

/// One walker's run, a step at a time (run_walker steps one walker, run_walker_pair two in
/// lockstep through TabulatedStepper::step2; the same operations either way). The CV sums are
/// shifted by the first kept value (sums of d and d^2, d = x - x_first: no division per step);
/// finish() turns them into Welford's mean and M2.
struct WalkerRun {
  const Config& cfg;
  const Level& lv;
  const dyn::ForcingScale& fs;
  std::uint64_t key;  // splitmix64(splitmix64(seed) ^ walker): the walker's part of the hash
  double phi0, tl0, tr0, step_length;
  bool pair0, pair1;
  Walker r;
  double w;
  int n = 0;
  bool live = true;
  double kT = 0, kv = 0, sT = 0, sTT = 0, sv = 0, svv = 0;

  WalkerRun(const dyn::ForcingScale& fs_, const Config& c, const Level& l, long j)
      : cfg(c), lv(l), fs(fs_), key(splitmix64(splitmix64(c.seed) ^ static_cast<std::uint64_t>(j))),
        phi0(c.base.phi.approx()), tl0(c.base.tau_l.approx()), tr0(c.base.tau_r.approx()),
        step_length(2 * c.base.l.approx() * std::sin(std::fabs(c.base.theta_reset.approx()))),
        pair0(l.sigma_phi > 0 || l.sigma_tau_l > 0), pair1(l.sigma_tau_r > 0), w(c.w0) {}

  /// the forcing of the next step, n + 1 (a pure function of (seed, walker, n + 1))
  dyn::StepForcing forcing() const {
    const auto step = static_cast<std::uint64_t>(n + 1);
    double z0 = 0, z1 = 0, z2 = 0, unused;
    if (pair0) normal_pair_keyed(key, step, 0, z0, z1);
    if (pair1) normal_pair_keyed(key, step, 1, z2, unused);
    return dyn::StepForcing{phi0 + lv.sigma_phi * z0, (tl0 + lv.sigma_tau_l * z1) * fs.a_per_tau_l,
                            (tr0 + lv.sigma_tau_r * z2) * fs.b_per_tau_r};
  }

  /// takes step n + 1's result; live becomes false when the walker's run has ended
  void take(const StepResult& s) {
    ++n;
    if (s.status == StepStatus::freeze) {
      r.outcome = Outcome::frozen;
      r.freeze_step = n;
      live = false;
      return;
    }
    if (s.status == StepStatus::no_event) {
      r.outcome = Outcome::no_event;
      live = false;
      return;
    }
    ++r.steps_walked;
    r.walking_time += s.T;
    if (n > cfg.transient) {
      const double v = step_length / s.T;
      if (r.cv_n == 0) kT = s.T, kv = v;
      ++r.cv_n;
      const double dT = s.T - kT, dv = v - kv;
      sT += dT;
      sTT += dT * dT;
      sv += dv;
      svv += dv * dv;
    }
    w = s.w_next;
    r.w_last = w;
    if (!(w < 0)) {  // omega(T) = 0 to rounding: no forward motion left, the next step freezes
      if (n < cfg.steps) {
        r.outcome = Outcome::frozen;
        r.freeze_step = n + 1;
      }
      live = false;
      return;
    }
    if (n >= cfg.steps) live = false;
  }

  Walker finish() {
    if (r.cv_n > 0) {
      const double m = static_cast<double>(r.cv_n);
      r.mean_T = kT + sT / m;
      r.mean_v = kv + sv / m;
      r.m2_T = std::max(0.0, sTT - sT * sT / m);
      r.m2_v = std::max(0.0, svv - sv * sv / m);
    }
    return r;
  }
};

}  // namespace

Walker run_walker(dyn::TabulatedStepper& st, const dyn::ForcingScale& fs, const Config& cfg, const Level& lv,
                  long j) {
  WalkerRun a(fs, cfg, lv, j);
  while (a.live) a.take(st.step(a.w, a.forcing()));
  return a.finish();
}

void run_walker_pair(dyn::TabulatedStepper& st, const dyn::ForcingScale& fs, const Config& cfg, const Level& lv,
                     long j0, long j1, Walker out[2]) {
  WalkerRun a(fs, cfg, lv, j0), b(fs, cfg, lv, j1);
  while (a.live && b.live) {
    const double w[2] = {a.w, b.w};
    const dyn::StepForcing q[2] = {a.forcing(), b.forcing()};
    StepResult s[2];
    st.step2(w, q, s, false);
    a.take(s[0]);
    b.take(s[1]);
  }
  while (a.live) a.take(st.step(a.w, a.forcing()));
  while (b.live) b.take(st.step(b.w, b.forcing()));
  out[0] = a.finish();
  out[1] = b.finish();
}

sweep::SweepSpec walkers_spec(const Config& cfg, const std::string& command) {
  cfg.validate();
  ParamList pl = param_list(cfg.base);
  pl.push_back({"w0", fmt_double(cfg.w0)});
  pl.push_back({"walkers", std::to_string(cfg.walkers)});
  pl.push_back({"steps", std::to_string(cfg.steps)});
  pl.push_back({"transient", std::to_string(cfg.transient)});
  pl.push_back({"seed", std::to_string(cfg.seed)});
  pl.push_back({"sigma_phi", cfg.sweep == "sigma_phi" ? "swept" : fmt_double(cfg.level.sigma_phi)});
  pl.push_back({"sigma_tau_l", cfg.sweep == "sigma_tau_l" ? "swept" : fmt_double(cfg.level.sigma_tau_l)});
  pl.push_back({"sigma_tau_r", cfg.sweep == "sigma_tau_r" ? "swept" : fmt_double(cfg.level.sigma_tau_r)});
  if (!cfg.sweep.empty()) {
    pl.push_back({"sweep", cfg.sweep});
    pl.push_back({"sweep_from", fmt_double(cfg.sweep_from)});
    pl.push_back({"sweep_to", fmt_double(cfg.sweep_to)});
  }
  pl.push_back({"levels", std::to_string(cfg.levels())});
  pl.push_back({"chunk", std::to_string(cfg.chunk)});
  pl.push_back({"t_max", fmt_double(cfg.step.t_max)});
  pl.push_back({"cell", fmt_double(cfg.step.h)});
  pl.push_back({"noise", "phi_n = phi + sigma_phi xi; tau_l,n = tau_l + sigma_tau_l xi; tau_r,n = tau_r + sigma_tau_r xi "
                         "(absolute, per step, not clipped); xi standard normal, counter-based (splitmix64 + Box-Muller)"});
  pl.push_back({"columns", "freeze_step = step that froze (0 none); steps_walked = heel strikes; mean_T, m2_T, mean_v, m2_v "
                           "= Welford sums of T (s) and v = 2 l sin|theta_reset| / T (m/s) over cv_n steps after the transient"});
  sweep::SweepSpec s;
  s.n_points = cfg.levels() * cfg.chunks();
  s.comments = csv_param_header(command, pl);
  s.columns = "index,level,sigma_phi,sigma_tau_l,sigma_tau_r,walker,outcome,freeze_step,steps_walked,walking_time,w_last,"
              "cv_n,mean_T,m2_T,mean_v,m2_v\n";
  s.label = command;
  Config c = cfg;
  auto c0 = ip_constants<double>(cfg.base);
  auto fs = dyn::forcing_scale(cfg.base);
  s.point = [c, c0, fs](long i) {
    const long level = i / c.chunks(), chunk = i % c.chunks();
    const Level lv = c.level_at(level);
    dyn::TabulatedStepper st(c0, c.step);
    std::string rows, head = std::to_string(i) + "," + std::to_string(level) + "," + num(lv.sigma_phi) + "," +
                             num(lv.sigma_tau_l) + "," + num(lv.sigma_tau_r) + ",";
    const long from = chunk * c.chunk, to = std::min(c.walkers, from + c.chunk);
    // walkers in pairs (their steps interleaved; each walker's row is the same as alone)
    for (long j = from; j < to; j += 2) {
      Walker pr[2];
      if (j + 1 < to) run_walker_pair(st, fs, c, lv, j, j + 1, pr);
      else pr[0] = run_walker(st, fs, c, lv, j);
      for (long i = j; i < std::min(to, j + 2); ++i) {
      const Walker& r = pr[i - j];
      rows += head + std::to_string(i) + "," + to_string(r.outcome) + "," + std::to_string(r.freeze_step) + "," +
              std::to_string(r.steps_walked) + "," + num(r.walking_time) + "," + num(r.w_last) + "," +
              std::to_string(r.cv_n) + "," + num(r.mean_T) + "," + num(r.m2_T) + "," + num(r.mean_v) + "," +
              num(r.m2_v) + "\n";
      }
    }
    return rows;
  };
  return s;
}

// ---- statistics from the walker CSV -------------------------------------------------------

namespace {

double to_d(const std::string& s) {
  size_t pos = 0;
  double x = std::stod(s, &pos);
  if (pos != s.size()) throw std::runtime_error("walker CSV: bad number '" + s + "'");
  return x;
}
long to_l(const std::string& s) {
  size_t pos = 0;
  long x = std::stol(s, &pos);
  if (pos != s.size()) throw std::runtime_error("walker CSV: bad integer '" + s + "'");
  return x;
}

long header_long(const std::string& text, const std::string& key) {
  std::string pat = "# " + key + " = ";
  size_t p = text.find("\n" + pat);
  if (p == std::string::npos) throw std::runtime_error("walker CSV: no '" + pat + "' header line");
  p += 1 + pat.size();
  return to_l(text.substr(p, text.find('\n', p) - p));
}

}  // namespace

std::vector<LevelStats> level_stats(const std::string& text, int& steps) {
  steps = static_cast<int>(header_long(text, "steps"));
  const long walkers = header_long(text, "walkers"), levels = header_long(text, "levels");
  if (steps < 1 || walkers < 1 || levels < 1) throw std::runtime_error("walker CSV: bad steps/walkers/levels header");
  std::vector<LevelStats> out(static_cast<size_t>(levels));
  struct Acc {
    double rs = 0, rs2 = 0, fs = 0, fs2 = 0;
  };
  std::vector<Acc> acc(out.size());
  for (long j = 0; j < levels; ++j) {
    out[j].level = j;
    out[j].freezes_at.assign(static_cast<size_t>(steps) + 1, 0);
  }
  std::istringstream in(text);
  std::string line;
  bool columns = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!columns) {
      if (line.rfind("index,level,sigma_phi", 0) != 0) throw std::runtime_error("walker CSV: unexpected column line");
      columns = true;
      continue;
    }
    auto f = split_csv_line(line);
    if (f.size() != 16) throw std::runtime_error("walker CSV: row with " + std::to_string(f.size()) + " fields");
    long lv = to_l(f[1]);
    if (lv < 0 || lv >= levels) throw std::runtime_error("walker CSV: level out of range");
    LevelStats& s = out[static_cast<size_t>(lv)];
    Acc& a = acc[static_cast<size_t>(lv)];
    s.sigma = Level{to_d(f[2]), to_d(f[3]), to_d(f[4])};
    long wk = to_l(f[5]);
    if (wk < 0 || wk >= walkers) throw std::runtime_error("walker CSV: walker index out of range");
    ++s.walkers;
    long fstep = to_l(f[7]), walked = to_l(f[8]);
    if (f[6] == "frozen") {
      if (fstep < 1 || fstep > steps) throw std::runtime_error("walker CSV: freeze_step out of range");
      ++s.frozen;
      ++s.freezes_at[static_cast<size_t>(fstep)];
      a.fs += static_cast<double>(fstep);
      a.fs2 += static_cast<double>(fstep) * static_cast<double>(fstep);
    } else if (f[6] == "no_event") {
      ++s.no_event;
    } else if (f[6] == "survived") {
      ++s.censored;
    } else {
      throw std::runtime_error("walker CSV: unknown outcome '" + f[6] + "'");
    }
    double x = static_cast<double>(std::min<long>(walked, steps));
    a.rs += x;
    a.rs2 += x * x;
    long n = to_l(f[11]);
    if (n > 0) {  // Chan et al. pairwise combination of the Welford accumulators
      double mT = to_d(f[12]), m2T = to_d(f[13]), mv = to_d(f[14]), m2v = to_d(f[15]);
      double na = static_cast<double>(s.cv_n), nb = static_cast<double>(n), nn = na + nb;
      double dT = mT - s.mean_T, dv = mv - s.mean_v;
      s.mean_T += dT * nb / nn;
      s.mean_v += dv * nb / nn;
      s.cv_T += m2T + dT * dT * na * nb / nn;  // holds M2 until the end
      s.cv_v += m2v + dv * dv * na * nb / nn;
      s.cv_n += n;
    }
  }
  for (size_t j = 0; j < out.size(); ++j) {
    LevelStats& s = out[j];
    const Acc& a = acc[j];
    if (s.walkers != walkers)
      throw std::runtime_error("walker CSV: level " + std::to_string(j) + " has " + std::to_string(s.walkers) +
                               " walkers, header says " + std::to_string(walkers) + " (a shard missing?)");
    double N = static_cast<double>(s.walkers);
    s.restricted_mean = a.rs / N;
    double var = N > 1 ? std::max(0.0, (a.rs2 - N * s.restricted_mean * s.restricted_mean) / (N - 1)) : 0.0;
    s.restricted_se = std::sqrt(var / N);
    if (s.frozen > 0) {
      double F = static_cast<double>(s.frozen);
      s.frozen_mean = a.fs / F;
      double vf = F > 1 ? std::max(0.0, (a.fs2 - F * s.frozen_mean * s.frozen_mean) / (F - 1)) : 0.0;
      s.frozen_se = std::sqrt(vf / F);
    }
    if (s.cv_n > 1) {
      double n1 = static_cast<double>(s.cv_n - 1);
      s.cv_T = std::sqrt(s.cv_T / n1) / s.mean_T;
      s.cv_v = std::sqrt(s.cv_v / n1) / s.mean_v;
    } else {
      s.cv_T = s.cv_v = 0;
    }
  }
  return out;
}

std::string survival_csv(const std::vector<LevelStats>& st, int steps) {
  std::string o = "level,sigma_phi,sigma_tau_l,sigma_tau_r,n,survival,p_freeze\n";
  for (const auto& s : st) {
    std::string head = std::to_string(s.level) + "," + num(s.sigma.sigma_phi) + "," + num(s.sigma.sigma_tau_l) + "," +
                       num(s.sigma.sigma_tau_r) + ",";
    long frozen = 0;
    for (int n = 0; n <= steps; ++n) {
      frozen += s.freezes_at[static_cast<size_t>(n)];
      double p = static_cast<double>(frozen) / static_cast<double>(s.walkers);
      o += head + std::to_string(n) + "," + num(1 - p) + "," + num(p) + "\n";
    }
  }
  return o;
}

std::string summary_csv(const std::vector<LevelStats>& st, int steps) {
  std::string o =
      "level,sigma_phi,sigma_tau_l,sigma_tau_r,walkers,frozen,no_event,censored,p_freeze,p_freeze_se,"
      "mean_steps_walked,mean_steps_walked_se,mean_freeze_step,mean_freeze_step_se,cv_steps,mean_T,cv_T,mean_speed,"
      "cv_speed\n";
  (void)steps;
  for (const auto& s : st) {
    double N = static_cast<double>(s.walkers), p = static_cast<double>(s.frozen) / N;
    o += std::to_string(s.level) + "," + num(s.sigma.sigma_phi) + "," + num(s.sigma.sigma_tau_l) + "," +
         num(s.sigma.sigma_tau_r) + "," + std::to_string(s.walkers) + "," + std::to_string(s.frozen) + "," +
         std::to_string(s.no_event) + "," + std::to_string(s.censored) + "," + num(p) + "," +
         num(std::sqrt(p * (1 - p) / N)) + "," + num(s.restricted_mean) + "," + num(s.restricted_se) + "," +
         (s.frozen ? num(s.frozen_mean) : "") + "," + (s.frozen > 1 ? num(s.frozen_se) : "") + "," +
         std::to_string(s.cv_n) + "," + (s.cv_n ? num(s.mean_T) : "") + "," + (s.cv_n > 1 ? num(s.cv_T) : "") + "," +
         (s.cv_n ? num(s.mean_v) : "") + "," + (s.cv_n > 1 ? num(s.cv_v) : "") + "\n";
  }
  return o;
}

}  // namespace fog::noise
