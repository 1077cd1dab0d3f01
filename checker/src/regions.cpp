// checker/src/regions.cpp -- prove-regions CSV (and a future JSON of kind "regions").
//
// Each row states facts for EVERY parameter in its box (the exact hex ends of the box); the
// checker re-proves every stated fact with its own means, from the row's box, the row's proof
// data and the header's exact parameter texts (the parameter box is split into sub-boxes when a
// test does not succeed on the whole box; every sub-box must succeed):
//   attracting_pP / fast_walking: the stated orbit enclosures E_i contain a period-P orbit for
//       every parameter (own Krawczyk test around E, then Krawczyk iterates inside E), its
//       minimal period is P, |multiplier| < 1 and the stated multiplier interval contains the
//       checker's; the stated band J_i contains E_i and the checker's own verified steps over
//       pieces of J_i land inside J_{i+1}; E lies inside the low-speed window W (attracting) or
//       below it (fast_walking);
//   entropy: the stated 2-horseshoe of f^n (u1 < u2m < u2p < u3 inside W): the four point images
//       satisfy the covering inequalities and f^n is continuous on [u1, u2m] and [u2p, u3] (own
//       verified steps on pieces), and the stated bound is at most log(2)/n;
//   w0_freezes = 1: the walk from w0 freezes;
//   period3 = 1: the stated period-3 enclosures contain a period-3 orbit (minimal period 3,
//       attracting if stated, multiplier contained);
//   window_freezes / no_survivor: every speed of W freezes (or freezes or leaves W) within
//       window_steps, by the checker's own window-fate tiling (fate.hpp) seeded with [w_f, 0] when
//       the row states freeze_from (the freeze at w_f is re-proven; the monotone-freeze lemma);
//   class: must be the label the stated facts imply.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "fate.hpp"
#include "model.hpp"
#include "orbit.hpp"
#include "parallel.hpp"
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
/// `min_steps`: the stated least number of steps before the freeze; a piece that freezes earlier
/// refutes it (every piece holds the walk of some parameter of the box).
bool prove_walk_freezes(const Params& P, double w0, int max_steps, std::string& why, int min_steps = 0) {
  int steps = 0;
  return prove_all_freeze(make_consts(P), {Ball::exact_d(w0)}, max_steps, 96, min_steps, steps, why);
}

bool prove_orbit(const Params& P, const std::vector<double>& guess, int period, Ball& mult, std::string& why,
                 std::vector<Ball>* Zout = nullptr) {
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
      if (Zout) *Zout = Z;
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

/// An untrusted guess of the attracting period-P orbit at the centre of q near the stated
/// enclosures: the double walk from their first midpoint, rotated to match them.
bool orbit_guess(const Params& q, const std::vector<double>& mids, std::vector<double>& out) {
  DConsts d = dconsts(make_consts(centre(q)));
  const int P = static_cast<int>(mids.size());
  double w = mids[0], f;
  for (int i = 0; i < 400; ++i) {
    if (!dstep(d, w, f)) return false;
    w = f;
  }
  std::vector<double> pts;
  for (int i = 0; i < P; ++i) {
    pts.push_back(w);
    if (!dstep(d, w, f)) return false;
    w = f;
  }
  int best = 0;
  double bd = 1e300;
  for (int r = 0; r < P; ++r) {
    double dd = 0;
    for (int i = 0; i < P; ++i) dd += std::fabs(pts[static_cast<size_t>((i + r) % P)] - mids[static_cast<size_t>(i)]);
    if (dd < bd) {
      bd = dd;
      best = r;
    }
  }
  out.clear();
  for (int i = 0; i < P; ++i) out.push_back(pts[static_cast<size_t>((i + best) % P)]);
  return true;
}

}  // namespace

