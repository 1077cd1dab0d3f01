// cascade_search -- locate the period-doubling points phi_k of the IP step map (double
// precision exploration, NOT a proof) and write them as candidates for prove-cascade.
//
// For k = 1, 2, ...: the period-p orbit (p = 2^(k-1)) is followed in phi (Newton at fixed phi on
// the multiple-shooting system) until its multiplier crosses -1; then Newton on the extended
// system (x_0..x_{p-1}, phi) of fog/rigorous/cascade_point.hpp gives phi_k. The period-2p orbit
// is started by iterating the map inside the next window. Reset times come from fog::step
// (first-crossing search). Output: a table on stdout, optional JSON guess file (--out).
//
//   cascade_search [--levels 8] [--out proofs/data/cascade_guess.json]
#include <CLI/CLI.hpp>
#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fog/io.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/step_map.hpp"

using namespace fog;
using namespace fog::cascade;

namespace {

struct Ctx {
  IPParams P;
  StepOptions so;
};

IPRaw<double> raw_at(const Ctx& cx, double phi) {
  IPRaw<double> r = ip_raw<double>(cx.P);
  r.phi = phi;
  return r;
}

// Jets at every orbit point; false on a freeze / no event.
bool jets_at(const Ctx& cx, const std::vector<double>& x, double phi, std::vector<StepJet<double>>& jets) {
  IPRaw<double> raw = raw_at(cx, phi);
  JetConstants<double> jc(raw);
  jets.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] < 0)) return false;
    StepResult s = step(jc.c, x[i], cx.so);
    if (s.status != StepStatus::step) return false;
    jets[i] = step_jet(jc, x[i], s.T);
  }
  return true;
}

double dabs(double v) { return std::fabs(v); }

// Newton at fixed phi on G_i = f(x_i) - x_{i+1}.
bool orbit_newton(const Ctx& cx, std::vector<double>& x, double phi, double& multiplier) {
  const std::size_t p = x.size();
  std::vector<StepJet<double>> jets;
  int settle = 0;
  for (int it = 0; it < 60; ++it) {
    if (!jets_at(cx, x, phi, jets)) return false;
    ExtendedSystem<double> E = extended_system(x, jets);
    multiplier = E.multiplier;
    std::vector<double> J(p * p, 0.0), r(p);
    for (std::size_t i = 0; i < p; ++i) {
      J[i * p + i] += E.a[i];
      J[i * p + (i + 1) % p] -= 1.0;
      r[i] = -E.G[i];
    }
    std::vector<double> dx;
    if (!dense_solve(J, r, dx, dabs)) return false;
    double nrm = 0;
    for (std::size_t i = 0; i < p; ++i) {
      x[i] += dx[i];
      nrm = std::max(nrm, std::fabs(dx[i]));
    }
    if (std::getenv("CASCADE_DEBUG")) std::fprintf(stderr, "orbit newton p=%zu it=%d |dx|=%g lam=%g\n", p, it, nrm, multiplier);
    if (nrm < 1e-10 && ++settle >= 3) {
      if (!jets_at(cx, x, phi, jets)) return false;
      multiplier = extended_system(x, jets).multiplier;
      return true;
    }
  }
  return false;
}

// Newton on the extended system; returns iterations used or -1.
int extended_newton(const Ctx& cx, std::vector<double>& x, double& phi, double& slope) {
  const std::size_t p = x.size();
  std::vector<StepJet<double>> jets;
  int settle = 0;
  for (int it = 0; it < 60; ++it) {
    if (!jets_at(cx, x, phi, jets)) return -1;
    ExtendedSystem<double> E = extended_system(x, jets);
    std::vector<double> J = dense_jacobian(E), r(p + 1), y;
    for (std::size_t i = 0; i <= p; ++i) r[i] = -E.G[i];
    if (!dense_solve(J, r, y, dabs)) return -1;
    double nrm = std::fabs(y[p]);
    for (std::size_t i = 0; i < p; ++i) {
      x[i] += y[i];
      nrm = std::max(nrm, std::fabs(y[i]));
    }
    phi += y[p];
    if (nrm < 1e-10 && ++settle >= 3) {
      // slope d(multiplier)/dphi along the orbit branch: e - c' A^{-1} b
      if (!jets_at(cx, x, phi, jets)) return -1;
      E = extended_system(x, jets);
      std::vector<double> A(p * p, 0.0), bb(E.b), z;
      for (std::size_t i = 0; i < p; ++i) {
        A[i * p + i] += E.a[i];
        A[i * p + (i + 1) % p] -= 1.0;
      }
      if (!dense_solve(A, bb, z, dabs)) return -1;
      slope = E.e;
      for (std::size_t i = 0; i < p; ++i) slope -= E.c[i] * z[i];
      return it + 1;
    }
  }
  return -1;
}

