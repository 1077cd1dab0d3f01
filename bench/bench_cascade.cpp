// bench_cascade -- cost of the cascade proof per level k (period p = 2^(k-1)).
//   BM_VerifiedStep      baseline: one verified_step (IntervalD) at the phi_1 orbit point
//   BM_ProveLevelD/k     prove_period_doubling<IntervalD> for level k (k = 1..7)
//   BM_ProveLevelMP/k    prove_period_doubling<IntervalMP> at 128 bits (k = 1..4)
//   BM_DoubleNewtonJet/k the non-rigorous part alone: double step_jet at the p orbit points
// Candidates are read from proofs/data/cascade_guess.json (FOG_CASCADE_GUESS overrides the path).
// At the end the ratio of every proof to the baseline and the growth factor per level are printed.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fog/rigorous/cascade.hpp"
#include "fog/step_map.hpp"

using namespace fog;
using namespace fog::rigorous;

namespace {

const nlohmann::json& guess() {
  static nlohmann::json g = [] {
    const char* env = std::getenv("FOG_CASCADE_GUESS");
    std::string here = __FILE__;  // <source>/bench/bench_cascade.cpp
    std::string src = here.substr(0, here.rfind("/bench/"));
    std::string path = env ? env : src + "/proofs/data/cascade_guess.json";
    std::ifstream in(path);
    if (!in) {
      std::fprintf(stderr, "bench_cascade: cannot read %s\n", path.c_str());
      std::exit(2);
    }
    return nlohmann::json::parse(in);
  }();
  return g;
}

IPParams params() {
  IPParams P;
  P.tau_l = "5";
  P.tau_r = "35";
  return P;
}

std::map<std::string, double>& times() {
  static std::map<std::string, double> t;
  return t;
}

void BM_VerifiedStep(benchmark::State& st) {
  const auto& L = guess()["levels"][0];
  IPRaw<IntervalD> raw = ip_raw<IntervalD>(params());
  raw.phi = IntervalD(std::stod(L["phi"].get<std::string>()));
  IPConstants<IntervalD> c = ip_constants(raw);
  IntervalD w(std::stod(L["x"][0].get<std::string>()));
  for (auto _ : st) benchmark::DoNotOptimize(verified_step(c, w).T);
}
BENCHMARK(BM_VerifiedStep)->Unit(benchmark::kMillisecond);

template <class I>
void prove_level(benchmark::State& st) {
  const int k = static_cast<int>(st.range(0));
  const auto& L = guess()["levels"][k - 1];
  ScopedMpPrecision prec(128);
  std::vector<I> x;
  for (const auto& s : L["x"]) x.push_back(I(std::stod(s.get<std::string>())));
  I phi(std::stod(L["phi"].get<std::string>()));
  long calls = 0;
  for (auto _ : st) {
    PeriodDoublingProof<I> pr = prove_period_doubling<I>(params(), x, phi);
    if (pr.status != ProofStatus::verified) st.SkipWithError(pr.reason.c_str());
    calls = pr.step_calls;
  }
  st.counters["period"] = static_cast<double>(x.size());
  st.counters["verified_steps"] = static_cast<double>(calls);
}
void BM_ProveLevelD(benchmark::State& st) { prove_level<IntervalD>(st); }
void BM_ProveLevelMP(benchmark::State& st) { prove_level<IntervalMP>(st); }
BENCHMARK(BM_ProveLevelD)->DenseRange(1, 7)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(1);
BENCHMARK(BM_ProveLevelMP)->DenseRange(1, 4)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(1);

void BM_DoubleNewtonJet(benchmark::State& st) {
  const int k = static_cast<int>(st.range(0));
  const auto& L = guess()["levels"][k - 1];
  IPRaw<double> raw = ip_raw<double>(params());
  raw.phi = std::stod(L["phi"].get<std::string>());
  cascade::JetConstants<double> jc(raw);
  std::vector<double> x;
  for (const auto& s : L["x"]) x.push_back(std::stod(s.get<std::string>()));
  for (auto _ : st) {
    double acc = 0;
    for (double w : x) {
      StepResult r = step(jc.c, w);
      acc += cascade::step_jet(jc, w, r.T).dx;
    }
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_DoubleNewtonJet)->DenseRange(1, 7)->Unit(benchmark::kMillisecond);

class Reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) times()[r.benchmark_name()] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Reporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto& t = times();
  auto it = t.find("BM_VerifiedStep");
  if (it != t.end() && it->second > 0) {
    std::printf("\nCPU time relative to one verified_step (%.3f ms), growth per level:\n", it->second);
    for (const char* fam : {"BM_ProveLevelD", "BM_ProveLevelMP"}) {
      double prev = 0;
      for (int k = 1; k <= 7; ++k) {
        auto jt = t.find(std::string(fam) + "/" + std::to_string(k) + "/iterations:1/repeats:1");
        if (jt == t.end()) jt = t.find(std::string(fam) + "/" + std::to_string(k) + "/iterations:1");
        if (jt == t.end()) continue;
        std::printf("  %s k=%d: %10.1f ms = %8.1f verified_steps%s", fam, k, jt->second, jt->second / it->second,
                    prev > 0 ? "" : "\n");
        if (prev > 0) std::printf("  (x%.2f vs k-1)\n", jt->second / prev);
        prev = jt->second;
      }
    }
  }
  benchmark::Shutdown();
  return 0;
}
