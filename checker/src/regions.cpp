// checker/src/regions.cpp -- prove-regions CSV (and a future JSON of kind "regions").
//
// Each row states facts for EVERY parameter in its box (the exact hex ends of the box); the
// checker re-proves every stated fact with its own means, from the row's box and the header's
// exact parameter texts:
//   freezes = 1:        the walk from w0 freezes (w balls iterated by the verified step, split
//                       when undecided; the parameter box split when too wide);
//   attr_period = P:    a period-P orbit (own untrusted double search at the box centre, then the
//                       Krawczyk test over the parameter box, epsilon-inflated), minimal period P,
//                       attracting = 1 -> |multiplier| < 1, the stated multiplier interval
//                       contains the checker's enclosure;
//   period3 = 1, entropy_n > 0: the row stores no orbit points / horseshoe intervals; these are
//                       re-proven only for period3 through the same search (f^3 = x roots), the
//                       entropy claims are reported "not confirmed";
//   class:              must be the label the stated facts imply (freezes > attracting_pP >
//                       entropy > period3 > orbit_pP > undecided).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "model.hpp"
#include "orbit.hpp"
#include "report.hpp"

namespace fogcheck {

namespace {

// ---------------------------------------------------------------- untrusted double guesses

struct DConsts {
  double k, k2, a1, b2, W1, W2, phi, thr, th0, cth, ck2, a, dp0;
};
DConsts dconsts(const Consts& c) {
  DConsts d;
  d.k = c.k.mid_d();
  d.k2 = c.k2.mid_d();
  d.a1 = c.a1.mid_d();
  d.b2 = c.b2.mid_d();
  d.W1 = c.W1.mid_d();
  d.W2 = c.W2.mid_d();
  d.phi = c.phi.mid_d();
  d.thr = c.theta_reset.mid_d();
  d.th0 = c.theta0.mid_d();
  d.cth = c.cos_th.mid_d();
  d.ck2 = c.c_over_k2.mid_d();
  d.a = c.a_hom.mid_d();
  d.dp0 = c.dp0.mid_d();
  return d;
}
void dflow(const DConsts& c, double w, double t, double& th, double& om) {
  double b = (w - c.dp0) / c.k, E = std::exp(c.k * t);
  double up = 0.5 * (c.a + b) * E, dn = 0.5 * (c.a - b) / E;
  th = up + dn - c.ck2 - c.a1 * std::sin(c.W1 * t + c.phi) + c.b2 * std::sin(c.W2 * t);
  om = c.k * (up - dn) - c.a1 * c.W1 * std::cos(c.W1 * t + c.phi) + c.b2 * c.W2 * std::cos(c.W2 * t);
}
/// one double step (untrusted): false on a freeze or no crossing
bool dstep(const DConsts& c, double w, double& f) {
  const double h = 1.0 / 32;  // coarse march (a guess only): omega's sign is checked at the grid points
  double t = 0, th, om;
  for (int i = 0; i < 30 * 32; ++i) {
    double t1 = t + h;
    dflow(c, w, t1, th, om);
    if (om >= 0) return false;
    if (th < c.thr) {
      double a = t, b = t1;
      for (int k = 0; k < 45; ++k) {
        double m = 0.5 * (a + b);
        dflow(c, w, m, th, om);
        (th > c.thr ? a : b) = m;
      }
      dflow(c, w, 0.5 * (a + b), th, om);
      f = om * c.cth;
      return true;
    }
    t = t1;
  }
  return false;
}

// ---------------------------------------------------------------- CSV parsing

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool q = false;
  for (char ch : line) {
    if (ch == '"') q = !q;
    else if (ch == ',' && !q) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

struct Row {
  std::map<std::string, std::string> v;
  const std::string& at(const std::string& k) const {
    auto it = v.find(k);
    if (it == v.end()) throw BadInput("regions: column " + k + " missing");
    return it->second;
  }
};

Ball hex_text_ball(const std::string& s, const std::string& where) { return hex_ball(json(s), where); }

/// Params over the row's box (hull of the exact hex ends).
Params row_params(const json& pj, const std::string& plane, const Row& r, const std::vector<std::pair<double, double>>* sub,
                  size_t si) {
  json q = pj;
  Params P;
  if (plane == "phi") {
    q["phi"] = "0";
    P = params_from_json(q, true, "regions header");
    Ball lo = hex_text_ball(r.at("phi_lo_hex"), "phi_lo_hex"), hi = hex_text_ball(r.at("phi_hi_hex"), "phi_hi_hex");
    P.phi = union_of(lo, hi);
    if (sub) {
      Ball d = hi - lo;
      P.phi = union_of(lo + d * Ball::exact_d((*sub)[si].first), lo + d * Ball::exact_d((*sub)[si].second));
    }
  } else {
    q["tau_l"] = "1";
    q["tau_r"] = "1";
    P = params_from_json(q, true, "regions header");
    Ball a = hex_text_ball(r.at("tau_l_lo_hex"), "tau_l_lo_hex"), b = hex_text_ball(r.at("tau_l_hi_hex"), "tau_l_hi_hex");
    Ball c = hex_text_ball(r.at("tau_r_lo_hex"), "tau_r_lo_hex"), d = hex_text_ball(r.at("tau_r_hi_hex"), "tau_r_hi_hex");
    P.tau_l = union_of(a, b);
    P.tau_r = union_of(c, d);
    if (sub) {  // sub-box (s, t) fractions: first = index into a 2D split encoded as pairs
      (void)si;
    }
  }
  return P;
}

/// The parameter box split into n^dim sub-boxes (balls covering it).
std::vector<Params> split_params(const Params& P, const std::string& plane, int n) {
  std::vector<Params> out;
  auto parts = [&](const Ball& x) {
    std::vector<Ball> v;
    arf_t lo, hi;
    arf_init(lo);
    arf_init(hi);
    arb_get_lbound_arf(lo, x.get(), prec());
    arb_get_ubound_arf(hi, x.get(), prec());
    Ball L = Ball::exact(lo), H = Ball::exact(hi);
    arf_clear(lo);
    arf_clear(hi);
    for (int i = 0; i < n; ++i)
      v.push_back(union_of(L + (H - L) * Ball(i) / Ball(n), L + (H - L) * Ball(i + 1) / Ball(n)));
    return v;
  };
  if (plane == "phi") {
    for (auto& b : parts(P.phi)) {
      Params q = P;
      q.phi = b;
      out.push_back(q);
    }
  } else {
    auto A = parts(P.tau_l), B = parts(P.tau_r);
    for (auto& a : A)
      for (auto& b : B) {
        Params q = P;
        q.tau_l = a;
        q.tau_r = b;
        out.push_back(q);
      }
  }
  return out;
}

Params centre(const Params& P) {
  Params q = P;
  q.phi = P.phi.mid();
  q.tau_l = P.tau_l.mid();
  q.tau_r = P.tau_r.mid();
  return q;
}

/// The walk from w0 freezes for every parameter in P.
bool prove_walk_freezes(const Params& P, double w0, int max_steps, std::string& why) {
  Consts c = make_consts(P);
  std::vector<Ball> live = {Ball::exact_d(w0)};
  int pieces = 1;
  for (int s = 0; s < max_steps && !live.empty(); ++s) {
    std::vector<Ball> next;
    for (size_t i = 0; i < live.size(); ++i) {
      const Ball& w = live[i];
      if (!w.neg()) {
        why = "w not certainly < 0 at step " + std::to_string(s);
        return false;
      }
      StepBox b = step_box(c, w, true, false);
      if (b.status == StepStatus::freeze) continue;
      if (b.status == StepStatus::step) {
        next.push_back(b.f);
        continue;
      }
      if (++pieces > 96 || w.rad_d() == 0) {
        why = "step " + std::to_string(s) + " undecided for w in " + w.str(12) + ": " + b.why;
        return false;
      }
      arf_t lo, hi;
      arf_init(lo);
      arf_init(hi);
      arb_get_lbound_arf(lo, w.get(), prec());
      arb_get_ubound_arf(hi, w.get(), prec());
      Ball m = w.mid();
      live.push_back(union_of(Ball::exact(lo), m));
      live.push_back(union_of(m, Ball::exact(hi)));
      arf_clear(lo);
      arf_clear(hi);
    }
    live = next;
  }
  if (!live.empty()) {
    why = "no freeze proven within " + std::to_string(max_steps) + " steps";
    return false;
  }
  return true;
}

/// Untrusted candidates of period-P orbits at the centre: the attractor from w0 (if it settles
/// to period P), then every root of f^P(x) = x on [-2.5, -0.05] of minimal period P.
std::vector<std::vector<double>> find_orbits(const Params& Pc, double w0, int P, bool roots, int transient = 300) {
  DConsts d = dconsts(make_consts(Pc));
  std::vector<std::vector<double>> out;
  {
    double w = w0, f;
    std::vector<double> tail;
    bool ok = true;
    for (int i = 0; i < transient + 4 * P && ok; ++i) {
      ok = dstep(d, w, f);
      w = f;
      if (i >= transient) tail.push_back(w);
    }
    if (ok && std::fabs(tail.back() - tail[tail.size() - 1 - size_t(P)]) < 1e-7) out.push_back(std::vector<double>(tail.end() - P, tail.end()));
  }
  if (!roots) return out;
  auto g = [&](double x, double& r, std::vector<double>* pts) {
    double y = x, f;
    for (int k = 0; k < P; ++k) {
      if (pts) pts->push_back(y);
      if (!dstep(d, y, f)) return false;
      y = f;
    }
    r = y - x;
    return true;
  };
  double px = 0, pg = 0;
  bool pok = false;
  const int N = 240;
  for (int i = 0; i <= N && out.size() < 8; ++i) {
    double x = -2.5 + 2.45 * i / N, gx = 0;
    bool ok = g(x, gx, nullptr);
    if (ok && pok && (gx > 0) != (pg > 0)) {
      double a = px, b = x, ga = pg;
      for (int k = 0; k < 60; ++k) {
        double m = 0.5 * (a + b), gm;
        if (!g(m, gm, nullptr)) break;
        if ((gm > 0) == (ga > 0)) { a = m; ga = gm; } else b = m;
      }
      std::vector<double> pts;
      double gr;
      if (g(0.5 * (a + b), gr, &pts) && (P == 1 || std::fabs(pts[1] - pts[0]) > 1e-6)) out.push_back(pts);
    }
    pok = ok;
    px = x;
    pg = gx;
  }
  return out;
}

/// A period-P orbit for every parameter in P (Krawczyk with epsilon inflation), its multiplier.
bool prove_orbit(const Params& P, const std::vector<double>& guess, int period, Ball& mult, std::string& why) {
  std::vector<Ball> X;
  double eps = 1e-10;
  for (double g : guess) X.push_back(union_of(Ball::exact_d(g - eps), Ball::exact_d(g + eps)));
  for (int it = 0; it < 25; ++it) {
    KrawczykResult k = krawczyk(P, X, false);
    if (!k.ok) {
      why = k.why;
      return false;
    }
    bool inside = true;
    for (size_t i = 0; i < X.size(); ++i) inside = inside && arb_contains_interior(X[i].get(), k.K[i].get());
    if (debug_enabled()) std::fprintf(stderr, "krawczyk it %d: X0 %s K0 %s tau_l %s tau_r %s\n", it, X[0].str(10).c_str(), k.K[0].str(10).c_str(), P.tau_l.str(8).c_str(), P.tau_r.str(8).c_str());
    if (inside) {
      std::vector<Ball> Z(X.size());
      for (size_t i = 0; i < X.size(); ++i) intersect(k.K[i], X[i], Z[i]);
      if (!minimal_period(Z, period, why)) return false;
      return multiplier(P, Z, mult, why);
    }
    for (size_t i = 0; i < X.size(); ++i) {
      Ball h = union_of(X[i], k.K[i]);
      if (h.rad_d() > 0.5) {
        why = "Krawczyk test did not succeed (the inflated box grows beyond 0.5: split the parameter box)";
        return false;
      }
      Ball inflate = union_of(Ball::exact_d(-1), Ball::exact_d(1)) * (Ball::exact_d(0.5) * Ball::exact_d(h.rad_d()) + Ball::exact_d(eps));
      X[i] = h + inflate;
    }
  }
  why = "Krawczyk test did not succeed (epsilon inflation)";
  return false;
}

}  // namespace

void check_regions_csv(const std::string& text, const std::string& path, Report& rep) {
  // the rows' claims are binary64 numbers: 80 bits are ample and faster than the default 128
  struct PrecGuard {
    slong saved = prec();
    PrecGuard() { prec() = std::min<slong>(saved, 80); }
    ~PrecGuard() { prec() = saved; }
  } guard;
  std::istringstream in(text);
  std::string line;
  std::map<std::string, std::string> hdr;
  std::vector<std::string> cols;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      auto eq = line.find(" = ");
      if (eq != std::string::npos) hdr[line.substr(2, eq - 2)] = line.substr(eq + 3);
      continue;
    }
    if (cols.empty()) {
      cols = split_csv(line);
      continue;
    }
    auto f = split_csv(line);
    if (f.size() != cols.size()) throw BadInput(path + ": a row has " + std::to_string(f.size()) + " fields, the header " + std::to_string(cols.size()));
    Row r;
    for (size_t i = 0; i < cols.size(); ++i) r.v[cols[i]] = f[i];
    rows.push_back(r);
  }
  if (cols.empty()) throw BadInput(path + ": no column line");
  auto need = [&](const char* k) -> std::string {
    auto it = hdr.find(k);
    if (it == hdr.end()) throw BadInput(path + ": header line '# " + std::string(k) + " = ...' missing");
    return it->second;
  };
  const std::string plane = need("plane");
  if (plane != "phi" && plane != "tau") throw BadInput(path + ": header plane must be phi or tau");
  json pj;
  for (const char* k : {"g", "l", "m", "theta_reset", "f1", "f2", "tau_l", "tau_r", "phi", "hip_rule", "theta_h", "clock"}) {
    std::string v = need(k);
    if (v != "swept (boxes)") pj[k] = v;
  }
  // w0 is written as the shortest text of the prover's double: that double is the claim's w0
  const std::string w0t = need("w0");
  char* end = nullptr;
  const double w0 = std::strtod(w0t.c_str(), &end);
  if (!end || *end != '\0' || !(w0 < 0)) throw BadInput(path + ": header w0 must be a number < 0");
  int n_claims = 0;
  for (const Row& r : rows) {
    std::string box = plane == "phi" ? "phi in [" + r.at("phi_lo") + ", " + r.at("phi_hi") + "]"
                                     : "tau_l in [" + r.at("tau_l_lo") + ", " + r.at("tau_l_hi") + "] x tau_r in [" + r.at("tau_r_lo") + ", " + r.at("tau_r_hi") + "]";
    const std::string cls = r.at("class");
    const bool fr = r.at("freezes") == "1";
    const int ap = std::atoi(r.at("attr_period").c_str());
    const bool att = r.at("attracting") == "1";
    const bool p3 = r.at("period3") == "1";
    const int en = std::atoi(r.at("entropy_n").c_str());
    std::string implied = fr ? "freezes" : (ap > 0 && att) ? "attracting_p" + std::to_string(ap) : en > 0 ? "entropy" : p3 ? "period3" : ap > 0 ? "orbit_p" + std::to_string(ap) : "undecided";
    if (cls != implied) {
      rep.fail("region class", box, "labelled " + cls + " but the stated facts give " + implied);
      continue;
    }
    if (cls == "undecided" && !p3 && en == 0 && ap == 0 && !fr) continue;
    ++n_claims;
    Params P = row_params(pj, plane, r, nullptr, 0);
    bool ok = true;
    std::string why;
    auto try_split = [&](auto&& proof) {
      // the whole box, then 2, 4 (per axis) sub-boxes: every sub-box must be proven
      const int n_max = plane == "phi" ? 256 : 32, n_mul = plane == "phi" ? 4 : 2;
      for (int n = 1; n <= n_max; n *= n_mul) {
        bool all = true;
        for (const Params& q : split_params(P, plane, n))
          if (!proof(q)) {
            all = false;
            break;
          }
        if (all) return true;
      }
      return false;
    };
    if (fr) {
      int steps = std::atoi(r.at("freeze_steps").c_str());
      if (!try_split([&](const Params& q) { return prove_walk_freezes(q, w0, steps + 12, why); })) {
        rep.fail("region freezes", box, why);
        ok = false;
      }
    }
    auto orbit_fact = [&](int per, bool attracting, const char* mlo, const char* mhi, bool attractor, const char* name) {
      Interval M;
      std::vector<double> hint;
      bool have_m = !r.at(mlo).empty();
      if (have_m) {
        parse_hex(M.lo(), r.at(mlo), mlo);
        parse_hex(M.hi(), r.at(mhi), mhi);
      }
      bool proved = try_split([&](const Params& q) {
        (void)attractor;
        // the attractor from w0 first; the (costly) root scan of f^P = x only if that fails
        // a neighbouring sub-box's proven orbit is the best start (short transient)
        std::vector<std::vector<double>> cands, more;
        if (!hint.empty()) cands = find_orbits(centre(q), hint[0], per, false, 40);
        if (cands.empty()) cands = find_orbits(centre(q), w0, per, false);
        bool scanned = false;
        if (cands.empty()) {
          cands = find_orbits(centre(q), w0, per, true);
          scanned = true;
        }
        if (cands.empty()) {
          why = "no period-" + std::to_string(per) + " candidate found at the centre";
          return false;
        }
        if (debug_enabled()) std::fprintf(stderr, "  sub-box %s x %s: %zu candidates\n", q.tau_l.str(6).c_str(), q.tau_r.str(6).c_str(), cands.size());
        for (size_t ci = 0; ci < cands.size(); ++ci) {
          const std::vector<double> g = cands[ci];
          Ball mult;
          if (!prove_orbit(q, g, per, mult, why)) continue;
          if (attracting && !lt(abs(mult), Ball(1))) {
            why = "|multiplier| < 1 not proven: " + mult.str(12);
            continue;
          }
          if (have_m && !M.contains(mult)) {
            why = "stated multiplier " + M.str() + " does not contain the checker's " + mult.str(17);
            continue;
          }
          hint = g;
          return true;
        }
        if (!scanned) more = find_orbits(centre(q), w0, per, true);
        for (const auto& g : more) {
          Ball mult;
          if (!prove_orbit(q, g, per, mult, why)) continue;
          if (attracting && !lt(abs(mult), Ball(1))) continue;
          if (have_m && !M.contains(mult)) {
            why = "stated multiplier " + M.str() + " does not contain the checker's " + mult.str(17);
            continue;
          }
          return true;
        }
        return false;
      });
      if (!proved) {
        rep.fail(name, box, why);
        ok = false;
      }
    };
    if (ap > 0) orbit_fact(ap, att, "multiplier_lo", "multiplier_hi", true, "region attr_period");
    if (p3 && ap != 3) orbit_fact(3, r.at("period3_attracting") == "1", "period3_multiplier_lo", "period3_multiplier_hi", false, "region period3");
    if (en > 0) {
      rep.fail("region entropy", box, "h_top >= log(2)/" + std::to_string(en) + " claimed; the row stores no horseshoe intervals to re-prove it from");
      ok = false;
    }
    if (debug_enabled()) std::fprintf(stderr, "row %s done\n", box.c_str());
    if (ok) rep.pass("region " + cls, box);
  }
  if (n_claims == 0) rep.note("no classified region (every row undecided)");
  rep.pass("regions", std::to_string(rows.size()) + " rows read, " + std::to_string(n_claims) + " with claims");
}

void check_regions_json(const json& j, Report& r) {
  (void)j;
  r.fail("regions", "", "a JSON region certificate is not written by any prover yet; fog-check reads the prove-regions CSV");
}

}  // namespace fogcheck