std::string g17(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// ---- 2-horseshoe search for f^n on the attractor (double; candidates for prove_horseshoe) ----
struct Horseshoe {
  bool found = false, high = false;
  int n = 0;
  double u1 = 0, u2m = 0, u2p = 0, u3 = 0, margin = 0;
};

Horseshoe find_horseshoe(const Ctx& cx, double phi, int n_max, int grid) {
  Horseshoe best;
  IPConstants<double> c = ip_constants(raw_at(cx, phi));
  Orbit o = iterate(c, -0.433, 3000, cx.so);
  if (o.end != OrbitEnd::completed) return best;
  double a = 0, b = -1;
  for (std::size_t i = 1000; i < o.w.size(); ++i) {
    a = (b > a) ? std::min(a, o.w[i]) : o.w[i];
    b = (b > -1 + 0.5) ? std::max(b, o.w[i]) : o.w[i];
  }
  a = *std::min_element(o.w.begin() + 1000, o.w.end());
  b = *std::max_element(o.w.begin() + 1000, o.w.end());
  std::vector<double> u(grid), F(grid);
  std::vector<char> ok(grid, 1);
  for (int i = 0; i < grid; ++i) u[i] = F[i] = a + (b - a) * i / (grid - 1);
  for (int n = 1; n <= n_max; ++n) {
    for (int i = 0; i < grid; ++i) {
      if (!ok[i]) continue;
      StepResult r = (F[i] < 0) ? step(c, F[i], cx.so) : StepResult{};
      if (r.status != StepStatus::step) ok[i] = 0; else F[i] = r.w_next;
    }
    const double tol = 2e-5;
    for (int variant = 0; variant < 2; ++variant) {
      for (int i = 0; i < grid; ++i) {
        if (!ok[i]) continue;
        int jbest = -1;
        double ext = variant == 0 ? -1e9 : 1e9;
        for (int k = i + 1; k < grid; ++k) {
          if (!ok[k]) break;  // need a contiguous verified-looking range
          // evaluate the candidate (i, jbest, k) before absorbing F[k] into the running extremum
          if (jbest >= 0 && jbest + 1 < k) {
            double m1, m2, m3;
            int j2 = jbest + 1 < k ? jbest + 1 : jbest - 1;
            double Fj2 = F[j2];
            if (variant == 0) {  // low: F(u1) < u1, F(u3) < u1, F(u2) > u3
              m1 = u[i] - F[i];
              m3 = u[i] - F[k];
              m2 = std::min(ext, Fj2) - u[k];
            } else {             // high: F(u1) > u3, F(u3) > u3, F(u2) < u1
              m1 = F[i] - u[k];
              m3 = F[k] - u[k];
              m2 = u[i] - std::max(ext, Fj2);
            }
            double m = std::min(m1, std::min(m2, m3));
            if (m > tol && m > best.margin) {
              best.found = true;
              best.high = variant == 1;
              best.n = n;
              best.u1 = u[i];
              best.u3 = u[k];
              best.u2m = u[std::min(jbest, j2)];
              best.u2p = u[std::max(jbest, j2)];
              best.margin = m;
            }
          }
          if (variant == 0 ? F[k] > ext : F[k] < ext) {
            ext = F[k];
            jbest = k;
          }
        }
      }
    }
    if (best.found) return best;  // smallest n: best entropy bound log(2)/n
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cascade_search: double-precision candidates for the period-doubling points phi_k"};
  int levels = 8;
  std::string out;
  double phi_start = -0.70;
  Ctx cx;
  cx.P.tau_l = "5";
  cx.P.tau_r = "35";
  app.add_option("--levels", levels, "number of period-doubling points, 1..12")->check(CLI::Range(1, 12));
  app.add_option("--out", out, "write the guess file (JSON) here");
  app.add_option("--phi-start", phi_start, "phase where the fixed point is attracting");
  std::vector<std::string> chaos_phis{"-1.365", "-1.366", "-1.368", "-1.37", "-1.3725", "-1.375", "-1.38", "-1.39", "-1.4"};
  int chaos_nmax = 64, chaos_grid = 1500;
  app.add_option("--chaos-phi", chaos_phis, "phases (exact text) for the horseshoe search");
  app.add_option("--chaos-nmax", chaos_nmax, "largest iterate n searched");
  int reg_from = -1450, reg_to = -600, reg_step = 5;  // thousandths of a radian
  app.add_option("--regions-from", reg_from, "region tiling start, in 1e-3 rad (e.g. -1450)");
  app.add_option("--regions-to", reg_to, "region tiling end, in 1e-3 rad");
  app.add_option("--regions-step", reg_step, "region box width, in 1e-3 rad (0 = no regions)");
  CLI11_PARSE(app, argc, argv);
  try {
    cx.P.validate();
    // period-1 orbit: iterate the map
    IPRaw<double> raw = raw_at(cx, phi_start);
    IPConstants<double> c = ip_constants(raw);
    Orbit o = iterate(c, -0.433, 400, cx.so);
    if (o.end != OrbitEnd::completed) throw std::runtime_error("no attracting fixed point at phi-start");
    std::vector<double> x{o.w.back()};
    double phi = phi_start;
    double window = 0.08;  // initial continuation step
    std::vector<double> phis;
    std::vector<std::vector<double>> orbits;  // period-2^(k-1) orbit at phi_k
    nlohmann::json levels_json = nlohmann::json::array();
    for (int k = 1; k <= levels; ++k) {
      auto t0 = std::chrono::steady_clock::now();
      const std::size_t p = x.size();
      double lam = 0;
      if (!orbit_newton(cx, x, phi, lam)) throw std::runtime_error("orbit Newton failed at level " + std::to_string(k));
      // step phi (decreasing) until the multiplier drops below -1
      double h = window / 12, phi_prev = phi, lam_prev = lam;
      std::vector<double> x_prev = x;
      int guard = 0;
      while (lam > -1) {
        if (++guard > 400) throw std::runtime_error("no multiplier crossing at level " + std::to_string(k));
        x_prev = x;
        phi_prev = phi;
        lam_prev = lam;
        phi -= h;
        if (!orbit_newton(cx, x, phi, lam)) {  // overshoot: halve the step
          x = x_prev;
          phi = phi_prev;
          lam = lam_prev;
          h /= 2;
        }
      }
      // bisection on multiplier + 1 (orbit Newton at fixed phi), then the extended Newton
      for (int b = 0; b < 30; ++b) {
        double pm = 0.5 * (phi + phi_prev), lm = 0;
        std::vector<double> xm = x_prev;
        if (!orbit_newton(cx, xm, pm, lm)) break;
        if (lm > -1) {
          phi_prev = pm;
          lam_prev = lm;
          x_prev = xm;
        } else {
          phi = pm;
          lam = lm;
          x = xm;
        }
        if (std::fabs(lam - lam_prev) < 1e-3) break;
      }
      double s = (-1 - lam_prev) / (lam - lam_prev);
      double phik = phi_prev + s * (phi - phi_prev);
      std::vector<double> xk(p);
      for (std::size_t i = 0; i < p; ++i) xk[i] = x_prev[i] + s * (x[i] - x_prev[i]);
      double slope = 0;
      int its = extended_newton(cx, xk, phik, slope);
      if (its < 0) throw std::runtime_error("extended Newton failed at level " + std::to_string(k));
      double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      phis.push_back(phik);
      orbits.push_back(xk);
      std::printf("k=%2d p=%4zu phi_k=%.16f  x0=%.16f  dlambda/dphi=%.6g  newton_its=%d  %.3fs",
                  k, p, phik, xk[0], slope, its, secs);
      if (phis.size() >= 3) {
        std::size_t n = phis.size();
        std::printf("  delta_%d=%.6f", k - 1, (phis[n - 2] - phis[n - 3]) / (phis[n - 1] - phis[n - 2]));
      }
      std::printf("\n");
      std::fflush(stdout);
      nlohmann::json L;
      L["k"] = k;
      L["period"] = p;
      L["phi"] = g17(phik);
      std::vector<std::string> xs;
      for (double v : xk) xs.push_back(g17(v));
      L["x"] = xs;
      L["dmultiplier_dphi"] = g17(slope);
      levels_json.push_back(L);
      if (k == levels) break;
      // start the period-2p orbit: go a fraction into the next window and iterate
      window = (phis.size() >= 2) ? std::fabs(phis[phis.size() - 1] - phis[phis.size() - 2]) / 4.669 : 0.4;
      phi = phik - 0.35 * window;
      IPConstants<double> cn = ip_constants(raw_at(cx, phi));
      Orbit on = iterate(cx.so.t_max > 0 ? cn : cn, xk[0], static_cast<int>(4000 + 400 * p), cx.so);
      if (on.end != OrbitEnd::completed) throw std::runtime_error("orbit freezes starting level " + std::to_string(k + 1));
      std::vector<double> xn(2 * p);
      for (std::size_t i = 0; i < 2 * p; ++i) xn[i] = on.w[on.w.size() - 2 * p + i];
      if (std::fabs(xn[0] - xn[p]) < 1e-9) throw std::runtime_error("no period-2p orbit found after level " + std::to_string(k));
      x = xn;
    }
    // Feigenbaum ratios and a geometric extrapolation of phi_inf
    double phi_inf_est = 0;
    std::printf("\nestimates (double precision, not rigorous):\n");
    for (std::size_t i = 2; i < phis.size(); ++i)
      std::printf("  delta_%zu = %.8f\n", i - 1 + 1, (phis[i - 1] - phis[i - 2]) / (phis[i] - phis[i - 1]));
    if (phis.size() >= 3) {
      std::size_t n = phis.size();
      double d = (phis[n - 2] - phis[n - 3]) / (phis[n - 1] - phis[n - 2]);
      double inf_d = phis[n - 1] + (phis[n - 1] - phis[n - 2]) / (d - 1);
      double inf_f = phis[n - 1] + (phis[n - 1] - phis[n - 2]) / (4.669201609102990 - 1);
      std::printf("  phi_inf (geometric extrapolation with last delta) = %.10f\n", inf_d);
      std::printf("  phi_inf (geometric extrapolation with Feigenbaum delta) = %.10f\n", inf_f);
      phi_inf_est = inf_d;
    }
    // windows: an attracting period-2^k orbit at an exact decimal phase between phi_k and phi_{k+1}
    nlohmann::json windows = nlohmann::json::array();
    for (std::size_t k = 0; k < phis.size(); ++k) {
      double lo = (k == 0) ? phi_start : phis[k - 1], hi = phis[k];
      char txt[64];
      std::snprintf(txt, sizeof txt, "%.15g", 0.5 * (lo + hi));
      double phs = Value(txt).approx();
      std::size_t per = orbits[k].size();
      std::vector<double> starts{-0.433};
      starts.insert(starts.end(), orbits[k].begin(), orbits[k].end());
      Orbit ow;
      for (double w0 : starts) {
        ow = iterate(ip_constants(raw_at(cx, phs)), w0, static_cast<int>(4000 + 400 * per), cx.so);
        if (ow.end == OrbitEnd::completed) break;
      }
      if (ow.end != OrbitEnd::completed) throw std::runtime_error("window orbit freezes");
      std::vector<double> xw(ow.w.end() - static_cast<long>(per), ow.w.end());
      double lam = 0;
      if (!orbit_newton(cx, xw, phs, lam)) throw std::runtime_error("window orbit Newton failed");
      std::printf("window %zu: phi = %s period %zu multiplier %.6f\n", k, txt, per, lam);
      nlohmann::json W;
      W["window"] = k;
      W["period"] = per;
      W["phi"] = txt;
      std::vector<std::string> xs;
      for (double v : xw) xs.push_back(g17(v));
      W["x"] = xs;
      W["multiplier_estimate"] = g17(lam);
      windows.push_back(W);
    }
    nlohmann::json chaos = nlohmann::json::array();
    for (const std::string& t : chaos_phis) {
      double ph = Value(t).approx();
      Horseshoe h = find_horseshoe(cx, ph, chaos_nmax, chaos_grid);
      if (!h.found) {
        std::printf("chaos phi = %s: no 2-horseshoe of f^n found for n <= %d\n", t.c_str(), chaos_nmax);
        continue;
      }
      std::printf("chaos phi = %s: 2-horseshoe of f^%d (%s) on [%.8f, %.8f] u [%.8f, %.8f], margin %.2e: h >= log2/%d = %.4f\n",
                  t.c_str(), h.n, h.high ? "high" : "low", h.u1, h.u2m, h.u2p, h.u3, h.margin, h.n, std::log(2.0) / h.n);
      chaos.push_back({{"phi", t}, {"n", h.n}, {"variant", h.high ? "high" : "low"}, {"u1", g17(h.u1)},
                       {"u2m", g17(h.u2m)}, {"u2p", g17(h.u2p)}, {"u3", g17(h.u3)}, {"margin", g17(h.margin)}});
    }
    // ---- regions: tile [from, to] into boxes; classify each box at its midpoint (candidates) ----
    nlohmann::json regions = nlohmann::json::array();
    auto milli = [](int v) {
      char b[32];
      std::snprintf(b, sizeof b, "%s%d.%03d", v < 0 ? "-" : "", std::abs(v) / 1000, std::abs(v) % 1000);
      return std::string(b);
    };
    for (int a = reg_from; reg_step > 0 && a + reg_step <= reg_to; a += reg_step) {
      double pm = 0.5 * (a + a + reg_step) * 1e-3;
      nlohmann::json R = {{"phi_lo", milli(a)}, {"phi_hi", milli(a + reg_step)}};
      IPConstants<double> c = ip_constants(raw_at(cx, pm));
      Orbit o = iterate(c, -0.433, 600, cx.so);
      if (o.end == OrbitEnd::freeze) {
        R["kind"] = "freeze";
        R["w0"] = "-0.433";
        R["steps"] = o.w.size() - 1;
      } else if (o.end == OrbitEnd::completed) {
        std::size_t N = o.w.size() - 1, per = 0;
        for (std::size_t q = 1; q <= 64; ++q)
          if (std::fabs(o.w[N] - o.w[N - q]) < 1e-10) {
            per = q;
            break;
          }
        std::vector<double> xo;
        double lam = 0;
        if (per > 0) {
          xo.assign(o.w.end() - static_cast<long>(per), o.w.end());
          if (!orbit_newton(cx, xo, pm, lam)) per = 0;
        }
        if (per > 0) {
          R["kind"] = "orbit";
          std::vector<std::string> xs;
          for (double v : xo) xs.push_back(g17(v));
          R["x"] = xs;
          R["multiplier_estimate"] = g17(lam);
        } else {
          Horseshoe h = find_horseshoe(cx, pm, 16, 600);
          if (h.found) {
            R["kind"] = "entropy";
            R["n"] = h.n;
            R["variant"] = h.high ? "high" : "low";
            R["u1"] = g17(h.u1);
            R["u2m"] = g17(h.u2m);
            R["u2p"] = g17(h.u2p);
            R["u3"] = g17(h.u3);
          } else {
            R["kind"] = "none";
          }
        }
      } else {
        R["kind"] = "none";
      }
      regions.push_back(R);
    }
    std::printf("regions: %zu boxes\n", regions.size());
    if (!out.empty()) {
      nlohmann::json j;
      j["schema_version"] = 1;
      j["kind"] = "cascade_guess";
      j["note"] = "double-precision candidates from experiments/cascade_search.cpp; NOT proven";
      nlohmann::json params;
      for (auto& kv : param_list(cx.P)) params[kv.first] = kv.second;
      params.erase("phi");
      j["params"] = params;
      j["levels"] = levels_json;
      j["windows"] = windows;
      j["chaos"] = chaos;
      j["regions"] = regions;
      j["phi_inf_estimate"] = {{"value", g17(phi_inf_est)},
                               {"method", "double precision, geometric tail with the last ratio, NOT proven"}};
      j["phi_start"] = g17(phi_start);
      write_file_atomic(out, j.dump(1) + "\n");
      std::fprintf(stderr, "wrote %s\n", out.c_str());
    }
  } catch (const ParamError& e) {
    std::cerr << "cascade_search: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cascade_search: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
