// checker/src/cantor.cpp -- re-verification of a "cantor" certificate (prove-cantor) with the
// checker's own model (step_box in Arb) and its own combinatorics.
//
// The certificate lists the pieces of the window with, per piece, its status (verified step /
// freeze), its removal round (0 = survivor) and the enclosures F of f and D of f' it was proven
// with. fog-check
//   1. re-proves every piece: its own step proof over the piece (split up to 64-fold) must give
//      the same status and, for a step, enclosures CONTAINED in the stated F and D (then every
//      later inequality derived from F, D holds for the true f, f');
//   2. checks the tiling of the window and the removal rule: the stated F of a removed step piece
//      meets only pieces removed in an earlier round (every point then leaves the window);
//   3. rebuilds the components of the survivors, requires strict monotonicity (D of one strict
//      sign), end points in removed step pieces whose F misses every component, and derives the
//      Markov edges (component j lies between the images of the two ends) with the derivative
//      bounds r, R per edge; prunes components without successors;
//   4. recomputes perfectness (no cycle of single-successor components), the expansion
//      min over paths of the product of r over n steps (the stated n; Arb products) and the
//      thermodynamic claims by Collatz-Wielandt bounds with its own Perron vectors (Kosaraju
//      components, double power iteration) and Arb powers w^(-s): rho(M_r(s_hi)) < 1,
//      rho(M_R(s_lo)) >= 1, rho(M_r(1)) < 1 and <= exp(-kappa_lo), rho(M_R(1)) >= exp(-kappa_hi),
//      exp(h_lo) <= rho(A) <= exp(h_hi).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "model.hpp"
#include "orbit.hpp"
#include "parallel.hpp"
#include "report.hpp"

namespace fogcheck {

namespace {

struct Pc {
  double lo = 0, hi = 0, Flo = 0, Fhi = 0, Dlo = 0, Dhi = 0;
  bool freeze = false;
  long round = 0;
};

double hexd(const json& v, const std::string& where) {
  Ball b = hex_ball(v, where);
  if (b.rad_d() != 0) throw BadInput(where + ": not an exact double");
  return b.mid_d();
}

/// Own step proof over [lo, hi]: the status must match and the stated enclosures must contain the
/// checker's (pieces split up to `max_split` times until they do).
bool reprove_piece(const Consts& c, const Pc& p, std::string& why, int* n_evals = nullptr) {
  Interval F, D;
  if (!p.freeze) {
    arf_set_d(F.lo(), p.Flo);
    arf_set_d(F.hi(), p.Fhi);
    arf_set_d(D.lo(), p.Dlo);
    arf_set_d(D.hi(), p.Dhi);
  }
  std::vector<std::pair<double, double>> stack{{p.lo, p.hi}};
  int evals = 0;
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    if (++evals > 129) {
      why = "piece limit (64-fold split) reached";
      return false;
    }
    Ball W = union_of(Ball::exact_d(a), Ball::exact_d(b));
    StepBox s = step_box(c, W, true, !p.freeze);
    // the stated F, D are about f and f' over the piece [a, b] (monotone there): its exact ends
    if (!p.freeze) tighten_by_ends(c, Ball::exact_d(a), Ball::exact_d(b), s);
    bool ok = p.freeze ? s.status == StepStatus::freeze
                       : (s.status == StepStatus::step && F.contains(s.f) && D.contains(s.df));
    if (!ok && s.status != StepStatus::undecided && s.status != (p.freeze ? StepStatus::freeze : StepStatus::step)) {
      why = std::string("proven to ") + (s.status == StepStatus::step ? "step" : "freeze") + " (stated the other way)";
      return false;
    }
    if (ok) continue;
    double m = 0.5 * (a + b);
    if (!(m > a && m < b)) {
      why = s.status == StepStatus::undecided ? "undecided: " + s.why : "stated enclosures do not contain the checker's";
      return false;
    }
    stack.push_back({m, b});
    stack.push_back({a, m});
  }
  if (n_evals) *n_evals = evals;
  return true;
}

/// Kosaraju strongly connected components.
std::vector<int> components(const std::vector<std::vector<int>>& succ, int& n_comp) {
  const int k = static_cast<int>(succ.size());
  std::vector<std::vector<int>> pred(static_cast<size_t>(k));
  for (int v = 0; v < k; ++v)
    for (int w : succ[static_cast<size_t>(v)]) pred[static_cast<size_t>(w)].push_back(v);
  std::vector<int> order, comp(static_cast<size_t>(k), -1);
  std::vector<char> seen(static_cast<size_t>(k), 0);
  for (int s = 0; s < k; ++s) {
    if (seen[static_cast<size_t>(s)]) continue;
    std::vector<std::pair<int, size_t>> st{{s, 0}};
    seen[static_cast<size_t>(s)] = 1;
    while (!st.empty()) {
      int v = st.back().first;
      size_t& i = st.back().second;
      if (i < succ[static_cast<size_t>(v)].size()) {
        int w = succ[static_cast<size_t>(v)][i++];
        if (!seen[static_cast<size_t>(w)]) {
          seen[static_cast<size_t>(w)] = 1;
          st.push_back({w, 0});
        }
      } else {
        order.push_back(v);
        st.pop_back();
      }
    }
  }
  n_comp = 0;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    if (comp[static_cast<size_t>(*it)] >= 0) continue;
    std::vector<int> st{*it};
    comp[static_cast<size_t>(*it)] = n_comp;
    while (!st.empty()) {
      int v = st.back();
      st.pop_back();
      for (int w : pred[static_cast<size_t>(v)])
        if (comp[static_cast<size_t>(w)] < 0) {
          comp[static_cast<size_t>(w)] = n_comp;
          st.push_back(w);
        }
    }
    ++n_comp;
  }
  return comp;
}

