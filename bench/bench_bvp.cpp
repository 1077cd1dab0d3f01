// Benchmarks of the BVP solvers. Baseline: the closed-form IP solution (ip_bvp_closed_form), timed once
// per run (thread CPU time); every single-solve benchmark reports "x_closed_form" = its thread CPU time
// per solve / the baseline's, so the ratios are comparable across machines and loads.
//   bench_bvp [--benchmark_filter=...]
// BM_SpeedDiffGrid/<n>/<threads>: an n x n (tau_l, tau_r) speed-difference grid through fog::sweep.
#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>

#include "fog/bvp.hpp"
#include "fog/rigorous/bvp_verified.hpp"
#include "fog/sweep.hpp"

using namespace fog;

namespace {

double thread_cpu_s() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

IPParams ip_params();

/// CPU seconds per closed-form solve (the baseline), measured once.
double baseline_s() {
  static double b = [] {
    auto c = ip_constants<double>(ip_params());
    double th = 0.0, tT = -0.1, T = 0.5;
    const int n = 1000000;
    double t0 = thread_cpu_s();
    for (int i = 0; i < n; ++i) {
      benchmark::DoNotOptimize(th);
      benchmark::DoNotOptimize(ip_bvp_closed_form(c, th, tT, T));
    }
    return (thread_cpu_s() - t0) / n;
  }();
  return b;
}

/// Runs body() in the benchmark loop and sets the "x_closed_form" and "us_per_solve" counters.
template <class F>
void timed(benchmark::State& st, F&& body) {
  double b = baseline_s();
  double t0 = thread_cpu_s();
  for (auto _ : st) body();
  double per = (thread_cpu_s() - t0) / double(st.iterations());
  st.counters["us_per_solve"] = per * 1e6;
  st.counters["x_closed_form"] = per / b;
}

IPParams ip_params() {
  IPParams p;
  p.tau_l = "2.3";
  p.tau_r = "15.74";
  p.validate();
  return p;
}

void BM_IPClosedForm(benchmark::State& st) {
  auto c = ip_constants<double>(ip_params());
  double th = 0.0, tT = -0.1, T = 0.5;
  timed(st, [&] {
    benchmark::DoNotOptimize(th);
    benchmark::DoNotOptimize(ip_bvp_closed_form(c, th, tT, T));
  });
}
BENCHMARK(BM_IPClosedForm);

void BM_IPNewtonShooting(benchmark::State& st) {
  auto c = ip_constants<double>(ip_params());
  timed(st, [&] { benchmark::DoNotOptimize(solve_ip_bvp(c, IPBvpSpec{})); });
}
BENCHMARK(BM_IPNewtonShooting);

void BM_IPVerified(benchmark::State& st) {
  IPParams p = ip_params();
  timed(st, [&] { benchmark::DoNotOptimize(rigorous::verified_ip_bvp(p, rigorous::VerifiedIPBvpSpec{})); });
}
BENCHMARK(BM_IPVerified);

void BM_BipedHybridFlowDouble(benchmark::State& st) {
  BipedParams p;
  p.validate();
  auto c = biped_constants<double>(p);
  timed(st, [&] { benchmark::DoNotOptimize(biped_hybrid_flow(c, p.ip.clock, {0.0, -0.1, -0.1, 1.0}, 0.5)); });
}
BENCHMARK(BM_BipedHybridFlowDouble);

void BM_BipedHybridFlowDual(benchmark::State& st) {
  BipedParams p;
  p.validate();
  auto c = biped_constants<Dual<double>>(p);
  using D = Dual<double>;
  timed(st, [&] {
    benchmark::DoNotOptimize(biped_hybrid_flow(c, p.ip.clock, {D(0.0), D(-0.1), D(-0.1, 1.0), D(1.0)}, 0.5));
  });
}
BENCHMARK(BM_BipedHybridFlowDual);

void BM_BipedBvpNoStrike(benchmark::State& st) {
  BipedParams p;
  p.ip.tau_l = "2.3";
  p.ip.tau_r = "15.74";
  p.validate();
  NewtonOptions o;
  o.tol_residual = 1e-12;  // as in the landscape rows
  timed(st, [&] { benchmark::DoNotOptimize(solve_biped_bvp(p, BipedBvpSpec{}, o)); });
}
BENCHMARK(BM_BipedBvpNoStrike);

void BM_BipedBvpWithStrike(benchmark::State& st) {
  BipedParams p;
  p.ip.tau_l = "2.3";
  p.ip.tau_r = "15.74";
  p.validate();
  BipedBvpSpec s;
  s.T = 0.8;
  s.theta1_T = -0.05;
  s.omega1_guess = -0.45;
  timed(st, [&] { benchmark::DoNotOptimize(solve_biped_bvp(p, s)); });
}
BENCHMARK(BM_BipedBvpWithStrike);

void BM_SpeedDiffGrid(benchmark::State& st) {
  LandscapeJob j;
  j.model = st.range(2) ? LandscapeModel::biped : LandscapeModel::ip;
  j.grid.n_tau_l = st.range(0);
  j.grid.n_tau_r = st.range(0);
  sweep::SweepSpec s = speed_diff_sweep(j);
  s.threads = int(st.range(1));
  s.progress = false;
  double wall = 0;
  for (auto _ : st) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(sweep::run_sweep_to_string(s));
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  double pts = double(st.range(0) * st.range(0));
  st.counters["points"] = pts;
  st.counters["wall_us_per_point"] = wall / double(st.iterations()) / pts * 1e6;
}
BENCHMARK(BM_SpeedDiffGrid)
    ->Args({200, 1, 0})
    ->Args({200, 2, 0})
    ->Args({200, 1, 1})
    ->Args({200, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
