// fog/bvp.hpp -- boundary-value (shooting) solvers for the IP and the biped (Remark 3, Figs. 6B, 8B),
// and the (tau_l, tau_r) landscape grids of Figs. 6 and 8. Exploration code (double precision);
// the verified IP enclosure is fog::rigorous::verified_ip_bvp (fog/rigorous/bvp_verified.hpp).
//
// Problem (docs/MODEL.md, "Boundary value problem"): angles given at t = 0 and t = T, initial velocities
// unknown. IP: theta(0) = theta0, theta(T) = theta_T, unknown omega(0). Biped: theta1(0) = theta1_0,
// theta2(0) = theta2_0, theta1(T) = theta1_T, unknown omega1(0); omega2(0) given, or (optionally)
// omega2(0) unknown too with a second condition theta2(T) = theta2_T.
//
// Method.
//  * Generic damped Newton (newton_solve): Eigen Jacobian supplied by the problem, full-pivot LU
//    with a rank / conditioning test (singular Jacobian is a reported failure), Armijo backtracking
//    line search on 0.5 |F|^2, iteration bound; optional NLopt fallback (bound-constrained
//    minimisation of 0.5 |F|^2 with the exact gradient J^T F, LD_SLSQP) for poor initial guesses,
//    followed by a Newton polish.
//  * IP: the flow is the closed form IPFlow; F(w) = theta(T; w) - theta_T is affine in w with slope
//    dtheta/domega0 = sinh(kT)/k (IPFlow::d_omega0), so Newton converges in one step; the closed
//    form ip_bvp_closed_form (generic in S, used in interval arithmetic by the verified solver) is
//      omega0 = (theta_T - theta(T; omega0 = 0)) k / sinh(kT).
//    The smooth flow is used on [0, T]; the solution is checked (sampling) for omega < 0 on [0, T]
//    and for theta > theta_reset on [0, T): a solution that reaches theta_reset earlier would have a
//    heel strike inside the window and is reported (status strike_inside).
//  * Biped (hybrid shooting): a fixed-step RK4 integrator written here, generic in the scalar, run
//    on Dual<double> (forward-mode AD; one pass per unknown). Heel strikes (g_reset crossing from
//    > 0 to <= 0 with theta1 < 0, biped.hpp) are located inside the RK4 step on the value parts:
//    the root s of G(s) = g(Phi_RK4(s; x_n)) by bracketed Newton. The event time's derivative
//    comes from the implicit function theorem, ds/dp = -(dG/dp at fixed s) / (dG/ds), evaluated
//    with duals; the step to the event and the reset map are then applied on duals, and the next
//    segment's step length (T - t_s)/n is a dual too (as is the forcing clock when it restarts at
//    the strike). The result is the exact derivative of the discrete hybrid map, i.e. the
//    saltation (jump) correction is included automatically: for the exact flow it reduces to
//    S = DDelta + (f+ - DDelta f-) (grad g)^T / (grad g . f-).
//    The forcing on the RK4 half-step grid is advanced by rotation recurrences for sin/cos
//    (re-synchronised with direct evaluation every 64 half-steps), which makes a dual pass ~3x a
//    double pass instead of ~10x; default step h = 1e-3 s gives ~1e-13 rad at T = 0.5.
//    Grazing strikes (dG/ds ~ 0) are reported. The shooting function is discontinuous where a heel
//    strike enters or leaves [0, T]; Newton's line search rejects steps across a jump, and if
//    Newton fails a scan of omega1(0) over [w_lo, w_hi] finds sign changes on continuous pieces
//    (same strike count at both ends) and solves the one nearest to the initial guess.
//  * Initial guess for the biped: the IP closed form (the stance equation is the IP's, so with no
//    heel strike in the window the biped's omega1(0) equals the IP's).
//  * Speed difference: |omega(0)| - |omega(T)|. For the biped, omega1(T) is the value after the
//    reset if a heel strike occurred in the window (the state at T on the hybrid trajectory).
//
// Findings at the paper's BVP data (theta(0) = 0, theta(0.5) = -0.1, theta2(0) = -0.1, omega2(0) = 1,
// phi = -pi/2) on tau_l in [0, 30], tau_r in [0, 80]: the biped solution never has a heel strike
// inside [0, 0.5] (the swing leg is still ahead of the stance leg at t = 0.5), for both swing-angle
// readings, so Fig. 6B equals Fig. 8B to the RK4 accuracy (~1e-12). Solutions with a strike exist
// for other data (e.g. T = 0.8, theta1(T) = -0.05, omega1(0) ~ -0.43, strike at t ~ 0.37; tests).
// The velocity reset of the hybrid flow is biped_reset (cos theta_h, or the actual inter-leg angle
// with HipAngleRule::actual_at_strike); simulate.hpp's ResetFactor::strike_angle reading is not
// implemented here (it only matters for solutions with a strike).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "fog/biped.hpp"
#include "fog/ip_model.hpp"
#include "fog/simulate.hpp"
#include "fog/sweep.hpp"

