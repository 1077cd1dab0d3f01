// prove-regions -- certified parameter regions: the (tau_l, tau_r) plane of Fig. 14 (phi = -pi/2)
// or the phi axis of Fig. 9, tiled into parameter boxes, each classified by what is PROVEN for
// every parameter in the box (interval arithmetic, fog_rigorous):
//   (a) freezes       the walk from w0 freezes (prove_freeze over the box);
//   (b) attracting_pP an attracting period-P orbit (Krawczyk over the parameter box, |multiplier| < 1);
//       orbit_pP      a period-P orbit whose stability is not proven;
//   (c) period3       a period-3 orbit exists (tau plane: roots of f^3(x) = x at the centre as candidates);
//   (d) entropy       h_top >= log(2)/n by a 2-horseshoe of f^n (prove_horseshoe over the box);
//   undecided         none of the above (the reason is recorded).
// A box may carry several facts (separate columns); `class` is one label for plotting, in the
// priority freezes > attracting_pP > entropy > period3 > orbit_pP > undecided.
// Candidates (periods, orbit points, horseshoe intervals) are double-precision GUESSES at the box
// centre (proofs/common/guess_search.hpp); the interval proofs accept or reject them.
//
// Tiling: a coarse grid (--coarse NxM, or N on the phi axis); each coarse cell is refined by
// bisection (quadtree in the plane) up to --max-depth while the box is undecided or the
// numerical class at a child centre differs from the box's (a rule local to the coarse cell, so
// a cell's rows are a pure function of its index). Parallel over coarse cells (--threads),
// shardable (--shard i/N: cells i, i+N, ...; join with --merge), resumable (--checkpoint, atomic),
// progress with ETA on stderr; under mpirun/srun, a dynamic master/worker distribution of the
// coarse cells over the MPI ranks (common/cell_scheduler.hpp), same CSV. Output CSV written
// atomically; summary on stdout.
// Exit: 0 run completed (undecided boxes are a result, not a failure); 2 bad input; 1 internal error.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "common/cell_scheduler.hpp"
#include "common/guess_search.hpp"
#include "common/ip_flags.hpp"
#include "fog/io.hpp"
#include "fog/rigorous/cascade.hpp"