void check_regions_csv(const std::string& text, const std::string& path, Report& rep) {
  // the rows' claims are binary64 numbers, their boxes ~1e-3 wide: 64 bits (one limb) are ample and
  // faster than 80 (two limbs; 14% of the tau plane's time) or the default 128
  struct PrecGuard {
    slong saved = prec();
    PrecGuard() { prec() = std::min<slong>(saved, 64); }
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
  // the low-speed window W from the header ("lo:hi (...)")
  double win_lo = 0, win_hi = 0;
  {
    const std::string wt = need("window");
    if (std::sscanf(wt.c_str(), "%lf:%lf", &win_lo, &win_hi) != 2 || !(win_lo < win_hi && win_hi < 0))
      throw BadInput(path + ": header window must be 'lo:hi' with lo < hi < 0");
  }
  auto hex_pairs = [&](const std::string& text, const char* field) {
    std::vector<Interval> v;
    std::string item;
    std::istringstream is(text);
    while (std::getline(is, item, ';')) {
      auto c = item.find(':');
      if (c == std::string::npos) throw BadInput(path + ": " + field + ": 'lo:hi' pairs expected");
      Interval I;
      parse_hex(I.lo(), item.substr(0, c), field);
      parse_hex(I.hi(), item.substr(c + 1), field);
      v.push_back(I);
    }
    return v;
  };
  const Interval Wwin = [&] {
    Interval I;
    arf_set_d(I.lo(), win_lo);
    arf_set_d(I.hi(), win_hi);
    return I;
  }();
  // rows are independent: checked in parallel, their lines merged in row order
  std::vector<Report> reps(rows.size(), Report(true));
  std::vector<char> claimed(rows.size(), 0);
  parallel_for(rows.size(), [&](std::size_t ri) {
    const Row& r = rows[ri];
    Report& rep = reps[ri];
    std::string box = plane == "phi" ? "phi in [" + r.at("phi_lo") + ", " + r.at("phi_hi") + "]"
                                     : "tau_l in [" + r.at("tau_l_lo") + ", " + r.at("tau_l_hi") + "] x tau_r in [" + r.at("tau_r_lo") + ", " + r.at("tau_r_hi") + "]";
    // the decimal box ends are the exact hex ends printed round-trip: a reader takes them as the box
    auto same = [&](const char* dec, const char* hx) { return std::strtod(r.at(dec).c_str(), nullptr) == std::strtod(r.at(hx).c_str(), nullptr); };
    const bool ends_agree = plane == "phi" ? same("phi_lo", "phi_lo_hex") && same("phi_hi", "phi_hi_hex")
                                           : same("tau_l_lo", "tau_l_lo_hex") && same("tau_l_hi", "tau_l_hi_hex") &&
                                                 same("tau_r_lo", "tau_r_lo_hex") && same("tau_r_hi", "tau_r_hi_hex");
    if (!ends_agree) {
      rep.fail("region box", box, "the decimal box ends are not the exact hex ends");
      return;
    }
    const std::string cls = r.at("class");
    const int ap = std::atoi(r.at("attr_period").c_str());
    const bool p3 = r.at("period3") == "1";
    const bool w0f = r.at("w0_freezes") == "1";
    const int en = std::atoi(r.at("entropy_n").c_str());
    const int ws = std::atoi(r.at("window_steps").c_str());
    const bool band = !r.at("band").empty();
    // the label the stated facts imply
    std::string implied = "undecided";
    if (ap > 0 && band) {
      // attracting_pP or fast_walking: decided below by where E lies
      implied = cls == "fast_walking" ? "fast_walking" : "attracting_p" + std::to_string(ap);
    } else if (en > 0) {
      implied = "entropy";
    } else if (ws > 0) {
      implied = cls == "no_survivor" ? "no_survivor" : "window_freezes";
    }
    if (cls != implied) {
      rep.fail("region class", box, "labelled " + cls + " but the stated facts give " + implied);
      return;
    }
    if (cls == "undecided" && !p3 && !w0f) return;
    claimed[ri] = 1;
    Params P = row_params(pj, plane, r, nullptr, 0);
    bool ok = true;
    std::string why;
    auto try_split = [&](auto&& proof) {
      // the whole box, then only the sub-boxes where the proof fails are halved (per axis), up to
      // 256 (phi) / 32 x 32 (tau) slices: every leaf sub-box must be proven, and they cover the box
      const int max_depth = plane == "phi" ? 8 : 5;
      std::vector<std::pair<Params, int>> todo{{P, 0}};
      const auto t0 = std::chrono::steady_clock::now();
      int calls = 0;
      auto done = [&](bool res) {  // FOGCHECK_DEBUG: the sub-boxes a claim needed and their time
        if (debug_enabled())
          std::fprintf(stderr, "  try_split %s: %d proofs, %.3f s, %s%s\n", box.c_str(), calls,
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), res ? "ok" : "failed: ", res ? "" : why.c_str());
        return res;
      };
      while (!todo.empty()) {
        auto [q, d] = todo.back();
        todo.pop_back();
        ++calls;
        if (proof(q)) continue;
        if (d >= max_depth) return done(false);
        for (const Params& k : split_params(q, plane, 2)) todo.push_back({k, d + 1});
      }
      return done(true);
    };
    // a period-per orbit inside the stated enclosures E for every parameter of q
    auto confirm_orbit = [&](const Params& q, const std::vector<Interval>& E, int per, bool attracting, const Interval* M) {
      if (static_cast<int>(E.size()) != per) {
        why = "the stated orbit has " + std::to_string(E.size()) + " points, period " + std::to_string(per);
        return false;
      }
      // first the stated enclosures themselves as the Krawczyk box (any centre in X will do, so no
      // guess is needed): K(E) inside int(E) for every parameter of q proves the unique orbit in E;
      // a few rounds Z <- K(Z) cap Z then tighten it for the multiplier
      auto accept = [&](const std::vector<Ball>& Z, const Ball& mult) {
        for (size_t i = 0; i < Z.size(); ++i)
          if (!E[i].contains(Z[i])) return false;
        if (attracting && !lt(abs(mult), Ball(1))) return false;
        return !M || M->contains(mult);
      };
      {
        std::vector<Ball> X;
        for (const Interval& e : E) X.push_back(e.ball());
        KrawczykResult k = krawczyk(q, X, false);
        bool inside = k.ok;
        for (size_t i = 0; i < X.size() && inside; ++i) inside = arb_contains_interior(X[i].get(), k.K[i].get());
        std::vector<Ball> Z(X.size());
        std::string why2;
        if (inside) {
          for (size_t i = 0; i < X.size(); ++i) intersect(k.K[i], X[i], Z[i]);
          double last = 1e300;
          for (int round = 0; round < 4 && minimal_period(Z, per, why2); ++round) {
            Ball mult;
            if (!multiplier(q, Z, mult, why2)) break;
            if (accept(Z, mult)) return true;
            if (mult.rad_d() > 0.98 * last) break;  // the tightening no longer helps
            if (M && mult.rad_d() > M->ball().rad_d()) break;  // wider than the whole stated interval: split
            last = mult.rad_d();
            tighten(q, Z, false, 1);
          }
          // the orbit is unique in E over q, yet its enclosure is too wide for a stated claim (the
          // multiplier): a smaller sub-box helps, a new guess at the same box would not
          why = "over this parameter sub-box the checker's orbit / multiplier enclosure is not inside the stated one" +
                (why2.empty() ? std::string() : " (" + why2 + ")");
          return false;
        }
      }
      // else an own guess (an attracting orbit: the double walk at the sub-box centre), a small box
      // around it inflated until Krawczyk succeeds, then its iterates until they lie inside E
      std::vector<double> mids, g;
      for (const Interval& e : E) mids.push_back(e.ball().mid_d());
      // an attracting orbit: the double walk at the sub-box centre finds it; otherwise (a period-3
      // orbit of unproven stability) the stated midpoints are the guess
      if (!attracting) g = mids;
      else if (!orbit_guess(q, mids, g)) {
        why = "no attracting orbit near the stated one at the centre of a sub-box (double walk)";
        return false;
      }
      Ball mult;
      std::vector<Ball> Z;
      if (!prove_orbit(q, g, per, mult, why, &Z)) return false;
      // Krawczyk iterates of Z (each contains the unique zero) until they lie inside E
      for (int j = 0; j < 8; ++j) {
        bool inE = true;
        for (size_t i = 0; i < Z.size(); ++i) inE = inE && E[i].contains(Z[i]);
        if (inE) {
          if (attracting && !lt(abs(mult), Ball(1))) {
            why = "|multiplier| < 1 not proven: " + mult.str(12);
            return false;
          }
          if (M && !M->contains(mult)) {
            why = "stated multiplier " + M->str() + " does not contain the checker's " + mult.str(17);
            return false;
          }
          return true;
        }
        KrawczykResult k2 = krawczyk(q, Z, false);
        if (!k2.ok) break;
        for (size_t i = 0; i < Z.size(); ++i) {
          Ball t;
          if (intersect(k2.K[i], Z[i], t)) Z[i] = t;
        }
      }
      why = "the checker's orbit enclosure does not lie inside the stated one";
      return false;
    };
    // the image of the band piece J_i (own verified steps over 8 pieces; a piece whose step is
    // not proven or whose image is not inside is halved, up to 4 times) lies in J_{i+1}
    auto confirm_band = [&](const Params& q, const std::vector<Interval>& J) {
      Consts c = make_consts(q);
      for (size_t i = 0; i < J.size(); ++i) {
        const Interval& nxt = J[(i + 1) % J.size()];
        Ball lo = J[i].lo_ball(), hi = J[i].hi_ball();
        const int n = 8, max_halvings = 4;
        struct Piece {
          Ball a, b;
          int depth;
        };
        std::vector<Piece> todo;
        for (int k = n - 1; k >= 0; --k)
          todo.push_back({k == 0 ? lo : lo + (hi - lo) * Ball(k) / Ball(n), k == n - 1 ? hi : lo + (hi - lo) * Ball(k + 1) / Ball(n), 0});
        while (!todo.empty()) {
          Piece pc = todo.back();
          todo.pop_back();
          Ball piece = union_of(pc.a, pc.b);
          StepBox sb = step_over_box(q, c, piece);  // f by the mean-value form in the boxed parameters
          const bool stepped = sb.status == StepStatus::step, inside = stepped && nxt.contains(sb.f);
          if (inside) continue;
          if (pc.depth < max_halvings) {
            Ball m = (pc.a + pc.b) / Ball(2);
            todo.push_back({m, pc.b, pc.depth + 1});
            todo.push_back({pc.a, m, pc.depth + 1});
            continue;
          }
          if (!stepped) why = "band piece " + piece.str(12) + ": step not proven: " + sb.why;
          else
            why = "band: the image " + sb.f.str(12) + " of a piece of J_" + std::to_string(i) + " is not inside J_" +
                  std::to_string((i + 1) % J.size()) + " = " + nxt.str();
          return false;
        }
      }
      return true;
    };
    if (ap > 0 && band) {
      std::vector<Interval> E = hex_pairs(r.at("orbit"), "orbit"), J = hex_pairs(r.at("band"), "band");
      Interval M;
      parse_hex(M.lo(), r.at("multiplier_lo"), "multiplier_lo");
      parse_hex(M.hi(), r.at("multiplier_hi"), "multiplier_hi");
      bool where = E.size() == J.size();
      for (size_t i = 0; i < E.size() && where; ++i) {
        where = J[i].contains(E[i]);
        if (cls == "fast_walking") where = where && arf_cmp_d(E[i].hi(), win_lo) < 0;
        else where = where && Wwin.contains(E[i]);
      }
      if (!where) {
        rep.fail("region " + cls, box, cls == "fast_walking" ? "the orbit is not below the window or not inside its band"
                                                              : "the orbit is not inside the window or not inside its band");
        ok = false;
      } else if (!try_split([&](const Params& q) { return confirm_orbit(q, E, ap, true, &M); })) {
        rep.fail("region orbit", box, why);
        ok = false;
      } else if (!try_split([&](const Params& q) { return confirm_band(q, J); })) {
        rep.fail("region band", box, why);
        ok = false;
      }
    }
    if (en > 0) {
      // "n;low|high;u1;u2m;u2p;u3"
      std::vector<std::string> h;
      {
        std::istringstream is(r.at("horseshoe"));
        std::string t;
        while (std::getline(is, t, ';')) h.push_back(t);
      }
      if (h.size() != 6 || std::atoi(h[0].c_str()) != en || (h[1] != "low" && h[1] != "high")) {
        rep.fail("region entropy", box, "horseshoe field must be 'n;low|high;u1;u2m;u2p;u3' with n = entropy_n");
        ok = false;
      } else {
        const bool high = h[1] == "high";
        Ball u1 = hex_to_ball(h[2], "u1"), u2m = hex_to_ball(h[3], "u2m"), u2p = hex_to_ball(h[4], "u2p"), u3 = hex_to_ball(h[5], "u3");
        // stated bound <= log(2)/n
        Ball bound = hex_to_ball(r.at("entropy_lower"), "entropy_lower");
        Ball ln2;
        arb_const_log2(ln2.get(), prec());
        Ball lim = ln2 / Ball(en);
        Interval Win = Wwin;
        bool order = lt(u1, u2m) && lt(u2m, u2p) && lt(u2p, u3) && Win.contains(u1) && Win.contains(u3);
        if (!order || !le(bound, lim)) {
          rep.fail("region entropy", box, !order ? "need u1 < u2m < u2p < u3 inside the window" : "stated bound exceeds log(2)/n");
          ok = false;
        } else {
          auto fn = [&](const Consts& c, Ball w, Ball& out) {
            for (int j = 0; j < en; ++j) {
              if (!w.neg()) return false;
              StepBox sb = step_box(c, w, true, false, false);
              if (sb.status != StepStatus::step) return false;
              w = sb.f;
            }
            out = w;
            return true;
          };
          bool proved = try_split([&](const Params& q) {
            Consts c = make_consts(q);
            Ball F1, F2m, F2p, F3;
            if (!fn(c, u1, F1) || !fn(c, u2m, F2m) || !fn(c, u2p, F2p) || !fn(c, u3, F3)) {
              why = "f^n at the horseshoe points not proven";
              return false;
            }
            bool cover = high ? (gt(F1, u3) && gt(F3, u3) && lt(F2m, u1) && lt(F2p, u1))
                              : (lt(F1, u1) && lt(F3, u1) && gt(F2m, u3) && gt(F2p, u3));
            if (!cover) {
              why = "covering inequalities not proven";
              return false;
            }
            // continuity of f^n on both intervals: pieces, bisected while undecided (bounded)
            int budget = 4096;
            for (auto [a, b] : {std::pair<Ball, Ball>{u1, u2m}, std::pair<Ball, Ball>{u2p, u3}}) {
              std::vector<std::pair<Ball, Ball>> stack;
              for (int i = 15; i >= 0; --i) stack.push_back({a + (b - a) * Ball(i) / Ball(16), a + (b - a) * Ball(i + 1) / Ball(16)});
              while (!stack.empty()) {
                auto [lo, hi] = stack.back();
                stack.pop_back();
                Ball out;
                if (fn(c, union_of(lo, hi), out)) continue;
                if (--budget < 0) {
                  why = "continuity of f^n not proven (piece budget)";
                  return false;
                }
                Ball m = (lo + hi) / Ball(2);
                stack.push_back({m, hi});
                stack.push_back({lo, m});
              }
            }
            return true;
          });
          if (!proved) {
            rep.fail("region entropy", box, why);
            ok = false;
          }
        }
      }
    }
    if (ws > 0) {
      // window_freezes: every w of W freezes within ws steps; no_survivor: every w of W freezes or
      // leaves W within ws steps. The checker's own window-fate tiling (fate.hpp) over each
      // parameter sub-box, seeded with [w_f, 0] (depth 1) when the row states freeze_from: the step
      // from w_f freezes for every parameter (re-proven here), and then so does the step from every
      // w in [w_f, 0) (monotone-freeze lemma, docs/MODEL.md: theta(t; w) is affine and increasing
      // in w, so the trajectory from a larger w stays above the frozen one while omega < 0). For
      // no_survivor the outside of W is a seed with 0 steps (open at W's ends: W.lo and W.hi belong
      // to W).
      double wf = 0;
      if (!r.at("freeze_from_hex").empty()) {
        wf = std::strtod(r.at("freeze_from_hex").c_str(), nullptr);
        if (!(wf < 0) || !std::isfinite(wf)) {
          rep.fail("region " + cls, box, "freeze_from_hex " + r.at("freeze_from_hex") + " is not a speed < 0");
          ok = false;
        }
      }
      const bool leave_ok = cls == "no_survivor";
      std::vector<Seg> seeds;
      if (wf < 0) seeds.push_back({wf, 0.0, 1});
      if (leave_ok) {
        seeds.push_back({-1e300, win_lo, 0, false, true});
        seeds.push_back({win_hi, 1e300, 0, true, false});
      }
      if (ok && !try_split([&](const Params& q) {
            if (wf < 0 && q.model != Model::ip) {  // the lemma is a property of the small-angle flow
              why = "freeze_from: the monotone-freeze lemma holds for the small-angle model only";
              return false;
            }
            if (wf < 0) {
              StepBox s = step_box(make_consts(q), Ball::exact_d(wf), false, false);
              if (s.status != StepStatus::freeze) {
                why = "freeze_from: the step from w_f = " + r.at("freeze_from_hex") + " is " + to_string(s.status) + ": " + s.why;
                return false;
              }
            }
            return fate_within(q, win_lo, win_hi, seeds, true, ws, why, true);
          })) {
        rep.fail("region " + cls, box, why);
        ok = false;
      }
    }
    if (w0f) {
      int steps = std::atoi(r.at("w0_freeze_steps").c_str());
      if (!try_split([&](const Params& q) { return prove_walk_freezes(q, w0, steps + 12, why, steps); })) {
        rep.fail("region w0_freezes", box, why);
        ok = false;
      }
    }
    if (p3 && !(ap == 3 && band)) {
      std::vector<Interval> E3 = hex_pairs(r.at("period3_orbit"), "period3_orbit");
      Interval M3;
      parse_hex(M3.lo(), r.at("period3_multiplier_lo"), "period3_multiplier_lo");
      parse_hex(M3.hi(), r.at("period3_multiplier_hi"), "period3_multiplier_hi");
      const bool att3 = r.at("period3_attracting") == "1";
      if (!try_split([&](const Params& q) { return confirm_orbit(q, E3, 3, att3, &M3); })) {
        rep.fail("region period3", box, why);
        ok = false;
      }
    }
    if (debug_enabled()) std::fprintf(stderr, "row %s done\n", box.c_str());
    if (ok) rep.pass("region " + cls, box);
  });
  for (const Report& x : reps) rep.merge(x);
  const int n_claims = static_cast<int>(std::count(claimed.begin(), claimed.end(), 1));
  if (n_claims == 0) rep.note("no classified region (every row undecided)");
  rep.pass("regions", std::to_string(rows.size()) + " rows read, " + std::to_string(n_claims) + " with claims");
}

void check_regions_json(const json& j, Report& r) {
  (void)j;
  r.fail("regions", "", "a JSON region certificate is not written by any prover yet; fog-check reads the prove-regions CSV");
}

}  // namespace fogcheck
