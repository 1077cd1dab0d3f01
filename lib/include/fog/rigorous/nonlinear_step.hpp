// fog/rigorous/nonlinear_step.hpp -- one step of the map of the NONLINEAR inverted pendulum
// (Eq. (10) of the paper, without sin(theta) = theta), proven with the validated integrator of
// taylor_ode.hpp:
//
//   theta'' = (g/l) sin(theta) + A (sin(W1 t + phi) + 1) - B (sin(W2 t) + 1)
//
// same parameters, reset rule and per-step clock as the closed-form step (docs/MODEL.md). The
// result is the closed-form step's VerifiedStep with the same statuses and the same meaning:
//  verified      for every w in the box: omega < 0 on [0, T(w)], theta(T(w)) = theta_reset with
//                exactly one root there (theta strictly decreasing), T(w) in T, f(w) in f,
//                f'(w) in df_dw, T'(w) in dT_dw (variational equation + implicit function theorem
//                at the crossing: T' = -theta_w / omega, f' = cos(theta_h) (omega_w + omega' T'));
//  freezes       for every w: omega < 0 on [0, t_a], theta > theta_reset on [0, t*], omega(t*) > 0;
//  not_verified  neither (reason says which test failed);
//  domain_error  w not certainly < 0, or an interval evaluation failed.
// `cells` counts integrator steps.
#pragma once

#include <array>

#include "fog/ip_model.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace fog::rigorous {

enum class IPFieldKind { nonlinear, linear };

struct NonlinearStepOptions {
  IPFieldKind field = IPFieldKind::nonlinear;
  double t_max = 30;       ///< search horizon, s
  int max_steps = 4000;    ///< bound on integrator steps
  double h_max = 0.125;    ///< largest integrator step, s
  double tol = 1e-17;      ///< remainder target per step
  int max_newton = 30;     ///< bound on interval Newton iterations for T
};

/// The integrator options of a verified_step call (its horizon and step bound).
inline NonlinearStepOptions nonlinear_options(const VerifiedStepOptions& so) {
  NonlinearStepOptions no;
  no.t_max = so.t_max;
  no.max_steps = so.max_subdivisions;
  return no;
}

/// Proves one step of the nonlinear (or, with field = linear, the small-angle) map for every w in
/// the box (w < 0 certain, else domain_error) and every parameter in the boxes inside c. Never
/// throws for a bad box.
template <class I>
VerifiedStep<I> nonlinear_step(const IPConstants<I>& c, const I& w, const NonlinearStepOptions& opt = {});

extern template VerifiedStep<IntervalD> nonlinear_step<IntervalD>(const IPConstants<IntervalD>&, const IntervalD&,
                                                                   const NonlinearStepOptions&);

/// The step with all first derivatives in (w, phi) and the derivatives of f' (the cascade's jet:
/// T, f, f_w, f_phi, f', f'_w, f'_phi, T_w, T_phi), proven for every w in the box and every phase
/// in the box c.phi (and every other parameter of the boxes in c). Method: the phase-augmented
/// field z = (theta, omega, phi, theta_w, omega_w, theta_phi, omega_phi) (phi' = 0 and the first
/// variational equations) integrated from the set (w, phi) = centre + (r_w, r_phi) by the same
/// validated integrator, whose own variational equation in (w, phi) gives the second
/// derivatives; the reset time's total derivatives T_q = -theta_q / omega at the crossing and
/// f' = cos_th (omega_w - theta'' theta_w / omega) differentiated along q (Dual) with every input
/// moving by z_q + z' T_q. Over a box, T, f and f' are tightened by mean value forms around the
/// centre's trajectory. `step` carries the status (a freeze is status freezes: no jet).
template <class I>
struct NonlinearJet {
  VerifiedStep<I> step;
  cascade::StepJet<I> jet;  ///< valid when step.status == verified
};
template <class I>
NonlinearJet<I> nonlinear_step_jet(const IPConstants<I>& c, const I& w, const NonlinearStepOptions& opt = {});

extern template NonlinearJet<IntervalD> nonlinear_step_jet<IntervalD>(const IPConstants<IntervalD>&, const IntervalD&,
                                                                       const NonlinearStepOptions&);

}  // namespace fog::rigorous
