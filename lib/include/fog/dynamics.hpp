// fog/dynamics.hpp -- one-dimensional dynamics of the IP step map f(w) in double precision
// (exploration code, NOT rigorous; the proofs live in fog/rigorous/).
//
//   orbit diagram   attractor(): iterate from w0, drop the transient, keep the last points,
//                   detect the period (smallest p with |w_{i+p} - w_i| <= tol (1 + |w_i|) over the
//                   kept window), freezing (and after how many steps), Lyapunov exponent
//                   (mean log|f'(w_i)| over the post-transient steps), regime classification.
//   map iterates    map_iterate(): f^n(w) with (f^n)'(w) (chain rule) and, optionally,
//                   d f^n / d q for one model parameter q (forward AD through Dual<double>
//                   and implicit differentiation of the reset condition).
//   diagonal        diagonal_crossings(): points with f^n(w) = w on a w grid, refined by a
//                   bracketed secant/bisection; jumps of f^n (freezing boundary, discontinuities
//                   of the first crossing time) are rejected, not reported as crossings.
//   continuation    continue_fixed_points(): curves of f^n(x; q) = x in the (q, x) plane by
//                   pseudo-arclength continuation (tangent predictor, Newton corrector on the
//                   bordered system), folds (dq/ds changes sign) and flips ((f^n)' = -1)
//                   located along the curve, stability |(f^n)'| < 1 at every point.
//                   Seeds come from a coarse grid; the curves themselves from continuation.
//
// Every iterative routine has an iteration bound and reports hitting it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/params.hpp"
#include "fog/step_map.hpp"

namespace fog::dyn {

/// The step map with per-parameter tables: the first-crossing search of fog::step (one
/// implementation, lib/src/model/first_crossing.hpp: march cells of width h, split a cell at
/// an interior maximum of omega, bracketed Newton polish), with the w-independent parts of the
/// closed-form flow at the cell ends (cosh, sinh of k t_i and the particular solution p, p',
/// p'', p''' at t_i) computed once per parameter set, each directly with libm (no
/// recurrences), so a cell costs a few flops plus the polish. Since theta0 = -theta_reset is
/// fixed, theta(t_i; w) = a ch_i + b(w) sh_i + p_i is linear in b(w) = (w - p'(0))/k. Not
/// thread-safe (tables grow lazily): one per thread. Agreement with fog::step is checked in
/// tests/test_dynamics.cpp.
///
/// step(w, forcing) is the same map with THIS step's forcing phase and amplitudes (phi, A, B)
/// instead of those of the constants (step-to-step noise, `fog noise`). Given g, l, f1, f2,
/// theta_reset and theta_h, the closed-form flow is linear in (w, A cos phi, A sin phi, A, B), so
/// its table holds only the t-only basis functions (cosh, sinh of k t_i, sin, cos of W1 t_i and
/// W2 t_i) and a cell end is a few dot products; between grid times the root polishes use the
/// addition theorems from the nearest grid time (no libm call per evaluation).
struct StepForcing {
  double phi = 0;  ///< phase of the leading-leg torque, rad
  double A = 0;    ///< tau_l / (m l^2), rad/s^2 (IPConstants::A of that tau_l)
  double B = 0;    ///< tau_r sin(theta_h) / (m l), rad/s^2 (IPConstants::B of that tau_r)
};
/// A and B per unit tau_l and tau_r for the parameters p (A = tau_l * a_per_tau_l, ...): the
/// forcing amplitudes are linear in the torques.
struct ForcingScale {
  double a_per_tau_l = 0, b_per_tau_r = 0;
};
ForcingScale forcing_scale(const IPParams& p);

class TabulatedStepper {
 public:
  explicit TabulatedStepper(const IPConstants<double>& c, const StepOptions& opt = {});
  StepResult step(double w);
  /// One step with this step's forcing (c's A, B, phi are ignored). Throws ParamError on a
  /// non-finite forcing or w not finite and < 0.
  StepResult step(double w, const StepForcing& q);
  /// Two independent steps, out[i] = step(w[i], q[i]) to the last bit: their closed-form
  /// searches run interleaved, so that one's latency hides the other's (the noisy walkers are
  /// stepped in pairs).
  /// With derivs false, dT_dw and df_dw may be left 0 (a walker needs only T and w_next).
  void step2(const double w[2], const StepForcing q[2], StepResult out[2], bool derivs = true);
  const IPConstants<double>& constants() const { return c_; }

