// One map step of the default model in double precision (fog::explore) and the same step proven
// in interval arithmetic (fog::rigorous), through the installed headers and libraries only.
#include <cstdio>

#include "fog/params.hpp"
#include "fog/rigorous/verified_step.hpp"
#include "fog/step_map.hpp"

int main() {
  fog::IPParams p;  // defaults: tau_l = 5, tau_r = 35, phi = -pi/2, m = 70 kg
  p.validate();
  fog::StepResult s = fog::step(fog::ip_constants<double>(p), -0.42);
  using I = fog::rigorous::IntervalD;
  auto v = fog::rigorous::verified_step<I>(fog::ip_constants<I>(p), I(-0.42));
  std::printf("double w_next %.17g\n", s.w_next);
  std::printf("verified %s f in [%.17g, %.17g]\n", fog::rigorous::to_string(v.status).c_str(), v.f.lower(), v.f.upper());
  return v.status == fog::rigorous::VStatus::verified ? 0 : 1;
}
