// The interventions as theorems of the step map (see fog/rigorous/interventions.hpp).
#include "fog/rigorous/interventions.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <vector>

#include "fog/io.hpp"
#include "fog/rigorous/guess_step.hpp"

namespace fog::rigorous {

std::string to_string(Intervention i) {
  switch (i) {
    case Intervention::cadence: return "cadence";
    case Intervention::step_length: return "step-length";
    case Intervention::sway: return "sway";
    case Intervention::push_off: return "push-off";
  }
  return "?";
}

Intervention parse_intervention(const std::string& s) {
  if (s == "cadence") return Intervention::cadence;
  if (s == "step-length" || s == "step_length") return Intervention::step_length;
  if (s == "sway") return Intervention::sway;
  if (s == "push-off" || s == "push_off") return Intervention::push_off;
  throw ParamError("intervention", "cadence, step-length, sway or push-off", s);
}

std::string intervention_param(Intervention i) {
  switch (i) {
    case Intervention::cadence: return "f1=f2";
    case Intervention::step_length: return "theta_reset";
    case Intervention::sway: return "w0";
    case Intervention::push_off: return "tau_r";
  }
  return "?";
}

IPParams apply_intervention(const IPParams& P, Intervention i, const Value& v) {
  IPParams q = P;
  switch (i) {
    case Intervention::cadence:
      q.f1 = v;
      q.f2 = v;
      break;
    case Intervention::step_length:
      if (P.hip_rule == HipAngleRule::fixed)
        throw ParamError("hip-rule", "twice_step for the step-length intervention (theta_h follows the step)", "fixed");
      q.theta_reset = v;
      break;
    case Intervention::push_off:
      q.tau_r = v;
      break;
    case Intervention::sway:
      throw ParamError("intervention", "a parameter (cadence, step-length, push-off); sway varies the initial speed",
                       "sway");
  }
  q.validate();
  return q;
}

ParamBox intervention_box(Intervention i, double lo, double hi) {
  ParamBox b;
  const ParamBounds pb{lo, hi};
  switch (i) {
    case Intervention::cadence:
      b.f1 = pb;
      b.f2 = pb;
      break;
    case Intervention::step_length: b.theta_reset = pb; break;
    case Intervention::push_off: b.tau_r = pb; break;
    case Intervention::sway: break;
  }
  return b;
}

namespace {

// Double constants at the centre of the box (guesses only): the boxed raw parameters' midpoints.
IPConstants<double> centre_constants(const IPParams& P, const ParamBox& b) {
  const IPRaw<IntervalD> raw = boxed_raw<IntervalD>(P, b);
  return ip_constants<double>(map_raw(raw, [](const IntervalD& x) { return 0.5 * x.lower() + 0.5 * x.upper(); }));
}

// [lo, hi] cut into n pieces with exact shared end points.
std::vector<std::pair<double, double>> tile(double lo, double hi, int n) {
  std::vector<std::pair<double, double>> t;
  if (!(lo < hi)) return t;
  double a = lo;
  for (int i = 1; i <= n; ++i) {
    const double b = i == n ? hi : lo + (hi - lo) * i / n;
    if (b > a) t.push_back({a, b});
    a = b;
  }
  return t;
}

// (B4): every piece of [a, b] freezes or its stepping points land above `floor` (strictly).
bool prove_stays_above(const BoxedStepMap& map, double a, double b, double floor, long max_pieces, long& pieces,
                       std::string& why) {
  std::vector<std::pair<double, double>> work = tile(a, b, 64);
  std::reverse(work.begin(), work.end());
  while (!work.empty()) {
    auto [lo, hi] = work.back();
    work.pop_back();
    if (++pieces > max_pieces) {
      why = "piece limit " + std::to_string(max_pieces) + " reached";
      return false;
    }
    const IntervalD X(lo, hi);
    const VerifiedStep<IntervalD> vs = map.step(X);
    if (vs.status == VStatus::freezes) continue;
    if (vs.status == VStatus::verified) {
      if (vs.f.lower() > floor) continue;
    } else if (hi - lo < 1e-5) {
      const StraddleStep ss = map.straddle(X);
      if (ss.status == VStatus::verified && (ss.all_freeze || ss.f.lower() > floor)) continue;
    }
    const double mid = 0.5 * lo + 0.5 * hi;
    if (!(mid > lo && mid < hi) || hi - lo < 1e-12) {
      why = "piece [" + hex(lo) + ", " + hex(hi) + "]: " + to_string(vs.status) +
            (vs.status == VStatus::verified ? ": its image " + IV<IntervalD>::str(vs.f) +
                                                  " reaches w* (slow speeds that may jump past the boundary)"
                                            : ": " + vs.reason);
      return false;
    }
    work.push_back({mid, hi});
    work.push_back({lo, mid});
  }
  return true;
}

}  // namespace

std::vector<FixedPointGuess> scan_fixed_points(const IPConstants<double>& c, double lo, double hi, int n) {
  std::vector<FixedPointGuess> out;
  if (!(lo < hi) || n < 2) return out;
  auto g = [&](double w, double& v) {
    double f;
    const DStep d = dstep(c, w);  // untrusted
    if (!d.ok) return false;
    f = d.f;
    v = f - w;
    return true;
  };
  double wa = lo, ga = 0;
  bool oka = g(wa, ga);
  for (int i = 1; i <= n; ++i) {
    const double wb = lo + (hi - lo) * i / n;
    double gb = 0;
    const bool okb = g(wb, gb);
    if (oka && okb && ((ga < 0) != (gb < 0))) {
      double a = wa, b = wb, gl = ga;
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (a + b);
        double gm;
        if (!g(m, gm)) break;
        if ((gm < 0) == (gl < 0)) {
          a = m;
          gl = gm;
        } else {
          b = m;
        }
      }
      FixedPointGuess fp;
      fp.w = 0.5 * (a + b);
      const DStep d = dstep(c, fp.w);  // untrusted
      if (d.ok) {
        fp.slope = d.df;
        out.push_back(fp);
      }
    }
    wa = wb;
    ga = gb;
    oka = okb;
  }
  return out;
}

