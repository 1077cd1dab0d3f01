// checker/src/fate.cpp -- the checker's own window-fate tiling (fate.hpp), built on its own model
// (step_box, step_jet, straddle_box of model.cpp).
#include "fate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "ball.hpp"

namespace fogcheck {

StepBox step_over_box(const Params& q, const Consts& cb, const Ball& W) {
  if (!boxed_params(q)) return step_box(cb, W, true, false, false);
  StepProof sb = prove_step(cb, W, 30.0, false);
  StepBox out;
  out.status = sb.status;
  out.why = sb.why;
  if (sb.status != StepStatus::step) return out;
  const Params qc = box_centre(q);
  StepBox sc = step_box(make_consts(qc), W, true, false, false);
  if (sc.status != StepStatus::step) {  // cannot happen (the centre is in the box); the direct form
    out.f = cb.cos_th * sb.omT;
    return out;
  }
  Ball f = sc.f + param_mv_terms(q, qc, cb, W, sb).f;
  Ball direct = cb.cos_th * sb.omT, t;
  out.f = intersect(f, direct, t) ? t : f;
  return out;
}

bool window_fate(const Params& q, double wlo, double whi, const std::vector<Seg>& seeds, bool freeze_ok, int n0, int& steps,
                 std::string& why, bool curve, bool halve_all, bool tile_gaps, int target) {
  const Consts c = make_consts(q);
  std::map<double, std::pair<double, int>> S;  // proven pieces of the window (disjoint up to shared ends)
  // depth of the cover of [L, H] by the seeds and S, or -1 if not covered. `in`: the point reach
  // itself is covered already (then an interval need only cover (reach, next]); seeds may have open
  // ends (a seed (-inf, W.lo) does not contain W.lo).
  auto covered = [&](double L, double H) -> int {
    double reach = L;
    bool in = false;
    int d = 0;
    for (;;) {
      double next = reach;
      bool next_open = false, found = false;
      int dn = 0;
      auto consider = [&](double lo, double hi, bool lo_open, bool hi_open, int depth) {
        const bool ok_lo = in ? lo <= reach : (lo < reach || (lo == reach && !lo_open));
        const bool ok_hi = in ? hi > reach : (hi > reach || (hi == reach && !hi_open));
        if (!ok_lo || !ok_hi) return;
        if (!found || hi > next || (hi == next && next_open && !hi_open)) {
          next = hi;
          next_open = hi_open;
          dn = depth;
          found = true;
        }
      };
      for (auto& sd : seeds) consider(sd.lo, sd.hi, sd.lo_open, sd.hi_open, sd.depth);
      auto it = S.upper_bound(reach);
      if (it != S.begin()) {
        --it;
        consider(it->first, it->second.first, false, false, it->second.second);
      }
      if (!found) return -1;
      d = std::max(d, dn);
      if (next > H || (next == H && !next_open)) return d;
      reach = next;  // progress: next > reach, or the point reach itself is now covered
      in = !next_open;
    }
  };
  struct Pc {
    double a, b;
    bool done = false, img = false, straddle = false, curve = false;
    std::vector<std::pair<double, double>> f;  // img: every stepping point of P lands in their union
    double flo = 0, fhi = 0;                    // img: the hull of f
    int fdepth = 0;                             // a freezing piece: 1; a seeded one: the seeds' depth
    bool seeded = false;                        // inside the seeds
    int st = -1;                                // joined: its steps
  };
  std::vector<Pc> open;  // every piece of the tiling, joined (done) or open
  const double min_w = (whi - wlo) * 0x1p-32;
  auto set_images = [](Pc& p, std::vector<std::pair<double, double>> f) {
    p.img = true;
    p.f = std::move(f);
    p.flo = p.f.front().first;
    p.fhi = p.f.back().second;
    for (auto& y : p.f) p.flo = std::min(p.flo, y.first), p.fhi = std::max(p.fhi, y.second);
  };
  auto prepare = [&](Pc& p, bool with_curve = false) -> bool {  // false: a failure (why set)
    const int sd = covered(p.a, p.b);
    if (sd >= 0) {  // inside the seeds: the fate is known
      p.seeded = true;
      p.fdepth = sd;
      return true;
    }
    Ball W = cell_ball(p.a, p.b);
    StepBox s = step_over_box(q, c, W);
    if (s.status == StepStatus::freeze) {
      if (!freeze_ok) {
        why = "the step from " + W.str(17) + " freezes";
        return false;
      }
      p.fdepth = 1;
      return true;
    }
    // near the freezing boundary the step is undecided, or its image is wide (|f'| grows like
    // e^{kT}): there the crossing curve encloses the images (a union, narrow in w). It says
    // "freezes or steps into", so only where freezing is an allowed fate.
    const bool wide = s.status == StepStatus::step && 2 * s.f.rad_d() > std::max(1.5 * (p.b - p.a), 1e-3);
    if ((curve || with_curve) && freeze_ok && (s.status != StepStatus::step || wide)) {
      CrossingImages ci = crossing_images(c, W);
      if (debug_enabled())
        std::fprintf(stderr, "    curve [%.17g, %.17g]: %s, %ld cells, %zu pieces%s\n", p.a, p.b, ci.ok ? "ok" : "failed", ci.cells, ci.f.size(),
                     ci.ok ? "" : (": " + ci.why).c_str());
      if (ci.ok) {
        if (ci.f.empty()) {
          p.fdepth = 1;
          return true;
        }
        std::vector<std::pair<double, double>> f;
        for (auto [lo, hi] : ci.f) {
          if (s.status == StepStatus::step) lo = std::max(lo, s.f.lo_d()), hi = std::min(hi, s.f.hi_d());
          if (lo <= hi) f.push_back({lo, hi});
        }
        if (!f.empty()) {
          p.curve = true;
          set_images(p, std::move(f));
          return true;
        }
      }
    }
    if (s.status == StepStatus::step) {
      set_images(p, {{s.f.lo_d(), s.f.hi_d()}});
      return true;
    }
    if (freeze_ok && p.b - p.a < 2e-5) {
      StraddleBox sb = straddle_box(c, W);
      if (sb.ok) {
        if (sb.all_freeze) p.fdepth = 1;
        else {
          p.straddle = true;
          set_images(p, {{sb.f.lo_d(), sb.f.hi_d()}});
        }
      }
    }
    return true;
  };
  // The start tiling: n0 pieces over the part of the window the seeds leave uncovered (the gaps
  // between the seeds' closures, each tiled evenly, by its share of the uncovered length; at least
  // one piece each). The seeds' own parts need no pieces: `covered` counts them.
  std::vector<std::pair<double, double>> gaps;
  {
    std::vector<std::pair<double, double>> sd;
    for (auto& g : seeds)
      if (g.hi > wlo && g.lo < whi) sd.push_back({std::max(g.lo, wlo), std::min(g.hi, whi)});
    std::sort(sd.begin(), sd.end());
    double at = wlo;
    for (auto& g : sd) {
      if (g.first > at) gaps.push_back({at, g.first});
      at = std::max(at, g.second);
    }
    if (at < whi) gaps.push_back({at, whi});
    if (!tile_gaps) gaps = {{wlo, whi}};
  }
  double uncovered = 0;
  for (auto& g : gaps) uncovered += g.second - g.first;
  for (auto& g : gaps) {
    const int n = std::max(1, int(std::lround(n0 * (g.second - g.first) / uncovered)));
    for (int i = 0; i < n; ++i) {
      Pc p;
      p.a = i == 0 ? g.first : g.first + (g.second - g.first) * i / n;
      p.b = i + 1 == n ? g.second : g.first + (g.second - g.first) * (i + 1) / n;
      if (!prepare(p)) return false;
      open.push_back(p);
    }
  }
  steps = 0;
  long total = long(open.size());
  int best = -1, refinements = 0, stale = 0;  // best: the count of the last complete tiling
  // The walk-back from the pieces over the target: a joined piece's steps are 1 + the largest
  // steps of the pieces its images meet; those attaining it are its critical pieces. Along such
  // chains the count gains about one step per piece crossed where a piece (or its image) is not
  // small against its drift |mid f(P) - mid P|: its image then reaches into the next, deeper,
  // piece. Those pieces are halved, the rest keep their images.
  auto critical_splits = [&]() {
    std::map<double, size_t> at;  // joined piece start -> index
    for (size_t i = 0; i < open.size(); ++i)
      if (open[i].done) at[open[i].a] = i;
    std::vector<char> seen(open.size(), 0), split(open.size(), 0);
    std::vector<size_t> stack;
    for (size_t i = 0; i < open.size(); ++i)
      if (open[i].done && open[i].st > target) stack.push_back(i), seen[i] = 1;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      const Pc& p = open[i];
      if (!p.img || p.seeded) continue;
      const double h = p.b - p.a, drift = std::abs(0.5 * (p.flo + p.fhi) - 0.5 * (p.a + p.b));
      if (p.straddle && freeze_ok) split[i] = 2;  // its stepping points' images by the crossing curve
      else if (!p.straddle && !(p.curve && h < 2e-5) && std::max(h, p.fhi - p.flo) > 0.25 * drift && h > 2 * min_w) split[i] = 1;
      for (auto& y : p.f) {
        auto it = at.upper_bound(y.first);
        if (it != at.begin()) --it;
        for (; it != at.end() && it->first <= y.second; ++it) {
          const Pc& r = open[it->second];
          if (r.b < y.first || r.st != p.st - 1 || seen[it->second]) continue;
          seen[it->second] = 1;
          stack.push_back(it->second);
        }
      }
    }
    return split;
  };
  // P's two halves, prepared, onto `tiles` (false: a failure, why set)
  auto halve = [&](const Pc& p, std::vector<Pc>& tiles) {
    const double m = 0.5 * (p.a + p.b);
    Pc l, r;
    l.a = p.a;
    l.b = m;
    r.a = m;
    r.b = p.b;
    if (!prepare(l) || !prepare(r)) return false;
    tiles.push_back(l);
    tiles.push_back(r);
    return true;
  };
  for (int round = 0;; ++round) {
    bool changed = true;
    for (int pass = 0; changed; ++pass) {
      changed = false;
      const size_t n = open.size();
      for (size_t k = 0; k < n; ++k) {
        Pc& p = open[pass % 2 ? n - 1 - k : k];
        if (p.done) continue;
        int st = -1;  // the steps within which every point of P has the fate
        if (p.seeded) st = p.fdepth;
        else if (p.fdepth) st = 1;
        else if (p.img) {
          int d = 0;
          for (auto& y : p.f) {
            const int cd = covered(y.first, y.second);
            if (cd < 0) {
              d = -1;
              break;
            }
            d = std::max(d, cd);
          }
          if (d >= 0) st = 1 + d;
        }
        if (st < 0) continue;
        p.done = true;
        p.st = st;
        changed = true;
        S[p.a] = {p.b, st};
        steps = std::max(steps, st);
      }
    }
    // a failure after a complete tiling (in its refinement) leaves that tiling's count standing
    auto fail = [&](std::string w) {
      if (best < 0) {
        why = std::move(w);
        return false;
      }
      if (debug_enabled()) std::fprintf(stderr, "  window_fate: refinement stopped (%s); the count %d of the last complete tiling stands\n", w.c_str(), best);
      steps = best;
      return true;
    };
    std::vector<Pc> next;
    for (auto& p : open)
      if (!p.done) next.push_back(p);
    if (next.empty()) {
      if (best < 0 || steps < best) stale = 0;
      else ++stale;
      if (best < 0 || steps < best) best = steps;
      if (target < 0 || best <= target || stale >= 2 || refinements >= 16) {
        steps = best;
        return true;
      }
      const std::vector<char> split = critical_splits();
      const long n_split = long(split.size()) - std::count(split.begin(), split.end(), 0);
      if (debug_enabled()) std::fprintf(stderr, "  window_fate: complete tiling, %d steps (best %d, stale %d), %ld to split\n", steps, best, stale, n_split);
      if (n_split == 0 || total + n_split > 4000) {
        steps = best;
        return true;
      }
      ++refinements;
      S.clear();  // (before the halves are prepared: the seeds alone decide which are seeded)
      std::vector<Pc> tiles;
      for (size_t i = 0; i < open.size(); ++i) {
        Pc p = open[i];
        p.done = false;
        p.st = -1;
        if (!split[i]) {
          tiles.push_back(p);
          continue;
        }
        if (split[i] == 2) {
          Pc c;
          c.a = p.a;
          c.b = p.b;
          if (!prepare(c, true)) return fail(why);
          tiles.push_back(c);
          continue;
        }
        if (!halve(p, tiles)) return fail(why);
        ++total;
      }
      if (debug_enabled())
        std::fprintf(stderr, "  window_fate refinement %d: %d steps over the target %d; %ld critical pieces halved (%zu pieces)\n", refinements,
                     steps, target, n_split, tiles.size());
      open.swap(tiles);
      steps = 0;
      continue;
    }
    if (debug_enabled()) {
      std::fprintf(stderr, "  window_fate round %d: %zu open of %ld; first [%.17g, %.17g] %s [%.17g, %.17g]\n", round, next.size(), total,
                   next[0].a, next[0].b, next[0].img ? (next[0].curve ? "curve" : "image") : "undecided", next[0].flo, next[0].fhi);
    }
    for (auto& p : next)
      if (p.img && !p.straddle && !p.curve && p.a <= p.flo && p.fhi <= p.b && covered(p.a, p.b) < 0) {
        // every point of P steps (verified) and f(P) lies inside P: by Brouwer f has a fixed point in
        // P, a speed that walks forever inside P, never freezing and never entering the seeds
        char buf[256];
        std::snprintf(buf, sizeof buf, "refuted: every w of [%.17g, %.17g] steps and f maps it into itself ([%.17g, %.17g]): a fixed point "
                      "there walks forever (Brouwer), neither freezing nor entering J", p.a, p.b, p.flo, p.fhi);
        return fail(buf);
      }
    for (auto& p : next)
      if (p.straddle && p.flo <= p.b && p.fhi >= p.a) {
        // straddle_box encloses the stepping points' images by the hull of its crossing cells, which
        // does not shrink with the piece: an image meeting its own piece cannot be resolved by halving
        char buf[256];
        std::snprintf(buf, sizeof buf, "w in [%.17g, %.17g] straddles the freezing boundary and the enclosure [%.17g, %.17g] of its stepping "
                      "points' images meets the piece itself (not resolvable by halving)", p.a, p.b, p.flo, p.fhi);
        return fail(buf);
      }
    // Which pieces to halve: the undecided ones when there are any (every image reaching them is
    // blocked); else the blocking ones: an image wider than 1.5 times its piece (halving narrows
    // it), or an image that meets its own piece (a slow drift f(w) ~ w: only a split frees it); a
    // crossing-curve piece below 2e-5 is not counted (its image width comes from the lingering
    // time, not from its width). Without such pieces, or with halve_all, every open piece is halved.
    auto undecided = [](const Pc& p) { return !p.img && !p.fdepth && !p.seeded; };
    auto blocking = [](const Pc& p) {
      if (p.curve && p.b - p.a < 2e-5) return false;
      if (p.fhi - p.flo > 1.5 * (p.b - p.a)) return true;
      for (auto& y : p.f)
        if (y.first < p.b && y.second > p.a) return true;
      return false;
    };
    const bool any_undecided = !halve_all && std::any_of(next.begin(), next.end(), undecided);
    const bool any_blocking = !halve_all && !any_undecided && std::any_of(next.begin(), next.end(), blocking);
    std::vector<Pc> tiles;
    for (auto& p : open) {
      if (p.done || (any_undecided && !undecided(p)) || (any_blocking && !blocking(p))) {
        tiles.push_back(p);
        continue;
      }
      const double m = 0.5 * (p.a + p.b);
      // a cap on the pieces: the certificates' windows need a few hundred; a window holding a slow
      // orbit would be halved without end
      if (!(p.b - p.a > min_w) || !(m > p.a && m < p.b) || ++total > 4000)
        return fail("no fate proven for w in [" + std::to_string(p.a) + ", " + std::to_string(p.b) + "] (" +
                    (p.img ? "image [" + std::to_string(p.flo) + ", " + std::to_string(p.fhi) + "] not covered" : std::string("step undecided")) + ")");
      if (!halve(p, tiles)) return fail(why);
    }
    open.swap(tiles);
  }
}

