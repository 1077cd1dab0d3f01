// fog/simulate.hpp -- hybrid time-domain simulation of the IP and biped models (exploration, double).
//
// A simulation runs the flow, stops at events, applies the heel-strike reset and goes on:
//   heel_strike  IP:    theta - theta_reset crosses from > 0 to <= 0 (reset (theta, omega) ->
//                       (-theta, omega cos theta_h));
//                biped: biped_reset_function crosses from > 0 to <= 0 with theta1 < 0 (reset
//                       biped_reset). The start state may lie on the surface (Fig. 5 starts with
//                       theta1 + theta2 = 0, and every reset lands on it), so the event is armed
//                       only once the function has become > arm_eps.
//   freeze       omega (biped: omega1) reaches 0 from below: no forward motion, the walk ends
//                there (SimEnd::freeze) unless stop_at_freeze = false. Armed only while omega < 0.
// walking_time = time of the last heel strike (0 if none), as in the paper's Figs. 6A and 8A.
//
// The forcing clock follows IPParams::clock: per_step restarts it at every heel strike (the step
// map's clock), global lets it run with the simulation time t.
//
// simulate_ip and simulate_biped integrate numerically (Boost.Odeint runge_kutta_dopri5 dense
// output, step <= max_dt). Events are bracketed on the dense output at `scan_points` points per
// step; the bracketing values and the event states are then recomputed accurately by
// integrating from the last accepted step point with runge_kutta_fehlberg78 (same tolerances),
// and the root is located by Brent's method to event_tol. Trajectory samples (every sample_dt,
// on the global time grid k * sample_dt) are computed the same accurate way.
// simulate_ip_closed_form uses the exact flow IPFlow per segment (clock offset t0 for the global
// clock) and finds the first event of each segment on a grid of cells of width closed_form_cell,
// split at the extrema of omega and of theta, so that each piece is monotone (assumption: omega'
// changes sign at most once per cell, as in fog::step).
//
// Every loop is bounded: max_events heel strikes (SimEnd::max_events), max_steps integrator
// steps (throws SimError), max_root_iterations per root (throws SimError), and |state| <=
// max_abs_state (SimEnd::diverged: the pendulum fell over, the model has no meaning there).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "fog/biped.hpp"
#include "fog/params.hpp"

namespace fog {

/// [reading] Which angle enters the velocity reset omega -> omega cos(.) at heel strike.
/// docs/MODEL.md takes theta_h (Eqs. 31, 34); Eq. (38) prints cos(theta_n), the stance angle at the strike.
enum class ResetFactor {
  hip_angle,     ///< cos(theta_h) as given by the parameters' hip rule (default)
  strike_angle,  ///< cos(theta (IP) / theta1 (biped) just before the strike), Eq. (38) as printed
};
std::string to_string(ResetFactor f);
ResetFactor parse_reset_factor(const std::string& s);

struct SimOptions {
  double t_end = 10;         ///< end of the simulation, s (> 0)
  double sample_dt = 0.01;   ///< trajectory sample spacing, s, in (0, t_end]
  double rtol = 1e-10, atol = 1e-12;  ///< integrator tolerances (integrator methods only)
  int max_events = 100000;   ///< bound on the number of heel strikes (>= 1)
  // ---- additions (defaults are fine for normal use) ----
  long max_steps = 20000000;     ///< bound on integrator steps -> SimError
  double max_dt = 0.01;          ///< largest integrator step, s
  int scan_points = 4;           ///< dense-output points per step used to bracket events
  double event_tol = 1e-13;      ///< absolute tolerance on event times, s
  int max_root_iterations = 200; ///< bound per root solve -> SimError
  double arm_eps = 1e-10;        ///< heel strike armed once the reset function exceeds this
  double max_abs_state = 1e3;    ///< |any state component| above this ends with SimEnd::diverged
  bool stop_at_freeze = true;    ///< false: record the freeze event and keep integrating
  bool store_samples = true;     ///< false: only events and the final state are stored
  double closed_form_cell = 0.01;  ///< cell width of the closed-form event search, s
  ResetFactor reset_factor = ResetFactor::hip_angle;  ///< [reading] see ResetFactor
  /// Stance equation of simulate_ip: small_angle (Eq. 11) or nonlinear ((g/l) sin(theta), Eq. 10;
  /// integrator method only). The biped's is BipedParams::stance.
  StepModel stance = StepModel::small_angle;
};

enum class SimEnd {
  time_limit,  ///< reached t_end
  freeze,      ///< omega (omega1) reached 0 from below
  max_events,  ///< max_events heel strikes happened
  diverged,    ///< a state component exceeded max_abs_state (fell over; addition)
};
std::string to_string(SimEnd e);

struct SimEvent {
  double t;           ///< simulation time of the event
  std::string kind;   ///< "heel_strike" | "freeze"
  std::vector<double> before, after;  ///< state just before / after (equal for a freeze)
};

struct SimResult {
  std::vector<double> t;               ///< sample times (grid, events twice: before and after)
  std::vector<std::vector<double>> x;  ///< states at t: (theta, omega) or (theta1, theta2, omega1, omega2)
  std::vector<SimEvent> events;
  SimEnd end = SimEnd::time_limit;
  double walking_time = 0;             ///< time of the last heel strike, 0 if none
  // ---- additions ----
  double t_final = 0;                  ///< time at which the simulation stopped
  std::vector<double> x_final;         ///< state at t_final
  long integrator_steps = 0;           ///< accepted dense-output steps (integrator methods)
  int heel_strikes() const;            ///< number of "heel_strike" events
};

/// The computation could not be completed within its bounds (iteration / step limit).
struct SimError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws ParamError naming the first invalid option (t-end, dt, rtol, atol, max-events, ...).
void validate(const SimOptions& o);

SimResult simulate_ip(const IPParams&, double theta0, double omega0, const SimOptions&);
SimResult simulate_ip_closed_form(const IPParams&, double theta0, double omega0, const SimOptions&);
SimResult simulate_biped(const BipedParams&, const BipedState<double>& x0, const SimOptions&);

}  // namespace fog
