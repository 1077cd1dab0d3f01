// fog/rigorous/bvp_verified.hpp -- verified solution of the IP boundary value problem (Remark 3).
//
// theta(0) = theta0, theta(T) = theta_T, unknown omega(0). The closed-form flow is affine in omega0,
//   theta(T; omega0) = theta(T; 0) + omega0 sinh(kT)/k,
// so the unique solution is omega0 = (theta_T - theta(T; 0)) k / sinh(kT) (fog::ip_bvp_closed_form,
// generic in the scalar), evaluated here in IntervalD (outward rounding, MPFR transcendentals)
// through the generic IPFlow, with every constant (g, l, m, tau_l, tau_r, phi, theta0, theta_T, T)
// enclosed from its exact text (fog::Value): the result is an enclosure of the exact solution.
//
// Beyond the enclosure, the solver tries to prove that the solution is a genuine forward stance
// phase: omega(t) < 0 for every t in [0, T] (then theta is strictly decreasing, so theta > theta_T
// >= theta_reset on [0, T): no heel strike before T, and with theta_T = theta_reset the heel strike
// is exactly at T). The proof evaluates the flow on time intervals (natural interval extension)
// and bisects [0, T] adaptively up to max_pieces pieces.
//
// Status:
//   verified      enclosures valid AND omega < 0 on [0, T] proven
//   not_verified  enclosures valid, the sign of omega on [0, T] not decided within max_pieces
//   freezes       enclosures valid, and omega >= 0 proven at some time in [0, T] (the stance leg
//                 stops or moves backwards inside the window: no forward walking solution)
//   domain_error  the enclosure could not be computed (sinh(kT) not certainly > 0, invalid input)
// The enclosures (omega0, omegaT, speed_diff) are meaningful for the first three statuses.
#pragma once

#include <string>

#include "fog/ip_model.hpp"
#include "fog/params.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/value.hpp"

namespace fog::rigorous {

enum class BvpVerdict { verified, not_verified, freezes, domain_error };
std::string to_string(BvpVerdict v);

struct VerifiedIPBvpSpec {
  Value theta0 = "0";      ///< rad
  Value theta_T = "-0.1";  ///< rad
  Value T = "0.5";         ///< s
  int max_pieces = 4096;   ///< bound on the time subintervals of the monotonicity proof
};

struct VerifiedIPBvp {
  BvpVerdict status = BvpVerdict::domain_error;
  std::string reason;
  IntervalD omega0{0.0}, omegaT{0.0}, speed_diff{0.0};  ///< enclosures of omega(0), omega(T), |omega(0)| - |omega(T)|
  int pieces = 0;          ///< time subintervals used by the monotonicity proof
};

/// Parameters enclosed from their exact text (tau_l, tau_r, phi, ... as in p).
VerifiedIPBvp verified_ip_bvp(const IPParams& p, const VerifiedIPBvpSpec& spec);
/// Same for a parameter box: any entry of raw may be a non-degenerate interval (e.g. a tau cell of a grid).
VerifiedIPBvp verified_ip_bvp(const IPRaw<IntervalD>& raw, const VerifiedIPBvpSpec& spec);

/// CSV fragment for a landscape row: "verdict,omega0_lo,omega0_hi,speed_diff_lo,speed_diff_hi" (bounds as
/// shortest round-trip decimals of the enclosure's double end points; empty on domain_error).
std::string verified_ip_bvp_columns();
/// The boundary data are exact Values (e.g. "-0.1" is enclosed as -1/10, not as the nearest double); the grid
/// point tau_l, tau_r is the exact double given.
std::string verified_ip_bvp_row(IPParams p, const VerifiedIPBvpSpec& spec, double tau_l, double tau_r);

}  // namespace fog::rigorous
