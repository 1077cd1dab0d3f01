// bench_proofs -- timings of the rigorous proofs (Google Benchmark).
//   BM_VerifiedStepPoint       baseline: one verified step (closed-form flow) at a point w
//   BM_KrawczykTestPeriod3     one Krawczyk evaluation on the proven period-3 enclosure
//   BM_ProvePeriod3            the whole period-3 proof (inflation, tightening, multiplier)
//   BM_CoveringDefault         the default golden-mean covering proof (2 intervals)
//   BM_SpectralBoundGolden     exact spectral bound of [[0,1],[1,1]]
//   BM_ProveCantor4096         prove_cantor at tau_l = 5.45 on the committed candidate window,
//                              4096 pieces (counter verified_steps; the fogcheck_cantor test size)
//   BM_ProveBasinBoundary      the basin-boundary theorem at the defaults (interventions.hpp: fast
//                              orbit, safe band, w*, expansion, fast and slow sides; counter steps)
//   BM_TaylorFlowToT           general-purpose comparison: a simple interval Taylor integrator
//                              (order 12, fixed step, a-priori enclosure by Picard inflation) of
//                              theta' = omega, omega' = k^2 theta + Gamma(t) from the same initial
//                              point to the enclosure of T; counter "width" = width of omega(T)
//   BM_NonlinearStepPoint      one verified step of the NONLINEAR IP (sin theta) at a point w, with
//                              T, f, f', T' (validated Taylor integrator, nonlinear_step.hpp)
//   BM_NonlinearStepBox        the same for a w box of width 1e-10 (direct image + mean-value form)
//   BM_IntegratorLinearField   the integrator on the small-angle field (same work as the closed form)
//   BM_ProvePeriod3Nonlinear   the whole period-3 proof of the NONLINEAR map (same engine, given guess)
//   BM_NonlinearJetPoint       the NONLINEAR cascade jet at a point (w, phi): T, f, f_w, f_phi, f',
//                              f'_w, f'_phi (phase-augmented field, nonlinear_step_jet)
//   BM_ProvePhi1Nonlinear      the whole proof of phi_1 (period-doubling point of the fixed point,
//                              transversality) of the NONLINEAR map (same engine as prove-cascade)
// Ratios vs the baseline are printed by main() after the run (same process, same machine).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include "fog/rigorous/cantor.hpp"
#include "fog/rigorous/covering.hpp"
#include "fog/rigorous/interventions.hpp"
#include "fog/rigorous/krawczyk.hpp"
#include "fog/rigorous/nonlinear_step.hpp"