 private:
  struct Row {
    double ch, sh, p, dp, ddp, dddp;
  };
  const Row& row(int i);
  void grow_basis(int i);
  void grow_to(double t);  ///< the basis rows up to the grid time nearest t (and one more)
  void phase_sincos(double phi, double& s, double& c) const;
  static void check_forcing(double w, const StepForcing& q);
  IPConstants<double> c_;
  StepOptions opt_;
  double a_ = 0, dp0_ = 0, a1_ = 0, b2_ = 0, pconst_ = 0;
  int n_cells_ = 0;
  std::vector<Row> rows_;
  detail::BasisInverses inverses_;
  std::vector<detail::BasisRow> basis_;
  double last_phi_ = 0, sin_phi_ = 0, cos_phi_ = 1;
  double base_sin_phi_ = 0, base_cos_phi_ = 1;  ///< sin, cos of c_.phi
};

/// Which implementation of the step map the dynamics routines use.
enum class Stepper { tabulated, reference };
std::string to_string(Stepper s);
Stepper parse_stepper(const std::string& s);

/// A model parameter usable as a sweep / continuation axis.
enum class Param { tau_l, tau_r, phi, theta_reset, g, l, m, f1, f2 };
/// Accepts "tau_l", "tau-l", "phi", "theta_reset", ... ; throws ParamError("param", ...).
Param parse_param(const std::string& s);
std::string to_string(Param q);            ///< "tau_l", "phi", ...
std::string param_units(Param q);          ///< "N m", "rad", ...
/// Sets parameter q of p to the double x (exactly, via Value::from_double).
void set_param(IPParams& p, Param q, double x);
double get_param(const IPParams& p, Param q);

// ------------------------------------------------------------------------------------------
// Orbit diagram
// ------------------------------------------------------------------------------------------

enum class Regime {
  periodic,    ///< walking on a detected periodic attractor (period >= 1)
  chaotic,     ///< no period found and Lyapunov exponent > lyap_chaos_min
  undetected,  ///< no period found, Lyapunov exponent <= lyap_chaos_min (slow convergence, long period)
  freezing,    ///< the orbit froze within the iterations
  no_event,    ///< a step had neither heel strike nor freeze within the search horizon
};
std::string to_string(Regime r);

struct DiagramOptions {
  double w0 = -0.433;          ///< initial velocity, rad/s (< 0)
  int iterations = 500;        ///< map iterations (Fig. 9: 500)
  int keep = 50;               ///< last points kept (Fig. 9: 50)
  int max_period = 25;         ///< largest period tested (<= keep / 2)
  double period_tol = 1e-6;    ///< |w_{i+p} - w_i| <= period_tol (1 + |w_i|) over the window
  int lyap_steps = 250;        ///< Lyapunov exponent averaged over the last lyap_steps steps
  double lyap_chaos_min = 1e-3;///< exponent above which an aperiodic attractor is called chaotic
  StepOptions step;
  Stepper stepper = Stepper::tabulated;  ///< reference = fog::step (slower; for cross-checks)
  /// Throws ParamError naming the option when out of range.
  void validate() const;
};

struct Attractor {
  std::vector<double> points;  ///< the kept iterates (last `keep`), or the last w before freezing
  std::vector<double> times;   ///< reset time T of the step that produced points[j] (walking only)
  int period = 0;              ///< >= 1 detected, 0 chaotic / undetected, -1 freeze
  double residual = 0;         ///< max_i |w_{i+p} - w_i| for the detected (or best tested) p
  int best_period = 0;         ///< the p with the smallest residual (even if above tolerance)
  int freeze_step = 0;         ///< number of the step that froze (1-based), 0 if none
  int steps_taken = 0;         ///< completed steps (heel strikes)
  double lyapunov = 0;         ///< mean log|f'| (defined unless freeze/no_event)
  bool lyapunov_defined = false;
  Regime regime = Regime::undetected;
  bool root_iteration_limit = false;  ///< a first-crossing polish hit its iteration bound
  /// Number k of the step that produced points[0] (points[j] is w_{k+j}); for a freeze the
  /// single point is the last w before the freezing step.
  int first_kept_step() const;
};

/// Iterates the map from opt.w0 and analyses the attractor.
Attractor attractor(const IPConstants<double>& c, const DiagramOptions& opt);

/// Period detection on a finite sequence (the last `keep` entries of w): smallest p in
/// [1, max_period] with max |w[i+p] - w[i]| <= tol (1 + |w[i]|); 0 if none.
int detect_period(const std::vector<double>& w, int max_period, double tol, double* residual = nullptr,
                  int* best_period = nullptr);

/// One row of the Fig. 9 summary: a maximal run of consecutive grid values with one regime.
struct RegimeRun {
  Regime regime;
  double from, to;   ///< first and last parameter value of the run
  long count;        ///< number of grid values
  int min_period = 0, max_period = 0;  ///< range of periods (periodic runs)
};
/// Groups a regime-per-parameter sequence (ordered by parameter) into runs.
std::vector<RegimeRun> regime_runs(const std::vector<double>& q, const std::vector<Attractor>& a);

// ------------------------------------------------------------------------------------------
// Map iterates, derivatives, diagonal crossings
// ------------------------------------------------------------------------------------------

struct Iterate {
  bool defined = false;  ///< all n steps were heel strikes
  int freeze_at = 0;     ///< 1-based number of the step that froze (0: none)
  bool no_event = false; ///< a step had neither event within t_max
  double x = 0;          ///< f^n(w)
  double dx = 0;         ///< (f^n)'(w)
  double dq = 0;         ///< d f^n(w) / d q (only with a ParamJet)
  std::vector<double> orbit;  ///< w, f(w), ..., f^n(w) (defined steps)
};

/// Constants of the model as dual numbers seeded in parameter q (derivative w.r.t. q).
struct ParamJet {
  Param q;
  IPConstants<Dual<double>> cd;
};
ParamJet make_param_jet(const IPParams& p, Param q);

/// d f(w) / d q at a known heel-strike time T of the step from w (implicit differentiation:
/// dT/dq = -(dtheta/dq - dtheta_reset/dq) / omega(T)).
double step_dparam(const ParamJet& j, double w, double T);

/// f^n(w) with (f^n)'(w) and, if jet != nullptr, d f^n / d q.
Iterate map_iterate(const IPConstants<double>& c, double w, int n, const StepOptions& so = {},
                    const ParamJet* jet = nullptr);
/// The same with a caller-owned stepper (reuses its tables across calls).
Iterate map_iterate(TabulatedStepper& st, double w, int n, const ParamJet* jet = nullptr);

struct Crossing {
  int n;             ///< iterate order (f^n)
  double w;          ///< f^n(w) = w
  double multiplier; ///< (f^n)'(w)
  bool stable;       ///< |multiplier| < 1
  int min_period;    ///< the least p dividing n with |f^p(w) - w| <= 1e-7 (1 + |w|)
  double residual;   ///< |f^n(w) - w|
};

/// Points where f^n crosses the diagonal between consecutive grid values of w (both defined,
/// f^n continuous across the bracket). Sorted by w.
std::vector<Crossing> diagonal_crossings(const IPConstants<double>& c, int n, const std::vector<double>& w_grid,
                                         const StepOptions& so = {});

// ------------------------------------------------------------------------------------------
// Continuation of f^n(x; q) = x
// ------------------------------------------------------------------------------------------

struct ContinuationOptions {
  int n = 1;                     ///< iterate order
  Param q = Param::tau_l;        ///< continuation parameter
  double q_min = 0, q_max = 5;   ///< parameter box
  double x_min = -1.5, x_max = -0.05;  ///< velocity box, rad/s
  int seed_q = 11;               ///< parameter values at which seeds are sampled
  int seed_x = 300;              ///< x grid points per seed parameter value
  double ds = 0.01;              ///< initial step (in box-scaled arclength)
  double ds_min = 1e-6, ds_max = 0.01;
  int max_points = 20000;        ///< per curve (bound; hitting it is reported)
  int max_newton = 12;           ///< corrector iterations per step
  double tol = 1e-11;            ///< corrector tolerance on |f^n(x) - x|
  StepOptions step;
  void validate() const;
};

struct CurvePoint {
  double q, x;        ///< parameter and velocity
  double multiplier;  ///< (f^n)'(x)
  bool stable;        ///< |multiplier| < 1
  int min_period;     ///< least p | n with f^p(x) = x (to 1e-7)
};

enum class EventType { fold, flip, end_box, end_undefined, end_closed, end_max_points, end_no_convergence };
std::string to_string(EventType e);

struct CurveEvent {
  EventType type;
  double q, x;
  double multiplier;
};

struct Curve {
  std::vector<CurvePoint> points;  ///< ordered along the curve
  std::vector<CurveEvent> events;  ///< folds, flips, and the two ends
};

struct ContinuationResult {
  std::vector<Curve> curves;
  long seeds = 0;             ///< seeds found by grid sampling
  long seeds_on_curves = 0;   ///< seeds already covered by a traced curve
};

ContinuationResult continue_fixed_points(const IPParams& base, const ContinuationOptions& opt);

}  // namespace fog::dyn
