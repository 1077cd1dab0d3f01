// fog-check -- the independent certificate checker (FLINT/Arb ball arithmetic, its own model,
// step map, Krawczyk, covering, cascade and region checks; no code shared with the provers).
//
//   fog-check CERTIFICATE [CERTIFICATE...] [--precision BITS]
//
// Dispatch on the certificate's kind (schema 1 and 2): step (prove-step; schema 1 has no kind
// but "program": "prove-step"), freezing_boundary (prove-step --freezing-boundary), periodic_orbit,
// covering, cascade (or "fog.cascade_certificate"), regions (a prove-regions CSV, or a JSON with
// kind "regions"), cantor (prove-cantor), basin_boundary (prove-interventions). inputs.model = "ip-nonlinear" (Eq. 10) is re-proven for
// step, freezing_boundary, periodic_orbit, covering and cascade; for the others it is not confirmed.
// Every stated claim is re-proven or reported as "not confirmed: <check> <box>: <reason>".
// Exit: 0 every claim of every certificate confirmed; 1 something not confirmed; 2 malformed
// input (unreadable file, invalid JSON, a missing or malformed field: the message names it).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model.hpp"
#include "nonlinear.hpp"
#include "parallel.hpp"
#include "report.hpp"

namespace {

using namespace fogcheck;

/// The checker's own closed-form flow against (a) the ODE itself: theta'' - k^2 theta - Gamma(t)
/// must contain 0, with theta'' from the power series in t, and (b) a classical RK4 integration
/// (double, step 1e-4) of theta'' = k^2 theta + Gamma(t) from the same start. Exit 0 = pass.
int self_test() {
  json pj = {{"g", "9.8"}, {"l", "0.6"}, {"m", "70"}, {"theta_reset", "-0.1"}, {"f1", "1"}, {"f2", "1"},
             {"tau_l", "5"}, {"tau_r", "35"}, {"phi", "-pi/2"}, {"hip_rule", "twice_step"}, {"clock", "per_step"}};
  int bad = 0;
  for (const char* ph : {"-pi/2", "-1.37", "0.3"}) {
    pj["phi"] = ph;
    Params P = params_from_json(pj, true);
    Consts c = make_consts(P);
    for (double w : {-0.42, -0.8, -1.5}) {
      // (a) ODE residual at a few times (series in t: theta_2 = theta''/2)
      for (double t : {0.0, 0.3, 0.9}) {
        Ser T(Ball::exact_d(t), 3);
        T.set_coeff(1, Ball(1));
        FlowSer F = flow(c, Ser(Ball::exact_d(w), 3), Ser(c.phi, 3), T);
        Ball s1, c1, s2, c2;
        sin_cos(c.W1 * Ball::exact_d(t) + c.phi, s1, c1);
        sin_cos(c.W2 * Ball::exact_d(t), s2, c2);
        Ball gamma = c.A * (s1 + Ball(1)) - c.B * (s2 + Ball(1));
        Ball res = Ball(2) * F.theta.coeff(2) - c.k2 * F.theta.coeff(0) - gamma;
        Ball res2 = F.theta.coeff(1) - F.omega.coeff(0);  // theta' = omega
        if (!res.has_zero() || !res2.has_zero()) {
          std::printf("self-test: ODE residual does not contain 0 at phi=%s w=%g t=%g\n", ph, w, t);
          ++bad;
        }
      }
      // (b) RK4 in double
      const double k2 = c.k2.mid_d(), A = c.A.mid_d(), B = c.B.mid_d(), W1 = c.W1.mid_d(), W2 = c.W2.mid_d(), phi = c.phi.mid_d();
      auto acc = [&](double t, double th) { return k2 * th + A * (std::sin(W1 * t + phi) + 1) - B * (std::sin(W2 * t) + 1); };
      double th = c.theta0.mid_d(), om = w, t = 0, h = 1e-4;
      for (int i = 0; i < 8000; ++i) {
        double k1t = om, k1o = acc(t, th);
        double k2t = om + 0.5 * h * k1o, k2o = acc(t + 0.5 * h, th + 0.5 * h * k1t);
        double k3t = om + 0.5 * h * k2o, k3o = acc(t + 0.5 * h, th + 0.5 * h * k2t);
        double k4t = om + h * k3o, k4o = acc(t + h, th + h * k3t);
        th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
        om += h / 6 * (k1o + 2 * k2o + 2 * k3o + k4o);
        t += h;
      }
      FlowAt F = flow_at(c, Ball::exact_d(w), Ball::exact_d(t));
      double e1 = std::fabs(F.theta.mid_d() - th), e2 = std::fabs(F.omega.mid_d() - om);
      if (!(e1 < 1e-8 * (1 + std::fabs(th)) && e2 < 1e-8 * (1 + std::fabs(om)))) {
        std::printf("self-test: closed form vs RK4 at phi=%s w=%g t=%g: |dtheta| %.3g |domega| %.3g\n", ph, w, t, e1, e2);
        ++bad;
      }
    }
  }
  // (c) the step over a w ball (T bracketed from the ends of W, mean-value f) against the point
  // steps (interval Newton at a point w) at 9 points of the ball: a proven verdict of the ball must
  // be every point's, and the ball's T and f must contain every point's, also after f and f' are
  // taken from the ends (tighten_by_ends), and so must those of its 8 pieces by one shared march
  // (step_tiling). A ball straddling the freezing boundary (at the defaults near w = -0.3803)
  // must stay undecided.
  int boxes = 0, n_verdict[3] = {0, 0, 0}, straddles = 0, tiled = 0, n_fate_freeze = 0, n_lemma = 0;
  for (const char* ph : {"-pi/2", "-1.37", "0.3"}) {
    pj["phi"] = ph;
    Consts c = make_consts(params_from_json(pj, true));
    // balls (w0 - half, w0 + half), and two just above the defaults' freezing boundary whose lower
    // end freezes late (the monotone-freeze lemma's case)
    std::vector<std::pair<double, double>> balls{{-0.38029, -0.36}, {-0.3802, -0.33}};
    for (double w0 : {-0.2, -0.3803, -0.42, -0.8, -1.5, -2.5})
      for (double half : {0.1, 1e-3, 1e-7}) balls.push_back({w0 - half, w0 + half});
    for (auto [lo, hi] : balls) {
        const Ball W = cell_ball(lo, hi);
        const StepBox b = step_box(c, W, true, true, true);
        const StepBox bfate = step_box(c, W, true, false, false);
        n_fate_freeze += bfate.status == StepStatus::freeze;
        n_lemma += bfate.why.find("monotone-freeze lemma") != std::string::npos;
        StepBox be = b;  // f, f' over [lo, hi] from the ends where monotone
        tighten_by_ends(c, Ball::exact_d(lo), Ball::exact_d(hi), be);
        // the same interval as 8 pieces of one shared march (step_tiling), against the point steps
        // at the pieces' ends and midpoints
        std::vector<double> xs;
        for (int i = 0; i <= 8; ++i) xs.push_back(i == 8 ? hi : std::min(hi, std::max(lo, lo + (hi - lo) * i / 8)));
        std::vector<StepBox> tiles;
        step_tiling(c, xs, tiles);
        for (int i = 0; i < 8; ++i) {
          if (tiles[size_t(i)].status != StepStatus::step) continue;
          ++tiled;
          for (double w : {xs[size_t(i)], 0.5 * (xs[size_t(i)] + xs[size_t(i) + 1]), xs[size_t(i) + 1]}) {
            const StepBox pt = step_box(c, Ball::exact_d(w), true, true);
            const StepBox& tb = tiles[size_t(i)];
            if (pt.status != StepStatus::step || !tb.T.contains(pt.T) || !tb.f.contains(pt.f) || !tb.df.contains(pt.df)) {
              std::printf("self-test: phi=%s piece [%.17g, %.17g] of a shared march: T %s f %s f' %s do not contain the point step at "
                          "w=%.17g (%s, T %s, f %s, f' %s)\n", ph, xs[size_t(i)], xs[size_t(i) + 1], tb.T.str(17).c_str(), tb.f.str(17).c_str(),
                          tb.df.str(17).c_str(), w, to_string(pt.status).c_str(), pt.T.str(17).c_str(), pt.f.str(17).c_str(), pt.df.str(17).c_str());
              ++bad;
            }
          }
        }
        ++boxes;
        int n_step = 0, n_freeze = 0;
        for (int i = 0; i <= 8; ++i) {
          const double w = std::min(hi, std::max(lo, lo + (hi - lo) * i / 8));
          const StepBox pt = step_box(c, Ball::exact_d(w), true, true);
          if (b.status == StepStatus::step && pt.status == StepStatus::step && (!be.f.contains(pt.f) || !be.df.contains(pt.df))) {
            std::printf("self-test: phi=%s [%.17g, %.17g]: f %s f' %s from the ends do not contain the point step at w=%.17g (f %s, f' %s)\n",
                        ph, lo, hi, be.f.str(17).c_str(), be.df.str(17).c_str(), w, pt.f.str(17).c_str(), pt.df.str(17).c_str());
            ++bad;
          }
          n_step += pt.status == StepStatus::step;
          n_freeze += pt.status == StepStatus::freeze;
          if (b.status == StepStatus::step && (pt.status != StepStatus::step || !b.T.contains(pt.T) || !b.f.contains(pt.f))) {
            std::printf("self-test: phi=%s w ball %s: T %s f %s do not contain the point step at w=%.17g (%s, T %s, f %s)\n", ph,
                        W.str(17).c_str(), b.T.str(17).c_str(), b.f.str(17).c_str(), w, to_string(pt.status).c_str(), pt.T.str(17).c_str(),
                        pt.f.str(17).c_str());
            ++bad;
          }
          if (b.status == StepStatus::freeze && pt.status != StepStatus::freeze) {
            std::printf("self-test: phi=%s w ball %s freezes but the point w=%.17g is %s\n", ph, W.str(17).c_str(), w, to_string(pt.status).c_str());
            ++bad;
          }
          // the fate-only proof (no freeze window: the monotone-freeze lemma from the ball's lower end)
          if (bfate.status != StepStatus::undecided && pt.status != bfate.status) {
            std::printf("self-test: phi=%s w ball %s is %s (fate only) but the point w=%.17g is %s\n", ph, W.str(17).c_str(),
                        to_string(bfate.status).c_str(), w, to_string(pt.status).c_str());
            ++bad;
          }
        }
        n_verdict[b.status == StepStatus::step ? 0 : b.status == StepStatus::freeze ? 1 : 2]++;
        straddles += n_step > 0 && n_freeze > 0;
        if (n_step > 0 && n_freeze > 0 && b.status != StepStatus::undecided) {
          std::printf("self-test: phi=%s w ball %s straddles the freezing boundary but is %s\n", ph, W.str(17).c_str(), to_string(b.status).c_str());
          ++bad;
        }
      }
  }
  std::printf("self-test: %s (closed-form flow: ODE residual in Arb, RK4 comparison; %d w balls against 9 point steps each: %d step, %d freeze (%d fate only, %d of them by the monotone-freeze lemma from the lower end), %d undecided, %d straddling; %d pieces of shared marches against 3 "
              "point steps each; %d failure(s))\n",
              bad ? "FAILED" : "passed", boxes, n_verdict[0], n_verdict[1], n_fate_freeze, n_lemma, n_verdict[2], straddles, tiled, bad);
  return bad ? 1 : 0;
}

int check_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  Report r;
  auto t0 = std::chrono::steady_clock::now();
  std::printf("== fog-check %s\n", path.c_str());
  size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] != '{') {
    check_regions_csv(text, path, r);
  } else {
    json j;
    try {
      j = json::parse(text);
    } catch (const std::exception& e) {
      throw BadInput(path + ": invalid JSON: " + e.what());
    }
    if (!j.is_object()) throw BadInput(path + ": the certificate must be a JSON object");
    const long schema = int_field(j, "schema_version", "certificate", 1, 2);
    std::string kind;
    if (j.contains("kind")) kind = str_field(j, "kind", "certificate");
    else if (j.contains("program") && j["program"] == "prove-step") kind = "step";
    else throw BadInput("certificate.kind: missing");
    if (schema == 2)
      for (const char* k : {"tool", "checks"})
        if (!j.contains(k)) throw BadInput(std::string("certificate.") + k + ": missing (schema 2 header)");
    std::printf("kind: %s (schema %ld)\n", kind.c_str(), schema);
    // a certificate proven at P bits states boxes as narrow as 2^-P (relative): work with at least
    // P + 64 bits for it, so that the balls can resolve them
    const slong saved_prec = prec();
    if (j.contains("precision_bits") && j["precision_bits"].is_number_integer()) {
      const long pb = j["precision_bits"].get<long>();
      if (pb > 0 && pb <= 4096 && pb + 64 > prec()) prec() = pb + 64;
    }
    struct RestorePrec {
      slong v;
      ~RestorePrec() { prec() = v; }
    } restore{saved_prec};
    // the nonlinear model (inputs.model = "ip-nonlinear") is re-verified for these kinds only;
    // any other kind naming a model other than "ip" is not confirmed (never checked as small-angle)
    const bool nl_kind = kind == "periodic_orbit" || kind == "covering" || kind == "step" || kind == "cascade" ||
                        kind == "freezing_boundary";
    if (!nl_kind && j.contains("inputs") && j["inputs"].is_object() &&
        model_of_inputs(j["inputs"], "inputs") != Model::ip)
      r.fail("inputs.model", "", "fog-check re-verifies the nonlinear model only for step, freezing_boundary, periodic_orbit, covering and cascade certificates");
    else if (kind == "step") check_step(j, r);
    else if (kind == "freezing_boundary") check_freezing_boundary(j, r);
    else if (kind == "periodic_orbit") check_periodic_orbit(j, r);
    else if (kind == "covering") check_covering(j, r);
    else if (kind == "cascade" || kind == "fog.cascade_certificate") check_cascade(j, r);
    else if (kind == "regions") check_regions_json(j, r);
    else if (kind == "cantor") check_cantor(j, r);
    else if (kind == "basin_boundary") check_basin_boundary(j, r);
    else throw BadInput("certificate.kind: unknown kind \"" + kind + "\"");
  }
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.ok())
    std::printf("CONFIRMED: %s: every claim re-proven by fog-check (Arb, %ld bits; %d checks, %.2f s)\n", path.c_str(),
                static_cast<long>(prec()), r.passed(), sec);
  else
    std::printf("NOT CONFIRMED: %s: %d check(s) not confirmed, %d confirmed (%.2f s)\n", path.c_str(), r.failed(), r.passed(), sec);
  return r.ok() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fog-check: the INDEPENDENT certificate checker (FLINT/Arb ball arithmetic, its own model and\n"
               "algorithms; shares no code with the provers). Re-proves every claim of prove-step, prove-periodic-orbit,\n"
               "prove-horseshoe, prove-default, prove-cascade and prove-regions certificates.\n"
               "Exit 0: everything confirmed; 1: something not confirmed; 2: malformed input."};
  std::vector<std::string> files;
  long bits = 128;
  bool selftest = false, selftest_nl = false;
  app.add_option("certificates", files, "certificate files (JSON; prove-regions CSV)");
  app.add_flag("--self-test", selftest, "check the closed-form flow against the ODE (Arb) and an RK4 integration, then exit");
  app.add_flag("--self-test-nonlinear", selftest_nl,
               "check the validated Taylor integrator (Eq. 10): on the small-angle field against the closed form, on the "
               "sine field against a 40-digit reference; then exit");
  app.add_option("--precision", bits, "Arb working precision in bits, 64..1024")->capture_default_str();
  long nthreads = static_cast<long>(threads());
  app.add_option("--threads", nthreads, "threads for the independent items (region rows, Cantor pieces), 1..256; the output does not depend on it")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fog-check: error: %s\n", e.what());
    return 2;
  }
  if (bits < 64 || bits > 1024) {
    std::fprintf(stderr, "fog-check: error: --precision: %ld out of [64, 1024]\n", bits);
    return 2;
  }
  if (nthreads < 1 || nthreads > 256) {
    std::fprintf(stderr, "fog-check: error: --threads: %ld out of [1, 256]\n", nthreads);
    return 2;
  }
  threads() = static_cast<unsigned>(nthreads);
  prec() = bits;
  if (selftest) return self_test();
  if (selftest_nl) return nl_self_test();
  if (files.empty()) {
    std::fprintf(stderr, "fog-check: error: no certificate given (see --help)\n");
    return 2;
  }
  int rc = 0;
  for (const auto& f : files) {
    int one;
    try {
      one = check_file(f);
    } catch (const BadInput& e) {
      std::fprintf(stderr, "fog-check: error: %s\n", e.what());
      std::printf("MALFORMED: %s: %s\n", f.c_str(), e.what());
      one = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fog-check: error: %s: %s\n", f.c_str(), e.what());
      std::printf("MALFORMED: %s: %s\n", f.c_str(), e.what());
      one = 2;
    }
    if (one > rc) rc = one;
  }
  flint_cleanup();
  return rc;
}
