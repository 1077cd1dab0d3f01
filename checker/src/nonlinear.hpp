// checker/src/nonlinear.hpp -- the checker's own validated integrator for the NONLINEAR stance
// equation (Eq. (10) of the paper, ../shared/MODEL.md "Without the small-angle approximation"):
//
//   theta' = omega,  omega' = k^2 sin(theta) + A (sin(W1 t + phi) + 1) - B (sin(W2 t) + 1)
//
// with its variational equation in the initial speed w (theta_w' = omega_w,
// omega_w' = k^2 cos(theta) theta_w; theta_w(0) = 0, omega_w(0) = 1), the same step start
// (theta0 = -theta_reset, omega0 = w, per-step clock t = 0), reset f(w) = cos(theta_h) omega(T)
// and freeze rule as the closed-form model of model.hpp. Written from the mathematics:
//
// * Taylor coefficients at (t_j, x_j) by the recurrences theta_{k+1} = omega_k/(k+1),
//   omega_{k+1} = (k^2 S_k + G_k)/(k+1), S = sin(theta), C = cos(theta) from
//   (k+1) S_{k+1} = (omega * C)_k, (k+1) C_{k+1} = -(omega * S)_k (s' = c theta', c' = -s theta'),
//   omega_w_{k+1} = k^2 (C * theta_w)_k/(k+1), and the forcing's coefficients
//   [sin(a + W s)]_k = W^k/k! sin(a + k pi/2) exactly;
// * an a-priori enclosure B of the 4-D state over [t_j, t_j + h] by the Picard-Lindelof test
//   x_j + [0, h] F([t_j, t_j + h], B) inside B;
// * the Lagrange remainder: x(t_j + s) = sum_{k<N} x_k s^k + r_N s^N with r_N the order-N
//   coefficient of the solution through some (xi, x(xi)), enclosed over ([t_j, t_j + h], B);
// * a w ball W: mean-value form at every grid time, x(t; W) in x(t; w_m) + x_w(t; W) (W - w_m)
//   (x_w over W from the variational equation), intersected with the direct box enclosure;
// * the first crossing of theta_reset: omega < 0 on every step enclosure up to the step whose end
//   has theta < theta_reset for every w (theta strictly decreasing: a unique crossing), T by
//   interval Newton on the Taylor model of that step (theta' = omega over the sub-interval), and
//   T' = -theta_w/omega, f' = cos(theta_h) (omega_w + omega'(T) T'), omega'(T) = k^2 sin(theta_reset)
//   + G(T) (theta(T) = theta_reset exactly); a freeze: omega > 0 at a grid time for every w with
//   theta > theta_reset on every step enclosure before it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "ball.hpp"
#include "model.hpp"

namespace fogcheck {

/// Which right-hand side the integrator uses: the nonlinear one (sin theta) or, for tests, the
/// small-angle one (sin theta -> theta, cos theta -> 1) that the closed form of model.hpp solves.
enum class NlField { sine, linear };

struct NlOptions {
  slong order = 28;     ///< Taylor order N (the remainder is the order-N coefficient)
  slong h_log2 = 3;     ///< time step h = 2^-h_log2 s (an exact binary number)
  double t_max = 30.0;  ///< no crossing or freeze proven by then: undecided
  NlField field = NlField::sine;
  /// also the phase derivatives and the second derivatives (10-D state: theta_phi, omega_phi,
  /// theta_ww, omega_ww, theta_wphi, omega_wphi; see nl_step_derivs)
  bool phase = false;
};

/// The step with its first and second derivatives in (w, phi), for the extended (flip) Krawczyk
/// system of the cascade: the step (f, f' = df/dw, T, T' = dT/dw), T_phi, f_phi = df/dphi, f_ww = d2f/dw2,
/// f_wphi = d2f/dw dphi, each over the whole w ball W and the phase ball of c.
struct NlDerivs {
  StepBox step;  ///< status, why, T, f, f' = df, T' = dT (as nl_step_box)
  Ball Tphi, fphi, fww, fwphi;
};
/// The augmented state: theta_phi' = omega_phi, omega_phi' = k^2 cos(theta) theta_phi + A cos(W1 t + phi);
/// theta_ww' = omega_ww, omega_ww' = k^2 (cos(theta) theta_ww - sin(theta) theta_w^2);
/// theta_wphi' = omega_wphi, omega_wphi' = k^2 (cos(theta) theta_wphi - sin(theta) theta_w theta_phi)
/// (all zero at t = 0: theta0 and the start of the clock depend on neither w nor phi); at the crossing
/// the implicit function theorem on theta(T) = theta_reset gives T_phi, T_ww, T_wphi and the chain rule
/// f_phi, f_ww, f_wphi (formulas in nonlinear.cpp). `o.phase` is set by the function.
NlDerivs nl_step_derivs(const Consts& c, const Ball& W, NlOptions o = NlOptions());

/// The step proof for every w in W (every parameter in the balls of c) with enclosures of T, f,
/// f' = df/dw, T' = dT/dw (StepBox; `t_freeze` for a freeze).
StepBox nl_step_box(const Consts& c, const Ball& W, const NlOptions& o = NlOptions());

/// The same as a StepProof (T, omega(T) or the freeze window).
StepProof nl_prove_step(const Consts& c, const Ball& W, const NlOptions& o = NlOptions());

/// Taylor coefficients along w (dir 0) as far as the integrator knows them: T, f to order 1 and
/// f' to order 0; every other coefficient (and every other direction) is the whole real line
/// (a valid enclosure that confirms nothing).
Jet nl_step_jet(const Consts& c, const Ball& W, slong n, int dir);

/// The model a certificate's `inputs.model` names: absent or "ip" = the small-angle closed form,
/// "ip-nonlinear" = Eq. (10). Anything else: BadInput naming the field.
Model model_of_inputs(const nlohmann::json& inputs, const std::string& where);

/// `fog-check --self-test-nonlinear`: (a) the integrator on the LINEAR field against the
/// closed-form step of model.hpp (the enclosures must intersect and be tight), for points and a
/// w box; (b) the nonlinear step at w = -0.42 against a 40-digit mpmath integration. Exit 0 = pass.
int nl_self_test();

}  // namespace fogcheck
