// Cost of a verified step against the double step map, in the same run (baseline: BM_DoubleStep).
//   build/bin/bench_rigorous [--benchmark_filter=...]
// BM_VerifiedStepD: IntervalD (binary64 intervals, MPFR transcendentals), thin w = -0.42.
// BM_VerifiedStepMP128: IntervalMP (MPFI) at 128 bits, same w.
// BM_VerifiedStepD_Box: IntervalD on the w box [-0.421, -0.42] (includes the midpoint step used
// by the mean value form). BM_FlowCellD: one closed-form flow evaluation over a time cell.
#include <benchmark/benchmark.h>

#include "fog/rigorous/verified_step.hpp"
#include "fog/step_map.hpp"

namespace {

namespace fr = fog::rigorous;

void BM_DoubleStep(benchmark::State& st) {
  auto c = fog::ip_constants<double>(fog::IPParams{});
  for (auto _ : st) {
    auto r = fog::step(c, -0.42);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_DoubleStep);

void BM_VerifiedStepD(benchmark::State& st) {
  auto c = fog::ip_constants<fr::IntervalD>(fog::IPParams{});
  fr::IntervalD w(-0.42);
  int cells = 0;
  for (auto _ : st) {
    auto r = fr::verified_step<fr::IntervalD>(c, w);
    if (r.status != fr::VStatus::verified) st.SkipWithError("not verified");
    cells = r.cells;
    benchmark::DoNotOptimize(r);
  }
  st.counters["cells"] = cells;
}
BENCHMARK(BM_VerifiedStepD)->Unit(benchmark::kMicrosecond);

void BM_VerifiedStepD_Box(benchmark::State& st) {
  auto c = fog::ip_constants<fr::IntervalD>(fog::IPParams{});
  fr::IntervalD w(-0.421, -0.42);
  for (auto _ : st) {
    auto r = fr::verified_step<fr::IntervalD>(c, w);
    if (r.status != fr::VStatus::verified) st.SkipWithError("not verified");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_VerifiedStepD_Box)->Unit(benchmark::kMicrosecond);

void BM_VerifiedStepMP128(benchmark::State& st) {
  fr::ScopedMpPrecision prec(128);
  auto c = fog::ip_constants<fr::IntervalMP>(fog::IPParams{});
  fr::IntervalMP w(-0.42);
  for (auto _ : st) {
    auto r = fr::verified_step<fr::IntervalMP>(c, w);
    if (r.status != fr::VStatus::verified) st.SkipWithError("not verified");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_VerifiedStepMP128)->Unit(benchmark::kMicrosecond);

void BM_FlowCellD(benchmark::State& st) {
  auto c = fog::ip_constants<fr::IntervalD>(fog::IPParams{});
  fog::IPFlow<fr::IntervalD> fl(c, -c.theta_reset, fr::IntervalD(-0.42), fr::IntervalD(0));
  fr::IntervalD cell(0.5, 0.5 + 1.0 / 64);
  for (auto _ : st) {
    auto s = fl.at(cell);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_FlowCellD)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