struct Edge {
  int from, to;
  double r, R;
};

/// Collatz-Wielandt ratios (Mv)_i / v_i per nontrivial strongly connected component of
/// M(s)_ij = w_e^(-s) (w = r or R); own Perron vectors.
std::vector<std::vector<Ball>> cw_ratios(int k, const std::vector<Edge>& edges, const Ball& s, bool use_r) {
  std::vector<std::vector<int>> succ(static_cast<size_t>(k));
  for (auto& e : edges) succ[static_cast<size_t>(e.from)].push_back(e.to);
  int nc = 0;
  std::vector<int> comp = components(succ, nc);
  std::vector<std::vector<Ball>> out;
  const double sd = s.mid_d();
  for (int C = 0; C < nc; ++C) {
    std::vector<const Edge*> in;
    for (auto& e : edges)
      if (comp[static_cast<size_t>(e.from)] == C && comp[static_cast<size_t>(e.to)] == C) in.push_back(&e);
    if (in.empty()) continue;
    std::vector<int> verts;
    for (int v = 0; v < k; ++v)
      if (comp[static_cast<size_t>(v)] == C) verts.push_back(v);
    std::vector<double> v(static_cast<size_t>(k), 0.0), y(static_cast<size_t>(k), 0.0);
    for (int x : verts) v[static_cast<size_t>(x)] = 1.0;
    for (int it = 0; it < 4000; ++it) {
      for (int x : verts) y[static_cast<size_t>(x)] = 0.5 * v[static_cast<size_t>(x)];
      for (auto* e : in) y[static_cast<size_t>(e->from)] += 0.5 * std::pow(use_r ? e->r : e->R, -sd) * v[static_cast<size_t>(e->to)];
      double nrm = 0;
      for (int x : verts) nrm += y[static_cast<size_t>(x)];
      double d = 0;
      for (int x : verts) {
        double z = std::max(y[static_cast<size_t>(x)] / nrm, 1e-290);
        d = std::max(d, std::fabs(z - v[static_cast<size_t>(x)]) / z);
        v[static_cast<size_t>(x)] = z;
      }
      if (d < 1e-14 && it > 30) break;
    }
    std::vector<Ball> Mv(static_cast<size_t>(k), Ball(0));
    for (auto* e : in) {
      Ball w = Ball::exact_d(use_r ? e->r : e->R), p;
      arb_pow(p.get(), w.get(), (-s).get(), prec());
      Mv[static_cast<size_t>(e->from)] = Mv[static_cast<size_t>(e->from)] + p * Ball::exact_d(v[static_cast<size_t>(e->to)]);
    }
    std::vector<Ball> ratios;
    for (int x : verts) ratios.push_back(Mv[static_cast<size_t>(x)] / Ball::exact_d(v[static_cast<size_t>(x)]));
    out.push_back(ratios);
  }
  return out;
}

