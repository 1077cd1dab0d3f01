// fog/clinical.hpp -- the clinical questions of the paper's Discussion asked of the model
// (exploration code in double precision, NOT rigorous):
//
//   variability     coefficient of variation (CV = population sd / mean) of the step times T_n and
//                   of the step speeds |w_n| on the attractor of the map (after the transient; the
//                   window of fog::dyn::attractor), with the Lyapunov exponent and the distance of
//                   phi to the proven period-doubling points phi_k and to the phi_inf estimate.
//                   A walker that freezes is reported as frozen and gets no statistics.
//   predictability  how many steps ahead "frozen by step n or not" can be predicted from an
//                   initial speed known to +-eps: the first step at which the members of the
//                   ensemble w0 + eps * u_j (u_j evenly spaced in [-1, 1]) disagree.
//   shrinking       trend of step length, step time and speed over the last k steps before a
//                   freeze, on the IP map and on the biped (Fig. 5) simulation.
//
// Each run is a fog::sweep::SweepSpec (threads, shards, checkpoint/resume, progress); the
// summaries are computed from the run's CSV text (so they also work on merged shards).
#pragma once

#include <string>
#include <vector>

#include "fog/dynamics.hpp"
#include "fog/params.hpp"
#include "fog/sweep.hpp"

namespace fog::dyn {

// ---- variability ------------------------------------------------------------------------------

/// Mean and CV of the step times and speeds of a walking attractor.
struct StepStats {
  bool defined = false;  ///< false for freezing / no_event attractors
  int n = 0;             ///< steps in the statistics
  double mean_T = 0, cv_T = 0;          ///< step time, s; CV (dimensionless, not %)
  double mean_speed = 0, cv_speed = 0;  ///< |w| at the start of the next step, rad/s
  double cv_stride = 0;  ///< CV of the stride times T_n + T_{n+1} (a stride is two steps, as in the clinic)
};
/// Statistics over the kept window of `a` (points and times). For a periodic attractor of
/// period p only the last floor(n / p) p steps are used, so the CV is that of whole periods
/// (and the strides wrap around the window, which then holds whole periods).
StepStats step_stats(const Attractor& a);
/// Population CV of a sample (sd / |mean|, sd with 1/n); 0 for fewer than 2 values.
double coefficient_of_variation(const std::vector<double>& x);

/// The proven period-doubling points phi_k (enclosures) and the extrapolated phi_inf.
struct CascadeMarks {
  std::vector<int> k;
  std::vector<double> lo, hi;  ///< enclosure of phi_k (proven levels only)
  double phi_inf = 0;          ///< geometric-tail estimate (not proven)
  bool has_phi_inf = false;
  std::string source;          ///< file or "--phi-k" (recorded in the CSV header)
  bool empty() const { return k.empty() && !has_phi_inf; }
};
/// Reads a cascade certificate (JSON of prove-cascade: levels[].{k, phi: [lo, hi] hex, proven},
/// phi_inf_estimate.with_feigenbaum_delta). Throws std::invalid_argument naming the problem.
CascadeMarks parse_cascade_certificate(const std::string& json_text, const std::string& source);

struct VariabilityConfig {
  IPParams base;                 ///< defaults: tau_l = 5, tau_r = 35 (Fig. 9)
  std::string axis1 = "phi";     ///< first axis (a Param name)
  sweep::Axis a1{-2 * 3.141592653589793, 0, 400};
  std::string axis2;             ///< second axis ("" = a 1-D sweep)
  sweep::Axis a2{20, 60, 41};
  DiagramOptions diag;           ///< set by default_diag(): 2000 iterations, 500 kept
  CascadeMarks marks;
  static DiagramOptions default_diag();
};
/// Columns: index,<axis1>[,<axis2>],regime,period,freeze_step,steps,mean_T,cv_T,mean_speed,
/// cv_speed,cv_stride,lyapunov,nearest_k,dist_phi_k,dist_phi_inf (dist = phi - phi_k midpoint, signed;
/// empty without marks). Statistics are empty for a frozen walker.
sweep::SweepSpec variability_spec(const VariabilityConfig& cfg, const std::string& command);
/// The statistics at one grid point (for tests).
StepStats variability_point(const VariabilityConfig& cfg, long index, Attractor* a_out = nullptr);

// ---- predictability ---------------------------------------------------------------------------

struct PredictabilityConfig {
  IPParams base;                      ///< default: the defaults (phi = -pi/2)
  double w_from = -0.6, w_to = -0.3;  ///< centres w0: the low-speed window, rad/s
  long w_count = 200;
  double eps_from = 1e-2, eps_to = 1e-8;  ///< log grid of eps
  long eps_steps = 7;
  int members = 3;                    ///< ensemble size (>= 2; the two ends and evenly between)
  int max_steps = 2000;               ///< steps followed; no disagreement by then = censored
  StepOptions step;
  Stepper stepper = Stepper::tabulated;
  void validate() const;
};
/// One (eps, w0) cell.
struct Prediction {
  double eps = 0, w0 = 0;
  int horizon = 0;        ///< steps 1..horizon: every member agrees on "frozen by step n"
  bool censored = false;  ///< no disagreement within max_steps (horizon = max_steps)
  int first_freeze = 0;   ///< earliest freeze step among the members (0: none)
  int centre_freeze = 0;  ///< freeze step of the centre w0 (0: none)
  double ftle = 0;        ///< mean log|f'| of the centre orbit over its first `horizon` steps
  bool ftle_defined = false;
};
Prediction predict_point(const PredictabilityConfig& cfg, long index);
/// Columns: index,eps,w0,horizon,censored,first_freeze,centre_freeze,ftle,log_inv_eps
sweep::SweepSpec predictability_spec(const PredictabilityConfig& cfg, const std::string& command);
/// Per eps: eps,n,uncertain,frac_uncertain,median,q1,q3,mean_ftle,lambda,predicted from the run's
/// CSV. "Uncertain" cells are those whose members disagree within max_steps (the others are
/// predictable for every n: all members freeze at the same step, or none freezes); the quartiles
/// of the horizon are over the uncertain cells. lambda = `lambda` if > 0, else the median over the
/// uncertain cells of their FTLE (> 0); predicted = log(1/eps) / lambda.
std::string predictability_summary(const std::string& csv_text, double lambda = 0);

// ---- shrinking steps --------------------------------------------------------------------------

enum class WalkModel { ip, biped };
std::string to_string(WalkModel m);
WalkModel parse_walk_model(const std::string& s);  ///< "ip" | "biped"; ParamError("model") otherwise

struct ShrinkingConfig {
  WalkModel model = WalkModel::ip;
  BipedParams base;               ///< IP: base.ip; biped: all (Fig. 5 values by fig5())
  sweep::Axis tau_l{3, 7, 5}, tau_r{25, 45, 5};
  sweep::Axis w0{-0.6, -0.3, 40}; ///< IP: w0; biped: omega1(0), rad/s
  double theta1_0 = 0.1, theta2_0 = -0.1;  ///< biped initial angles (Fig. 5)
  int k = 4;                      ///< last k completed steps before the freeze (>= 2)
  int max_steps = 500;            ///< IP: map steps followed; biped: heel strikes
  double t_end = 200;             ///< biped: simulated time, s
  StepOptions step;
  static ShrinkingConfig fig5();  ///< biped at Fig. 5: tau_l 2.3, tau_r 15.74, omega2^0 = 2
  void validate() const;
};
/// Columns: index,tau_l,tau_r,w0,steps,froze,used,slope_len,slope_T,slope_speed,len_last,
/// len_first,T_last,T_first,speed_last,speed_first. Slopes are least-squares slopes per step over
/// the last `used` = min(k, steps) steps before the freeze (empty if the walker did not freeze or
/// took fewer than 2 steps). IP: the step length is 2 |theta_reset| on every step, so slope_len
/// is 0 and the trend shows in T and the speed |w_n|; biped: length = |theta1| at heel strike.
sweep::SweepSpec shrinking_spec(const ShrinkingConfig& cfg, const std::string& command);
/// Over the freezes with >= 2 steps: count, fraction with slope_len < 0 (shrinking), with
/// slope_T > 0 (lengthening step time), with slope_speed < 0 (slowing), mean slopes.
std::string shrinking_summary(const std::string& csv_text, const std::string& model);

// ---- interventions (exploration side of `fog interventions`) ----------------------------------

/// Fates of n initial speeds evenly spaced in [lo, hi] (double map, max_steps steps each): frozen,
/// reached speeds faster than `fast_below` (|w| above the basin boundary: fast walking), or still
/// walking slowly after max_steps (slow walking).
struct SpeedCensus {
  int n = 0, frozen = 0, fast = 0, slow = 0;
  double mean_freeze_steps = 0;  ///< over the frozen ones (0 if none)
};
SpeedCensus speed_census(const IPConstants<double>& c, double lo, double hi, int n, int max_steps, double fast_below);

/// Least-squares slope of y against 0, 1, ..., n-1 (0 for n < 2).
double ls_slope(const std::vector<double>& y);

}  // namespace fog::dyn
