// fog/step_map.hpp -- the IP step map in double precision (model code in fog_model, NOT rigorous:
// the exploration code and the proofs' untrusted candidate searches use it; verified_step proves).
//
// A step starts at theta0 = -theta_reset with omega0 = w < 0 at clock time 0. The reset time
// T(w) is the FIRST t > 0 with theta(t) = theta_reset while omega < 0 on [0, T]; the step
// freezes if omega reaches 0 first (docs/MODEL.md, "Freezing"). The first crossing is found by
// marching a fine time grid (cell width h) with the closed-form flow at the cell ends (here from
// incremental recurrences for exp and sin/cos; fog::dyn::TabulatedStepper reads the same values
// from a per-parameter table), splitting a cell at the maximum of omega (root of omega' = alpha,
// alpha going from + to -) so that omega is monotone on every piece, then polishing each root
// (maximum of omega, freeze time, reset time from a cubic Hermite guess) with a bracketed
// (safeguarded) Newton iteration. The split is skipped when omega stays clearly negative:
// max(omega at the ends) + 2 h (max|alpha| + h max|jerk| at the ends) < 0. One implementation
// serves both steppers (lib/src/model/first_crossing.hpp). The paper's bare Newton (Eq. 39)
// can converge to a later root; this cannot, up to the assumptions that omega' changes sign at
// most once per cell and that alpha and jerk inside a cell are no larger than that bound allows
// (h = 0.02 s by default, 50x shorter than the forcing period). The rigorous counterpart, which
// proves the first crossing, is fog::rigorous::verified_step.
#pragma once

#include <string>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/step_model.hpp"

namespace fog {

enum class StepStatus {
  step,      ///< heel strike at T, next velocity w_next
  freeze,    ///< omega reached 0 at t_freeze before theta reached theta_reset
  no_event,  ///< neither happened within t_max (the search horizon)
};
std::string to_string(StepStatus s);


struct StepOptions {
  StepModel model = StepModel::small_angle;
  double t_max = 30.0;   ///< search horizon, s
  double h = 0.02;       ///< grid cell width, s
  int max_newton = 80;   ///< iteration bound of each root polish (bisection fallback inside)
};

struct StepResult {
  StepStatus status = StepStatus::no_event;
  double T = 0;         ///< reset time (status == step)
  double w_next = 0;    ///< f(w) = omega(T) cos(theta_h) (status == step)
  double dT_dw = 0;     ///< T'(w) (status == step)
  double df_dw = 0;     ///< f'(w) (status == step)
  double t_freeze = 0;  ///< time at which omega = 0 (status == freeze)
  double theta_freeze = 0;  ///< theta at t_freeze (> theta_reset)
  int evaluations = 0;  ///< full closed-form evaluations used by root polishing
  bool root_iteration_limit = false;  ///< a polish hit max_newton (result still bracketed)
  bool overflow = false;  ///< status no_event because exp(k t) overflowed before any event
};

namespace detail {
/// The t-only basis functions of the closed-form flow at one grid time t_i = i h: exp(k t_i),
/// exp(-k t_i), sin, cos of W1 t_i and of W2 t_i (the table of fog::dyn::TabulatedStepper's
/// per-step-forcing step; lib/src/model/first_crossing.hpp).
struct BasisRow {
  double e, ei, s1, c1, s2, c2;
};
/// Reciprocals of a table's grid width h and of the constants D1, D2, k^2, k, computed once per
/// table: the per-step-forcing flow is built every step, with multiplications, not divisions.
struct BasisInverses {
  double h = 1, D1 = 1, D2 = 1, k2 = 1, k = 1;
  BasisInverses() = default;
  BasisInverses(const IPConstants<double>& c, double h_)
      : h(1.0 / h_), D1(1.0 / c.D1), D2(1.0 / c.D2), k2(1.0 / c.k2), k(1.0 / c.k) {}
};
}  // namespace detail

/// One step of the map in double precision. Precondition: w finite and < 0 (throws ParamError).
/// opt.model = nonlinear dispatches to step_nonlinear.
StepResult step(const IPConstants<double>& c, double w, const StepOptions& opt = {});

/// One step of the NONLINEAR IP map (theta'' = (g/l) sin(theta) + forcing) in double precision:
/// Taylor method of order 20 on the jets of taylor.hpp (fixed step 1/8 s, variational equation on
/// Dual<double> for T'(w), f'(w)); on each step omega and theta - theta_reset are sampled at 16
/// points of the step polynomial to find the first event (as the closed-form step's grid, a
/// heuristic: an excursion shorter than 8 ms could be missed), which is then polished by bracketed
/// Newton on the polynomial. NOT rigorous: fog::rigorous::nonlinear_step proves.
StepResult step_nonlinear(const IPConstants<double>& c, double w, const StepOptions& opt = {});

enum class OrbitEnd { completed, freeze, no_event };
std::string to_string(OrbitEnd e);

struct Orbit {
  std::vector<double> w;      ///< w_0 .. w_n (n steps taken)
  std::vector<double> T;      ///< reset time of each step taken
  std::vector<double> df_dw;  ///< f'(w_i) of each step taken
  OrbitEnd end = OrbitEnd::completed;
  double t_freeze = 0;        ///< time into the last (freezing) step, if end == freeze
  double walking_time() const;  ///< sum of T: time of the last heel strike
};

/// Iterate the map n times from w0, stopping early at a freeze (a first-class outcome).
Orbit iterate(const IPConstants<double>& c, double w0, int n, const StepOptions& opt = {});

/// Throws ParamError unless w is finite and < 0.
void check_initial_velocity(double w, const char* name = "w");

/// Throws ParamError naming t-max ((0, 1000] s) or cell ([1e-5, 0.1] s) when out of range.
void check_step_options(const StepOptions& so);

}  // namespace fog