/// rho(M) < bound (every ratio of every component certainly below it).
bool rho_below(const std::vector<std::vector<Ball>>& R, const Ball& bound, bool strict) {
  for (auto& comp : R)
    for (auto& q : comp)
      if (!(strict ? lt(q, bound) : le(q, bound))) return false;
  return true;
}
/// rho(M) >= bound (some component whose every ratio is certainly >= it).
bool rho_above(const std::vector<std::vector<Ball>>& R, const Ball& bound) {
  for (auto& comp : R) {
    bool all = !comp.empty();
    for (auto& q : comp) all = all && le(bound, q);
    if (all) return true;
  }
  return false;
}

Ball exp_ball(const Ball& x) {
  Ball r;
  arb_exp(r.get(), x.get(), prec());
  return r;
}

}  // namespace

void check_cantor(const json& j, Report& r) {
  const json& in = field(j, "inputs", "certificate");
  Params P = params_from_json(field(in, "params", "inputs"), true, "inputs.params");
  Consts c = make_consts(P);
  Interval Wi = interval_of(field(in, "window", "inputs"), "inputs.window");
  const double A = Wi.lo_ball().mid_d(), B = Wi.hi_ball().mid_d();
  const json& pj = field(j, "pieces", "certificate");
  if (!pj.is_array() || pj.empty()) throw BadInput("pieces: must be a non-empty array");
  std::vector<Pc> ps;
  for (size_t i = 0; i < pj.size(); ++i) {
    const std::string w = "pieces[" + std::to_string(i) + "]";
    const json& e = pj[i];
    if (!e.is_array() || e.size() < 4 || !e[2].is_string() || !e[3].is_number_integer()) throw BadInput(w + ": malformed");
    Pc p;
    p.lo = hexd(e[0], w + "[0]");
    p.hi = hexd(e[1], w + "[1]");
    std::string st = e[2].get<std::string>();
    if (st != "verified" && st != "freezes") throw BadInput(w + "[2]: verified or freezes");
    p.freeze = st == "freezes";
    p.round = e[3].get<long>();
    if (!p.freeze) {
      if (e.size() != 8) throw BadInput(w + ": a verified piece needs F_lo, F_hi, D_lo, D_hi");
      p.Flo = hexd(e[4], w + "[4]");
      p.Fhi = hexd(e[5], w + "[5]");
      p.Dlo = hexd(e[6], w + "[6]");
      p.Dhi = hexd(e[7], w + "[7]");
      if (!(p.Flo <= p.Fhi && p.Dlo <= p.Dhi)) throw BadInput(w + ": enclosure ends out of order");
    }
    if (p.round < 0) throw BadInput(w + "[3]: round must be >= 0");
    ps.push_back(p);
  }
  const int n = static_cast<int>(ps.size());
  std::vector<std::string> confirmed;
  auto finish = [&]() {
    check_stated_checks(j, {"pieces", "markov", "monotone", "expansion", "nonempty", "perfect", "measure_zero", "exits_freeze"},
                        confirmed, r);
  };
  // 1-2: tiling, re-proof of every piece, removal rounds
  bool ok = ps.front().lo == A && ps.back().hi == B;
  for (int i = 0; i < n && ok; ++i) {
    ok = ps[static_cast<size_t>(i)].lo < ps[static_cast<size_t>(i)].hi &&
         (i + 1 == n || ps[static_cast<size_t>(i)].hi == ps[static_cast<size_t>(i) + 1].lo) &&
         !(ps[static_cast<size_t>(i)].freeze && ps[static_cast<size_t>(i)].round == 0);
  }
  if (!ok) {
    r.fail("pieces", "", "the pieces do not tile the window in order (or a freezing piece is called a survivor)");
    return finish();
  }
  {
    // the pieces are independent: re-proven in parallel; the first failing piece (in order) is named
    std::vector<std::string> whys(static_cast<size_t>(n));
    std::vector<char> good(static_cast<size_t>(n), 0);
    std::vector<int> evals(static_cast<size_t>(n), 0);
    // runs of up to 64 consecutive stepping pieces share one march and their tile points' steps
    // (step_tiling); a piece it leaves undecided, or whose stated F, D do not contain its enclosures,
    // and every freezing piece, is proven alone (reprove_piece)
    std::vector<std::pair<int, int>> runs;  // [first, last)
    for (int i = 0; i < n;) {
      int j = i + 1;
      if (!ps[static_cast<size_t>(i)].freeze)
        while (j < n && j - i < 64 && !ps[static_cast<size_t>(j)].freeze) ++j;
      runs.push_back({i, j});
      i = j;
    }
    std::vector<char> tiled(static_cast<size_t>(n), 0);
    parallel_for(runs.size(), [&](std::size_t r) {
      const auto [a, b] = runs[r];
      if (!ps[static_cast<size_t>(a)].freeze && b - a > 1) {
        std::vector<double> xs;
        for (int i = a; i < b; ++i) xs.push_back(ps[static_cast<size_t>(i)].lo);
        xs.push_back(ps[static_cast<size_t>(b - 1)].hi);
        std::vector<StepBox> out;
        step_tiling(c, xs, out);
        for (int i = a; i < b; ++i) {
          const Pc& p = ps[static_cast<size_t>(i)];
          const StepBox& sb = out[static_cast<size_t>(i - a)];
          if (sb.status != StepStatus::step) continue;
          Interval F, D;
          arf_set_d(F.lo(), p.Flo);
          arf_set_d(F.hi(), p.Fhi);
          arf_set_d(D.lo(), p.Dlo);
          arf_set_d(D.hi(), p.Dhi);
          if (F.contains(sb.f) && D.contains(sb.df)) good[static_cast<size_t>(i)] = tiled[static_cast<size_t>(i)] = 1;
        }
      }
      for (int i = a; i < b; ++i)
        if (!tiled[static_cast<size_t>(i)]) good[static_cast<size_t>(i)] = reprove_piece(c, ps[static_cast<size_t>(i)], whys[static_cast<size_t>(i)], &evals[static_cast<size_t>(i)]);
    });
    if (debug_enabled()) {
      long tot = 0, split = 0, most = 0;
      long shared = 0;
      for (int e : evals) tot += e, split += e > 1, most = std::max<long>(most, e);
      for (char t : tiled) shared += t;
      std::fprintf(stderr, "  pieces: %ld by shared marches (%zu runs), %ld step proofs for the other %ld (%ld split, at most %ld for one)\n",
                   shared, runs.size(), tot, n - shared, split, most);
    }
    for (int i = 0; i < n; ++i) {
      if (good[static_cast<size_t>(i)]) continue;
      char box[128];
      std::snprintf(box, sizeof box, "[%.17g, %.17g]", ps[static_cast<size_t>(i)].lo, ps[static_cast<size_t>(i)].hi);
      r.fail("pieces", box, whys[static_cast<size_t>(i)]);
      return finish();
    }
  }
  for (int i = 0; i < n; ++i) {
    const Pc& p = ps[static_cast<size_t>(i)];
    if (p.round == 0 || p.freeze) continue;
    auto first = std::lower_bound(ps.begin(), ps.end(), p.Flo, [](const Pc& a, double x) { return a.hi < x; });
    for (auto qi = first; qi != ps.end() && qi->lo <= p.Fhi; ++qi) {
      const Pc& Q = *qi;
      if (Q.round == 0 || Q.round >= p.round) {
        char box[128];
        std::snprintf(box, sizeof box, "[%.17g, %.17g]", p.lo, p.hi);
        r.fail("pieces", box, "removed in round " + std::to_string(p.round) + " but f maps it into a piece of round " +
                                  std::to_string(Q.round));
        return finish();
      }
    }
  }
  confirmed.push_back("pieces");
  r.pass("pieces", std::to_string(n) + " pieces re-proven (own step proof, stated enclosures contain the checker's); every removed piece leaves the window");
  // 2b: where the escapes land. A point of the window that leaves it does so from a verified piece P,
  // into F(P) outside [A, B]; the stated segments must cover hull(F) outside [A, B], and every speed
  // of them must freeze (own follow-and-bisect proof with straddle enclosures at the freezing boundary)
  if (j.contains("exits")) {
    const json& ex = j["exits"];
    if (!ex.is_object()) throw BadInput("exits: must be an object");
    const json& sj = field(ex, "segments", "exits");
    if (!sj.is_array()) throw BadInput("exits.segments: must be an array");
    const int max_steps = static_cast<int>(int_field(ex, "max_steps", "exits", 0, 100000));
    const int min_steps = static_cast<int>(int_field(ex, "min_steps", "exits", 0, 100000));
    std::vector<std::pair<double, double>> segs;
    for (size_t i = 0; i < sj.size(); ++i) {
      const std::string w = "exits.segments[" + std::to_string(i) + "]";
      if (!sj[i].is_array() || sj[i].size() != 2) throw BadInput(w + ": [lo, hi] expected");
      segs.push_back({hexd(sj[i][0], w + "[0]"), hexd(sj[i][1], w + "[1]")});
      if (!(segs.back().first <= segs.back().second)) throw BadInput(w + ": lo > hi");
    }
    double Hlo = std::numeric_limits<double>::infinity(), Hhi = -Hlo;
    for (const Pc& p : ps)
      if (!p.freeze) {
        Hlo = std::min(Hlo, p.Flo);
        Hhi = std::max(Hhi, p.Fhi);
      }
    auto covered = [&](double a, double b) {  // [a, b] inside one stated segment
      for (auto& sg : segs)
        if (sg.first <= a && b <= sg.second) return true;
      return false;
    };
    bool cover = (!(Hlo < A) || covered(Hlo, A)) && (!(Hhi > B) || covered(B, Hhi));
    if (!cover) {
      r.fail("exits_freeze", "", "the stated segments do not cover the images of the window outside it");
    } else if (segs.empty()) {
      confirmed.push_back("exits_freeze");
      r.pass("exits_freeze", "f(W) inside W: no speed leaves the window; every speed outside Lambda freezes in W");
    } else {
      std::vector<Ball> start;
      for (auto& sg : segs) start.push_back(cell_ball(sg.first, sg.second));
      int steps = 0;
      std::string why;
      if (!prove_all_freeze(c, start, max_steps, 1 << 22, min_steps, steps, why)) {
        r.fail("exits_freeze", "", why);
      } else {
        confirmed.push_back("exits_freeze");
        r.pass("exits_freeze", "every speed the escapes reach freezes within " + std::to_string(steps) +
                                   " steps (stated at most " + std::to_string(max_steps) + ", at least " +
                                   std::to_string(min_steps) + "): every speed of the window outside Lambda freezes");
      }
    }
  }
  // 3: components, monotone, Markov edges
  struct Comp {
    int first, last, sign;
  };
  std::vector<Comp> comps;
  bool mono = true, markov = true;
  for (int i = 0; i < n;) {
    if (ps[static_cast<size_t>(i)].round != 0) {
      ++i;
      continue;
    }
    int e = i;
    while (e + 1 < n && ps[static_cast<size_t>(e) + 1].round == 0) ++e;
    bool pos = true, neg = true;
    for (int q = i; q <= e; ++q) {
      pos = pos && ps[static_cast<size_t>(q)].Dlo > 0;
      neg = neg && ps[static_cast<size_t>(q)].Dhi < 0;
    }
    if (!pos && !neg) mono = false;
    if (i == 0 || e == n - 1 || ps[static_cast<size_t>(i) - 1].freeze || ps[static_cast<size_t>(e) + 1].freeze) markov = false;
    comps.push_back({i, e, pos ? 1 : -1});
    i = e + 1;
  }
  const int k = static_cast<int>(comps.size());
  if (!mono) r.fail("monotone", "", "f' of both signs (or containing 0) on a component");
  else {
    confirmed.push_back("monotone");
    r.pass("monotone", std::to_string(k) + " components, f strictly monotone on each");
  }
  if (!markov || !mono || k == 0) {
    r.fail("markov", "", "a component touches the window end, or an end lies in a freezing piece, or no component");
    return finish();
  }
  auto lo_of = [&](int jc) { return ps[static_cast<size_t>(comps[static_cast<size_t>(jc)].first)].lo; };
  auto hi_of = [&](int jc) { return ps[static_cast<size_t>(comps[static_cast<size_t>(jc)].last)].hi; };
  std::vector<std::map<int, std::pair<double, double>>> wts(static_cast<size_t>(k));
  for (int ic = 0; ic < k && markov; ++ic) {
    const Pc& L = ps[static_cast<size_t>(comps[static_cast<size_t>(ic)].first) - 1];
    const Pc& R = ps[static_cast<size_t>(comps[static_cast<size_t>(ic)].last) + 1];
    for (int jc = 0; jc < k; ++jc) {
      auto side = [&](const Pc& E) { return E.Fhi < lo_of(jc) ? -1 : (E.Flo > hi_of(jc) ? 1 : 0); };
      int sa = side(L), sb = side(R);
      if (sa == 0 || sb == 0) {
        markov = false;
        break;
      }
      if (sa != sb) wts[static_cast<size_t>(ic)][jc] = {std::numeric_limits<double>::infinity(), 0.0};
    }
    for (int q = comps[static_cast<size_t>(ic)].first; q <= comps[static_cast<size_t>(ic)].last; ++q) {
      const Pc& p = ps[static_cast<size_t>(q)];
      double dl = comps[static_cast<size_t>(ic)].sign > 0 ? p.Dlo : -p.Dhi, dh = comps[static_cast<size_t>(ic)].sign > 0 ? p.Dhi : -p.Dlo;
      for (auto& kv : wts[static_cast<size_t>(ic)]) {
        if (p.Fhi < lo_of(kv.first) || p.Flo > hi_of(kv.first)) continue;
        kv.second.first = std::min(kv.second.first, dl);
        kv.second.second = std::max(kv.second.second, dh);
      }
    }
    for (auto& kv : wts[static_cast<size_t>(ic)])
      if (!(kv.second.first > 0)) markov = false;
  }
  if (!markov) {
    r.fail("markov", "", "the image of a component end meets a component (not a Markov partition)");
    return finish();
  }
  confirmed.push_back("markov");
  r.pass("markov", std::to_string(k) + " Markov intervals: end images miss every component, f(I_i) contains or misses each I_j");
  // prune, graph G
  std::vector<char> alive(static_cast<size_t>(k), 1);
  for (bool ch = true; ch;) {
    ch = false;
    for (int ic = 0; ic < k; ++ic) {
      if (!alive[static_cast<size_t>(ic)]) continue;
      bool has = false;
      for (auto& kv : wts[static_cast<size_t>(ic)]) has = has || alive[static_cast<size_t>(kv.first)];
      if (!has) {
        alive[static_cast<size_t>(ic)] = 0;
        ch = true;
      }
    }
  }
  std::vector<int> idx(static_cast<size_t>(k), -1);
  int ka = 0;
  for (int ic = 0; ic < k; ++ic)
    if (alive[static_cast<size_t>(ic)]) idx[static_cast<size_t>(ic)] = ka++;
  std::vector<Edge> edges;
  std::vector<std::vector<int>> succ(static_cast<size_t>(ka));
  for (int ic = 0; ic < k; ++ic)
    if (idx[static_cast<size_t>(ic)] >= 0)
      for (auto& kv : wts[static_cast<size_t>(ic)])
        if (idx[static_cast<size_t>(kv.first)] >= 0) {
          edges.push_back({idx[static_cast<size_t>(ic)], idx[static_cast<size_t>(kv.first)], kv.second.first, kv.second.second});
          succ[static_cast<size_t>(idx[static_cast<size_t>(ic)])].push_back(idx[static_cast<size_t>(kv.first)]);
        }
  const json& cl = field(j, "claims", "certificate");
  if (ka == 0) {
    r.fail("nonempty", "", "no component with an infinite path");
    return finish();
  }
  if (int_field(cl, "components", "claims", 0, 1L << 40) != k || int_field(cl, "alive_components", "claims", 0, 1L << 40) != ka ||
      int_field(cl, "edges", "claims", 0, 1L << 40) != static_cast<long>(edges.size()))
    r.fail("claims.components", "", "stated counts differ from the checker's (" + std::to_string(k) + " components, " +
                                        std::to_string(ka) + " alive, " + std::to_string(edges.size()) + " edges)");
  confirmed.push_back("nonempty");
  r.pass("nonempty", std::to_string(ka) + " components with an infinite path, " + std::to_string(edges.size()) + " edges");
  // perfect: no cycle of out-degree-1 vertices (walk the forced successor map)
  bool perfect = true;
  {
    std::vector<int> mark(static_cast<size_t>(ka), 0);
    for (int s = 0; s < ka && perfect; ++s) {
      int v = s, steps = 0;
      while (succ[static_cast<size_t>(v)].size() == 1 && steps <= ka) {
        v = succ[static_cast<size_t>(v)][0];
        ++steps;
      }
      if (steps > ka) perfect = false;  // ka + 1 forced steps: a forced cycle
    }
  }
  int nc = 0;
  components(succ, nc);
  const bool irreducible = nc == 1;
  if (bool_field(cl, "irreducible", "claims") && !irreducible) r.fail("claims.irreducible", "", "the checker's graph is reducible");
  if (perfect) {
    confirmed.push_back("perfect");
    r.pass("perfect", "no cycle of single-successor components: the path space has no isolated point");
  } else {
    r.fail("perfect", "", "a cycle of single-successor components");
  }
  // expansion at the stated n
  const long en = int_field(cl, "expansion_n", "claims", 1, 64);
  Ball lam_claim = hex_ball(field(cl, "expansion_lambda", "claims"), "claims.expansion_lambda");
  {
    std::vector<Ball> m(static_cast<size_t>(ka), Ball(1));
    for (long t = 0; t < en; ++t) {
      std::vector<Ball> nm(static_cast<size_t>(ka));
      std::vector<char> set(static_cast<size_t>(ka), 0);
      for (auto& e : edges) {
        Ball v = Ball::exact_d(e.r) * m[static_cast<size_t>(e.to)];
        if (!set[static_cast<size_t>(e.from)] || lt(v, nm[static_cast<size_t>(e.from)])) nm[static_cast<size_t>(e.from)] = v;
        else if (!le(nm[static_cast<size_t>(e.from)], v)) nm[static_cast<size_t>(e.from)] = union_of(nm[static_cast<size_t>(e.from)], v);
        set[static_cast<size_t>(e.from)] = 1;
      }
      m = nm;
    }
    bool ex = gt(lam_claim, Ball(1));
    for (auto& x : m) ex = ex && le(lam_claim, x);
    if (ex) {
      confirmed.push_back("expansion");
      r.pass("expansion", "|(f^" + std::to_string(en) + ")'| >= " + lam_claim.str(8) + " > 1 along every path");
    } else {
      r.fail("expansion", "", "min over paths of prod r is not >= the stated lambda > 1");
    }
  }
  // thermodynamic claims
  Interval dim = interval_of(field(cl, "dimension", "claims"), "claims.dimension");
  Interval kap = interval_of(field(cl, "kappa", "claims"), "claims.kappa");
  Interval ent = interval_of(field(cl, "log_entropy", "claims"), "claims.log_entropy");
  auto r1 = cw_ratios(ka, edges, Ball(1), true);
  if (rho_below(r1, Ball(1), true)) {
    confirmed.push_back("measure_zero");
    r.pass("measure_zero", "rho(M_r(1)) < 1: the n-step survivors have measure <= C rho^n, Leb(Lambda) = 0");
  } else {
    r.fail("measure_zero", "", "rho(M_r(1)) < 1 not confirmed");
  }
  bool dim_ok = true;
  if (lt(dim.hi_ball(), Ball(1))) dim_ok = rho_below(cw_ratios(ka, edges, dim.hi_ball(), true), Ball(1), true);
  if (gt(dim.lo_ball(), Ball(0))) dim_ok = dim_ok && rho_above(cw_ratios(ka, edges, dim.lo_ball(), false), Ball(1));
  if (dim_ok) r.pass("claims.dimension", "dim_H Lambda in " + dim.str() + " (rho(M_r(s_hi)) < 1, rho(M_R(s_lo)) >= 1)");
  else r.fail("claims.dimension", dim.str(), "not confirmed");
  bool kap_ok = rho_below(r1, exp_ball(-kap.lo_ball()), false) &&
                rho_above(cw_ratios(ka, edges, Ball(1), false), exp_ball(-kap.hi_ball()));
  if (kap_ok) r.pass("claims.kappa", "escape rate in " + kap.str());
  else r.fail("claims.kappa", kap.str(), "not confirmed");
  auto r0 = cw_ratios(ka, edges, Ball(0), true);
  if (rho_below(r0, exp_ball(ent.hi_ball()), false) && rho_above(r0, exp_ball(ent.lo_ball())))
    r.pass("claims.log_entropy", "log rho(A) in " + ent.str());
  else r.fail("claims.log_entropy", ent.str(), "not confirmed");
  finish();
}

}  // namespace fogcheck
