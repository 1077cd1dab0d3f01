// bench_dynamics -- Google Benchmark of the Fig. 9 orbit diagram (fog/dynamics_runs.hpp).
//   BM_Fig9Slice      : the slice of the 2000-value phi grid that bench/baseline_scipy.py also
//                       computes (indices 125, 375, ..., 1875: 8 values x 500 iterations), one thread
//   BM_Fig9Full/1     : the whole diagram (2000 phi values x 500 iterations, CSV rows), 1 thread
//   BM_Fig9Full/0     : the same on all cores (output identical)
//   BM_StepTabulated / BM_StepReference: one map step, tabulated stepper vs fog::step
//   BM_OrbitTabulated / BM_OrbitReference / BM_OrbitNoisy: a walker's orbit loop (w_{n+1} =
//                       f(w_n) at the defaults, phi = -pi/2, from w0 = -0.433; per map step):
//                       the tabulated stepper's step(w), fog::step, and one noisy walker of
//                       `fog noise` (sigma_phi = 0.02 rad, sigma_tau_l = 0.2 N m, sigma_tau_r =
//                       1 N: counter-based normals + TabulatedStepper::step(w, forcing))
//   BM_OrbitForcingStep: BM_OrbitTabulated's orbit through step(w, forcing) (no noise)
// The ratio against the scipy baseline is printed by bench/run_dynamics_bench.sh.
#include <benchmark/benchmark.h>

#include "fog/dynamics_runs.hpp"
#include "fog/noise.hpp"
#include "fog/sweep.hpp"

namespace {

fog::dyn::BifurcationConfig fig9() { return fog::dyn::BifurcationConfig{}; }

void BM_Fig9Slice(benchmark::State& st) {
  auto cfg = fig9();
  long steps = 0;
  for (auto _ : st) {
    for (long i = 125; i < cfg.steps; i += 250) {
      auto a = fog::dyn::bifurcation_point(cfg, i);
      steps += a.steps_taken;
      benchmark::DoNotOptimize(a.points.data());
    }
  }
  st.counters["map_steps_per_iter"] = benchmark::Counter(static_cast<double>(steps) / st.iterations());
}
BENCHMARK(BM_Fig9Slice)->Unit(benchmark::kMillisecond);

void BM_Fig9Full(benchmark::State& st) {
  auto cfg = fig9();
  fog::sweep::SweepSpec s = fog::dyn::bifurcation_spec(cfg, "bench");
  s.progress = false;
  s.threads = static_cast<int>(st.range(0));
  size_t bytes = 0;
  for (auto _ : st) {
    std::string out = fog::sweep::run_sweep_to_string(s);
    bytes = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["csv_bytes"] = static_cast<double>(bytes);
  st.counters["threads"] = fog::sweep::resolve_threads(s.threads);
}
BENCHMARK(BM_Fig9Full)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_StepTabulated(benchmark::State& st) {
  fog::IPParams p;
  p.phi = "-1.4";
  auto c = fog::ip_constants<double>(p);
  fog::dyn::TabulatedStepper s(c);
  double w = -0.41;
  for (auto _ : st) {
    auto r = s.step(w);
    benchmark::DoNotOptimize(r.w_next);
  }
}
BENCHMARK(BM_StepTabulated);

void BM_StepReference(benchmark::State& st) {
  fog::IPParams p;
  p.phi = "-1.4";
  auto c = fog::ip_constants<double>(p);
  double w = -0.41;
  for (auto _ : st) {
    auto r = fog::step(c, w);
    benchmark::DoNotOptimize(r.w_next);
  }
}
BENCHMARK(BM_StepReference);

constexpr int kOrbit = 1000;

void BM_OrbitTabulated(benchmark::State& st) {
  auto c = fog::ip_constants<double>(fog::IPParams{});
  fog::dyn::TabulatedStepper s(c);
  for (auto _ : st) {
    double w = -0.433;
    for (int i = 0; i < kOrbit; ++i) {
      auto r = s.step(w);
      if (r.status != fog::StepStatus::step) st.SkipWithError("orbit froze");
      w = r.w_next;
    }
    benchmark::DoNotOptimize(w);
  }
  st.SetItemsProcessed(st.iterations() * kOrbit);
}
BENCHMARK(BM_OrbitTabulated);

void BM_OrbitReference(benchmark::State& st) {
  auto c = fog::ip_constants<double>(fog::IPParams{});
  for (auto _ : st) {
    double w = -0.433;
    for (int i = 0; i < kOrbit; ++i) {
      auto r = fog::step(c, w);
      if (r.status != fog::StepStatus::step) st.SkipWithError("orbit froze");
      w = r.w_next;
    }
    benchmark::DoNotOptimize(w);
  }
  st.SetItemsProcessed(st.iterations() * kOrbit);
}
BENCHMARK(BM_OrbitReference);

// The noisy walkers' setting: kOrbit steps at 0.02 rad, 0.2 N m, 1 N.
struct NoisyWalkers {
  fog::noise::Config cfg;
  fog::dyn::ForcingScale fs;
  fog::dyn::TabulatedStepper s;
  NoisyWalkers() : cfg(make()), fs(fog::dyn::forcing_scale(cfg.base)), s(fog::ip_constants<double>(cfg.base), cfg.step) {}
  static fog::noise::Config make() {
    fog::noise::Config c;
    c.steps = kOrbit;
    c.level = fog::noise::Level{0.02, 0.2, 1.0};
    return c;
  }
};

void BM_OrbitNoisy(benchmark::State& st) {
  NoisyWalkers nw;
  auto& [cfg, fs, s] = nw;
  long steps = 0, j = 0;
  for (auto _ : st) {
    auto r = fog::noise::run_walker(s, fs, cfg, cfg.level, j++);
    steps += r.steps_walked + (r.freeze_step > 0);
    benchmark::DoNotOptimize(r.walking_time);
  }
  st.SetItemsProcessed(steps);
}
BENCHMARK(BM_OrbitNoisy);

// The same walkers two at a time (run_walker_pair: their steps interleaved, as `fog noise` runs
// them; each walker's result is the same as alone).
void BM_OrbitNoisyPairs(benchmark::State& st) {
  NoisyWalkers nw;
  auto& [cfg, fs, s] = nw;
  long steps = 0, j = 0;
  for (auto _ : st) {
    fog::noise::Walker r[2];
    fog::noise::run_walker_pair(s, fs, cfg, cfg.level, j, j + 1, r);
    j += 2;
    for (const auto& x : r) steps += x.steps_walked + (x.freeze_step > 0);
    benchmark::DoNotOptimize(r[0].walking_time);
  }
  st.SetItemsProcessed(steps);
}
BENCHMARK(BM_OrbitNoisyPairs);

// The same deterministic orbit as BM_OrbitTabulated, through step(w, forcing) with the
// parameters' own forcing (the per-step-forcing step without the random numbers).
void BM_OrbitForcingStep(benchmark::State& st) {
  auto c = fog::ip_constants<double>(fog::IPParams{});
  fog::dyn::TabulatedStepper s(c);
  const fog::dyn::StepForcing q{c.phi, c.A, c.B};
  for (auto _ : st) {
    double w = -0.433;
    for (int i = 0; i < kOrbit; ++i) {
      auto r = s.step(w, q);
      if (r.status != fog::StepStatus::step) st.SkipWithError("orbit froze");
      w = r.w_next;
    }
    benchmark::DoNotOptimize(w);
  }
  st.SetItemsProcessed(st.iterations() * kOrbit);
}
BENCHMARK(BM_OrbitForcingStep);

}  // namespace

BENCHMARK_MAIN();
