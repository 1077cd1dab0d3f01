// Verified IP boundary value problem; see fog/rigorous/bvp_verified.hpp.
// Uses only the scalar-generic model templates of fog/ip_model.hpp (ip_bvp_closed_form);
// no exploration code is linked.
#include "fog/rigorous/bvp_verified.hpp"

#include <sstream>
#include <utility>
#include <vector>

#include "fog/io.hpp"
#include "fog/ip_model.hpp"

namespace fog::rigorous {

std::string to_string(BvpVerdict v) {
  switch (v) {
    case BvpVerdict::verified: return "verified";
    case BvpVerdict::not_verified: return "not_verified";
    case BvpVerdict::freezes: return "freezes";
    case BvpVerdict::domain_error: return "domain_error";
  }
  return "?";
}

VerifiedIPBvp verified_ip_bvp(const IPParams& p, const VerifiedIPBvpSpec& spec) {
  VerifiedIPBvp r;
  try {
    p.validate();
  } catch (const std::exception& e) {
    r.reason = std::string("invalid parameters: ") + e.what();
    return r;
  }
  return verified_ip_bvp(ip_raw<IntervalD>(p), spec);
}

VerifiedIPBvp verified_ip_bvp(const IPRaw<IntervalD>& raw, const VerifiedIPBvpSpec& spec) {
  using I = IntervalD;
  using V = IV<I>;
  VerifiedIPBvp r;
  try {
    IPConstants<I> c = ip_constants(raw);
    I theta0 = enclose_d(spec.theta0), thetaT = enclose_d(spec.theta_T), T = enclose_d(spec.T);
    if (!V::certainly_pos(T)) {
      r.reason = "T = " + spec.T.text() + " is not certainly > 0 (the Jacobian sinh(kT)/k vanishes at T = 0)";
      return r;
    }
    IPFlow<I> probe(c, theta0, I(0.0), I(0.0));
    FlowState<I> sT = probe.at(T);
    if (!V::certainly_pos(sT.sh)) {
      r.reason = "sinh(kT) not certainly > 0";
      return r;
    }
    IPBvpClosed<I> cf = ip_bvp_closed_form(c, theta0, thetaT, T);
    r.omega0 = cf.omega0;
    r.omegaT = cf.omegaT;
    r.speed_diff = cf.speed_diff;
    if (!V::is_finite(r.omega0) || !V::is_finite(r.omegaT)) {
      r.reason = "non-finite enclosure";
      return r;
    }
    // Monotonicity: omega(t) < 0 for t in [0, T], by adaptive bisection of the time interval.
    IPFlow<I> fl(c, theta0, r.omega0, I(0.0));
    std::vector<std::pair<double, double>> stack{{0.0, V::hi_d(T)}};
    int pieces = 0, evaluated = 0;
    const int max_evals = 4 * spec.max_pieces;
    bool undecided = false;
    while (!stack.empty()) {
      auto [a, b] = stack.back();
      stack.pop_back();
      I t = V::from_bounds(a, b);
      ++evaluated;
      FlowState<I> s = fl.at(t);
      if (V::certainly_neg(s.omega)) {
        ++pieces;
        continue;
      }
      // omega >= 0 proven at a time inside [0, T]: use the thin end point a (a <= T certainly when a < lo(T)).
      if (V::lo_d(s.omega) >= 0 && (a == b || b <= V::lo_d(T))) {
        std::ostringstream o;
        o << "omega >= 0 proven on t in [" << a << ", " << b << "] inside [0, T]";
        r.status = BvpVerdict::freezes;
        r.reason = o.str();
        r.pieces = pieces;
        return r;
      }
      double mid = 0.5 * (a + b);
      if (evaluated >= max_evals || !(mid > a && mid < b)) {
        undecided = true;
        break;
      }
      stack.push_back({mid, b});
      stack.push_back({a, mid});
    }
    r.pieces = pieces;
    if (undecided) {
      r.status = BvpVerdict::not_verified;
      r.reason = "sign of omega on [0, T] not decided within " + std::to_string(max_evals) +
                 " interval evaluations (omega may touch 0)";
      return r;
    }
    r.status = BvpVerdict::verified;
    r.reason = "omega0 enclosed by the closed form; omega < 0 on [0, T] proven on " + std::to_string(pieces) +
               " time pieces";
    return r;
  } catch (const std::exception& e) {
    r.status = BvpVerdict::domain_error;
    r.reason = std::string("interval evaluation failed: ") + e.what();
    return r;
  }
}

std::string verified_ip_bvp_columns() { return "verdict,omega0_lo,omega0_hi,speed_diff_lo,speed_diff_hi"; }

std::string verified_ip_bvp_row(IPParams p, const VerifiedIPBvpSpec& spec, double tau_l, double tau_r) {
  p.tau_l = Value::from_double(tau_l);
  p.tau_r = Value::from_double(tau_r);
  VerifiedIPBvp v = verified_ip_bvp(p, spec);
  std::string r = to_string(v.status);
  if (v.status == BvpVerdict::domain_error) return r + ",,,,";
  // fmt_double of an end point: %.17g round-trips, so the decimal denotes exactly that double.
  return r + "," + fmt_double(v.omega0.lower()) + "," + fmt_double(v.omega0.upper()) + "," +
         fmt_double(v.speed_diff.lower()) + "," + fmt_double(v.speed_diff.upper());
}

}  // namespace fog::rigorous
