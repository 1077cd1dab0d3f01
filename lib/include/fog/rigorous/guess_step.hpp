// fog/rigorous/guess_step.hpp -- the one place where the rigorous library and the proof programs
// call the double-precision step map (fog::step, fog_model): NON-RIGOROUS guesses only (orbit
// guesses, fixed points to start a Krawczyk box from, iteration counts to try). Nothing it returns
// is trusted: the interval code proves or rejects every guess.
#pragma once

#include <cmath>

#include "fog/ip_model.hpp"
#include "fog/step_map.hpp"

namespace fog {

/// One untrusted double step.
struct DStep {
  bool ok = false;  ///< heel strike found with a finite f (false: freeze, no event, w not < 0)
  double T = 0, f = 0, df = 0;
};

/// One double step of the model's map (first crossing by the grid march with cells split at the
/// maxima of omega); untrusted. h: the march's cell width.
inline DStep dstep(const IPConstants<double>& c, double w, double t_max = 30.0, double h = 0.02,
                   StepModel model = StepModel::small_angle) {
  DStep r;
  if (!(std::isfinite(w) && w < 0)) return r;
  StepOptions o;
  o.model = model;
  o.t_max = t_max;
  o.h = h;
  const StepResult s = step(c, w, o);
  if (s.status != StepStatus::step || !std::isfinite(s.w_next)) return r;
  r.ok = true;
  r.T = s.T;
  r.f = s.w_next;
  r.df = s.df_dw;
  return r;
}

}  // namespace fog