namespace fog {

// ------------------------------------------------------------------------------------------------
// Generic damped Newton
// ------------------------------------------------------------------------------------------------

enum class BvpStatus {
  converged,           ///< |F| <= tol_residual
  max_iterations,      ///< the iteration bound was hit
  singular_jacobian,   ///< the Jacobian is (numerically) singular at an iterate
  line_search_failed,  ///< no step length reduced |F| (e.g. a discontinuity of F)
  evaluation_failed,   ///< the residual could not be evaluated (grazing strike, too many strikes, non-finite)
  no_solution,         ///< no trajectory meets the boundary conditions in the searched range
  strike_inside,       ///< IP: the smooth solution reaches theta_reset before T (a heel strike would reset it)
};
std::string to_string(BvpStatus s);

/// Residual callback: fill F (size n) and, if J != nullptr, the Jacobian (n x n). Return false with a
/// reason if the residual cannot be evaluated at x.
using ResidualFn = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& F, Eigen::MatrixXd* J,
                                      std::string& why)>;

struct NewtonOptions {
  int max_iterations = 50;       ///< bound on Newton iterations
  double tol_residual = 1e-13;   ///< max-norm of F at convergence (rad)
  int max_backtracks = 30;       ///< line-search halvings per iteration
  double rcond_min = 1e-14;      ///< Jacobian reciprocal condition number below which it is singular
  bool nlopt_fallback = false;   ///< on failure, minimise 0.5|F|^2 with NLopt within [lower, upper]
  Eigen::VectorXd lower, upper;  ///< box for the fallback (required if nlopt_fallback)
  int nlopt_max_evals = 2000;
};

struct NewtonResult {
  BvpStatus status = BvpStatus::max_iterations;
  std::string reason;
  Eigen::VectorXd x, F;
  double residual = 0;  ///< max-norm of F at x
  int iterations = 0, evaluations = 0;
  bool used_fallback = false;
};

NewtonResult newton_solve(const ResidualFn& fn, const Eigen::VectorXd& x0, const NewtonOptions& opt = {});

// ------------------------------------------------------------------------------------------------
// IP boundary value problem
// ------------------------------------------------------------------------------------------------

struct IPBvpSpec {
  double theta0 = 0.0;    ///< theta(0), rad
  double theta_T = -0.1;  ///< theta(T), rad
  double T = 0.5;         ///< second boundary time, s (the forcing clock is 0 at t = 0)
};

// (the closed form ip_bvp_closed_form, generic in S, is model code: fog/ip_model.hpp)

struct IPBvpResult {
  BvpStatus status = BvpStatus::no_solution;
  std::string reason;
  double omega0 = 0, omegaT = 0, speed_diff = 0;
  double residual = 0;  ///< |theta(T) - theta_T|
  int iterations = 0;
  bool monotone = false;  ///< omega < 0 at every sample of [0, T] (walking forward throughout)
  double t_first_reset = -1;  ///< first sampled time < T with theta <= theta_reset, or -1
};

