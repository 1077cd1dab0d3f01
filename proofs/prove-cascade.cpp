// prove-cascade -- the period-doubling cascade of the IP step map in phi (tau_l = 5, tau_r = 35),
// proven level by level.
//
//   prove-cascade [--guess proofs/data/cascade_guess.json] [--levels 6] [--mp-levels 0]
//                 [--mp-bits 128] [--no-windows] [--out certificate.json] [--model ip|ip-nonlinear]
//   prove-cascade --check certificate.json
//
// For k = 1..levels (+ mp-levels with the multiprecision interval IntervalMP): Krawczyk on the
// extended system (x_0..x_{p-1}, phi), p = 2^(k-1), proves a unique period-p orbit with
// multiplier exactly -1 at phi_k in an interval, the transversal crossing (d multiplier/d phi
// enclosed away from 0) and the minimal period. For every window k (between phi_k and
// phi_{k+1}; window 0 before phi_1) an attracting period-2^k orbit is proven at an exact decimal
// phase lying provably inside the window. The Feigenbaum ratios
// delta_k = (phi_k - phi_{k-1}) / (phi_{k+1} - phi_k) are enclosed by interval arithmetic on the
// proven phi_k. The accumulation point phi_inf is an ESTIMATE (geometric extrapolation).
// --model ip-nonlinear: the same Krawczyk driver on the step map of Eq. (10) (sin theta), whose
// jets (phase and second derivatives) come from the validated integrator on the phase-augmented
// field (nonlinear_step_jet); IntervalD only, no chaos (the guess file's horseshoes are the
// small-angle map's), the flip normal form is not claimed (it needs third derivatives).
// Candidates come only from the guess file (experiments/cascade_search.cpp writes it).
// Exit: 0 every listed level (and window) proven, 1 something not proven, 2 bad input.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fog/cli_flags.hpp"
#include "fog/io.hpp"
#include "common/check_cascade.hpp"
#include "fog/rigorous/certificate.hpp"
#include "fog/rigorous/cascade.hpp"
#include "fog/rigorous/flip_normal_form.hpp"

using namespace fog;
using namespace fog::rigorous;
using nlohmann::json;

namespace {

const char* kFeigenbaum = "4.669201609102990671853203820466201617258185577475768632745651343004134";

struct Fail : std::runtime_error {
  using std::runtime_error::runtime_error;
};

IPParams guess_params_from_json(const json& j) {
  IPParams P;
  auto get = [&](const char* key, Value& v) {
    if (!j.contains(key)) throw ParamError(key, "present in the params object", "missing");
    if (!j[key].is_string()) throw ParamError(key, "exact text (a JSON string)", j[key].dump());
    v = Value(j[key].get<std::string>());
  };
  get("g", P.g);
  get("l", P.l);
  get("m", P.m);
  get("theta_reset", P.theta_reset);
  get("f1", P.f1);
  get("f2", P.f2);
  get("tau_l", P.tau_l);
  get("tau_r", P.tau_r);
  if (j.contains("hip_rule")) P.hip_rule = parse_hip_angle_rule(j["hip_rule"].get<std::string>());
  if (j.contains("theta_h") && P.hip_rule == HipAngleRule::fixed) P.theta_h = Value(j["theta_h"].get<std::string>());
  if (j.contains("clock")) P.clock = parse_forcing_clock(j["clock"].get<std::string>());
  P.phi = "-1.37";  // placeholder; phi is an unknown or set per window
  P.validate();
  return P;
}

json cascade_params_json(const IPParams& P) {
  json j;
  for (auto& kv : param_list(P))
    if (kv.first != "phi") j[kv.first] = kv.second;
  return j;
}

json read_json(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw ParamError(what, "a readable JSON file", path);
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw ParamError(what, "valid JSON", path + " (" + e.what() + ")");
  }
}