BasinBoundary prove_basin_boundary(const IPParams& P, const ParamBox& box, const BasinOptions& opt) {
  using V = IV<IntervalD>;
  const auto t0 = std::chrono::steady_clock::now();
  BasinBoundary r;
  r.w_lo = opt.w_lo;
  r.w_hi = opt.w_hi;
  auto done = [&](ProofStatus st, std::string why) {
    r.status = st;
    r.reason = std::move(why);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (!(std::isfinite(opt.w_lo) && std::isfinite(opt.w_hi) && opt.w_lo < opt.w_hi && opt.w_hi < 0))
    return done(ProofStatus::not_verified, "the speed range must be w_lo < w_hi < 0");
  if (opt.step.model != StepModel::small_angle)
    return done(ProofStatus::not_verified, "small-angle model only (the slow side uses the affine flow in w)");
  const std::string inv = box.invalid();
  if (!inv.empty()) return done(ProofStatus::not_verified, "parameter box: " + inv);
  try {
    // candidates at the box centre (untrusted)
    const IPConstants<double> cd = centre_constants(P, box);
    const std::vector<FixedPointGuess> fps = scan_fixed_points(cd, opt.w_lo, opt.w_hi, opt.scan_cells);
    int ifast = -1;
    for (int i = 0; i < static_cast<int>(fps.size()); ++i)
      if (std::fabs(fps[static_cast<std::size_t>(i)].slope) < 1) {
        ifast = i;
        break;
      }
    if (ifast < 0) return done(ProofStatus::not_verified, "no attracting fixed point seen in [w_lo, w_hi] (double scan)");
    int ibd = -1;
    for (int i = ifast + 1; i < static_cast<int>(fps.size()); ++i)
      if (fps[static_cast<std::size_t>(i)].slope > 1) {
        ibd = i;
        break;
      }
    OrbitOptions ko;
    ko.params = box;
    ko.step = opt.step;
    r.fast = prove_periodic_orbit<IntervalD>(P, {IntervalD(fps[static_cast<std::size_t>(ifast)].w)}, ko);
    r.step_calls += r.fast.step_calls;
    r.fast_proven = r.fast.status == ProofStatus::verified && r.fast.attracting();
    // without the fast orbit (e.g. a parameter box where f' is close to 1 there and Krawczyk
    // does not contract) the band and (B3) are not proven; the boundary, (B4) and "no slow
    // walking" do not need them
    std::string fast_why;
    if (!r.fast_proven)
      fast_why = "fast fixed point: " +
                 (r.fast.status == ProofStatus::verified ? std::string("stability not proven attracting") : r.fast.reason);
    std::pair<double, double> J{0, 0};
    bool have_band = false;
    if (r.fast_proven) {
      const IntervalD E_f = r.fast.x[0];
      // (B2) the safe band: as wide as proven, up to the boundary (or to 1 rad/s without one)
      double room = 1.0;
      if (ibd >= 0) room = fps[static_cast<std::size_t>(ibd)].w - E_f.upper();
      std::vector<double> radii;
      for (double q : {0.9, 0.75, 0.6, 0.45, 0.3, 0.15, 0.05}) radii.push_back(q * room);
      for (double x : trapping_band_radii(r.fast.x, std::max(1.0, std::fabs(E_f.lower())))) radii.push_back(x);
      std::sort(radii.begin(), radii.end(), [](double a, double b) { return a > b; });
      radii.erase(std::remove_if(radii.begin(), radii.end(),
                                 [&](double x) { return !(x > 0) || E_f.lower() - x < opt.w_lo || x > room; }),
                  radii.end());
      r.band = prove_trapping_band(P, box, r.fast.x, radii, opt.step);
      r.step_calls += r.band.step_calls;
      have_band = r.band.status == ProofStatus::verified;
      if (have_band) J = r.band.J[0];
      else fast_why = "safe band: " + r.band.reason;
    }
    const BoxedStepMap map(P, box, opt.step);
    auto w_hi_freezes = [&]() {
      const VerifiedStep<IntervalD> vh = map.step(IntervalD(opt.w_hi));
      ++r.step_calls;
      r.w_hi_freezes = vh.status == VStatus::freezes;
      return r.w_hi_freezes;
    };
    if (ibd < 0) {
      // past the fold: no basin boundary; the claim is "every speed freezes or enters J"
      if (!opt.slow_freeze || !have_band)
        return done(ProofStatus::not_verified, "no repelling fixed point (basin boundary) seen above the fast orbit" +
                                                   (fast_why.empty() ? std::string() : "; " + fast_why));
      if (!w_hi_freezes()) return done(ProofStatus::not_verified, "w_hi = " + fmt_double(opt.w_hi) + " is not proven to freeze");
      std::vector<std::pair<double, double>> start = tile(opt.w_lo, J.first, 64), upper = tile(J.second, opt.w_hi, 256);
      start.insert(start.end(), upper.begin(), upper.end());
      const std::pair<double, double> win{opt.w_lo, opt.w_hi};
      r.slow_fate = prove_walk_fate(P, box, start, &win, opt.fate_steps, opt.fate_pieces, opt.step, {J});
      r.step_calls += r.slow_fate.pieces;
      r.no_slow_walking = r.slow_fate.status == ProofStatus::verified && r.slow_fate.left_low == 0;
      r.slow_freeze_reason = r.slow_fate.status != ProofStatus::verified ? r.slow_fate.reason
                             : r.slow_fate.left_low                      ? "an image reaches below w_lo"
                                                                         : r.slow_fate.reason;
      if (!r.no_slow_walking)
        return done(ProofStatus::not_verified, "no basin boundary seen; every speed freezes or enters J: not proven: " +
                                                   r.slow_freeze_reason);
      return done(ProofStatus::verified, "no basin boundary: every speed of [w_lo, w_hi] freezes or enters the band J within " +
                                             std::to_string(r.slow_fate.max_steps) + " steps (no slow walking)");
    }
    // (B1) the basin boundary w*
    r.boundary = prove_periodic_orbit<IntervalD>(P, {IntervalD(fps[static_cast<std::size_t>(ibd)].w)}, ko);
    r.step_calls += r.boundary.step_calls;
    if (r.boundary.status != ProofStatus::verified)
      return done(ProofStatus::not_verified, "basin boundary fixed point: " + r.boundary.reason);
    const IntervalD E = r.boundary.x[0];
    if (have_band && !(E.lower() > J.second)) return done(ProofStatus::not_verified, "the band reaches the boundary enclosure");
    bool have_u = false;
    std::string uwhy;
    for (double ru : {2e-2, 1e-2, 5e-3, 2e-3, 1e-3, 3e-4, 1e-4, 3e-5}) {
      const double ulo = have_band ? std::max(E.lower() - ru, J.second) : E.lower() - ru, uhi = E.upper() + ru;
      const VerifiedStep<IntervalD> vs = map.step(IntervalD(ulo, uhi));
      ++r.step_calls;
      if (vs.status == VStatus::verified && vs.df_dw.lower() > 1) {
        r.U = {ulo, uhi};
        r.dfU = vs.df_dw;
        r.fU = vs.f;
        have_u = true;
        break;
      }
      uwhy = vs.status == VStatus::verified ? "f' over U is " + V::str(vs.df_dw) : to_string(vs.status) + ": " + vs.reason;
    }
    if (!have_u) return done(ProofStatus::not_verified, "no neighbourhood of w* with f' > 1 proven (" + uwhy + ")");
    r.boundary_proven = true;
    const double wf_lo = opt.w_lo;
    // (B3) fast side
    if (opt.fast_side && have_band) {
      const VerifiedStep<IntervalD> fu = map.step(IntervalD(r.U.first));
      ++r.step_calls;
      std::vector<std::pair<double, double>> start = tile(wf_lo, J.first, 64), upper = tile(J.second, r.U.first, 64);
      start.insert(start.end(), upper.begin(), upper.end());
      const std::pair<double, double> win{wf_lo, r.U.first};
      r.fast_fate = prove_walk_fate(P, box, start, &win, opt.fate_steps, opt.fate_pieces, opt.step, {J});
      r.step_calls += r.fast_fate.pieces;
      r.fast_side = fu.status == VStatus::verified && fu.f.lower() >= wf_lo && r.fast_fate.status == ProofStatus::verified &&
                    r.fast_fate.froze == 0 && r.fast_fate.left == 0;
      if (!r.fast_side)
        return done(ProofStatus::not_verified,
                    "fast side: " + (fu.status != VStatus::verified || fu.f.lower() < wf_lo
                                         ? std::string("f(U.lo) not proven >= w_lo")
                                         : r.fast_fate.status != ProofStatus::verified
                                               ? r.fast_fate.reason
                                               : "a piece froze or left [w_lo, U.lo] (" + r.fast_fate.reason + ")"));
    }
    // (B4) slow side
    if (opt.slow_side || opt.slow_freeze) {
      if (!w_hi_freezes()) return done(ProofStatus::not_verified, "w_hi = " + fmt_double(opt.w_hi) + " is not proven to freeze");
      if (!(r.U.second < opt.w_hi)) return done(ProofStatus::not_verified, "U reaches w_hi");
    }
    if (opt.slow_side) {
      std::string why;
      r.slow_side = prove_stays_above(map, r.U.second, opt.w_hi, E.upper(), opt.fate_pieces, r.slow_pieces, why);
      r.step_calls += r.slow_pieces;
      if (!r.slow_side) return done(ProofStatus::not_verified, "slow side: " + why);
    }
    if (opt.slow_freeze) {
      // untrusted pre-check: a double orbit that stays slower than w* for 400 steps is slow walking
      bool slow_seen = false;
      double seen_at = 0;
      for (const auto& [a, b] : tile(r.U.second, opt.w_hi, 200)) {
        double w = 0.5 * (a + b), f = 0;
        int n = 0;
        for (DStep d; n < 400 && (d = dstep(cd, w)).ok && (f = d.f) > E.upper(); ++n) w = f;
        if (n == 400) {
          slow_seen = true;
          seen_at = 0.5 * (a + b);
          break;
        }
      }
      if (slow_seen) {
        r.slow_freeze_reason = "not attempted: the double orbit from w = " + fmt_double(seen_at) +
                               " stays slower than w* for 400 steps (slow walking)";
      } else {
        const std::pair<double, double> win{r.U.second, opt.w_hi};
        r.slow_fate = prove_walk_fate(P, box, tile(r.U.second, opt.w_hi, 64), &win, opt.fate_steps, opt.fate_pieces,
                                      opt.step);
        r.step_calls += r.slow_fate.pieces;
        r.no_slow_walking = r.slow_fate.status == ProofStatus::verified && r.slow_fate.left_low == 0 && r.w_hi_freezes;
        r.slow_freeze_reason = r.slow_fate.status != ProofStatus::verified
                                   ? r.slow_fate.reason
                                   : r.slow_fate.left_low ? "an image reaches below U.hi" : r.slow_fate.reason;
      }
    }
    if (!fast_why.empty() && (opt.fast_side || opt.slow_side)) {
      r.slow_freeze_reason += (r.slow_freeze_reason.empty() ? "" : "; ") + fast_why;
      return done(ProofStatus::not_verified, "boundary proven, but " + fast_why);
    }
    std::string what = "w* in " + V::str(E) + " (f' in " + V::str(r.dfU) + " on U)";
    if (opt.fast_side) what += "; [w_lo, w*) enters the band within " + std::to_string(r.fast_fate.max_steps) + " steps of [w_lo, U.lo]";
    if (opt.slow_side) what += "; (w*, w_hi] freezes or stays slower than w*";
    if (r.no_slow_walking) what += "; every speed slower than w* freezes (no slow walking)";
    return done(ProofStatus::verified, what);
  } catch (const std::exception& e) {
    return done(ProofStatus::domain_error, e.what());
  }
}

LowSpeedOrbit prove_low_speed_orbit(const IPParams& P, double w_from, double w_to, int max_period,
                                    const VerifiedStepOptions& so) {
  LowSpeedOrbit s;
  try {
    const IPConstants<double> cd = ip_constants<double>(P);
    std::vector<std::vector<double>> cands;  // attracting candidates first, then the other fixed points
    for (const auto& [a, b] : tile(w_from, w_to, 400)) {
      double w = 0.5 * (a + b), f = 0;
      std::vector<double> orb;
      int n = 0;
      for (DStep d; n < 3000 && (d = dstep(cd, w)).ok && (f = d.f) >= w_from && f <= w_to; ++n) {
        w = f;
        if (n >= 3000 - 2 * max_period - 1) orb.push_back(w);
      }
      if (n < 3000) continue;
      for (int p = 1; p <= max_period; ++p) {
        bool ok = true;
        for (std::size_t j = 0; j + static_cast<std::size_t>(p) < orb.size(); ++j)
          ok = ok && std::fabs(orb[j] - orb[j + static_cast<std::size_t>(p)]) < 1e-9;
        if (ok) {
          cands.emplace_back(orb.begin(), orb.begin() + p);
          break;
        }
      }
      if (!cands.empty()) break;
    }
    for (const FixedPointGuess& g : scan_fixed_points(cd, w_from, w_to, 4000)) cands.push_back({g.w});
    std::string last = "no candidate orbit in [" + fmt_double(w_from) + ", " + fmt_double(w_to) + "]";
    for (const auto& c : cands) {
      std::vector<IntervalD> guess;
      for (double x : c) guess.push_back(IntervalD(x));
      OrbitOptions ko;
      ko.step = so;
      s.orbit = prove_periodic_orbit<IntervalD>(P, guess, ko);
      bool inside = s.orbit.status == ProofStatus::verified;
      for (const auto& x : s.orbit.x) inside = inside && x.lower() >= w_from && x.upper() <= w_to;
      if (inside && s.orbit.minimal_period_proven()) {
        s.status = ProofStatus::verified;
        s.reason = to_string(s.orbit.stability) + " period-" + std::to_string(s.orbit.period) + " orbit in [" +
                   fmt_double(w_from) + ", " + fmt_double(w_to) + "]";
        return s;
      }
      last = "period-" + std::to_string(c.size()) + " candidate: " +
             (s.orbit.status == ProofStatus::verified ? "outside the window or minimal period not proven" : s.orbit.reason);
    }
    s.reason = last;
  } catch (const std::exception& e) {
    s.status = ProofStatus::domain_error;
    s.reason = e.what();
  }
  return s;
}

}  // namespace fog::rigorous