/// Validates the spec (ParamError): T in (0, 100], finite angles, theta0 > theta_reset,
/// theta_T >= theta_reset (a stance trajectory never goes below theta_reset: heel strike resets it).
void check_ip_bvp_spec(const IPConstants<double>& c, const IPBvpSpec& spec);

/// Newton shooting on the closed-form flow with the analytic Jacobian sinh(kT)/k.
IPBvpResult solve_ip_bvp(const IPConstants<double>& c, const IPBvpSpec& spec, const NewtonOptions& opt = {},
                         double omega_guess = 0.0);

// ------------------------------------------------------------------------------------------------
// Biped hybrid flow and boundary value problem
// ------------------------------------------------------------------------------------------------

enum class HybridStatus { ok, grazing, too_many_strikes, nonfinite, event_iteration_limit };
std::string to_string(HybridStatus s);

struct HybridOptions {
  double h = 1e-3;       ///< nominal RK4 step, s (each segment uses (T - t_s)/ceil((T - t_s)/h))
  int max_strikes = 50;  ///< bound on heel strikes inside [0, T]
  double arm = 1e-10;    ///< g_reset must exceed this (after the start or a reset) before a strike counts
  int max_event_iterations = 60;  ///< bound on the event-time root polish
};

template <class S>
struct HybridResult {
  HybridStatus status = HybridStatus::ok;
  std::string reason;
  BipedState<S> x;                 ///< state at T (after any reset)
  std::vector<double> strike_times;
};

/// Hybrid flow of the biped from x0 at t = 0 to t = T (forcing clock per `clock`). S = double or Dual<double>.
HybridResult<double> biped_hybrid_flow(const BipedConstants<double>& c, ForcingClock clock,
                                       const BipedState<double>& x0, double T, const HybridOptions& opt = {});
HybridResult<Dual<double>> biped_hybrid_flow(const BipedConstants<Dual<double>>& c, ForcingClock clock,
                                             const BipedState<Dual<double>>& x0, double T,
                                             const HybridOptions& opt = {});

struct BipedBvpSpec {
  double T = 0.5;
  double theta1_0 = 0.0, theta2_0 = -0.1;  ///< angles at t = 0, rad
  double omega2_0 = 1.0;                   ///< swing velocity at t = 0 (initial guess if solve_omega2)
  double theta1_T = -0.1;                  ///< stance angle at T, rad
  bool solve_omega2 = false;               ///< also unknown omega2(0), with theta2(T) = theta2_T
  double theta2_T = 0.1;
  double w_lo = -6.0, w_hi = 2.0;          ///< omega1(0) search range of the scan fallback, rad/s
  int scan_points = 161;                   ///< samples of the scan fallback
  bool scan_fallback = true;                ///< one unknown: scan omega1(0) if Newton fails
  bool nlopt_fallback = true;               ///< two unknowns: NLopt (SLSQP on 0.5|F|^2) if Newton fails,
                                            ///< omega1(0) in [w_lo, w_hi], omega2(0) in [-20, 20]
  /// Initial guess of omega1(0); NaN (default) = the IP closed form (the no-strike solution).
  double omega1_guess = std::numeric_limits<double>::quiet_NaN();
};

struct BipedBvpResult {
  BvpStatus status = BvpStatus::no_solution;
  std::string reason;
  double omega1_0 = 0, omega2_0 = 0;  ///< the initial velocities found
  BipedState<double> xT{};            ///< state at T (after any reset inside the window)
  double speed_diff = 0;              ///< |omega1(0)| - |omega1(T)| (omega1(T) post-reset if a strike occurred)
  std::vector<double> strike_times;   ///< heel strikes inside (0, T]
  double residual = 0;
  int iterations = 0, evaluations = 0;
  std::string method;                 ///< "newton", "newton+scan" or "newton+nlopt"
};

void check_biped_bvp_spec(const BipedBvpSpec& spec, const HybridOptions& hopt);

BipedBvpResult solve_biped_bvp(const BipedParams& p, const BipedBvpSpec& spec, const NewtonOptions& nopt = {},
                               const HybridOptions& hopt = {});