bool fate_within(const Params& q, double wlo, double whi, const std::vector<Seg>& seeds, bool freeze_ok, int max_steps,
                 std::string& why, bool curve) {
  int steps = 0;
  // With the crossing curve, halving only the blocking pieces is cheapest; halving every open piece
  // gives finer tilings and so usually lower counts; finer start tilings lower them further. Each
  // start tiling over the seeds' gaps first (finer where the fates are decided), then over the
  // whole window (the two counts differ either way).
  struct Try {
    int n0;
    bool all, gaps;
  };
  std::vector<Try> tries{{64, true, true}, {64, true, false}, {256, true, true}, {256, true, false}, {1024, true, true}, {1024, true, false}};
  if (curve) tries.insert(tries.begin(), {{64, false, true}, {64, false, false}});
  int best = -1;
  for (const Try& t : tries) {
    if (!window_fate(q, wlo, whi, seeds, freeze_ok, t.n0, steps, why, curve, t.all, t.gaps, max_steps)) return false;
    if (debug_enabled())
      std::fprintf(stderr, "  fate_within: start tiling %d%s%s: %d steps (stated %d)\n", t.n0, t.all ? "" : " (blocking)",
                   t.gaps ? " over the gaps" : " over the window", steps, max_steps);
    if (steps <= max_steps) return true;
    best = best < 0 ? steps : std::min(best, steps);
  }
  steps = best;
  why = "the checker needs " + std::to_string(steps) + " steps, more than the stated " + std::to_string(max_steps) +
        " (start tilings of 64, 256 and 1024 pieces, over the seeds' gaps and over the whole window)";
  return false;
}

}  // namespace fogcheck
