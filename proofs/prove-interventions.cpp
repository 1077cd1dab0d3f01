// prove-interventions -- the interventions of the paper as theorems (fog/rigorous/interventions.hpp):
//
//   (default)                the basin boundary at the given parameters (defaults: docs/MODEL.md):
//                            the repelling fixed point w* (Krawczyk, f' > 1 on a neighbourhood U),
//                            every speed faster than w* (down to --w-lo) enters the proven safe
//                            band J of the fast walking fixed point, every speed slower than w*
//                            (up to --w-hi) freezes or stays slower than w* forever; the swaying
//                            threshold of the paper ("omega_n > 0.45 rad/s") is |w*|.
//   --intervention NAME --box-lo X --box-hi Y [--pieces k]
//                            "no slow walking" for every value of the intervention parameter in
//                            [X, Y] (tiled into k boxes, each proven): the basin boundary exists and
//                            every speed slower than it freezes (no low-speed orbit survives).
//   --witness V              minimality: at the intervention value V (below the box) an attracting
//                            low-speed periodic orbit is proven (slow walking still exists there).
//   --threads N              the sub-boxes on N threads (0 = all cores); results and output are
//                            the same for any N (collected in box order); progress with ETA on
//                            stderr.
// Writes a certificate (kind "basin_boundary") with --certificate. Exit 0 only if every claim
// asked for is proven, 1 if not, 2 bad input.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "common/ip_flags.hpp"
#include "common/proof_runs.hpp"
#include "fog/rigorous/certificate.hpp"
#include "fog/rigorous/interventions.hpp"

