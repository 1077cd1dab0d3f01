// fog/noise.hpp -- step-to-step noise on the IP step map: Monte Carlo over walkers (`fog noise`).
// Exploration code in double precision (NOT rigorous).
//
// Noise model. Step n (n = 1, 2, ...) of walker j uses its own forcing
//     phi_n   = phi   + sigma_phi   xi_{j,n,0}     (CPG timing jitter: phase of the leading-leg torque)
//     tau_l,n = tau_l + sigma_tau_l xi_{j,n,1}     (ABSOLUTE amplitude noise, N m)
//     tau_r,n = tau_r + sigma_tau_r xi_{j,n,2}     (ABSOLUTE amplitude noise, N)
// with xi standard normal; nothing is clipped (a negative amplitude is allowed by the model's
// equations, and is rare for the sigmas of interest). g, l, m, f1, f2, theta_reset, theta_h are
// not noisy, so every step is a TabulatedStepper::step(w, forcing) of one table.
//
// Random numbers. Counter-based: xi_{j,n,i} is a pure function of (seed, j, n, i): a splitmix64
// hash chain of the four integers gives two 53-bit uniforms, Box-Muller turns them into a pair of
// normals (pair 0 -> components 0, 1; pair 1 -> component 2). No generator state is shared, so
// the results do not depend on threads, shards or the order of evaluation, and the same walker
// index sees the same xi at every noise level (common random numbers across a sigma sweep).
//
// A walker starts at w0 and takes up to `steps` steps; it ends frozen (step k froze: omega = 0
// before heel strike; freeze_step = k, k - 1 heel strikes done), no_event (neither event within
// t_max; counted as not frozen) or survived (censored at `steps`). Step times T_n and speeds
// v_n = 2 l sin|theta_reset| / T_n (m/s; the step length is the chord between the feet, fixed)
// of the heel strikes after the first `transient` are accumulated for the CVs (sums shifted by
// the first kept value; a walker's row holds Welford's mean and M2). Walkers are stepped in pairs
// (run_walker_pair), each to the same bits as alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fog/dynamics.hpp"
#include "fog/params.hpp"
#include "fog/step_map.hpp"
#include "fog/sweep.hpp"

namespace fog::noise {

/// splitmix64 finaliser (Steele, Lea, Flood 2014).
std::uint64_t splitmix64(std::uint64_t x);
/// The standard normal xi_{walker, step, component} (component 0, 1, 2) for this seed.
double normal(std::uint64_t seed, std::uint64_t walker, std::uint64_t step, int component);

struct Level {
  double sigma_phi = 0, sigma_tau_l = 0, sigma_tau_r = 0;
};

struct Config {
  IPParams base;
  StepOptions step;
  double w0 = -0.433;
  long walkers = 1000;
  int steps = 500;
  int transient = 0;        ///< heel strikes not counted in the CVs
  std::uint64_t seed = 1;
  Level level;              ///< the sigmas (the swept one is replaced by the sweep values)
  std::string sweep;        ///< "" or sigma_phi / sigma_tau_l / sigma_tau_r
  double sweep_from = 0, sweep_to = 0;
  long sweep_n = 1;         ///< number of sigma values (1 without --sweep)
  long chunk = 64;          ///< walkers per sweep point (checkpoint / shard granularity)
  void validate() const;    ///< ParamError naming the flag
  long levels() const { return sweep.empty() ? 1 : sweep_n; }
  Level level_at(long j) const;
  long chunks() const { return (walkers + chunk - 1) / chunk; }
};

enum class Outcome { survived, frozen, no_event };
std::string to_string(Outcome o);

struct Walker {
  Outcome outcome = Outcome::survived;
  int freeze_step = 0;      ///< 1-based step that froze (0: none)
  int steps_walked = 0;     ///< heel strikes
  double walking_time = 0;  ///< sum of T (time of the last heel strike)
  double w_last = 0;        ///< velocity after the last heel strike
  long cv_n = 0;            ///< steps in the CV accumulators
  double mean_T = 0, m2_T = 0, mean_v = 0, m2_v = 0;  ///< mean and M2 (sum of squared deviations) of T and v
};

/// Runs walker j at level lv with a caller-owned stepper (built from ip_constants(cfg.base)).
Walker run_walker(dyn::TabulatedStepper& st, const dyn::ForcingScale& fs, const Config& cfg, const Level& lv,
                  long j);
/// Walkers j0 and j1 stepped in lockstep (TabulatedStepper::step2 while both walk; then the one
/// left alone): out[0], out[1] equal run_walker(.., j0) and run_walker(.., j1) to the last bit.
void run_walker_pair(dyn::TabulatedStepper& st, const dyn::ForcingScale& fs, const Config& cfg, const Level& lv,
                     long j0, long j1, Walker out[2]);

/// The sweep over (level, chunk of walkers): one CSV row per walker (fog/sweep.hpp: threads,
/// shards, checkpoint, progress). Columns: index (point),level,sigma_phi,sigma_tau_l,
/// sigma_tau_r,walker,outcome,freeze_step,steps_walked,walking_time,w_last,cv_n,mean_T,m2_T,
/// mean_v,m2_v.
sweep::SweepSpec walkers_spec(const Config& cfg, const std::string& command);

/// Statistics of one level, from the walker rows.
struct LevelStats {
  long level = 0;
  Level sigma;
  long walkers = 0, frozen = 0, no_event = 0, censored = 0;
  std::vector<long> freezes_at;  ///< freezes_at[n] = walkers that froze at step n (1..steps)
  double restricted_mean = 0, restricted_se = 0;  ///< steps walked, min(., steps), over all walkers
  double frozen_mean = 0, frozen_se = 0;          ///< freeze_step over the frozen walkers
  long cv_n = 0;
  double mean_T = 0, cv_T = 0, mean_v = 0, cv_v = 0;  ///< pooled over all counted steps
};
/// Parses a walker CSV (the output of walkers_spec, merged shards included); `steps` is read
/// from its header. Throws std::runtime_error on a malformed file or a missing walker.
std::vector<LevelStats> level_stats(const std::string& walker_csv, int& steps);
/// survival CSV: level,sigma_phi,sigma_tau_l,sigma_tau_r,n,survival,p_freeze (n = 0..steps).
std::string survival_csv(const std::vector<LevelStats>& s, int steps);
/// summary CSV: one row per level.
std::string summary_csv(const std::vector<LevelStats>& s, int steps);

}  // namespace fog::noise