#include "fog/rigorous/certificate.hpp"

namespace fog::rigorous {

nlohmann::json basin_boundary_json(const BasinBoundary& r, const ParamBox& box) {
  using nlohmann::json;
  auto iv = [](const IntervalD& x) { return box_to_json(x.lower(), x.upper()); };
  auto ivs = [&](const std::vector<IntervalD>& x) {
    json a = json::array();
    for (const auto& v : x) a.push_back(iv(v));
    return a;
  };
  auto pr = [](bool b) { return b ? "proven" : "not_proven"; };
  json jb = json::object();
  const std::pair<const char*, const std::optional<ParamBounds>*> comps[] = {
      {"g", &box.g},   {"l", &box.l},   {"m", &box.m},         {"theta_reset", &box.theta_reset}, {"f1", &box.f1},
      {"f2", &box.f2}, {"tau_l", &box.tau_l}, {"tau_r", &box.tau_r}, {"phi", &box.phi}};
  for (const auto& [name, b] : comps)
    if (*b) jb[name] = box_to_json((*b)->lo, (*b)->hi);
  json j = {{"param_box", jb}, {"w_range", box_to_json(r.w_lo, r.w_hi)}, {"status", to_string(r.status)},
            {"reason", r.reason}, {"step_calls", r.step_calls}, {"seconds", fmt_double(r.seconds)}};
  if (r.fast_proven)
    j["fast_orbit"] = {{"uniqueness", ivs(r.fast.box)}, {"enclosure", ivs(r.fast.x)}, {"multiplier", iv(r.fast.multiplier)}};
  if (r.band.status == ProofStatus::verified) {
    json J = json::array();
    for (const auto& b : r.band.J) J.push_back(box_to_json(b.first, b.second));
    j["band"] = {{"J", J}, {"image", ivs(r.band.image)}, {"width", fmt_double(r.band_width())}};
  }
  if (r.boundary_proven) {
    j["boundary"] = {{"uniqueness", ivs(r.boundary.box)}, {"enclosure", ivs(r.boundary.x)},
                     {"multiplier", iv(r.boundary.multiplier)}};
    j["expansion"] = {{"U", box_to_json(r.U.first, r.U.second)}, {"f", iv(r.fU)}, {"df_dw", iv(r.dfU)}};
  }
  if (r.fast_side)
    j["fast_fate"] = {{"window", box_to_json(r.w_lo, r.U.first)}, {"max_steps", r.fast_fate.max_steps},
                      {"pieces", r.fast_fate.pieces}};
  if (r.slow_side) j["slow_fate"] = {{"window", box_to_json(r.U.second, r.w_hi)}, {"pieces", r.slow_pieces}};
  if (r.no_slow_walking)
    j["no_slow_walking"] = {{"form", r.boundary_proven ? "every speed slower than w* freezes"
                                                       : "no basin boundary: every speed freezes or enters J"},
                            {"window", r.boundary_proven ? box_to_json(r.U.second, r.w_hi) : box_to_json(r.w_lo, r.w_hi)},
                            {"max_steps", r.slow_fate.max_steps},
                            {"pieces", r.slow_fate.pieces}, {"froze", r.slow_fate.froze},
                            {"left_high", r.slow_fate.left_high}};
  j["slow_freeze_reason"] = r.slow_freeze_reason;
  j["checks"] = {{"fast_orbit", pr(r.fast_proven)},
                 {"band", pr(r.band.status == ProofStatus::verified)},
                 {"boundary", pr(r.boundary_proven)},
                 {"expansion", pr(r.boundary_proven)},
                 {"w_hi_freezes", pr(r.w_hi_freezes)},
                 {"fast_side", pr(r.fast_side)},
                 {"slow_side", pr(r.slow_side)},
                 {"no_slow_walking", pr(r.no_slow_walking)}};
  return j;
}

}  // namespace fog::rigorous