int main(int argc, char** argv) {
  using namespace fog;
  using namespace fog::rigorous;
  CLI::App app{"prove-interventions: the basin boundary (swaying threshold) and the smallest interventions that "
               "provably remove every low-speed orbit"};
  IPParams p;
  proofs::add_ip_flags(app, p);
  std::string intervention, certificate;
  std::optional<Value> box_lo, box_hi, witness;
  int pieces = 1;
  BasinOptions bo;
  bool no_fast_side = false;
  app.add_option("--intervention", intervention, "push-off (tau_r), step-length (theta_reset), cadence (f1 = f2)");
  proofs::add_optional_value_flag(app, "--box-lo", box_lo, "lower end of the intervention parameter box");
  proofs::add_optional_value_flag(app, "--box-hi", box_hi, "upper end of the intervention parameter box");
  app.add_option("--pieces", pieces, "sub-boxes the parameter box is tiled into (each proven), in [1, 4096]")
      ->capture_default_str();
  proofs::add_optional_value_flag(app, "--witness", witness,
                                  "intervention value at which slow walking is proven (minimality witness)");
  Value w_lo("-3"), w_hi("-0.02");
  proofs::add_value_flag(app, "--w-lo", w_lo, "fastest speed of the claims, rad/s, < w-hi");
  proofs::add_value_flag(app, "--w-hi", w_hi, "slowest speed of the claims, rad/s, in (w-lo, 0)");
  bool with_fast_side = false;
  app.add_flag("--no-fast-side", no_fast_side, "basin proof: skip the fast-side fate proof (B3)");
  app.add_flag("--fast-side", with_fast_side, "with --intervention: also prove the fast side (B3) per box");
  app.add_option("--certificate", certificate, "write the certificate JSON here (atomic)");
  int threads = 0;
  app.add_option("--threads", threads, "threads for the sub-boxes (0 = all cores), in [0, 1024]")->capture_default_str();
  return proofs::run(app, argc, argv, [&]() -> int {
    proofs::check_map_params(p);
    bo.w_lo = w_lo.approx();
    bo.w_hi = w_hi.approx();
    if (!(bo.w_lo < bo.w_hi)) throw ParamError("w-lo", "< w-hi", w_lo.text());
    if (!(bo.w_hi < 0)) throw ParamError("w-hi", "in (w-lo, 0)", w_hi.text());
    if (pieces < 1 || pieces > 4096) throw ParamError("pieces", "[1, 4096]", std::to_string(pieces));
    if (threads < 0 || threads > 1024) throw ParamError("threads", "[0, 1024] (0 = all cores)", std::to_string(threads));
    // the fast side (B3) belongs to the basin theorem; for a no-slow-walking claim it is optional
    bo.fast_side = intervention.empty() ? !no_fast_side : with_fast_side;
    const bool boxed = !intervention.empty();
    Intervention iv{};
    double lo = 0, hi = 0;
    bool point = false;
    if (boxed) {
      iv = parse_intervention(intervention);
      if (iv == Intervention::sway)
        throw ParamError("intervention", "push-off, step-length or cadence (sway is the default basin proof)", intervention);
      if (!box_lo || !box_hi) throw ParamError("box-lo/box-hi", "both given with --intervention", "missing");
      // the box ends as exact doubles enclosing the decimal text outward
      const IntervalD a = Math<IntervalD>::from_value(*box_lo), b = Math<IntervalD>::from_value(*box_hi);
      lo = a.lower();
      hi = b.upper();
      point = box_lo->text() == box_hi->text();  // a single exact value (no box)
      if (!point && !(lo < hi)) throw ParamError("box-lo", "< box-hi (or equal: one exact value)", box_lo->text());
      if (point && pieces != 1) throw ParamError("pieces", "1 for a single value (box-lo = box-hi)", std::to_string(pieces));
      apply_intervention(p, iv, *box_lo);  // validates both ends
      apply_intervention(p, iv, *box_hi);
    } else if (box_lo || box_hi || witness) {
      throw ParamError("intervention", "given with --box-lo/--box-hi/--witness", "missing");
    }
    bo.slow_freeze = boxed;
    nlohmann::json cert = certificate_header("basin_boundary", "IntervalD (binary64, outward rounding; MPFR transcendentals)", 53);
    cert["inputs"] = {{"params", params_to_json(p)}, {"w_lo", w_lo.text()}, {"w_hi", w_hi.text()}};
    bool all = true;
    nlohmann::json results = nlohmann::json::array();
    if (!boxed) {
      BasinBoundary r = prove_basin_boundary(p, ParamBox{}, bo);
      std::printf("basin boundary at the given parameters: %s\n  %s\n", to_string(r.status).c_str(), r.reason.c_str());
      if (r.boundary_proven)
        std::printf("  w* in [%.16g, %.16g], |w*| = %.6f rad/s (the swaying threshold), f'(w*) in [%.6f, %.6f]\n",
                    r.boundary.x[0].lower(), r.boundary.x[0].upper(), -r.boundary.x[0].upper(),
                    r.boundary.multiplier.lower(), r.boundary.multiplier.upper());
      if (r.band.status == ProofStatus::verified)
        std::printf("  fast orbit in [%.16g, %.16g], safe band J = [%.9f, %.9f] (width %.6f rad/s)\n",
                    r.fast.x[0].lower(), r.fast.x[0].upper(), r.band.J[0].first, r.band.J[0].second, r.band_width());
      std::printf("  %ld step evaluations, %.2f s\n", r.step_calls, r.seconds);
      all = r.status == ProofStatus::verified && r.fast_side == bo.fast_side && r.slow_side;
      results.push_back(basin_boundary_json(r, ParamBox{}));
      cert["inputs"]["claim"] = "basin_boundary";
    } else {
      cert["inputs"]["claim"] = "no_slow_walking";
      cert["inputs"]["intervention"] = to_string(iv);
      cert["inputs"]["parameter"] = intervention_param(iv);
      cert["inputs"]["box"] = {{"text", {box_lo->text(), box_hi->text()}}, {"enclosure", box_to_json(lo, hi)},
                               {"pieces", pieces}, {"exact_value", point}};
      if (point) cert["inputs"]["params"] = params_to_json(apply_intervention(p, iv, *box_lo));
      // the sub-boxes: ends a pure function of the index, each proven on its own (any thread),
      // collected and reported in box order
      std::vector<std::pair<double, double>> ends(static_cast<std::size_t>(pieces));
      for (int k = 1; k <= pieces; ++k)
        ends[static_cast<std::size_t>(k - 1)] = {k == 1 ? lo : ends[static_cast<std::size_t>(k - 2)].second,
                                                 k == pieces ? hi : lo + (hi - lo) * k / pieces};
      std::vector<BasinBoundary> rs(static_cast<std::size_t>(pieces));
      auto box_of = [&](std::size_t k) { return point ? ParamBox{} : intervention_box(iv, ends[k].first, ends[k].second); };
      {
        const int nt = std::max(1, std::min(pieces, threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))));
        std::atomic<int> next{0}, done{0};
        std::mutex mu;
        std::exception_ptr err;
        const auto t0 = std::chrono::steady_clock::now();
        auto work = [&]() {
          for (int k; (k = next.fetch_add(1)) < pieces;) {
            try {
              const std::size_t i = static_cast<std::size_t>(k);
              rs[i] = prove_basin_boundary(point ? apply_intervention(p, iv, *box_lo) : p, box_of(i), bo);
            } catch (...) {
              std::lock_guard<std::mutex> g(mu);
              if (!err) err = std::current_exception();
              next = pieces;
            }
            const int d = ++done;
            if (pieces > 1) {
              std::lock_guard<std::mutex> g(mu);
              const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
              std::fprintf(stderr, "\rprove-interventions: %d/%d boxes, %.0f s, ETA %.0f s   ", d, pieces, el,
                           el / d * (pieces - d));
              if (d == pieces) std::fprintf(stderr, "\n");
            }
          }
        };
        std::vector<std::thread> pool;
        for (int t = 1; t < nt; ++t) pool.emplace_back(work);
        work();
        for (auto& t : pool) t.join();
        if (err) std::rethrow_exception(err);
      }
      for (std::size_t k = 0; k < rs.size(); ++k) {
        const BasinBoundary& r = rs[k];
        // with a boundary: (B1)-(B4) and every slower speed freezes; past the fold (no boundary):
        // every speed freezes or enters the band
        // (the band and the fast side are reported, not required: over a box where f' is close to 1
        // at the fast orbit its Krawczyk proof may fail without touching the claim)
        const bool ok = r.no_slow_walking && (!r.boundary_proven || r.slow_side);
        const std::string where =
            point ? " = " + box_lo->text() + " (exact)" : " in [" + hex(ends[k].first) + ", " + hex(ends[k].second) + "]";
        std::printf("%s %s%s: %s (%.2f s)\n", proofs::mark(ok), intervention_param(iv).c_str(), where.c_str(),
                    ok ? "no slow walking" : (r.reason + (r.slow_freeze_reason.empty() ? "" : "; " + r.slow_freeze_reason)).c_str(),
                    r.seconds);
        all = all && ok;
        results.push_back(basin_boundary_json(r, box_of(k)));
      }
      if (witness) {
        const IPParams q = apply_intervention(p, iv, *witness);
        // the window of the witness: slower than the basin boundary at the witness value
        BasinOptions wo = bo;
        wo.fast_side = wo.slow_side = wo.slow_freeze = false;
        const BasinBoundary wb = prove_basin_boundary(q, ParamBox{}, wo);
        if (!wb.boundary_proven) throw proofs::NotProven("witness: no basin boundary proven at the witness value: " + wb.reason);
        const double from = wb.U.second;
        LowSpeedOrbit s = prove_low_speed_orbit(q, from, bo.w_hi);
        const bool ok = s.status == ProofStatus::verified;
        std::printf("%s witness %s = %s: %s\n", proofs::mark(ok), intervention_param(iv).c_str(), witness->text().c_str(),
                    s.reason.c_str());
        nlohmann::json w = {{"value", witness->text()}, {"status", to_string(s.status)}, {"reason", s.reason},
                            {"window", box_to_json(from, bo.w_hi)}, {"boundary", basin_boundary_json(wb, ParamBox{})}};
        if (ok) {
          nlohmann::json e = nlohmann::json::array(), X = nlohmann::json::array();
          for (const auto& x : s.orbit.x) e.push_back(box_to_json(x.lower(), x.upper()));
          for (const auto& x : s.orbit.box) X.push_back(box_to_json(x.lower(), x.upper()));
          w["period"] = s.orbit.period;
          w["enclosure"] = e;
          w["uniqueness"] = X;
          w["multiplier"] = box_to_json(s.orbit.multiplier.lower(), s.orbit.multiplier.upper());
          w["stability"] = to_string(s.orbit.stability);
        }
        cert["witness"] = w;
        all = all && ok;
      }
    }
    cert["results"] = results;
    // per box: with a boundary its (B1)-(B4); past the fold "no_boundary" (then no_slow_walking
    // is the form "every speed freezes or enters the band")
    bool boundary = true, band = true, fast = true, slow = true, nsw = true;
    int with_boundary = 0;
    for (const auto& r : results) {
      const bool has = r["checks"]["boundary"] == "proven";
      with_boundary += has ? 1 : 0;
      boundary = boundary && (has || boxed);
      band = band && r["checks"]["band"] == "proven";
      fast = fast && (!has || !bo.fast_side || r["checks"]["fast_side"] == "proven");
      slow = slow && (!has || r["checks"]["slow_side"] == "proven");
      nsw = nsw && r["checks"]["no_slow_walking"] == "proven";
    }
    auto pr = [](bool b) { return b ? "proven" : "not_proven"; };
    // boxed claim: the verdict needs no_slow_walking (and the slow side where a boundary exists);
    // band and fast_side are then informational (per box in results[].checks)
    cert["checks"] = {{"boundary", pr(boundary)}, {"band", pr(band)},
                      {"fast_side", bo.fast_side ? pr(fast) : "not_asked"}, {"slow_side", pr(slow)}};
    // a boxed claim past the fold: no box has a basin boundary, so its side claims do not apply
    // (a "proven" there would be vacuous)
    if (boxed && with_boundary == 0)
      for (const char* k : {"boundary", "fast_side", "slow_side"}) cert["checks"][k] = "not_applicable";
    if (boxed) cert["checks"]["no_slow_walking"] = pr(nsw);
    if (witness) cert["checks"]["witness"] = pr(cert["witness"]["status"] == "verified");
    cert["verdict"] = all ? "proven" : "not_proven";
    if (!certificate.empty()) write_certificate(certificate, cert);
    std::printf("final verdict: %s\n", all ? "PROVEN" : "NOT PROVEN");
    return all ? 0 : 1;
  });
}