namespace {

using namespace fog;
using namespace fog::rigorous;
using fog::proofs::DStep;

// ---------------------------------------------------------------------------------------------
// configuration

struct Config {
  bool tau_plane = true;
  double a_lo = 0, a_hi = 8, b_lo = 20, b_hi = 60;  ///< tau plane: tau_l (a) x tau_r (b); phi axis: phi (a)
  long na = 16, nb = 16;                              ///< coarse grid (nb = 1 on the phi axis)
  int max_depth = 3;
  int p3_depth = 0;      ///< extra depth for boxes whose centre attractor is period 3 and p3 is not yet proven
  int chaos_depth = 0;   ///< extra depth for boxes whose centre is chaotic and positive entropy is not yet proven
  int undecided_depth = 0;  ///< extra depth for any undecided box (near the boundaries of the proven classes)
  double w0 = -0.4;
  double win_lo = -0.8, win_hi = -0.1;  ///< the low-speed window W (rad/s)
  int seeds = 16;                       ///< double seeds across W for the attractor probe
  bool window_classes = false;          ///< try window_freezes / no_survivor (--window-classes; costly)
  int fate_steps = 60;                  ///< window classes: every speed freezes/leaves within this many steps
  long fate_pieces = 300;               ///< step evaluations allowed for one window-fate proof
  std::vector<int> periods{1, 2, 3, 4, 6};
  bool period3 = true;   ///< try to prove a period-3 orbit exists (tau plane default)
  bool chaos = true;     ///< horseshoe search where the centre is numerically chaotic
  int transient = 300;   ///< double steps before the period test
  bool timing = true;    ///< seconds column (off: 0, for byte-identical reruns)
  long shard_i = 0, shard_n = 1;
};

struct Box {
  double a_lo, a_hi, b_lo, b_hi;
  double ac() const { return 0.5 * a_lo + 0.5 * a_hi; }
  double bc() const { return 0.5 * b_lo + 0.5 * b_hi; }
};

ParamBox param_box(const Config& cfg, const Box& b) {
  ParamBox pb;
  if (cfg.tau_plane) {
    pb.tau_l = ParamBounds{b.a_lo, b.a_hi};
    pb.tau_r = ParamBounds{b.b_lo, b.b_hi};
  } else {
    pb.phi = ParamBounds{b.a_lo, b.a_hi};
  }
  return pb;
}

/// Double constants at the box centre (guesses only).
IPConstants<double> centre_constants(const IPParams& P, const Config& cfg, const Box& b) {
  IPRaw<double> r = ip_raw<double>(P);
  if (cfg.tau_plane) {
    r.tau_l = b.ac();
    r.tau_r = b.bc();
  } else {
    r.phi = b.ac();
  }
  return ip_constants(r);
}

// ---------------------------------------------------------------------------------------------
// numerical (untrusted) probes at a parameter point

DStep dstep_fast(const IPConstants<double>& c, double w) { return proofs::dstep(c, w, 30.0, 0.02); }

/// A periodic attractor seen in the window at the box centre (its points rotated to the smallest).
struct Attr {
  int period = 0;
  std::vector<double> orbit;
};

struct Probe {
  std::string label;  ///< the predicted class: "pQ" (attractor of least period Q in W, smallest Q),
                      ///< "chaos", "freeze" (every seed freezes), "leave" (every seed freezes or leaves W)
  std::vector<Attr> attractors;  ///< periodic attractors in W (distinct, smallest period first)
  bool chaotic = false;          ///< a seed wanders in W without freezing, leaving or settling
  double chaos_lo = 0, chaos_hi = 0;  ///< the range of the chaotic seeds' tails
  bool any_left = false;
  Attr fast;  ///< a periodic attractor faster than the window, reached by a seed that left it
  bool w0_freeze = false;
  int w0_freeze_steps = 0;
  std::vector<std::vector<double>> p3;  ///< period-3 candidates (f^3(x) = x, least period 3)
};

std::vector<std::vector<double>> period3_candidates(const IPConstants<double>& c) {
  const int n = 110;
  const double lo = -1.2, hi = -0.1;
  auto g = [&](double x, double& out, std::vector<double>* pts) {
    double y = x;
    for (int k = 0; k < 3; ++k) {
      if (pts) pts->push_back(y);
      DStep s = dstep_fast(c, y);
      if (!s.ok) return false;
      y = s.f;
    }
    out = y - x;
    return true;
  };
  std::vector<std::vector<double>> found;
  double prev_x = 0, prev_g = 0;
  bool prev_ok = false;
  for (int i = 0; i <= n; ++i) {
    double x = lo + (hi - lo) * i / n, gx = 0;
    bool ok = g(x, gx, nullptr);
    if (ok && prev_ok && (gx > 0) != (prev_g > 0)) {
      double a = prev_x, b = x, ga = prev_g;
      bool good = true;
      for (int k = 0; k < 50 && b - a > 1e-13; ++k) {
        double m = 0.5 * (a + b), gm = 0;
        if (!g(m, gm, nullptr)) {
          good = false;
          break;
        }
        if ((gm > 0) == (ga > 0)) {
          a = m;
          ga = gm;
        } else {
          b = m;
        }
      }
      std::vector<double> pts;
      double gr = 0;
      if (good && g(0.5 * (a + b), gr, &pts) && std::fabs(pts[1] - pts[0]) > 1e-6 && std::fabs(gr) < 1e-8) {
        std::rotate(pts.begin(), std::min_element(pts.begin(), pts.end()), pts.end());
        bool dup = false;
        for (const auto& f : found) dup = dup || std::fabs(f[0] - pts[0]) < 1e-7;
        if (!dup) found.push_back(pts);
      }
    }
    prev_ok = ok;
    prev_x = x;
    prev_g = gx;
  }
  return found;
}

/// Seeds across the window (and w0): each walk freezes, leaves the window, settles on a periodic
/// attractor in it, or wanders (chaotic).
Probe probe(const IPConstants<double>& c, const Config& cfg) {
  Probe pr;
  const int tail = 64;
  std::vector<double> seeds;
  for (int i = 0; i < cfg.seeds; ++i) seeds.push_back(cfg.win_lo + (cfg.win_hi - cfg.win_lo) * (i + 0.5) / cfg.seeds);
  int frozen = 0;
  bool have_chaos = false;
  for (double s0 : seeds) {
    std::vector<double> w{s0};
    bool gone = false;
    for (int i = 0; i < cfg.transient + tail; ++i) {
      DStep s = dstep_fast(c, w.back());
      if (!s.ok) {
        ++frozen;
        gone = true;
        break;
      }
      if (s.f < cfg.win_lo || s.f > cfg.win_hi) {
        pr.any_left = true;
        gone = true;
        if (pr.fast.period == 0 && s.f < cfg.win_lo) {  // follow it: a fast walking attractor?
          std::vector<double> v{s.f};
          bool ok = true;
          for (int j = 0; j < cfg.transient + tail && ok; ++j) {
            DStep u = dstep_fast(c, v.back());
            ok = u.ok && u.f < cfg.win_lo;
            if (ok) v.push_back(u.f);
          }
          if (ok) {
            const std::size_t M = v.size() - 1;
            for (int q = 1; q <= 16 && pr.fast.period == 0; ++q) {
              bool same = true;
              for (int k = 0; k < 2 * q && same; ++k) same = std::fabs(v[M - k] - v[M - k - q]) < 1e-6 * std::max(1.0, -v[M]);
              if (same) {
                pr.fast.period = q;
                pr.fast.orbit.assign(v.end() - q, v.end());
                std::rotate(pr.fast.orbit.begin(), std::min_element(pr.fast.orbit.begin(), pr.fast.orbit.end()), pr.fast.orbit.end());
              }
            }
          }
        }
        break;
      }
      w.push_back(s.f);
    }
    if (gone) continue;
    const std::size_t N = w.size() - 1;
    int period = 0;
    for (int q = 1; q <= 16 && period == 0; ++q) {
      bool same = true;
      for (int k = 0; k < 2 * q && same; ++k) same = std::fabs(w[N - k] - w[N - k - q]) < 1e-6;
      if (same) period = q;
    }
    if (period > 0) {
      std::vector<double> orb(w.end() - period, w.end());
      std::rotate(orb.begin(), std::min_element(orb.begin(), orb.end()), orb.end());
      bool dup = false;
      for (const Attr& a : pr.attractors) dup = dup || (a.period == period && std::fabs(a.orbit[0] - orb[0]) < 1e-5);
      if (!dup) pr.attractors.push_back({period, orb});
    } else {
      const double lo = *std::min_element(w.end() - tail, w.end()), hi = *std::max_element(w.end() - tail, w.end());
      pr.chaos_lo = have_chaos ? std::min(pr.chaos_lo, lo) : lo;
      pr.chaos_hi = have_chaos ? std::max(pr.chaos_hi, hi) : hi;
      have_chaos = pr.chaotic = true;
    }
  }
  std::stable_sort(pr.attractors.begin(), pr.attractors.end(), [](const Attr& x, const Attr& y) { return x.period < y.period; });
  if (!pr.attractors.empty()) pr.label = "p" + std::to_string(pr.attractors[0].period);
  else if (pr.chaotic) pr.label = "chaos";
  else if (!pr.any_left) pr.label = "freeze";
  else pr.label = "leave";
  // the walk from w0 (the extra, non-robust column)
  double w = cfg.w0;
  for (int i = 0; i < cfg.transient; ++i) {
    DStep s = dstep_fast(c, w);
    if (!s.ok) {
      pr.w0_freeze = true;
      pr.w0_freeze_steps = i;
      break;
    }
    w = s.f;
  }
  if (cfg.period3) pr.p3 = period3_candidates(c);
  return pr;
}

/// 2-horseshoe search for f^n on [a, b] (a chaotic attractor's range, or the whole window for a
/// transient-chaos repeller): a grid of points, those that freeze are dropped.
bool find_horseshoe(const IPConstants<double>& c, double a, double b, int n_max, int grid, HorseshoeCandidate& best) {
  if (!(b > a)) return false;
  std::vector<double> u(grid), F(grid);
  std::vector<char> ok(grid, 1);
  for (int i = 0; i < grid; ++i) u[i] = F[i] = a + (b - a) * i / (grid - 1);
  double best_margin = 0;
  for (int n = 1; n <= n_max; ++n) {
    for (int i = 0; i < grid; ++i) {
      if (!ok[i]) continue;
      DStep r = F[i] < 0 ? dstep_fast(c, F[i]) : DStep{};
      if (!r.ok) ok[i] = 0;
      else F[i] = r.f;
    }
    const double tol = 2e-5;
    for (int variant = 0; variant < 2; ++variant) {
      for (int i = 0; i < grid; ++i) {
        if (!ok[i]) continue;
        int jbest = -1;
        double ext = variant == 0 ? -1e9 : 1e9;
        for (int k = i + 1; k < grid; ++k) {
          if (!ok[k]) break;
          if (jbest >= 0 && jbest + 1 < k) {
            int j2 = jbest + 1;
            double m1, m2, m3;
            if (variant == 0) {
              m1 = u[i] - F[i];
              m3 = u[i] - F[k];
              m2 = std::min(ext, F[j2]) - u[k];
            } else {
              m1 = F[i] - u[k];
              m3 = F[k] - u[k];
              m2 = u[i] - std::max(ext, F[j2]);
            }
            double m = std::min(m1, std::min(m2, m3));
            if (m > tol && m > best_margin) {
              best_margin = m;
              best.n = n;
              best.high = variant == 1;
              best.u1 = u[i];
              best.u3 = u[k];
              best.u2m = u[jbest];
              best.u2p = u[j2];
            }
          }
          if (variant == 0 ? F[k] > ext : F[k] < ext) {
            ext = F[k];
            jbest = k;
          }
        }
      }
    }
    if (best_margin > 0) return true;  // smallest n: the best entropy bound
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// the certified classification of one box

struct BoxResult {
  std::string cls = "undecided";
  int window_steps = 0;  ///< window_freezes / no_survivor: within this many steps
  double freeze_from = 0;  ///< window classes: [freeze_from, 0) proven frozen in one step (monotone-freeze lemma); 0: not used
  int attr_period = 0;
  IntervalD mult{0};
  std::vector<IntervalD> orbit;                ///< tight enclosures of the attracting orbit
  std::vector<std::pair<double, double>> band; ///< its trapping band
  double entropy = 0;
  int entropy_n = 0;
  HorseshoeCandidate horseshoe;
  bool w0_freezes = false;
  int w0_freeze_steps = 0;
  bool period3 = false, period3_attracting = false;
  IntervalD mult3{0};
  std::vector<IntervalD> orbit3;
  std::string reason;
  double seconds = 0;
};

std::string clean(std::string s) {
  for (char& ch : s)
    if (ch == '"' || ch == '\n' || ch == '\r' || ch == ',') ch = ch == ',' ? ';' : ' ';
  if (s.size() > 240) s = s.substr(0, 237) + "...";
  return s;
}

BoxResult classify(const IPParams& P, const Config& cfg, const Box& box, const Probe& pr) {
  auto t0 = std::chrono::steady_clock::now();
  BoxResult r;
  const ParamBox pb = param_box(cfg, box);
  OrbitOptions ko;
  ko.params = pb;
  std::vector<std::string> why;
  auto orbit_proof = [&](const std::vector<double>& x) {
    std::vector<IntervalD> xg;
    for (double v : x) xg.push_back(IntervalD(v));
    return prove_periodic_orbit<IntervalD>(P, xg, ko);
  };
  const std::pair<double, double> window{cfg.win_lo, cfg.win_hi};
  // (1) an attracting periodic orbit in the window with a trapping band
  for (const Attr& at : pr.attractors) {
    if (!r.band.empty()) break;
    // the candidate is the least period q, or else the smallest multiple p = m q listed in
    // --periods, the orbit traversed m times (the engine then proves the orbit but refuses the
    // minimal period p: every proper divisor of p is tested, so a period-2 orbit never becomes
    // "attracting_p6")
    int cand = 0;
    for (int p : cfg.periods)
      if (p % at.period == 0 && (cand == 0 || p < cand)) cand = p;
    if (cand == 0) {
      why.push_back("period " + std::to_string(at.period) + " detected; neither it nor a multiple in --periods");
      continue;
    }
    std::vector<double> guess;
    for (int i = 0; i < cand; ++i) guess.push_back(at.orbit[static_cast<std::size_t>(i % at.period)]);
    PeriodicOrbitProof<IntervalD> po = orbit_proof(guess);
    if (!(po.status == ProofStatus::verified && po.minimal_period_proven())) {
      why.push_back("period-" + std::to_string(cand) + ": " +
                    (po.status == ProofStatus::verified ? "minimal period not proven: " + po.period_reason : po.reason));
      continue;
    }
    if (po.period == 3 && !r.period3) {
      r.period3 = true;
      r.period3_attracting = po.attracting();
      r.mult3 = po.multiplier;
      r.orbit3 = po.x;
    }
    if (!po.attracting()) {
      why.push_back("period-" + std::to_string(cand) + " orbit proven, stability not (multiplier " + IV<IntervalD>::str(po.multiplier) + ")");
      continue;
    }
    // The class says where the ORBIT lies (inside W); its band is a trapping interval with no
    // freeze and may reach past W's ends (a fixed point near W.lo has a band straddling it).
    bool inside = true;
    for (const IntervalD& x : po.x) inside = inside && x.lower() >= cfg.win_lo && x.upper() <= cfg.win_hi;
    if (!inside) {
      why.push_back("period-" + std::to_string(cand) + " attracting; the orbit is not inside the window");
      continue;
    }
    TrappingBand tb = prove_trapping_band(P, pb, po.x, trapping_band_radii(po.x, 1.0), ko.step);
    if (tb.status != ProofStatus::verified) {
      why.push_back("period-" + std::to_string(cand) + " attracting; band: " + tb.reason);
      continue;
    }
    r.attr_period = po.period;
    r.mult = po.multiplier;
    r.orbit = po.x;
    r.band = tb.J;
  }
  if (!r.band.empty()) r.cls = "attracting_p" + std::to_string(r.attr_period);
  // (2) positive entropy: a horseshoe of f^n in the window (on a chaotic attractor's range, or on
  //     the whole window when the probe sees no attractor: a transient-chaos repeller)
  auto try_horseshoe = [&](double a, double b) {
    HorseshoeCandidate h;
    if (!find_horseshoe(centre_constants(P, cfg, box), a, b, 12, 400, h)) {
      why.push_back("no horseshoe candidate of f^n (n <= 12) at the centre");
      return;
    }
    HorseshoeProof hp = prove_horseshoe(P, h, pb, 2048, ko.step);
    if (hp.status == ProofStatus::verified) {
      r.entropy = hp.entropy_lower;
      r.entropy_n = h.n;
      r.horseshoe = h;
    } else {
      why.push_back("horseshoe: " + hp.reason);
    }
  };
  if (r.cls == "undecided" && cfg.chaos && pr.chaotic) {
    try_horseshoe(std::max(cfg.win_lo, pr.chaos_lo), std::min(cfg.win_hi, pr.chaos_hi));
    if (r.entropy_n > 0) r.cls = "entropy";
  }
  // (3) a fast walking attractor (faster than the window) with a trapping band (tried before the
  //     window classes: where it is proven, the costly window proof is skipped)
  if (r.cls == "undecided" && pr.fast.period > 0) {
    int cand = 0;
    for (int p : cfg.periods)
      if (p % pr.fast.period == 0 && (cand == 0 || p < cand)) cand = p;
    if (cand > 0) {
      std::vector<double> guess;
      for (int i = 0; i < cand; ++i) guess.push_back(pr.fast.orbit[static_cast<std::size_t>(i % pr.fast.period)]);
      PeriodicOrbitProof<IntervalD> po = orbit_proof(guess);
      if (po.status == ProofStatus::verified && po.minimal_period_proven() && po.attracting()) {
        // band radius relative to the speed (fast orbits reach hundreds of rad/s)
        const double sc = std::max(1.0, std::fabs(IV<IntervalD>::mid(po.x[0]).lower()));
        TrappingBand tb = prove_trapping_band(P, pb, po.x, trapping_band_radii(po.x, sc), ko.step);
        // as for the slow attractors: the orbit lies below W, its band may reach into W
        bool outside = tb.status == ProofStatus::verified;
        for (const IntervalD& x : po.x) outside = outside && x.upper() < cfg.win_lo;
        if (outside) {
          r.cls = "fast_walking";
          r.attr_period = po.period;
          r.mult = po.multiplier;
          r.orbit = po.x;
          r.band = tb.J;
        } else {
          why.push_back("fast period-" + std::to_string(cand) + ": " + (tb.status == ProofStatus::verified ? "the orbit is not below the window" : "band: " + tb.reason));
        }
      } else {
        why.push_back("fast period-" + std::to_string(cand) + ": " + (po.status == ProofStatus::verified ? "not proven attracting/minimal" : po.reason));
      }
    }
  }
  // (4) every speed of the window freezes (or leaves it) within n steps
  if (r.cls == "undecided" && cfg.window_classes && pr.attractors.empty() && !pr.chaotic) {
    std::vector<std::pair<double, double>> start;
    const int n0 = 32;
    for (int i = 0; i < n0; ++i)
      start.push_back({i == 0 ? cfg.win_lo : cfg.win_lo + (cfg.win_hi - cfg.win_lo) * i / n0,
                       i == n0 - 1 ? cfg.win_hi : cfg.win_lo + (cfg.win_hi - cfg.win_lo) * (i + 1) / n0});
    WalkFate wf = prove_walk_fate(P, pb, start, &window, cfg.fate_steps, cfg.fate_pieces, ko.step);
    if (wf.status == ProofStatus::verified) {
      r.cls = wf.all_freeze ? "window_freezes" : "no_survivor";
      r.window_steps = wf.max_steps;
      r.freeze_from = wf.freeze_from;
    } else {
      why.push_back("window: " + wf.reason);
      if (cfg.chaos) {
        try_horseshoe(cfg.win_lo, cfg.win_hi);
        if (r.entropy_n > 0) r.cls = "entropy";
      }
    }
  }
  // extra, not robust: the walk from w0 freezes
  if (pr.w0_freeze) {
    FreezeProof fp = prove_freeze(P, pb, cfg.w0, pr.w0_freeze_steps + 12, ko.step);
    if (fp.status == ProofStatus::verified) {
      r.w0_freezes = true;
      r.w0_freeze_steps = fp.steps;
    }
  }
  // extra (Fig. 14): a period-3 orbit exists (any of the candidates)
  if (cfg.period3 && !r.period3) {
    for (const auto& x : pr.p3) {
      PeriodicOrbitProof<IntervalD> po = orbit_proof(x);
      if (po.status == ProofStatus::verified && po.minimal_period_proven()) {
        if (!r.period3 || (po.attracting() && !r.period3_attracting)) {
          r.period3 = true;
          r.period3_attracting = po.attracting();
          r.mult3 = po.multiplier;
          r.orbit3 = po.x;
        }
        if (r.period3_attracting) break;
      }
    }
  }
  {  // what could not be proven (for a decided box: the candidates that failed before its class)
    std::string s;
    for (const auto& w : why) s += (s.empty() ? "" : " | ") + w;
    r.reason = clean(s.empty() && r.cls == "undecided" ? "no candidate" : s);
  }
  r.seconds = cfg.timing ? std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() : 0.0;
  return r;
}

// ---------------------------------------------------------------------------------------------
// CSV

std::string columns(const Config& cfg) {
  std::string s = "cell,depth,";
  s += cfg.tau_plane ? "tau_l_lo,tau_l_hi,tau_r_lo,tau_r_hi," : "phi_lo,phi_hi,";
  s += "class,window_steps,attr_period,multiplier_lo,multiplier_hi,orbit,band,entropy_lower,entropy_n,horseshoe,"
       "w0_freezes,w0_freeze_steps,period3,period3_attracting,period3_multiplier_lo,period3_multiplier_hi,period3_orbit,numeric,";
  s += cfg.tau_plane ? "tau_l_lo_hex,tau_l_hi_hex,tau_r_lo_hex,tau_r_hi_hex," : "phi_lo_hex,phi_hi_hex,";
  s += "undecided_path,seconds,reason,freeze_from_hex\n";
  return s;
}

std::string hex_list(const std::vector<IntervalD>& x) {
  std::string s;
  for (const IntervalD& v : x) s += (s.empty() ? "" : ";") + hex(v.lower()) + ":" + hex(v.upper());
  return s;
}

std::string row(const Config& cfg, long cell, int depth, const Box& b, const Probe& pr, const BoxResult& r,
                const std::string& path) {
  std::ostringstream o;
  o << cell << ',' << depth << ',' << fmt_double(b.a_lo) << ',' << fmt_double(b.a_hi) << ',';
  if (cfg.tau_plane) o << fmt_double(b.b_lo) << ',' << fmt_double(b.b_hi) << ',';
  o << r.cls << ',' << r.window_steps << ',' << r.attr_period << ',';
  if (r.attr_period > 0) o << hex(r.mult.lower()) << ',' << hex(r.mult.upper()) << ',';
  else o << ",,";
  o << hex_list(r.orbit) << ',';
  for (std::size_t i = 0; i < r.band.size(); ++i) o << (i ? ";" : "") << hex(r.band[i].first) << ':' << hex(r.band[i].second);
  o << ',';
  if (r.entropy_n > 0)
    o << hex(r.entropy) << ',' << r.entropy_n << ',' << r.horseshoe.n << ';' << (r.horseshoe.high ? "high" : "low") << ';'
      << hex(r.horseshoe.u1) << ';' << hex(r.horseshoe.u2m) << ';' << hex(r.horseshoe.u2p) << ';' << hex(r.horseshoe.u3) << ',';
  else o << ",0,,";
  o << int(r.w0_freezes) << ',' << r.w0_freeze_steps << ',' << int(r.period3) << ',' << int(r.period3_attracting) << ',';
  if (r.period3) o << hex(r.mult3.lower()) << ',' << hex(r.mult3.upper()) << ',';
  else o << ",,";
  o << hex_list(r.orbit3) << ',' << pr.label << ',' << hex(b.a_lo) << ',' << hex(b.a_hi) << ',';
  if (cfg.tau_plane) o << hex(b.b_lo) << ',' << hex(b.b_hi) << ',';
  char sec[32];
  std::snprintf(sec, sizeof sec, "%.4f", r.seconds);
  o << path << ',' << sec << ",\"" << r.reason << "\",";
  if (r.freeze_from < 0) o << hex(r.freeze_from);
  o << "\n";
  return o.str();
}

/// The rows of one coarse cell (a pure function of the cell index and the configuration).
/// `path`: one character per ancestor (depth 0 .. depth-1), 'u' if it was undecided, 'd' if not
/// (so that the undecided fraction at every refinement depth can be read off the leaves).
void refine(const IPParams& P, const Config& cfg, long cell, int depth, const Box& b, const Probe& pr, std::string& out,
            long& boxes, const std::string& path = "") {
  BoxResult r = classify(P, cfg, b, pr);
  ++boxes;
  // period-3 proofs need small boxes (measured: tau_l width ~1e-3 near (5, 35)): the stable
  // period-3 band gets --p3-depth extra levels
  const bool want_p3 = cfg.period3 && !r.period3 && !pr.p3.empty() && pr.label == "p3";
  const bool want_h = cfg.chaos && pr.chaotic && (r.cls == "undecided" || r.cls == "fast_walking");
  const bool want_u = r.cls == "undecided";
  if (depth < cfg.max_depth || (want_p3 && depth < cfg.max_depth + cfg.p3_depth) ||
      (want_h && depth < cfg.max_depth + cfg.chaos_depth) || (want_u && depth < cfg.max_depth + cfg.undecided_depth)) {
    std::vector<Box> kids;
    kids.reserve(4);
    const double am = b.ac(), bm = b.bc();
    if (cfg.tau_plane) {
      kids.push_back({b.a_lo, am, b.b_lo, bm});
      kids.push_back({b.a_lo, am, bm, b.b_hi});
      kids.push_back({am, b.a_hi, b.b_lo, bm});
      kids.push_back({am, b.a_hi, bm, b.b_hi});
    } else {
      kids.push_back({b.a_lo, am, 0, 0});
      kids.push_back({am, b.a_hi, 0, 0});
    }
    std::vector<Probe> kp;
    bool split = depth >= cfg.max_depth || r.cls == "undecided";
    for (const Box& k : kids) {
      kp.push_back(probe(centre_constants(P, cfg, k), cfg));
      split = split || kp.back().label != pr.label;
    }
    if (split) {
      const std::string kid_path = path + (r.cls == "undecided" ? "u" : "d");
      for (std::size_t i = 0; i < kids.size(); ++i) refine(P, cfg, cell, depth + 1, kids[i], kp[i], out, boxes, kid_path);
      return;
    }
  }
  out += row(cfg, cell, depth, b, pr, r, path);
}

Box coarse_box(const Config& cfg, long cell) {
  long i = cell / cfg.nb, j = cell % cfg.nb;
  auto at = [](double lo, double hi, long k, long n) { return k == 0 ? lo : (k == n ? hi : lo + (hi - lo) * double(k) / double(n)); };
  Box b{at(cfg.a_lo, cfg.a_hi, i, cfg.na), at(cfg.a_lo, cfg.a_hi, i + 1, cfg.na), 0, 0};
  if (cfg.tau_plane) {
    b.b_lo = at(cfg.b_lo, cfg.b_hi, j, cfg.nb);
    b.b_hi = at(cfg.b_lo, cfg.b_hi, j + 1, cfg.nb);
  }
  return b;
}

// ---------------------------------------------------------------------------------------------
// merge, summary (the checkpoint: common/cell_scheduler.hpp)

std::vector<std::string> split_csv_simple(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool q = false;
  for (char ch : line) {
    if (ch == '"') q = !q;
    else if (ch == ',' && !q) {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  f.push_back(cur);
  return f;
}

/// The undecided fraction against the refinement depth, `undecided_fraction=<x>`, then the boxes
/// and area fraction per class, from CSV rows.
void print_summary(const std::string& cols, const std::string& rows, double total_area, bool tau_plane) {
  std::vector<std::string> names = split_csv_simple(cols.substr(0, cols.size() - 1));
  auto idx = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  std::size_t ic = idx("class"), ia = tau_plane ? idx("tau_l_lo") : idx("phi_lo"), p3 = idx("period3"),
              iw = idx("w0_freezes"), ip = idx("undecided_path"), idp = idx("depth");
  std::map<std::string, std::pair<long, double>> by;
  long n3 = 0, nw = 0;
  double a3 = 0, aw = 0;
  std::vector<double> und_at;  // undecided area had the refinement stopped at depth d
  std::vector<std::tuple<int, std::string, bool, double>> leaves;
  std::istringstream in(rows);
  std::string line;
  long n = 0;
  int dmax = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f = split_csv_simple(line);
    double area = std::stod(f[ia + 1]) - std::stod(f[ia]);
    if (tau_plane) area *= std::stod(f[ia + 3]) - std::stod(f[ia + 2]);
    by[f[ic]].first += 1;
    by[f[ic]].second += area;
    if (f[p3] == "1") {
      ++n3;
      a3 += area;
    }
    if (f[iw] == "1") {
      ++nw;
      aw += area;
    }
    const int d = std::stoi(f[idp]);
    dmax = std::max(dmax, d);
    leaves.emplace_back(d, f[ip], f[ic] == "undecided", area);
    ++n;
  }
  std::printf("undecided fraction against the refinement depth (had the refinement stopped there):\n");
  std::printf("%-6s %12s\n", "depth", "undecided");
  double last = 0;
  for (int d = 0; d <= dmax; ++d) {
    double u = 0;
    for (const auto& [dl, path, und, area] : leaves)
      if (dl <= d ? und : (static_cast<int>(path.size()) > d && path[static_cast<std::size_t>(d)] == 'u')) u += area;
    last = u / total_area;
    std::printf("%-6d %11.4f%%\n", d, 100.0 * last);
  }
  std::printf("undecided_fraction=%.6f\n", last);
  std::printf("%-18s %8s %10s\n", "class", "boxes", "area");
  for (const auto& [k, v] : by) std::printf("%-18s %8ld %9.4f%%\n", k.c_str(), v.first, 100.0 * v.second / total_area);
  std::printf("%-18s %8ld %9.4f%%   (period-3 orbit proven, any class)\n", "period3_exists", n3, 100.0 * a3 / total_area);
  std::printf("%-18s %8ld %9.4f%%   (walk from w0 freezes: not a robust class)\n", "w0_freezes", nw, 100.0 * aw / total_area);
  std::printf("%-18s %8ld\n", "total", n);
}

}  // namespace

int main(int argc, char** argv) {
  proofs::cell_run_init(argc, argv);  // MPI when started by mpirun / srun (common/cell_scheduler.hpp)
  CLI::App app{"prove-regions: certified parameter regions of the (tau_l, tau_r) plane (Fig. 14) or the phi axis (Fig. 9)"};
  IPParams P;
  proofs::add_ip_flags(app, P);
  Config cfg;
  std::string plane = "tau", coarse, out, checkpoint, shard = "0/1", periods = "1,2,3,4,6";
  std::optional<Value> w0v, lo_a, hi_a, lo_b, hi_b;
  int threads = 0, max_depth = -1;
  bool quick = false, quiet = false, no_timing = false, no_period3 = false, no_chaos = false, merge = false;
  std::vector<std::string> merge_inputs;
  app.add_option("--plane", plane, "tau: the (tau_l, tau_r) plane at P.phi; phi: the phi axis at P.tau_l, P.tau_r")
      ->check(CLI::IsMember({"tau", "phi"}))
      ->capture_default_str();
  proofs::add_optional_value_flag(app, "--tau-l-lo", lo_a, "tau plane: tau_l range start (default 0)");
  proofs::add_optional_value_flag(app, "--tau-l-hi", hi_a, "tau plane: tau_l range end (default 8)");
  proofs::add_optional_value_flag(app, "--tau-r-lo", lo_b, "tau plane: tau_r range start (default 20)");
  proofs::add_optional_value_flag(app, "--tau-r-hi", hi_b, "tau plane: tau_r range end (default 60)");
  std::optional<Value> phi_lo, phi_hi;
  proofs::add_optional_value_flag(app, "--phi-lo", phi_lo, "phi axis: range start (default -2pi; box ends are doubles)");
  proofs::add_optional_value_flag(app, "--phi-hi", phi_hi, "phi axis: range end (default 0)");
  std::optional<Value> win_lo_v, win_hi_v;
  proofs::add_optional_value_flag(app, "--window-lo", win_lo_v, "low-speed window W: lower end, rad/s (default -0.8)");
  proofs::add_optional_value_flag(app, "--window-hi", win_hi_v, "low-speed window W: upper end, rad/s (default -0.1)");
  app.add_option("--seeds", cfg.seeds, "double seeds across W for the attractor probe, 1..1000")->capture_default_str();
  bool window_on = false, window_off = false;
  app.add_flag("--window-classes", window_on,
               "try the classes window_freezes / no_survivor (every speed of W freezes / freezes or leaves) where the "
               "centre sees no attractor and no chaos (off by default: a failed window proof costs seconds of CPU)");
  app.add_flag("--no-window-classes", window_off, "do not try the window classes");
  app.add_option("--fate-steps", cfg.fate_steps, "window classes: steps within which every speed of W must freeze or leave, 1..1000")
      ->capture_default_str();
  app.add_option("--fate-pieces", cfg.fate_pieces, "step evaluations allowed per window-fate proof, 10..10000000")->capture_default_str();
  proofs::add_optional_value_flag(app, "--w0", w0v, "initial velocity of the walk (default -0.4 tau plane, -0.433 phi axis)");
  app.add_option("--coarse", coarse, "coarse grid NxM (tau plane, default 16x16) or N (phi axis, default 256)");
  app.add_option("--max-depth", max_depth, "bisection depth of the adaptive refinement in 0..10 (default 2 tau, 3 phi)");
  int p3_depth = -1, chaos_depth = -1, undecided_depth = -1;
  app.add_option("--undecided-depth", undecided_depth, "extra bisection depth (0..10) for any box still undecided (the "
                 "boundaries between the proven classes; default 0)");
  app.add_option("--chaos-depth", chaos_depth, "extra bisection depth (0..10) where the centre is numerically chaotic and "
                 "no horseshoe is proven yet (default 0 tau, 3 phi)");
  app.add_option("--p3-depth", p3_depth, "extra bisection depth (0..10) where the centre attractor has period 3 and no "
                 "period-3 orbit is proven yet (default 5 tau, 0 phi)");
  app.add_option("--periods", periods, "periods whose attracting orbits are proven, comma list in 1..16 (a detected least period q not listed is tried as its smallest listed multiple; the minimal period is then refused, never claimed)")->capture_default_str();
  app.add_flag("--no-period3", no_period3, "do not try to prove period-3 orbits besides the attractor");
  app.add_flag("--no-chaos", no_chaos, "no horseshoe search");
  app.add_option("--transient", cfg.transient, "double steps from w0 before the period test, 10..100000")->capture_default_str();
  app.add_option("--out", out, "output CSV (default regions_<plane>.csv; '-' = stdout)");
  app.add_option("--threads", threads, "threads per process (0 = all cores; under mpirun/srun with N > 1 ranks, 0 = 1 thread "
                 "per rank: rank 0 hands out the coarse cells, computes some itself, and alone writes the output and the "
                 "checkpoint)")->capture_default_str();
  app.add_option("--shard", shard, "compute shard i/N only: coarse cells i, i+N, ...")->capture_default_str();
  app.add_option("--checkpoint", checkpoint, "checkpoint path (default <out>.ckpt; 'none' disables)");
  double ckpt_every = 2.0;
  app.add_option("--checkpoint-every", ckpt_every, "seconds between checkpoints, in [0.05, 3600]")->capture_default_str();
  app.add_flag("--quick", quick, "tiny grid for tests (tau 4x4 / phi 16, depth 1)");
  app.add_flag("--no-timing", no_timing, "write 0 in the seconds column (byte-identical reruns)");
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  app.add_flag("--merge", merge, "merge shard CSV files (positional) into --out and print the summary");
  app.add_option("inputs", merge_inputs, "shard files for --merge");
  auto body = [&]() -> int {
    P.validate();
    if (P.clock != ForcingClock::per_step)
      throw ParamError("clock", "per_step (the step map restarts the forcing clock at heel strike)", to_string(P.clock));
    cfg.tau_plane = plane == "tau";
    auto need = [](bool ok, const char* name, const std::string& range, const std::string& got) {
      if (!ok) throw ParamError(name, range, got);
    };
    if (merge) {
      need(!merge_inputs.empty(), "inputs", "at least one shard file", "none");
      need(!out.empty(), "out", "an output path", "none");
    } else {
      need(merge_inputs.empty(), "inputs", "positional files only with --merge", merge_inputs.empty() ? "" : merge_inputs[0]);
    }
    if (cfg.tau_plane) {
      cfg.a_lo = lo_a ? lo_a->approx() : 0;
      cfg.a_hi = hi_a ? hi_a->approx() : 8;
      cfg.b_lo = lo_b ? lo_b->approx() : 20;
      cfg.b_hi = hi_b ? hi_b->approx() : 60;
      need(cfg.a_lo >= 0 && cfg.a_lo < cfg.a_hi && cfg.a_hi <= 1e6, "tau-l-lo/tau-l-hi", "0 <= lo < hi <= 1e6",
           fmt_double(cfg.a_lo) + ".." + fmt_double(cfg.a_hi));
      need(cfg.b_lo >= 0 && cfg.b_lo < cfg.b_hi && cfg.b_hi <= 1e6, "tau-r-lo/tau-r-hi", "0 <= lo < hi <= 1e6",
           fmt_double(cfg.b_lo) + ".." + fmt_double(cfg.b_hi));
      need(!phi_lo && !phi_hi, "phi-lo/phi-hi", "only with --plane phi", "given");
    } else {
      cfg.a_lo = phi_lo ? phi_lo->approx() : Value("-2pi").approx();
      cfg.a_hi = phi_hi ? phi_hi->approx() : 0;
      need(cfg.a_lo < cfg.a_hi && cfg.a_lo >= -100 && cfg.a_hi <= 100, "phi-lo/phi-hi", "-100 <= lo < hi <= 100",
           fmt_double(cfg.a_lo) + ".." + fmt_double(cfg.a_hi));
      need(!lo_a && !hi_a && !lo_b && !hi_b, "tau-l-lo/...", "only with --plane tau", "given");
      cfg.b_lo = cfg.b_hi = 0;
      cfg.period3 = false;
    }
    if (no_period3) cfg.period3 = false;
    need(!(window_on && window_off), "window-classes", "either --window-classes or --no-window-classes", "both");
    cfg.window_classes = window_on && !window_off;
    cfg.chaos = !no_chaos;
    cfg.timing = !no_timing;
    cfg.w0 = w0v ? w0v->approx() : (cfg.tau_plane ? -0.4 : -0.433);
    need(std::isfinite(cfg.w0) && cfg.w0 < 0 && cfg.w0 >= -10, "w0", "[-10, 0)", fmt_double(cfg.w0));
    cfg.win_lo = win_lo_v ? win_lo_v->approx() : -0.8;
    cfg.win_hi = win_hi_v ? win_hi_v->approx() : -0.1;
    need(std::isfinite(cfg.win_lo) && std::isfinite(cfg.win_hi) && cfg.win_lo >= -100 && cfg.win_lo < cfg.win_hi && cfg.win_hi < 0,
         "window-lo/window-hi", "-100 <= lo < hi < 0", fmt_double(cfg.win_lo) + ".." + fmt_double(cfg.win_hi));
    need(cfg.seeds >= 1 && cfg.seeds <= 1000, "seeds", "1..1000", std::to_string(cfg.seeds));
    need(cfg.fate_steps >= 1 && cfg.fate_steps <= 1000, "fate-steps", "1..1000", std::to_string(cfg.fate_steps));
    need(cfg.fate_pieces >= 10 && cfg.fate_pieces <= 10000000, "fate-pieces", "10..10000000", std::to_string(cfg.fate_pieces));
    need(cfg.transient >= 10 && cfg.transient <= 100000, "transient", "10..100000", std::to_string(cfg.transient));
    need(ckpt_every >= 0.05 && ckpt_every <= 3600, "checkpoint-every", "[0.05, 3600] s", fmt_double(ckpt_every));
    need(threads >= 0 && threads <= 1024, "threads", "0..1024 (0 = all cores)", std::to_string(threads));
    // periods
    cfg.periods.clear();
    {
      std::istringstream ps(periods);
      std::string tok;
      while (std::getline(ps, tok, ',')) {
        char* end = nullptr;
        long v = std::strtol(tok.c_str(), &end, 10);
        need(!tok.empty() && end && *end == '\0' && v >= 1 && v <= 16, "periods", "comma list of integers in 1..16", periods);
        cfg.periods.push_back(static_cast<int>(v));
      }
      need(!cfg.periods.empty(), "periods", "comma list of integers in 1..16", periods);
    }
    // coarse grid and depth
    if (quick) {
      cfg.na = cfg.tau_plane ? 4 : 16;
      cfg.nb = cfg.tau_plane ? 4 : 1;
      cfg.max_depth = 1;
    } else {
      cfg.na = cfg.tau_plane ? 16 : 256;
      cfg.nb = cfg.tau_plane ? 16 : 1;
      cfg.max_depth = cfg.tau_plane ? 2 : 3;
      cfg.p3_depth = cfg.tau_plane ? 5 : 0;
      cfg.chaos_depth = cfg.tau_plane ? 0 : 3;
    }
    if (!coarse.empty()) {
      long n = 0, m = 1;
      char x = 0, extra = 0;
      int got = std::sscanf(coarse.c_str(), "%ld%c%ld%c", &n, &x, &m, &extra);
      bool ok = cfg.tau_plane ? (got == 3 && (x == 'x' || x == 'X')) : got == 1;
      need(ok && n >= 1 && n <= 4096 && m >= 1 && m <= 4096, "coarse",
           cfg.tau_plane ? "NxM with 1 <= N, M <= 4096" : "N in 1..4096", coarse);
      cfg.na = n;
      cfg.nb = cfg.tau_plane ? m : 1;
    }
    if (max_depth >= 0 || app.count("--max-depth")) {
      need(max_depth >= 0 && max_depth <= 10, "max-depth", "0..10", std::to_string(max_depth));
      cfg.max_depth = max_depth;
    }
    if (chaos_depth != -1 || app.count("--chaos-depth")) {
      need(chaos_depth >= 0 && chaos_depth <= 10, "chaos-depth", "0..10", std::to_string(chaos_depth));
      cfg.chaos_depth = chaos_depth;
    }
    if (undecided_depth != -1 || app.count("--undecided-depth")) {
      need(undecided_depth >= 0 && undecided_depth <= 10, "undecided-depth", "0..10", std::to_string(undecided_depth));
      cfg.undecided_depth = undecided_depth;
    }
    if (p3_depth != -1 || app.count("--p3-depth")) {
      need(p3_depth >= 0 && p3_depth <= 10, "p3-depth", "0..10", std::to_string(p3_depth));
      cfg.p3_depth = p3_depth;
    }
    {
      long i = -1, n = 0;
      char slash = 0, extra = 0;
      int got = std::sscanf(shard.c_str(), "%ld%c%ld%c", &i, &slash, &n, &extra);
      need(got == 3 && slash == '/' && n >= 1 && n <= 1000000 && i >= 0 && i < n, "shard", "i/N with 0 <= i < N <= 1e6",
           shard);
      cfg.shard_i = i;
      cfg.shard_n = n;
    }
    // ---- header (every parameter) ----
    ParamList pl = param_list(P);
    for (auto& kv : pl) {
      if (cfg.tau_plane && (kv.first == "tau_l" || kv.first == "tau_r")) kv.second = "swept (boxes)";
      if (!cfg.tau_plane && kv.first == "phi") kv.second = "swept (boxes)";
    }
    pl.push_back({"plane", cfg.tau_plane ? "tau" : "phi"});
    if (cfg.tau_plane) {
      pl.push_back({"tau_l_range", fmt_double(cfg.a_lo) + ":" + fmt_double(cfg.a_hi)});
      pl.push_back({"tau_r_range", fmt_double(cfg.b_lo) + ":" + fmt_double(cfg.b_hi)});
    } else {
      pl.push_back({"phi_range", fmt_double(cfg.a_lo) + ":" + fmt_double(cfg.a_hi) + " (double box ends, exact)"});
    }
    pl.push_back({"coarse", std::to_string(cfg.na) + (cfg.tau_plane ? "x" + std::to_string(cfg.nb) : "")});
    pl.push_back({"max_depth", std::to_string(cfg.max_depth)});
    pl.push_back({"p3_depth", std::to_string(cfg.p3_depth)});
    pl.push_back({"chaos_depth", std::to_string(cfg.chaos_depth)});
    pl.push_back({"undecided_depth", std::to_string(cfg.undecided_depth)});
    pl.push_back({"w0", fmt_double(cfg.w0)});
    pl.push_back({"w0_use", "the w0_freezes column only (the walk from w0 freezes: not a robust class)"});
    pl.push_back({"window", fmt_double(cfg.win_lo) + ":" + fmt_double(cfg.win_hi) + " (the low-speed window W, rad/s; double ends, exact)"});
    pl.push_back({"seeds", std::to_string(cfg.seeds)});
    pl.push_back({"window_classes", cfg.window_classes ? "on" : "off"});
    pl.push_back({"fate_steps", std::to_string(cfg.fate_steps)});
    pl.push_back({"fate_pieces", std::to_string(cfg.fate_pieces)});
    pl.push_back({"classes", "attracting_pP (attracting period-P orbit in W with a proven trapping band) > entropy (horseshoe of "
                             "f^n in W) > fast_walking (an attracting orbit faster than W with a proven trapping band; the fate of "
                             "W not proven) > window_freezes (every speed of W freezes within window_steps; freeze_from_hex: "
                             "[freeze_from, 0) frozen by the monotone-freeze lemma) > no_survivor (every speed of W freezes or "
                             "leaves W within window_steps) > undecided"});
    pl.push_back({"periods", periods});
    pl.push_back({"period3_search", cfg.period3 ? "on (f^3(x) = x roots on [-1.2, -0.1], 111 points)" : "off"});
    pl.push_back({"horseshoe_search", cfg.chaos ? "on (f^n, n <= 12, 400 points)" : "off"});
    pl.push_back({"transient", std::to_string(cfg.transient)});
    pl.push_back({"claims", "each row: proven (outward-rounded interval arithmetic) for EVERY parameter in the box"});
    const std::string header = csv_param_header("prove-regions", pl);
    const std::string cols = columns(cfg);
    const double total_area = (cfg.a_hi - cfg.a_lo) * (cfg.tau_plane ? (cfg.b_hi - cfg.b_lo) : 1.0);

    if (merge) {
      if (!proofs::cell_run_root()) return 0;  // under MPI: rank 0 merges
      // ---- merge shard files ----
      std::map<long, std::string> seen;
      long count = -1;
      std::string common, body_cols;
      std::vector<std::pair<long, std::string>> all;  // (cell, row)
      for (const auto& f : merge_inputs) {
        std::string t = proofs::read_file(f);
        if (t.empty()) throw std::invalid_argument("inputs: cannot read " + f + " (or empty)");
        std::istringstream in(t);
        std::string line, hdr;
        long si = -1, sn = -1;
        bool cols_seen = false;
        std::string colline;
        while (std::getline(in, line)) {
          if (!cols_seen && line.rfind("# shard = ", 0) == 0) {
            if (std::sscanf(line.c_str(), "# shard = %ld/%ld", &si, &sn) != 2) throw std::invalid_argument("inputs: bad shard line in " + f);
            continue;
          }
          if (!cols_seen && !line.empty() && line[0] == '#') {
            hdr += line + "\n";
            continue;
          }
          if (!cols_seen) {
            cols_seen = true;
            colline = line + "\n";
            continue;
          }
          if (line.empty()) continue;
          all.push_back({std::stol(line.substr(0, line.find(','))), line + "\n"});
        }
        if (si < 0) { si = 0; sn = 1; }
        if (count < 0) {
          count = sn;
          common = hdr;
          body_cols = colline;
        } else if (sn != count || hdr != common || colline != body_cols) {
          throw std::invalid_argument("inputs: " + f + " is from another run (header or shard count differs)");
        }
        if (seen.count(si)) throw std::invalid_argument("inputs: shard " + std::to_string(si) + " given twice");
        seen[si] = f;
      }
      for (long i = 0; i < count; ++i)
        if (!seen.count(i)) throw std::invalid_argument("inputs: shard " + std::to_string(i) + "/" + std::to_string(count) + " missing");
      std::stable_sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      std::string rows;
      for (const auto& r : all) rows += r.second;
      if (out == "-") std::fwrite((common + body_cols + rows).data(), 1, common.size() + body_cols.size() + rows.size(), stdout);
      else write_file_atomic(out, common + body_cols + rows);
      // summary (the area from the merged header's own ranges is not parsed: recompute from rows)
      double area = 0;
      {
        std::vector<std::string> names = split_csv_simple(body_cols.substr(0, body_cols.size() - 1));
        bool tau = std::find(names.begin(), names.end(), "tau_l_lo") != names.end();
        std::size_t ia = static_cast<std::size_t>(std::find(names.begin(), names.end(), tau ? "tau_l_lo" : "phi_lo") - names.begin());
        for (const auto& r : all) {
          std::vector<std::string> fl = split_csv_simple(r.second.substr(0, r.second.size() - 1));
          double a = std::stod(fl[ia + 1]) - std::stod(fl[ia]);
          if (tau) a *= std::stod(fl[ia + 3]) - std::stod(fl[ia + 2]);
          area += a;
        }
        std::printf("prove-regions --merge: %zu shard files, %zu boxes -> %s\n", merge_inputs.size(), all.size(), out.c_str());
        if (out != "-") print_summary(body_cols, rows, area, tau);
      }
      return 0;
    }

    // ---- the run ----
    if (out.empty()) out = std::string("regions_") + (cfg.tau_plane ? "tau" : "phi") +
                           (cfg.shard_n > 1 ? ".shard" + std::to_string(cfg.shard_i) : "") + ".csv";
    std::string shard_line = cfg.shard_n > 1 ? "# shard = " + std::to_string(cfg.shard_i) + "/" + std::to_string(cfg.shard_n) + "\n" : "";
    if (checkpoint.empty()) checkpoint = out == "-" ? "none" : out + ".ckpt";
    const bool use_ckpt = checkpoint != "none";
    proofs::CellRun run;
    for (long c = cfg.shard_i, ncells = cfg.na * cfg.nb; c < ncells; c += cfg.shard_n) run.cells.push_back(c);
    run.compute = [&](long cell, long& nb) {
      Box b = coarse_box(cfg, cell);
      Probe pr = probe(centre_constants(P, cfg, b), cfg);
      std::string r;
      refine(P, cfg, cell, 0, b, pr, r, nb);
      return r;
    };
    run.checkpoint = checkpoint;
    run.fingerprint = proofs::fnv1a(header + shard_line + cols + (cfg.timing ? "timing" : "no-timing"));
    run.checkpoint_every = ckpt_every;
    run.threads = threads;
    run.quiet = quiet;
    run.label = "prove-regions " + plane;
    const std::vector<long>& cells = run.cells;
    proofs::CellRunResult res = proofs::run_cells(run);
    if (!res.root) return 0;  // an MPI rank != 0: rank 0 writes and prints
    std::string body;
    for (const auto& r : res.rows) body += r;
    const std::string text = header + shard_line + cols + body;
    if (out == "-") {
      std::fwrite(text.data(), 1, text.size(), stdout);
    } else {
      write_file_atomic(out, text);
      if (use_ckpt) std::remove(checkpoint.c_str());
    }
    FILE* so = out == "-" ? stderr : stdout;
    const std::string on = res.ranks > 1 ? std::to_string(res.ranks) + " MPI ranks x " + std::to_string(res.threads) + " threads"
                                         : std::to_string(res.workers) + " threads";
    std::fprintf(so, "prove-regions --plane %s: %zu coarse cells (%ld resumed), %ld boxes evaluated in %.2f s wall on %s: "
                 "%.2f boxes/s -> %s\n",
                 plane.c_str(), cells.size(), res.resumed, res.boxes, res.wall, on.c_str(),
                 res.wall > 0 ? double(res.boxes) / res.wall : 0.0, out.c_str());
    if (out != "-") {
      double area = total_area;
      if (cfg.shard_n > 1) {  // a shard covers only its cells
        area = 0;
        for (long c : cells) {
          Box b = coarse_box(cfg, c);
          area += (b.a_hi - b.a_lo) * (cfg.tau_plane ? (b.b_hi - b.b_lo) : 1.0);
        }
      }
      print_summary(cols, body, area, cfg.tau_plane);
    }
    return 0;
  };
  return proofs::cell_run_finalize(proofs::run(app, argc, argv, [&]() -> int {
    try {
      return body();
    } catch (const std::invalid_argument&) {
      throw;  // bad input: exit 2
    } catch (const std::exception& e) {
      std::fprintf(stderr, "prove-regions: internal error: %s\n", e.what());
      return 1;
    }
  }));
}