double num(const json& v, const char* what) {
  try {
    if (v.is_string()) return parse_hex(v.get<std::string>());
    if (v.is_number()) return v.get<double>();
  } catch (const std::exception&) {
  }
  throw ParamError(what, "a finite number (decimal or hex-float text)", v.dump());
}

json hex_pair(double lo, double hi) { return json::array({hex(lo), hex(hi)}); }
template <class I>
json hex_iv(const I& x) {
  return hex_pair(IV<I>::lo_d(x), IV<I>::hi_d(x));
}
IntervalD to_d(const IntervalD& x) { return x; }
IntervalD to_d(const IntervalMP& x) { return IntervalD(IV<IntervalMP>::lo_d(x), IV<IntervalMP>::hi_d(x)); }

template <class I>
I from_text(const std::string& s);
template <>
IntervalD from_text<IntervalD>(const std::string& s) {
  return IntervalD(parse_hex(s));
}
template <>
IntervalMP from_text<IntervalMP>(const std::string& s) {
  return IV<IntervalMP>::mid(IntervalMP(s));  // a candidate point: any point will do
}

template <class I>
std::vector<I> box_from_json(const json& arr, const char* what) {
  if (!arr.is_array() || arr.empty()) throw ParamError(what, "a non-empty array of [lo, hi] pairs", "other");
  std::vector<I> X;
  for (const auto& e : arr) {
    if (!e.is_array() || e.size() != 2) throw ParamError(what, "[lo, hi] pairs", e.dump());
    double lo = num(e[0], what), hi = num(e[1], what);
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) throw ParamError(what, "finite lo <= hi", e.dump());
    X.push_back(IV<I>::from_bounds(lo, hi));
  }
  return X;
}

std::string dec(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.16f", v);
  return b;
}

struct LevelResult {
  int k = 0, period = 0;
  bool proven = false, transversal = false, minimal = false;
  std::string arithmetic, reason;
  IntervalD phi{0};
  std::vector<IntervalD> box;  // certified verification box (doubles), x..., phi
  IntervalD slope{0};
  double seconds = 0;
  long calls = 0;
  // flip normal form c = (g''/2)^2 + g'''/6 over the certified box (an additional statement: it
  // does not change `proven`)
  bool nf_done = false, nondegenerate = false, supercritical = false;
  std::string nf_reason;
  IntervalD g1{0}, g2{0}, g3{0}, c{0};
  double nf_seconds = 0;
};

/// Flip normal form over the certified box Xd (x..., phi) in arithmetic I, copied into r.
template <class I>
void normal_form_into(const IPParams& P, const std::vector<I>& Xd, const VerifiedStepOptions& so, LevelResult& r) {
  std::vector<I> x(Xd.begin(), Xd.end() - 1);
  FlipNormalForm<I> nf = flip_normal_form<I>(P, x, Xd.back(), so);
  r.nf_reason = nf.reason;
  r.nondegenerate = nf.status == ProofStatus::verified && nf.nondegenerate;
  r.supercritical = r.nondegenerate && nf.supercritical;
  r.nf_done = nf.computed;
  if (r.nf_done) {
    r.g1 = to_d(nf.g1);
    r.g2 = to_d(nf.g2);
    r.g3 = to_d(nf.g3);
    r.c = to_d(nf.c);
  }
  r.calls += nf.step_calls;
  r.nf_seconds = nf.seconds;
}

