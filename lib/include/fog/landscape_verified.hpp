// fog/landscape_verified.hpp -- the verified IP enclosure columns of a (tau_l, tau_r) speed-difference
// sweep (header-only; used by `fog bvp grid` and experiments/fig08_ip_landscapes).
//
//   sweep::SweepSpec s = fog::speed_diff_sweep(job);              // fog_explore (doubles)
//   fog::add_verified_columns(s, job, vs);                        // + fog::rigorous::verified_ip_bvp_row
//
// Each row of s gains the columns of fog::rigorous::verified_ip_bvp_columns() (verdict and interval
// bounds of omega0 and the speed difference; fog/rigorous/bvp_verified.hpp). The sweep itself is an
// exploration: a target that includes this header links both fog_explore and fog_rigorous, so proof
// executables must not include it.
#pragma once

#include <string>

#include "fog/bvp.hpp"
#include "fog/rigorous/bvp_verified.hpp"
#include "fog/sweep.hpp"

namespace fog {

/// Adds the verified IP enclosure columns (fog/rigorous/bvp_verified.hpp) to an IP speed-diff sweep.
inline void add_verified_columns(sweep::SweepSpec& s, const LandscapeJob& job, const rigorous::VerifiedIPBvpSpec& vs) {
  sweep::Grid2D g;
  g.a1 = {job.grid.tau_l_min, job.grid.tau_l_max, job.grid.n_tau_l};
  g.a2 = {job.grid.tau_r_min, job.grid.tau_r_max, job.grid.n_tau_r};
  auto inner = s.point;
  IPParams p = job.p.ip;
  s.point = [inner, g, p, vs](long i) {
    std::string row = inner(i);
    auto [tl, tr] = g.at(i);
    row.pop_back();  // '\n'
    return row + "," + rigorous::verified_ip_bvp_row(p, vs, tl, tr) + "\n";
  };
  s.columns.pop_back();
  s.columns += "," + rigorous::verified_ip_bvp_columns() + "\n";
  s.comments += "# verified = interval enclosure of the exact closed-form solution (IntervalD, MPFR transcendentals);"
                " verdict verified = omega < 0 on [0, T] proven\n";
}

}  // namespace fog
