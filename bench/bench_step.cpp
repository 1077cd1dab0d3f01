// bench_step -- one step of the IP map at the defaults (tau_l = 5, tau_r = 35, phi = -pi/2,
// w = -0.42): fog::step (closed form, first-crossing search) against the same map computed the
// way a typical user would write it: odeint runge_kutta_dopri5 dense output (rtol 1e-10,
// atol 1e-12) with event detection at step ends and bisection on the dense output.
// The ratio (baseline / fog::step) is printed at the end of the same run.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

#include "fog/step_map.hpp"

namespace {

const fog::IPConstants<double>& consts() {
  static const fog::IPConstants<double> c = fog::ip_constants<double>(fog::IPParams{});
  return c;
}

struct OdeStep {
  bool freeze = false;
  double T = 0, w_next = 0;
};

// The "typical user" baseline.
OdeStep ode_step(const fog::IPConstants<double>& c, double w) {
  namespace ode = boost::numeric::odeint;
  using State = std::array<double, 2>;
  auto rhs = [&c](const State& x, State& d, double t) {
    d[0] = x[1];
    d[1] = c.k2 * x[0] + fog::ip_forcing(c, t);
  };
  auto st = ode::make_dense_output(1e-12, 1e-10, ode::runge_kutta_dopri5<State>());
  State x = {-c.theta_reset, w};
  st.initialize(x, 0.0, 1e-3);
  OdeStep r;
  for (int n = 0; n < 100000; ++n) {
    st.do_step(rhs);
    const State& xc = st.current_state();
    bool hit = xc[0] <= c.theta_reset, stop = xc[1] >= 0;
    if (!hit && !stop) continue;
    double lo = st.previous_time(), hi = st.current_time();
    State y;
    for (int i = 0; i < 60 && hi - lo > 1e-13; ++i) {  // bisection on the event that fired
      double mid = 0.5 * (lo + hi);
      st.calc_state(mid, y);
      bool fired = hit ? y[0] <= c.theta_reset : y[1] >= 0;
      (fired ? hi : lo) = mid;
    }
    st.calc_state(hi, y);
    r.freeze = !hit;
    r.T = hi;
    r.w_next = y[1] * c.cos_th;
    return r;
  }
  return r;
}

void BM_fog_step(benchmark::State& s) {
  const auto& c = consts();
  double w = -0.42;
  for (auto _ : s) {
    benchmark::DoNotOptimize(w);
    fog::StepResult r = fog::step(c, w);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_fog_step);

void BM_odeint_dopri5_events(benchmark::State& s) {
  const auto& c = consts();
  double w = -0.42;
  for (auto _ : s) {
    benchmark::DoNotOptimize(w);
    OdeStep r = ode_step(c, w);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_odeint_dopri5_events);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns, cpu;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration) {
        ns[r.benchmark_name()] = r.GetAdjustedRealTime();
        cpu[r.benchmark_name()] = r.GetAdjustedCPUTime();
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // agreement of the two computations (so the comparison is of equal work)
  fog::StepResult a = fog::step(consts(), -0.42);
  OdeStep b = ode_step(consts(), -0.42);
  std::printf("fog::step: T = %.15g, w_next = %.15g; odeint: T = %.15g, w_next = %.15g; |dT| = %.2e, |dw| = %.2e\n", a.T,
              a.w_next, b.T, b.w_next, std::fabs(a.T - b.T), std::fabs(a.w_next - b.w_next));
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto f = rep.ns.find("BM_fog_step"), o = rep.ns.find("BM_odeint_dopri5_events");
  if (f != rep.ns.end() && o != rep.ns.end() && f->second > 0) {
    double fc = rep.cpu["BM_fog_step"], oc = rep.cpu["BM_odeint_dopri5_events"];
    std::printf("ratio odeint/fog::step: real time %.1f (%.0f ns vs %.0f ns), CPU time %.1f (%.0f ns vs %.0f ns)\n",
                o->second / f->second, f->second, o->second, fc > 0 ? oc / fc : 0.0, fc, oc);
  }
  benchmark::Shutdown();
  return 0;
}