/// Proves level k with arithmetic I; the certified box is the verification box rounded outward to
/// doubles and re-checked (so that the certificate states exactly what was checked).
template <class I>
LevelResult prove_level(const IPParams& P, const json& L, const OrbitOptions& opt) {
  LevelResult r;
  r.k = L.at("k").get<int>();
  r.arithmetic = IV<I>::name;
  std::vector<I> xg;
  for (const auto& s : L.at("x")) xg.push_back(from_text<I>(s.get<std::string>()));
  r.period = static_cast<int>(xg.size());
  if (r.period != (1 << (r.k - 1))) throw ParamError("guess level k", "period 2^(k-1)", std::to_string(r.period));
  I phig = from_text<I>(L.at("phi").get<std::string>());
  auto t0 = std::chrono::steady_clock::now();
  PeriodDoublingProof<I> pr = prove_period_doubling<I>(P, xg, phig, opt);
  r.calls = pr.step_calls;
  r.reason = pr.reason;
  if (pr.status == ProofStatus::verified) {
    r.transversal = pr.transversal;
    r.minimal = pr.minimal_period_proven();
    if (pr.transversal) r.slope = to_d(pr.slope);
    std::vector<I> Xd;
    for (const I& v : pr.box) {
      IntervalD d = to_d(v);
      r.box.push_back(d);
      Xd.push_back(IV<I>::from_bounds(d.lower(), d.upper()));
    }
    KrawczykCheck<I> ck = krawczyk_check<I>(P, true, Xd, opt.step);
    r.calls += ck.step_calls;
    if (ck.inside) {
      r.proven = pr.transversal && pr.minimal_period_proven();
      r.phi = r.box.back();
      normal_form_into<I>(P, Xd, opt.step, r);
      if (!r.proven) r.reason += " (level not counted: transversality or minimal period missing)";
    } else {
      r.reason = "re-check of the double-rounded box failed: " + ck.reason;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

struct WindowResult {
  int window = 0, period = 0;
  std::string phi_text, reason;
  bool proven = false, attracting = false, inside_window = false, minimal = false;
  std::vector<IntervalD> box;
  IntervalD multiplier{0};
  double seconds = 0;
};

WindowResult prove_window(IPParams P, const json& W, const std::vector<LevelResult>& levels, const OrbitOptions& opt) {
  WindowResult r;
  r.window = W.at("window").get<int>();
  r.phi_text = W.at("phi").get<std::string>();
  P.phi = Value(r.phi_text);
  std::vector<IntervalD> xg;
  for (const auto& s : W.at("x")) xg.push_back(from_text<IntervalD>(s.get<std::string>()));
  r.period = static_cast<int>(xg.size());
  if (r.period != (1 << r.window)) throw ParamError("guess window", "period 2^window", std::to_string(r.period));
  auto t0 = std::chrono::steady_clock::now();
  PeriodicOrbitProof<IntervalD> pr = prove_periodic_orbit<IntervalD>(P, xg, opt);
  r.reason = pr.reason;
  if (pr.status == ProofStatus::verified) {
    r.box = pr.box;
    r.multiplier = pr.multiplier;
    r.attracting = pr.attracting();
    r.minimal = pr.minimal_period_proven();
    // the exact phase lies strictly between the proven phi_{window+1} (below) and phi_window (above)
    IntervalD ph = enclose_d(P.phi);
    bool below_upper = true, above_lower = false;
    for (const auto& L : levels) {
      if (!L.proven) continue;
      if (L.k == r.window) below_upper = IV<IntervalD>::certainly_lt(ph, L.phi);
      if (L.k == r.window + 1) above_lower = IV<IntervalD>::certainly_gt(ph, L.phi);
    }
    r.inside_window = below_upper && above_lower;
    r.proven = r.attracting && r.minimal && r.inside_window;
    if (!r.inside_window) r.reason += "; phase not proven inside the window";
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

HorseshoeCandidate horseshoe_from_json(const json& C) {
  HorseshoeCandidate h;
  h.n = C.at("n").get<int>();
  std::string v = C.at("variant").get<std::string>();
  if (v != "low" && v != "high") throw ParamError("chaos variant", "low or high", v);
  h.high = v == "high";
  h.u1 = num(C.at("u1"), "chaos u1");
  h.u2m = num(C.at("u2m"), "chaos u2m");
  h.u2p = num(C.at("u2p"), "chaos u2p");
  h.u3 = num(C.at("u3"), "chaos u3");
  return h;
}

/// --check: the ONE cascade checker (common/check_cascade.cpp, also behind check-certificate).
int run_check(const std::string& path) {
  json c = read_json(path, "check");
  if (c.value("schema_version", 0) != kCertificateSchemaVersion || c.value("kind", "") != "cascade")
    throw ParamError("check", "a cascade certificate with schema_version " + std::to_string(kCertificateSchemaVersion), path);
  proofs::cascade_check::Result r = proofs::cascade_check::check_cascade_certificate(c);
  for (const auto& f : r.failures) std::printf("FAILED: %s\n", f.c_str());
  std::printf("check %s: %d checks passed, %zu failed: %s\n", path.c_str(), r.passes, r.failures.size(),
              r.failures.empty() ? "ALL RE-VERIFIED" : "NOT VERIFIED");
  return r.failures.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"prove-cascade: rigorous period-doubling cascade of the IP step map in phi"};
  std::string guess = "proofs/data/cascade_guess.json", out, check;
  int levels = 6, mp_levels = 0;
  unsigned mp_bits = 128;
  bool no_windows = false, no_chaos = false, quiet = false, regions_flag = false;
  app.add_option("--guess", guess, "candidate file written by experiments/cascade_search");
  app.add_option("--levels", levels, "levels k = 1..N proven in IntervalD (1..12)");
  app.add_option("--mp-levels", mp_levels, "further levels proven with IntervalMP (0..6)");
  app.add_option("--mp-bits", mp_bits, "IntervalMP precision in bits (64..1024)");
  app.add_flag("--no-windows", no_windows, "skip the attracting-orbit proofs between the levels");
  app.add_flag("--no-chaos", no_chaos, "skip the positive-entropy (horseshoe) proofs");
  app.add_flag("--regions", regions_flag, "withdrawn: the phi axis is classified by prove-regions --plane phi");
  app.add_option("--out", out, "write the certificate (JSON) here");
  app.add_option("--check", check, "re-verify a certificate instead of proving");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  StepModel model = StepModel::small_angle;
  flags::add_model_flag(app, model);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    if (levels < 1 || levels > 12) throw ParamError("levels", "1..12", std::to_string(levels));
    if (mp_levels < 0 || mp_levels > 6) throw ParamError("mp-levels", "0..6", std::to_string(mp_levels));
    if (mp_bits < 64 || mp_bits > 1024) throw ParamError("mp-bits", "64..1024", std::to_string(mp_bits));
    // the region tiling of the phi axis moved to prove-regions --plane phi, whose rows carry the
    // proof data of each class (the entries written here carried none, so no checker could re-prove them)
    if (regions_flag)
      throw ParamError("regions", "absent (withdrawn: the phi axis is classified by prove-regions --plane phi, whose CSV fog-check re-verifies)",
                       "given");
    if (model != StepModel::small_angle && mp_levels > 0)
      throw ParamError("mp-levels", "0 with --model ip-nonlinear (its integrator runs in binary64 intervals)",
                       std::to_string(mp_levels));
    if (!check.empty()) return run_check(check);
    if (!out.empty()) require_writable(out, "out");  // bad input (exit 2) before the proof, not after it

    json g = read_json(guess, "guess");
    if (!g.contains("params") || !g.contains("levels")) throw ParamError("guess", "params and levels present", guess);
    IPParams P = guess_params_from_json(g["params"]);
    const json& GL = g["levels"];
    const int total = levels + mp_levels;
    if (static_cast<int>(GL.size()) < total)
      throw ParamError("levels", "at most " + std::to_string(GL.size()) + " (levels in the guess file)",
                       std::to_string(total));
    set_mp_precision_bits(mp_bits);
    OrbitOptions opt;
    opt.step.model = model;
    if (model != StepModel::small_angle) {
      std::printf("model: %s (stance equation with sin(theta), Eq. 10: validated Taylor integration; the flip normal "
                  "form is not claimed)\n", to_string(model).c_str());
      if (!no_chaos && g.contains("chaos")) {
        std::printf("chaos: not tried (the guess file's horseshoe candidates are the small-angle map's)\n");
        no_chaos = true;
      }
    }
    auto t_start = std::chrono::steady_clock::now();

    std::vector<LevelResult> res;
    Progress prog("prove-cascade levels", total, 1.0, !quiet);
    for (int i = 0; i < total; ++i) {
      const json& L = GL[static_cast<std::size_t>(i)];
      if (L.at("k").get<int>() != i + 1) throw ParamError("guess levels", "k = 1, 2, ... in order", L.dump().substr(0, 40));
      LevelResult r = (i < levels) ? prove_level<IntervalD>(P, L, opt) : prove_level<IntervalMP>(P, L, opt);
      if (!r.proven && i < levels && mp_levels > 0) {  // fall back to multiprecision
        LevelResult rm = prove_level<IntervalMP>(P, L, opt);
        rm.seconds += r.seconds;
        r = rm;
      }
      res.push_back(r);
      prog.update(i + 1);
    }
    prog.finish();

    std::vector<WindowResult> wins;
    if (!no_windows && g.contains("windows")) {
      for (const auto& W : g["windows"]) {
        int w = W.at("window").get<int>();
        if (w >= total) continue;  // window w needs phi_{w+1}
        wins.push_back(prove_window(P, W, res, opt));
      }
    }

    struct ChaosResult {
      std::string phi;
      HorseshoeProof hp;
      bool beyond = false;
      int beyond_k = 0;
    };
    std::vector<ChaosResult> chaos;
    if (!no_chaos && g.contains("chaos")) {
      for (const auto& C : g["chaos"]) {
        IPParams Pc = P;
        Pc.phi = Value(C.at("phi").get<std::string>());
        chaos.push_back({C.at("phi").get<std::string>(), prove_horseshoe(Pc, horseshoe_from_json(C)), false});
        // is the phase provably beyond the last proven period-doubling point?
        IntervalD ph = enclose_d(Pc.phi);
        for (auto it = res.rbegin(); it != res.rend(); ++it)
          if (it->proven) {
            chaos.back().beyond = IV<IntervalD>::certainly_lt(ph, it->phi);
            chaos.back().beyond_k = it->k;
            break;
          }
      }
    }

    // ---- table ----
    bool all = true;
    std::printf("Period-doubling cascade of the IP step map in phi (tau_l = %s, tau_r = %s, m = %s)\n",
                P.tau_l.text().c_str(), P.tau_r.text().c_str(), P.m.text().c_str());
    std::printf("%3s %5s %-11s %-42s %9s %-24s %8s %7s\n", "k", "p", "arith", "phi_k enclosure", "width",
                "d(mult)/dphi", "seconds", "steps");
    for (const auto& r : res) {
      all = all && r.proven;
      if (r.proven)
        std::printf("%3d %5d %-11s [%s, %s] %9.2e [%.5g, %.5g] %8.3f %7ld\n", r.k, r.period, r.arithmetic.c_str(),
                    dec(r.phi.lower()).c_str(), dec(r.phi.upper()).c_str(), IV<IntervalD>::width(r.phi),
                    r.slope.lower(), r.slope.upper(), r.seconds, r.calls);
      else
        std::printf("%3d %5d %-11s NOT PROVEN: %s (%.3f s)\n", r.k, r.period, r.arithmetic.c_str(), r.reason.c_str(),
                    r.seconds);
    }
    // ---- flip normal form (second non-degeneracy condition; does not change "proven") ----
    std::printf("\nFlip normal form of g = f^p at the flip point: c = (g''/2)^2 + g'''/6 (Kuznetsov Thm 4.3; "
                "Schwarzian = -6c),\nc > 0 supercritical (attracting period-2p orbit born where the period-p "
                "orbit is unstable), c < 0 subcritical:\n");
    std::printf("%3s %-44s %9s %-26s %-26s %-26s %8s %s\n", "k", "c enclosure", "width", "g'(x*)", "g''(x*)",
                "g'''(x*)", "seconds", "statement");
    for (const auto& r : res) {
      if (!r.proven) continue;
      if (!r.nf_done) {
        std::printf("%3d normal form NOT computed: %s\n", r.k, r.nf_reason.c_str());
        continue;
      }
      // consistency with the windows: the proven attracting period-2p orbit of window k lies at
      // phi < phi_k, where the multiplier of the period-p orbit is < -1 when the slope is > 0
      std::string side;
      for (const auto& w : wins)
        if (w.window == r.k && w.proven)
          side = (r.slope.lower() > 0) == r.supercritical ? "; window " + std::to_string(r.k) + " agrees"
                                                          : "; window " + std::to_string(r.k) + " DISAGREES";
      std::printf("%3d [%+.12e, %+.12e] %9.2e [%+.8f, %+.8f] [%+.6e, %+.6e] [%+.6e, %+.6e] %8.3f %s%s\n", r.k,
                  r.c.lower(), r.c.upper(), IV<IntervalD>::width(r.c), r.g1.lower(), r.g1.upper(), r.g2.lower(),
                  r.g2.upper(), r.g3.lower(), r.g3.upper(), r.nf_seconds,
                  !r.nondegenerate ? "0 in c: non-degeneracy NOT proven"
                  : r.transversal  ? (r.supercritical ? "genuine (non-degenerate) flip, supercritical"
                                                      : "genuine (non-degenerate) flip, subcritical")
                                   : "c != 0 but transversality missing",
                  side.c_str());
    }
    std::vector<std::pair<int, IntervalD>> deltas;
    IntervalD feig = enclose_d(Value(std::string(kFeigenbaum).substr(0, 40)));
    for (std::size_t i = 1; i + 1 < res.size(); ++i) {
      if (!res[i - 1].proven || !res[i].proven || !res[i + 1].proven) continue;
      IntervalD d = (res[i].phi - res[i - 1].phi) / (res[i + 1].phi - res[i].phi);
      deltas.push_back({static_cast<int>(i + 1), d});
    }
    std::printf("\nFeigenbaum ratios delta_k = (phi_k - phi_{k-1})/(phi_{k+1} - phi_k) (rigorous), delta = %.12s...\n",
                kFeigenbaum);
    for (auto& [k, d] : deltas)
      std::printf("  delta_%-2d in [%.10f, %.10f]   (delta_k - delta in [%+.3e, %+.3e])\n", k, d.lower(), d.upper(),
                  (d - feig).lower(), (d - feig).upper());
    json est = nullptr;
    if (deltas.size() >= 1) {
      // ESTIMATE: geometric tail with the last ratio, phi_inf ~ phi_N + (phi_N - phi_{N-1}) / (delta_{N-1} - 1)
      std::size_t N = res.size();
      double pN = 0.5 * (res[N - 1].phi.lower() + res[N - 1].phi.upper());
      double pN1 = 0.5 * (res[N - 2].phi.lower() + res[N - 2].phi.upper());
      double dl = 0.5 * (deltas.back().second.lower() + deltas.back().second.upper());
      double e1 = pN + (pN - pN1) / (dl - 1);
      double e2 = pN + (pN - pN1) / (std::stod(std::string(kFeigenbaum).substr(0, 20)) - 1);
      std::printf("\nphi_inf ESTIMATE (not proven; geometric extrapolation from phi_%zu):\n", N);
      std::printf("  with the last ratio delta_%d: %.10f;  with Feigenbaum's delta: %.10f;  paper: -1.37\n",
                  deltas.back().first, e1, e2);
      if (g.contains("phi_inf_estimate"))
        std::printf("  exploration estimate stored in the guess file (double precision, %zu levels): %s (NOT proven)\n",
                    GL.size(), g["phi_inf_estimate"].value("value", "?").c_str());
      est = {{"proven", false},
             {"method", "geometric tail phi_N + (phi_N - phi_{N-1})/(delta - 1) from interval midpoints"},
             {"with_last_ratio", fmt_double(e1)},
             {"with_feigenbaum_delta", fmt_double(e2)},
             {"paper", "-1.37"}};
    }
    if (!wins.empty()) {
      std::printf("\nAttracting orbits between the period-doubling points:\n");
      for (const auto& w : wins) {
        all = all && w.proven;
        if (w.proven)
          std::printf("  window %d: phi = %s: period-%d orbit, multiplier in [%.6f, %.6f]: attracting (%.3f s)\n",
                      w.window, w.phi_text.c_str(), w.period, w.multiplier.lower(), w.multiplier.upper(), w.seconds);
        else
          std::printf("  window %d: phi = %s: NOT PROVEN: %s\n", w.window, w.phi_text.c_str(), w.reason.c_str());
      }
    }
    if (!chaos.empty()) {
      std::printf("\nChaos: positive topological entropy by a 2-horseshoe of f^n (covering relations):\n");
      for (const auto& ch : chaos) {
        const HorseshoeProof& h = ch.hp;
        all = all && h.status == ProofStatus::verified;
        if (h.status == ProofStatus::verified)
          std::printf("  phi = %-8s n = %2d: f^n(I1), f^n(I2) contain I1 u I2, I1 = [%.8f, %.8f], I2 = [%.8f, %.8f]: "
                      "h_top >= log(2)/%d >= %.5f (%d pieces, %.2f s)%s\n",
                      ch.phi.c_str(), h.cand.n, h.cand.u1, h.cand.u2m, h.cand.u2p, h.cand.u3, h.cand.n, h.entropy_lower,
                      h.pieces, h.seconds, ch.beyond ? "" : "  [phase NOT proven beyond the last phi_k]");
        else
          std::printf("  phi = %-8s NOT PROVEN: %s\n", ch.phi.c_str(), h.reason.c_str());
      }
    }
    double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    std::printf("\n%s: %d levels%s%s, %.2f s\n", all ? "PROVEN" : "NOT ALL PROVEN", total,
                wins.empty() ? "" : ", their windows", chaos.empty() ? "" : ", positive entropy at every listed phase",
                total_s);
    if (all)
      std::printf("Theorem: for k = 1..%d the period-2^(k-1) orbit loses stability through a transversal "
                  "period doubling (multiplier = -1) at a unique phi_k in the intervals above, and%s\n",
                  total, wins.empty() ? " (windows not checked)." :
                  " an attracting period-2^k orbit exists at the listed phase inside each window (phi_{k+1}, phi_k).");
    if (all && !chaos.empty())
      std::printf("Chaos: at every listed phase (including the paper's phi = -1.37; all proven beyond phi_%d unless marked) "
                  "f^n has a 2-horseshoe, hence the map has positive topological entropy >= log(2)/n.\n", total);

    if (!out.empty()) {
      json c = certificate_header("cascade",
                                  mp_levels > 0 ? "IntervalD (binary64, outward rounding; MPFR transcendentals) and "
                                                  "IntervalMP (MPFI) for the mp_levels"
                                                : "IntervalD (binary64, outward rounding; MPFR transcendentals)",
                                  mp_levels > 0 ? mp_bits : 53);
      c["inputs"] = {{"params", cascade_params_json(P)}, {"guess_file", guess}, {"levels", levels},
                     {"mp_levels", mp_levels}, {"mp_bits", mp_bits}};
      if (model != StepModel::small_angle) c["inputs"]["model"] = to_string(model);  // absent: "ip"
      c["claims"] =
          "levels: K(box) in int(box) for the extended system (x_0..x_{p-1}, phi): unique zero with multiplier -1, "
          "phi_k in phi; windows: K(box) in int(box) at the exact phase, |multiplier| < 1";
      json lv = json::array();
      for (const auto& r : res) {
        json L = {{"k", r.k}, {"period", r.period}, {"arithmetic", r.arithmetic}, {"proven", r.proven},
                  {"reason", r.reason}, {"seconds", r.seconds}};
        if (r.proven) {
          L["phi"] = hex_iv(r.phi);
          L["phi_decimal"] = json::array({decimal_directed(r.phi.lower(), false), decimal_directed(r.phi.upper(), true)});
          L["slope"] = hex_iv(r.slope);
          L["transversal"] = r.transversal;
          L["minimal_period"] = r.minimal;
          json b = json::array();
          for (auto& v : r.box) b.push_back(hex_iv(v));
          L["box"] = b;
          if (r.nf_done)
            L["normal_form"] = {{"c", hex_iv(r.c)}, {"g1", hex_iv(r.g1)}, {"g2", hex_iv(r.g2)}, {"g3", hex_iv(r.g3)},
                                {"nondegenerate", r.nondegenerate}, {"supercritical", r.supercritical},
                                {"box", "the level's box"}, {"reason", r.nf_reason},
                                {"seconds", r.nf_seconds}};
          else if (model != StepModel::small_angle)
            L["normal_form"] = {{"claimed", false}, {"reason", r.nf_reason}};
        }
        lv.push_back(L);
      }
      c["levels"] = lv;
      json dj = json::array();
      for (auto& [k, d] : deltas) dj.push_back({{"k", k}, {"delta", hex_iv(d)}, {"decimal", json::array({decimal_directed(d.lower(), false), decimal_directed(d.upper(), true)})}});
      c["deltas"] = dj;
      c["feigenbaum_delta"] = kFeigenbaum;
      c["phi_inf_estimate"] = est;
      json wj = json::array();
      for (const auto& w : wins) {
        json W = {{"window", w.window}, {"period", w.period}, {"phi", w.phi_text}, {"proven", w.proven},
                  {"reason", w.reason}};
        if (w.proven) {
          W["multiplier"] = hex_iv(w.multiplier);
          json b = json::array();
          for (auto& v : w.box) b.push_back(hex_iv(v));
          W["box"] = b;
        }
        wj.push_back(W);
      }
      c["windows"] = wj;
      json cj = json::array();
      for (const auto& ch : chaos) {
        const HorseshoeProof& h = ch.hp;
        json C = {{"phi", ch.phi}, {"n", h.cand.n}, {"variant", h.cand.high ? "high" : "low"},
                  {"u1", hex(h.cand.u1)}, {"u2m", hex(h.cand.u2m)}, {"u2p", hex(h.cand.u2p)}, {"u3", hex(h.cand.u3)},
                  {"proven", h.status == ProofStatus::verified}, {"reason", h.reason},
                  {"beyond_last_level", ch.beyond}, {"last_level", ch.beyond_k}};
        if (h.status == ProofStatus::verified) {
          C["entropy_lower_bound"] = hex(h.entropy_lower);
          C["entropy_lower_bound_decimal"] = "log(2)/" + std::to_string(h.cand.n);
          C["images"] = {{"f^n(u1)", hex_iv(h.Fu1)}, {"f^n(u2m)", hex_iv(h.Fu2m)}, {"f^n(u2p)", hex_iv(h.Fu2p)},
                         {"f^n(u3)", hex_iv(h.Fu3)}};
        }
        cj.push_back(C);
      }
      c["chaos"] = cj;
      c["all_proven"] = all;
      {
        auto verdict_of = [](const json& arr) {
          bool any = false, every = true;
          for (const auto& e : arr) {
            any = true;
            every = every && e.value("proven", false);
          }
          return !any ? "none" : (every ? "proven" : "not_proven");
        };
        c["checks"] = {{"levels", verdict_of(c["levels"])}, {"windows", verdict_of(c["windows"])},
                       {"chaos", verdict_of(c["chaos"])}};
      }
      c["verdict"] = all ? "proven" : "not_proven";
      write_file_atomic(out, c.dump(1) + "\n");
      std::fprintf(stderr, "wrote %s\n", out.c_str());
    }
    return all ? 0 : 1;
  } catch (const std::invalid_argument& e) {  // ParamError, OutputError: bad input
    std::cerr << "prove-cascade: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "prove-cascade: " << e.what() << "\n";
    return 1;
  }
}