namespace {

using namespace fog;
using namespace fog::rigorous;
using V = IV<IntervalD>;

const std::vector<double> kGuess3 = {-0.426799484328856, -0.405770700695017, -0.384417931016629};
const std::vector<std::pair<double, double>> kLR = {{-0.42659, -0.40524}, {-0.40524, -0.38442}};

const IPConstants<IntervalD>& consts() {
  static IPConstants<IntervalD> c = ip_constants<IntervalD>(IPParams{});
  return c;
}

void BM_VerifiedStepPoint(benchmark::State& st) {
  auto w = V::make_point(kGuess3[0]);
  for (auto _ : st) benchmark::DoNotOptimize(verified_step(consts(), w));
}
BENCHMARK(BM_VerifiedStepPoint)->Unit(benchmark::kMicrosecond);

std::vector<IntervalD> guess3() {
  std::vector<IntervalD> g;
  for (double x : kGuess3) g.push_back(IntervalD(x));
  return g;
}

void BM_KrawczykTestPeriod3(benchmark::State& st) {
  static PeriodicOrbitProof<IntervalD> r = prove_periodic_orbit<IntervalD>(IPParams{}, guess3());
  for (auto _ : st) benchmark::DoNotOptimize(krawczyk_check<IntervalD>(IPParams{}, false, r.box));
}
BENCHMARK(BM_KrawczykTestPeriod3)->Unit(benchmark::kMicrosecond);

void BM_ProvePeriod3(benchmark::State& st) {
  const IPParams P{};
  const std::vector<IntervalD> g = guess3();
  long calls = 0;
  for (auto _ : st) {
    auto r = prove_periodic_orbit<IntervalD>(P, g);
    if (r.status != ProofStatus::verified || !r.minimal_period_proven()) st.SkipWithError("period-3 proof failed");
    calls = r.step_calls;
    benchmark::DoNotOptimize(r);
  }
  st.counters["verified_steps"] = static_cast<double>(calls);
}
BENCHMARK(BM_ProvePeriod3)->Unit(benchmark::kMillisecond);

void BM_CoveringDefault(benchmark::State& st) {
  for (auto _ : st) {
    auto r = prove_coverings(consts(), kLR, {{0, 1}, {1, 1}});
    if (!r.entropy_proven) st.SkipWithError("covering proof failed");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_CoveringDefault)->Unit(benchmark::kMillisecond);

void BM_SpectralBoundGolden(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(spectral_radius_bounds({{0, 1}, {1, 1}}));
}
BENCHMARK(BM_SpectralBoundGolden)->Unit(benchmark::kMicrosecond);

void BM_ProveCantor4096(benchmark::State& st) {
  IPParams p;
  p.tau_l = Value("5.45");
  const IPConstants<IntervalD> c = ip_constants<IntervalD>(p);
  CantorOptions opt;
  opt.pieces = 4096;
  long calls = 0;
  for (auto _ : st) {
    CantorProof r = prove_cantor(c, parse_hex("-0x1.b310287dd9c31p-2"), parse_hex("-0x1.88d12656ff255p-2"), opt);
    if (!r.proven) st.SkipWithError("Cantor proof failed");
    calls = r.step_calls;
    benchmark::DoNotOptimize(r);
  }
  st.counters["verified_steps"] = static_cast<double>(calls);
}
BENCHMARK(BM_ProveCantor4096)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ProveBasinBoundary(benchmark::State& st) {
  BasinOptions o;
  o.slow_freeze = false;
  long calls = 0;
  for (auto _ : st) {
    BasinBoundary r = prove_basin_boundary(IPParams{}, ParamBox{}, o);
    if (r.status != ProofStatus::verified) st.SkipWithError("basin boundary not proven");
    calls = r.step_calls;
    benchmark::DoNotOptimize(r);
  }
  st.counters["steps"] = static_cast<double>(calls);
}
BENCHMARK(BM_ProveBasinBoundary)->Unit(benchmark::kMillisecond)->Iterations(5);

// ---------------------------------------------------------------- interval Taylor integrator

struct TaylorResult {
  IntervalD theta, omega;
  bool ok = true;
};

/// Taylor coefficients (order N) of the solution through (th, om) at time t (interval), with
/// Gamma(t) = A(sin(W1 t + phi) + 1) - B(sin(W2 t) + 1); Gamma^(j) = A W1^j sin(W1 t + phi + j pi/2)
/// - B W2^j sin(W2 t + j pi/2) for j >= 1.
void taylor_coeffs(const IPConstants<IntervalD>& c, const IntervalD& t, const IntervalD& th, const IntervalD& om, int N,
                   std::vector<IntervalD>& a, std::vector<IntervalD>& b) {
  const IntervalD half_pi = pi_d() / IntervalD(2);
  a.assign(size_t(N) + 2, IntervalD(0));
  b.assign(size_t(N) + 2, IntervalD(0));
  std::vector<IntervalD> gam(size_t(N) + 2);
  IntervalD p1(1), p2(1);
  for (int j = 0; j <= N + 1; ++j) {
    IntervalD jj(j);
    IntervalD s1 = rigorous::sin(c.W1 * t + c.phi + jj * half_pi), s2 = rigorous::sin(c.W2 * t + jj * half_pi);
    gam[size_t(j)] = c.A * p1 * s1 - c.B * p2 * s2;
    if (j == 0) gam[0] = gam[0] + c.A - c.B;
    p1 = p1 * c.W1;
    p2 = p2 * c.W2;
  }
  a[0] = th;
  b[0] = om;
  IntervalD fact(1);
  // derivatives d_j: theta^(j+1) = omega^(j), omega^(j+1) = k2 theta^(j) + Gamma^(j)
  std::vector<IntervalD> dth(size_t(N) + 2), dom(size_t(N) + 2);
  dth[0] = th;
  dom[0] = om;
  for (int j = 0; j <= N; ++j) {
    dth[size_t(j) + 1] = dom[size_t(j)];
    dom[size_t(j) + 1] = c.k2 * dth[size_t(j)] + gam[size_t(j)];
  }
  for (int j = 1; j <= N + 1; ++j) {
    fact = fact * IntervalD(j);
    a[size_t(j)] = dth[size_t(j)] / fact;
    b[size_t(j)] = dom[size_t(j)] / fact;
  }
}

TaylorResult taylor_flow(const IPConstants<IntervalD>& c, double w, const IntervalD& T, int N = 12, int steps = 64) {
  TaylorResult r;
  IntervalD th = -c.theta_reset, om = V::make_point(w), t(0);
  double Tend = T.upper();
  double h = Tend / steps;
  std::vector<IntervalD> a, b, ra, rb;
  for (int s = 0; s < steps; ++s) {
    double hs = (s == steps - 1) ? Tend - h * s : h;
    IntervalD H = V::make_point(hs), H01 = V::from_bounds(0, hs), tcell = t + H01;
    // a-priori enclosure Z of the solution on [t, t + h]: Picard inflation
    IntervalD Zt = th + V::from_bounds(-0.1, 0.1), Zo = om + V::from_bounds(-0.1, 0.1);
    bool found = false;
    for (int it = 0; it < 20 && !found; ++it) {
      IntervalD g = c.A * (rigorous::sin(c.W1 * tcell + c.phi) + IntervalD(1)) - c.B * (rigorous::sin(c.W2 * tcell) + IntervalD(1));
      IntervalD nt = th + H01 * Zo, no = om + H01 * (c.k2 * Zt + g);
      if (V::subset(nt, Zt) && V::subset(no, Zo)) found = true;
      Zt = V::hull(nt, Zt) + V::from_bounds(-1e-3, 1e-3);
      Zo = V::hull(no, Zo) + V::from_bounds(-1e-3, 1e-3);
    }
    if (!found) {
      r.ok = false;
      return r;
    }
    taylor_coeffs(c, t, th, om, N, a, b);
    taylor_coeffs(c, tcell, Zt, Zo, N, ra, rb);  // remainder coefficient on the enclosure
    IntervalD nt = ra[size_t(N) + 1], no = rb[size_t(N) + 1];
    for (int j = N; j >= 0; --j) {  // Horner: sum_j a_j h^j + remainder h^(N+1)
      nt = nt * H + a[size_t(j)];
      no = no * H + b[size_t(j)];
    }
    th = nt;
    om = no;
    t = t + H;
  }
  r.theta = th;
  r.omega = om;
  return r;
}

void BM_TaylorFlowToT(benchmark::State& st) {
  VerifiedStep<IntervalD> vs = verified_step(consts(), V::make_point(kGuess3[0]));
  TaylorResult r;
  for (auto _ : st) {
    r = taylor_flow(consts(), kGuess3[0], vs.T);
    benchmark::DoNotOptimize(r);
  }
  if (!r.ok) st.SkipWithError("Taylor a-priori enclosure failed");
  st.counters["width_omega_T"] = r.ok ? V::width(r.omega) : -1;
  IPFlow<IntervalD> fl(consts(), -consts().theta_reset, V::make_point(kGuess3[0]), IntervalD(0));
  st.counters["width_closed_form"] = V::width(fl.at(V::make_point(vs.T.upper())).omega);
}
BENCHMARK(BM_TaylorFlowToT)->Unit(benchmark::kMicrosecond);

void BM_NonlinearStepPoint(benchmark::State& st) {
  auto w = V::make_point(kGuess3[0]);
  VerifiedStep<IntervalD> r;
  for (auto _ : st) benchmark::DoNotOptimize(r = nonlinear_step(consts(), w));
  if (r.status != VStatus::verified) st.SkipWithError("nonlinear step not verified");
  st.counters["steps"] = r.cells;
  st.counters["width_f"] = V::width(r.f);
  st.counters["width_df"] = V::width(r.df_dw);
}
BENCHMARK(BM_NonlinearStepPoint)->Unit(benchmark::kMicrosecond);

void BM_NonlinearStepBox(benchmark::State& st) {
  auto w = V::from_bounds(kGuess3[0], kGuess3[0] + 2e-10);
  VerifiedStep<IntervalD> r;
  for (auto _ : st) benchmark::DoNotOptimize(r = nonlinear_step(consts(), w));
  if (r.status != VStatus::verified) st.SkipWithError("nonlinear step not verified");
  st.counters["width_f_over_width_w"] = V::width(r.f) / V::width(w);
  st.counters["df"] = V::mid(r.df_dw).lower();
}
BENCHMARK(BM_NonlinearStepBox)->Unit(benchmark::kMicrosecond);

void BM_IntegratorLinearField(benchmark::State& st) {
  auto w = V::make_point(kGuess3[0]);
  NonlinearStepOptions o;
  o.field = IPFieldKind::linear;
  for (auto _ : st) benchmark::DoNotOptimize(nonlinear_step(consts(), w, o));
}
BENCHMARK(BM_IntegratorLinearField)->Unit(benchmark::kMicrosecond);

void BM_ProvePeriod3Nonlinear(benchmark::State& st) {
  const IPParams P{};
  const std::vector<IntervalD> g = {IntervalD(-0.426645198988621), IntervalD(-0.405610883152015),
                                    IntervalD(-0.384255724686833)};  // fog orbit --model ip-nonlinear
  OrbitOptions o;
  o.step.model = StepModel::nonlinear;
  long calls = 0;
  for (auto _ : st) {
    auto r = prove_periodic_orbit<IntervalD>(P, g, o);
    if (r.status != ProofStatus::verified || !r.minimal_period_proven()) st.SkipWithError("nonlinear period-3 proof failed");
    calls = r.step_calls;
    benchmark::DoNotOptimize(r);
  }
  st.counters["verified_steps"] = static_cast<double>(calls);
}
BENCHMARK(BM_ProvePeriod3Nonlinear)->Unit(benchmark::kMillisecond);

void BM_NonlinearJetPoint(benchmark::State& st) {
  IPRaw<IntervalD> raw = ip_raw<IntervalD>(IPParams{});
  raw.phi = IntervalD(-0.8205115369306186);
  const IPConstants<IntervalD> c = ip_constants(raw);
  const IntervalD w(-0.41085858102515405);
  NonlinearJet<IntervalD> r;
  for (auto _ : st) benchmark::DoNotOptimize(r = nonlinear_step_jet(c, w));
  if (r.step.status != VStatus::verified) st.SkipWithError("nonlinear jet not verified");
  st.counters["steps"] = r.step.cells;
  st.counters["width_dphi"] = V::width(r.jet.dphi);
}
BENCHMARK(BM_NonlinearJetPoint)->Unit(benchmark::kMicrosecond);

void BM_ProvePhi1Nonlinear(benchmark::State& st) {
  const IPParams P{};
  const std::vector<IntervalD> x = {IntervalD(-0.41085858102515405)};  // prove-cascade --model ip-nonlinear
  OrbitOptions o;
  o.step.model = StepModel::nonlinear;
  long calls = 0;
  for (auto _ : st) {
    auto r = prove_period_doubling<IntervalD>(P, x, IntervalD(-0.8205115369306186), o);
    if (r.status != ProofStatus::verified || !r.transversal) st.SkipWithError("nonlinear phi_1 proof failed");
    calls = r.step_calls;
    benchmark::DoNotOptimize(r);
  }
  st.counters["jets"] = static_cast<double>(calls);
}
BENCHMARK(BM_ProvePhi1Nonlinear)->Unit(benchmark::kMillisecond);

/// Collects real times per benchmark to print ratios against the baseline.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (auto& r : runs)
      if (!r.error_occurred) times_[r.benchmark_name()] = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratios() const {
    auto base = times_.find("BM_VerifiedStepPoint");
    if (base == times_.end() || base->second <= 0) return;
    std::printf("\nratios vs BM_VerifiedStepPoint (closed-form verified step at a point, %.3g s):\n", base->second);
    for (auto& kv : times_) std::printf("  %-28s %10.2f x\n", kv.first.c_str(), kv.second / base->second);
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  rep.print_ratios();
  benchmark::Shutdown();
  return 0;
}