// ------------------------------------------------------------------------------------------------
// Landscape rows (Figs. 6, 8): one CSV row fragment per (tau_l, tau_r) point, for fog::sweep
// ------------------------------------------------------------------------------------------------

/// IP speed difference: columns ip_speed_diff_columns(). Status strike_inside rows still carry the
/// numbers (the smooth solution exists; the flag says a heel strike would come first).
std::string ip_speed_diff_columns();  ///< "status,omega0,omegaT,speed_diff,monotone"
std::string ip_speed_diff_row(IPParams p, const IPBvpSpec& spec, double tau_l, double tau_r);

/// Biped speed difference: columns biped_speed_diff_columns().
std::string biped_speed_diff_columns();  ///< "status,omega1_0,omega1_T,speed_diff,strikes,iterations"
std::string biped_speed_diff_row(BipedParams p, const BipedBvpSpec& spec, const HybridOptions& h, double tau_l,
                                 double tau_r);

/// Walking time in a window (Figs. 6A, 8A) from fog::simulate_* (simulate.hpp): the time of the last
/// heel strike before the end of the window or a freeze. Columns walking_time_columns().
enum class IPSimMethod { integrator, closed_form };
std::string to_string(IPSimMethod m);
IPSimMethod parse_ip_sim_method(const std::string& s);
struct WalkingTimeSpec {
  double window = 10;                    ///< s
  double theta0 = 0.1, omega0 = -1.0;    ///< IP initial state ([reading] Fig. 7's omega0, theta0 = -theta_reset)
  BipedState<double> x0{0.1, -0.1, -0.6, 1.0};  ///< biped initial state (Fig. 6A caption)
  IPSimMethod ip_method = IPSimMethod::closed_form;
  ResetFactor reset_factor = ResetFactor::hip_angle;  ///< [reading] velocity reset factor (simulate.hpp)
};
std::string walking_time_columns();  ///< "end,walking_time,heel_strikes,t_final"
std::string ip_walking_time_row(IPParams p, const WalkingTimeSpec& spec, double tau_l, double tau_r);
std::string biped_walking_time_row(BipedParams p, const WalkingTimeSpec& spec, double tau_l, double tau_r);

// ------------------------------------------------------------------------------------------------
// Landscape sweeps over (tau_l, tau_r), built on fog::sweep (sharded, threaded, checkpointed)
// ------------------------------------------------------------------------------------------------

enum class LandscapeModel { ip, biped };
std::string to_string(LandscapeModel m);
LandscapeModel parse_landscape_model(const std::string& s);

/// [reading] The paper does not state the tau ranges of Figs. 6 and 8. Defaults: tau_l in [0, 30] N m,
/// tau_r in [0, 80] N. They contain the paper's own parameter points (Fig. 5: 2.3, 15.74; Fig. 7: 2, 11;
/// Figs. 10-12: tau_l 0..5, tau_r 30..55), the freezing boundary of the walking-time panels, and, under
/// docs/MODEL.md's m = 70 kg reading, the zero contour of the speed difference (about tau_l = 20.7 + 0.19 tau_r),
/// so that both the gain and the loss regions the paper describes appear.
struct LandscapeGrid {
  double tau_l_min = 0, tau_l_max = 30;
  long n_tau_l = 61;
  double tau_r_min = 0, tau_r_max = 80;
  long n_tau_r = 81;
  void validate() const;  ///< ParamError on a bad range or count
};

struct LandscapeJob {
  LandscapeModel model = LandscapeModel::ip;
  BipedParams p;  ///< the IP uses p.ip
  LandscapeGrid grid;
  IPBvpSpec ip_bvp;
  BipedBvpSpec biped_bvp;
  HybridOptions hybrid;
  WalkingTimeSpec walking;
};

/// Sweep specs (rows "index,tau_l,tau_r,<model columns>"; comments record every parameter). The caller
/// sets output / shard / threads / checkpoint and runs fog::sweep::run_sweep.
sweep::SweepSpec speed_diff_sweep(const LandscapeJob& job);
sweep::SweepSpec walking_time_sweep(const LandscapeJob& job);

}  // namespace fog
