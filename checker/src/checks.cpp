// checker/src/checks.cpp -- step, periodic-orbit and covering certificates.
#include <flint/fmpq.h>
#include <flint/fmpz.h>
#include <flint/fmpz_mat.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>

#include "model.hpp"
#include "nonlinear.hpp"
#include "orbit.hpp"
#include "report.hpp"

namespace fogcheck {

namespace {

/// params with the optional parameter box object merged in ({"tau_l_hi": "5.01", ...}).
json merged_params(const json& inputs, const std::string& where) {
  json p = field(inputs, "params", where);
  if (inputs.contains("param_box")) {
    const json& b = inputs["param_box"];
    if (!b.is_object()) throw BadInput(where + ".param_box: must be an object");
    for (auto it = b.begin(); it != b.end(); ++it) p[it.key()] = it.value();
  }
  return p;
}

}  // namespace

/// The ball x (as the exact interval [lo, hi] of its ends) split into n pieces that cover it: exact
/// arf division points (each piece the hull of its exact ends; neighbours share their end).
std::vector<Ball> split_ball(const Ball& x, int n) {
  arf_t lo, hi, a, b;
  arf_init(lo);
  arf_init(hi);
  arf_init(a);
  arf_init(b);
  arb_get_lbound_arf(lo, x.get(), prec());
  arb_get_ubound_arf(hi, x.get(), prec());
  std::vector<Ball> out;
  // point i/n of [lo, hi]: lo + (hi - lo) i / n, exact when n is a power of 2 (ARF_PREC_EXACT)
  auto point = [&](arf_t dst, int i) {
    if (i == 0) arf_set(dst, lo);
    else if (i == n) arf_set(dst, hi);
    else {
      arf_sub(dst, hi, lo, ARF_PREC_EXACT, ARF_RND_DOWN);
      arf_mul_si(dst, dst, i, ARF_PREC_EXACT, ARF_RND_DOWN);
      arf_div_si(dst, dst, n, prec() + 64, ARF_RND_DOWN);  // exact for n = 2^k; a rounded point is the
      // end of one piece and the start of the next alike, so the pieces still tile [lo, hi]
      arf_add(dst, dst, lo, ARF_PREC_EXACT, ARF_RND_DOWN);
    }
  };
  for (int i = 0; i < n; ++i) {
    point(a, i);
    point(b, i + 1);
    out.push_back(Ball::hull(a, b));
  }
  arf_clear(lo);
  arf_clear(hi);
  arf_clear(a);
  arf_clear(b);
  return out;
}

namespace {

/// Covers the exact interval D by N overlapping balls.
std::vector<Ball> pieces_of(const Interval& D, int N) {
  std::vector<Ball> pts(size_t(N) + 1);
  Ball lo = D.lo_ball(), hi = D.hi_ball();
  for (int i = 0; i <= N; ++i) {
    if (i == 0) pts[0] = lo;
    else if (i == N) pts[size_t(N)] = hi;
    else pts[size_t(i)] = lo + (hi - lo) * Ball(i) / Ball(N);
  }
  std::vector<Ball> out;
  for (int i = 0; i < N; ++i) out.push_back(union_of(pts[size_t(i)], pts[size_t(i) + 1]));
  return out;
}

}  // namespace

void check_stated_checks(const json& j, const std::vector<std::string>& known, const std::vector<std::string>& confirmed,
                         Report& r) {
  const char* key = j.contains("checks") ? "checks" : (j.contains("verdicts") ? "verdicts" : nullptr);
  if (!key) return;
  const json& c = j[key];
  if (!c.is_object()) throw BadInput(std::string(key) + ": must be an object");
  for (auto it = c.begin(); it != c.end(); ++it) {
    if (!it.value().is_string()) throw BadInput(std::string(key) + "." + it.key() + ": must be a string");
    std::string v = it.value().get<std::string>();
    if (v.rfind("proven", 0) != 0) continue;  // not claimed
    bool is_known = std::find(known.begin(), known.end(), it.key()) != known.end();
    bool is_conf = std::find(confirmed.begin(), confirmed.end(), it.key()) != confirmed.end();
    if (!is_known) r.fail(it.key(), "", "stated " + v + " but fog-check knows no such check (cannot re-prove it)");
    else if (!is_conf) r.fail(it.key(), "", "stated " + v + " but not confirmed (see above)");
  }
}

// ======================================================================== step

void check_step(const json& j, Report& r) {
  const json& in = field(j, "inputs", "certificate");
  Params P = params_from_json(merged_params(in, "inputs"), true, "inputs.params");
  // the nonlinear model (Eq. 10): step_box dispatches to the validated integrator of nonlinear.cpp
  P.model = model_of_inputs(in, "inputs");
  Ball w = parse_value(str_field(in, "w", "inputs"), "inputs.w"), w_hi = w;
  if (in.contains("w_hi") && !in["w_hi"].is_null()) {
    w_hi = parse_value(str_field(in, "w_hi", "inputs"), "inputs.w_hi");
    if (gt(w, w_hi)) throw BadInput("inputs.w_hi: below inputs.w");
  }
  Interval D = interval_of(field(j, "w_enclosure", "certificate"), "w_enclosure");
  const std::string box = "w in " + D.str();
  // [w, w_hi] is inside the exact interval D iff both (enclosed) ends are
  if (!D.contains(w) || !D.contains(w_hi)) {
    r.fail("w_enclosure", box, "does not contain the stated w box [" + w.str(17) + ", " + w_hi.str(17) + "]");
    return;
  }
  r.pass("w_enclosure", "contains the exact w box [" + w.str(17) + ", " + w_hi.str(17) + "]");
  std::string verdict = str_field(j, "verdict", "certificate");
  const json empty = json::object();
  const json& enc = j.contains("enclosures") ? j["enclosures"] : empty;
  const json& encf = j.contains("enclosures_full_precision") ? j["enclosures_full_precision"] : empty;
  if (verdict == "not_verified" || verdict == "domain_error") {
    // the prover proved nothing: no claim to re-prove, but the file must not state one either
    bool claims_something = false;
    for (const json* e : {&enc, &encf}) {
      if (!e->is_object()) throw BadInput("enclosures: must be an object");
      for (auto it = e->begin(); it != e->end(); ++it) {
        r.fail("enclosures." + it.key(), box, "stated by a " + verdict + " certificate (it proves nothing, so nothing may be enclosed)");
        claims_something = true;
      }
    }
    check_stated_checks(j, {"first_crossing", "freeze"}, {}, r);  // a check stated proven is not confirmed
    if (!claims_something) r.pass("verdict", "\"" + verdict + "\": no claim (well-formed: parameters, w box and status read)");
    return;
  }
  if (verdict != "verified" && verdict != "freezes") {
    r.fail("verdict", box, "\"" + verdict + "\": unknown status (fog-check knows verified, freezes, not_verified, domain_error)");
    return;
  }
  const bool want_step = verdict == "verified";
  std::vector<std::string> names = want_step ? std::vector<std::string>{"T", "f", "df_dw", "dT_dw"}
                                             : std::vector<std::string>{"t_freeze_window"};
  std::map<std::string, std::vector<Interval>> claims;
  for (const auto& n : names) {
    if (!enc.contains(n)) {
      r.fail(n, box, "missing enclosure");
      return;
    }
    claims[n].push_back(interval_of(enc[n], "enclosures." + n));
    if (encf.contains(n)) claims[n].push_back(interval_of(encf[n], "enclosures_full_precision." + n));
  }
  for (auto it = enc.begin(); it != enc.end(); ++it)
    if (!claims.count(it.key())) r.fail("enclosures." + it.key(), box, "not a claim of a " + verdict + " step (cannot re-prove it)");
  // prove over the whole stated domain D x the parameter box: pieces (a cover of it) are refined
  // adaptively where the step is undecided or a claim does not contain the piece's enclosure (an
  // interval contains the hull of the pieces' enclosures iff it contains every one of them). A
  // piece is split in w, or (alternately, when a parameter is boxed) in every boxed parameter: the
  // parameter box's width does not shrink by splitting w alone.
  const StepStatus want = want_step ? StepStatus::step : StepStatus::freeze;
  const bool twice_step = P.theta_h_from_reset;
  // the boxed parameters are those given with an upper end "<name>_hi" (a decimal like 9.8 is a
  // ball of positive radius too, but a point parameter)
  std::vector<Ball Params::*> boxed_params;
  {
    const json mp = merged_params(in, "inputs");
    const std::pair<const char*, Ball Params::*> names[] = {
        {"m", &Params::m},          {"tau_l", &Params::tau_l}, {"tau_r", &Params::tau_r},
        {"phi", &Params::phi},      {"g", &Params::g},         {"l", &Params::l},
        {"theta_reset", &Params::theta_reset}, {"f1", &Params::f1}, {"f2", &Params::f2}};
    for (const auto& [name, f] : names)
      if (mp.contains(std::string(name) + "_hi")) boxed_params.push_back(f);
  }
  // omega < 0 on [a, b] for w in W and every parameter of q: over q, else over 64 slices of its one
  // boxed parameter (the box's width dominates the omega enclosure)
  auto omega_neg = [&](const Params& q0, const Consts& c0, const Ball& W, double a, double b) {
    if (omega_negative_on(c0, W, a, b)) return true;
    if (boxed_params.size() != 1) return false;  // none, or two boxed parameters: not tried
    Params q = q0;
    Ball& boxed = q.*boxed_params[0];
    for (const Ball& sl : split_ball(q0.*boxed_params[0], 64)) {
      boxed = sl;
      if (twice_step) q.theta_h = Ball(-2) * q.theta_reset;
      if (!omega_negative_on(make_consts(q), W, a, b)) return false;
    }
    return true;
  };
  const Consts c0 = make_consts(P);
  struct Piece {
    Ball w;
    Params q;
    int pdepth = 0;                 ///< parameter halvings so far
    std::shared_ptr<StepBox> sb;    ///< its step proof when already computed (while choosing a split)
  };
  std::vector<Piece> stack;
  for (const Ball& b : pieces_of(D, 4)) stack.push_back({b, P, 0, nullptr});
  std::reverse(stack.begin(), stack.end());
  std::map<std::string, Ball> mine;
  std::map<std::string, bool> held;
  for (auto& kv : claims) held[kv.first] = true;
  const double min_rad = std::max(1e-300, D.ball().rad_d() / 4096);
  const int max_param_depth = 12;  // 4096 slices of each boxed parameter at most
  int pieces = 0;
  std::string unsure;
  while (!stack.empty()) {
    Piece pc = stack.back();
    stack.pop_back();
    const Ball& piece = pc.w;
    if (++pieces > 40000) {
      unsure = "piece limit reached";
      break;
    }
    const Consts c = pc.pdepth == 0 ? c0 : make_consts(pc.q);
    const StepBox s = pc.sb ? *pc.sb : step_box(c, piece, true);
    bool split = false;
    if (s.status != want) {
      if (s.status != StepStatus::undecided) {
        r.fail("verdict", box, "stated " + verdict + " but proven to " + std::string(s.status == StepStatus::step ? "step" : "freeze") +
                                   " for w in " + piece.str(17));
        check_stated_checks(j, {"first_crossing", "freeze"}, {}, r);
        return;
      }
      split = true;
      unsure = "undecided for w in " + piece.str(17) + ": " + s.why;
    }
    std::map<std::string, Ball> v;
    if (!split) {
      if (want_step) {
        v["T"] = s.T;
        v["f"] = s.f;
        v["df_dw"] = s.df;
        v["dT_dw"] = s.dT;
      } else {
        v["t_freeze_window"] = s.t_freeze;
        // the own window's lower end can be looser than the stated one (over a parameter box): omega
        // < 0 is proven on [0, own lo]; proving it on [own lo, stated lo] too puts the first zero of
        // omega after the stated lo, so [stated lo, own hi] encloses the freeze time
        for (auto& I : claims["t_freeze_window"]) {
          if (I.contains(s.t_freeze)) continue;
          arf_t lo_own, hi_own;
          arf_init(lo_own);
          arf_init(hi_own);
          arb_get_lbound_arf(lo_own, s.t_freeze.get(), prec());
          arb_get_ubound_arf(hi_own, s.t_freeze.get(), prec());
          // b a little above the stated lo: a ball's radius is rounded up (30-bit mag), so the hull
          // [b, own hi] as a ball reaches slightly below b
          const double a = arf_get_d(lo_own, ARF_RND_DOWN), b0 = arf_get_d(I.lo(), ARF_RND_UP);
          const double b = b0 + 1e-9 * (1 + std::fabs(b0));
          const bool cond = arf_cmp(hi_own, I.hi()) <= 0 && arf_cmp(lo_own, I.lo()) < 0;
          if (cond && omega_neg(pc.q, c, piece, a, b)) {
            arf_t slo;
            arf_init(slo);
            arf_set_d(slo, b);
            v["t_freeze_window"] = Ball::hull(slo, hi_own);
            arf_clear(slo);
          }
          arf_clear(lo_own);
          arf_clear(hi_own);
        }
      }
      for (auto& kv : claims)
        for (size_t i = 0; i < kv.second.size(); ++i) {
          const Interval& I = kv.second[i];
          if (I.contains(v[kv.first])) continue;
          // the true value for the w of this piece lies in the checker's enclosure: a stated interval
          // disjoint from it is refuted (splitting further cannot help; it took seconds per claim)
          if (!I.ball().overlaps(v[kv.first])) {
            r.fail((i == 0 ? "enclosures." : "enclosures_full_precision.") + kv.first, box,
                   "stated " + I.str() + " is refuted: for w in " + piece.str(17) + " the value lies in " + v[kv.first].str(17));
            check_stated_checks(j, {"first_crossing", "freeze"}, {}, r);
            return;
          }
          split = true;
        }
    }
    const bool can_w = piece.rad_d() > min_rad, can_p = !boxed_params.empty() && pc.pdepth < max_param_depth;
    if (split && (can_w || can_p)) {
      auto w_kids = [&] {
        std::vector<Piece> kids;
        for (const Ball& half : split_ball(piece, 2)) kids.push_back({half, pc.q, pc.pdepth, nullptr});
        return kids;
      };
      auto p_kids = [&] {
        std::vector<Piece> kids{{piece, pc.q, pc.pdepth + 1, nullptr}};
        for (Ball Params::*f : boxed_params) {
          std::vector<Piece> next;
          for (const Piece& k : kids)
            for (const Ball& half : split_ball(k.q.*f, 2)) {
              Piece n = k;
              n.q.*f = half;
              if (twice_step) n.q.theta_h = Ball(-2) * n.q.theta_reset;
              next.push_back(n);
            }
          kids = next;
        }
        return kids;
      };
      std::vector<Piece> kids;
      if (can_w && can_p) {
        // split where it helps: the variant whose worse child has the narrower enclosures (relative
        // to the stated ones; undecided counts as worst), the children's proofs kept for reuse
        auto score = [&](std::vector<Piece>& ks) {
          double worst = 0;
          for (Piece& k : ks) {
            k.sb = std::make_shared<StepBox>(step_box(make_consts(k.q), k.w, true));
            if (k.sb->status != want) return 1e300;
            double sc = 0;
            for (auto& kv : claims) {
              const Ball& mineb = want_step ? (kv.first == "T" ? k.sb->T : kv.first == "f" ? k.sb->f : kv.first == "df_dw" ? k.sb->df : k.sb->dT)
                                            : k.sb->t_freeze;
              for (auto& I : kv.second) sc = std::max(sc, mineb.rad_d() / (I.ball().rad_d() + 1e-300));
            }
            worst = std::max(worst, sc);
          }
          return worst;
        };
        std::vector<Piece> a = w_kids(), b = p_kids();
        const double sa = score(a), sb = score(b);
        kids = sb < sa ? b : (sa < sb ? a : (pc.pdepth % 2 ? a : b));
      } else {
        kids = can_w ? w_kids() : p_kids();
      }
      for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(*it);
      continue;
    }
    if (v.empty()) {  // undecided at the finest resolution
      r.fail("verdict", box, "stated " + verdict + " not re-proven: " + unsure);
      check_stated_checks(j, {"first_crossing", "freeze"}, {}, r);
      return;
    }
    bool refuted = false;
    for (auto& kv : v) {
      mine[kv.first] = mine.count(kv.first) ? union_of(mine[kv.first], kv.second) : kv.second;
      for (auto& I : claims[kv.first])
        if (!I.contains(kv.second)) {
          held[kv.first] = false;
          refuted = true;
        }
    }
    if (refuted) {
      // a piece at the finest resolution whose own enclosure the stated one does not contain: stop
      // there (the rest of the domain cannot make the claim confirmed)
      for (auto& kv : claims)
        for (size_t i = 0; i < kv.second.size(); ++i)
          if (!kv.second[i].contains(v[kv.first]))
            r.fail(std::string(i == 0 ? "enclosures." : "enclosures_full_precision.") + kv.first, box,
                   "stated " + kv.second[i].str() + " does not contain the checker's enclosure " + v[kv.first].str(17) +
                       " for w in " + piece.str(17) + (boxed_params.empty() ? "" : " (a piece of the parameter box)") +
                       " at the finest resolution");
      check_stated_checks(j, {"first_crossing", "freeze"}, {}, r);
      return;
    }
  }
  if (!stack.empty()) {
    r.fail("verdict", box, "stated " + verdict + " not re-proven: " + unsure);
    check_stated_checks(j, {"first_crossing", "freeze"}, {}, r);
    return;
  }
  bool all_held = true;
  for (auto& kv : held) all_held = all_held && kv.second;
  std::vector<std::string> conf;
  if (all_held) conf.push_back(want_step ? "first_crossing" : "freeze");
  check_stated_checks(j, {"first_crossing", "freeze"}, conf, r);
  r.pass("verdict", std::string(want_step ? "a unique first heel strike with omega < 0 before it" : "a freeze (omega reaches 0 while theta > theta_reset)") +
                        " for every w in the stated domain" + (boxed_params.empty() ? "" : " and every parameter of its box") + " (" +
                        std::to_string(pieces) + " piece(s))");
  for (auto& kv : claims)
    for (size_t i = 0; i < kv.second.size(); ++i) {
      std::string nm = (i == 0 ? "enclosures." : "enclosures_full_precision.") + kv.first;
      // per piece (no ball-hull rounding): held[] is per name over all its stated intervals
      bool ok = held[kv.first] || kv.second[i].contains(mine[kv.first]);
      if (ok && held[kv.first]) r.pass(nm, kv.second[i].str() + " contains the checker's " + mine[kv.first].str(17));
      else r.fail(nm, box, "stated " + kv.second[i].str() + " does not contain the checker's enclosure " + mine[kv.first].str(17));
    }
}

// ======================================================================== freezing boundary

void check_freezing_boundary(const json& j, Report& r) {
  const json& in = field(j, "inputs", "certificate");
  Params P = params_from_json(merged_params(in, "inputs"), true, "inputs.params");
  P.model = model_of_inputs(in, "inputs");
  Consts c = make_consts(P);
  const std::string verdict = str_field(j, "verdict", "certificate");
  if (verdict != "freezing_boundary") {
    r.fail("verdict", "", "\"" + verdict + "\": the certificate proves nothing");
    check_stated_checks(j, {"bracket"}, {}, r);
    return;
  }
  const json& bj = field(j, "boundary", "certificate");
  if (!bj.is_array() || bj.size() != 2) throw BadInput("boundary: expected [\"a\", \"b\"] hex-float strings");
  const Ball a = hex_ball(bj[0], "boundary[0]"), b = hex_ball(bj[1], "boundary[1]");
  const std::string sa = str_field(j, "outcome_a", "certificate"), sb = str_field(j, "outcome_b", "certificate");
  auto status_of = [](const std::string& s, const std::string& where) {
    if (s == "verified") return StepStatus::step;
    if (s == "freezes") return StepStatus::freeze;
    throw BadInput(where + ": \"" + s + "\" (known: \"verified\", \"freezes\")");
  };
  const StepStatus wa = status_of(sa, "outcome_a"), wb = status_of(sb, "outcome_b");
  const std::string box = "[a, b] = [" + a.str(17) + ", " + b.str(17) + "]";
  bool ok = true;
  // a bracket: a < b, the two stated outcomes differ, and it lies in the stated search bracket
  if (!lt(a, b)) {
    r.fail("bracket", box, "a < b does not hold");
    ok = false;
  }
  if (wa == wb) {
    r.fail("bracket", box, "the same outcome (" + sa + ") at both ends: no boundary is bracketed");
    ok = false;
  }
  Ball w = parse_value(str_field(in, "w", "inputs"), "inputs.w"), w_hi = parse_value(str_field(in, "w_hi", "inputs"), "inputs.w_hi");
  if (!(le(w, a) && le(b, w_hi))) {
    r.fail("bracket", box, "not inside the stated search bracket [" + w.str(17) + ", " + w_hi.str(17) + "]");
    ok = false;
  }
  // both ends re-proven (the point step of the model the certificate names, over the parameter balls)
  for (int e = 0; e < 2 && ok; ++e) {
    const Ball& x = e == 0 ? a : b;
    const StepStatus want = e == 0 ? wa : wb;
    const std::string nm = e == 0 ? "outcome_a" : "outcome_b";
    StepBox s = step_box(c, x, true, false, false);
    if (s.status != want) {
      r.fail(nm, box, "stated " + (e == 0 ? sa : sb) + " at " + x.str(17) + " but fog-check finds " + to_string(s.status) +
                          (s.status == StepStatus::undecided ? " (" + s.why + ")" : ""));
      ok = false;
    } else {
      r.pass(nm, std::string(want == StepStatus::step ? "a first heel strike with omega < 0 before it" : "a freeze") + " at w = " +
                     x.str(17) + " (" + (P.model == Model::ip ? "closed form" : "validated Taylor integrator, Eq. 10") + ")");
    }
  }
  // the printed decimals must name the same doubles (informational text, checked for consistency)
  if (j.contains("boundary_decimal")) {
    const json& d = j["boundary_decimal"];
    if (!d.is_array() || d.size() != 2 || !d[0].is_string() || !d[1].is_string())
      throw BadInput("boundary_decimal: expected two decimal strings");
    for (int e = 0; e < 2; ++e) {
      const double v = std::strtod(d[size_t(e)].get<std::string>().c_str(), nullptr);
      if (!(v == (e == 0 ? a : b).mid_d())) {
        r.fail("boundary_decimal", box, "[" + std::to_string(e) + "] = " + d[size_t(e)].get<std::string>() + " is not the double of boundary[" + std::to_string(e) + "]");
        ok = false;
      }
    }
  }
  if (ok) r.pass("bracket", "the freezing boundary lies in " + box + " (the outcomes at its ends are proven and differ)");
  check_stated_checks(j, {"bracket"}, ok ? std::vector<std::string>{"bracket"} : std::vector<std::string>{}, r);
}

// ======================================================================== periodic orbit

void check_periodic_orbit(const json& j, Report& r) {
  const json& in = field(j, "inputs", "certificate");
  Params P = params_from_json(merged_params(in, "inputs"), true, "inputs.params");
  P.model = model_of_inputs(in, "inputs");
  const json& cl = field(j, "claims", "certificate");
  const int p = static_cast<int>(int_field(cl, "period", "claims", 1, 64));
  const json& bx = field(j, "boxes", "certificate");
  std::vector<Interval> U = intervals_of(field(bx, "uniqueness", "boxes"), "boxes.uniqueness");
  std::vector<Interval> E = intervals_of(field(bx, "enclosure", "boxes"), "boxes.enclosure");
  std::vector<std::string> conf;
  if (int(U.size()) != p || int(E.size()) != p) {
    r.fail("period", "", "claims.period = " + std::to_string(p) + " but the boxes have " + std::to_string(U.size()) + " / " +
                             std::to_string(E.size()) + " components");
    check_stated_checks(j, {"krawczyk_uniqueness_box", "krawczyk_enclosure", "enclosure_inside_uniqueness", "minimal_period", "stability"}, conf, r);
    return;
  }
  auto boxes_text = [](const std::vector<Interval>& X) {
    std::string s;
    for (auto& I : X) s += (s.empty() ? "" : " x ") + I.str();
    return s;
  };
  auto run_k = [&](const std::vector<Interval>& X, const char* name, std::vector<Ball>& K) -> bool {
    std::vector<Ball> B;
    for (auto& I : X) B.push_back(I.ball());
    KrawczykResult k = krawczyk(P, B, false);
    if (!k.ok) {
      r.fail(name, boxes_text(X), "Krawczyk operator not computable: " + k.why);
      return false;
    }
    for (int i = 0; i < p; ++i)
      if (!X[size_t(i)].contains_interior(k.K[size_t(i)])) {
        r.fail(name, boxes_text(X), "K(X) not inside the interior of X in component " + std::to_string(i + 1) + ": K = " + k.K[size_t(i)].str(17));
        return false;
      }
    K = k.K;
    r.pass(name, "K(X) inside int(X): a unique period-" + std::to_string(p) + " point of the multiple-shooting system in " + boxes_text(X));
    conf.push_back(name);
    return true;
  };
  std::vector<Ball> KU, KE;
  bool u_ok = run_k(U, "krawczyk_uniqueness_box", KU);
  bool e_ok = run_k(E, "krawczyk_enclosure", KE);
  bool inside = true;
  for (int i = 0; i < p; ++i) inside = inside && U[size_t(i)].contains(E[size_t(i)]);
  if (inside) {
    r.pass("enclosure_inside_uniqueness", "E inside U");
    conf.push_back("enclosure_inside_uniqueness");
  } else {
    r.fail("enclosure_inside_uniqueness", boxes_text(E), "E is not inside U");
  }
  if (cl.contains("unique_in_box") && bool_field(cl, "unique_in_box", "claims") && !u_ok)
    r.fail("unique_in_box", boxes_text(U), "claimed but the Krawczyk test over U failed");
  if (!e_ok) {
    check_stated_checks(j, {"krawczyk_uniqueness_box", "krawczyk_enclosure", "enclosure_inside_uniqueness", "minimal_period", "stability"}, conf, r);
    return;
  }
  std::vector<Ball> Z(static_cast<size_t>(p));
  for (int i = 0; i < p; ++i) intersect(KE[size_t(i)], E[size_t(i)].ball(), Z[size_t(i)]);
  tighten(P, Z, false, 2);
  // minimal period
  long mp = int_field(cl, "minimal_period", "claims", 0, 64);
  if (mp != 0) {
    std::string why;
    if (mp != p) r.fail("minimal_period", boxes_text(E), "claims.minimal_period = " + std::to_string(mp) + " but the orbit is a zero of the period-" + std::to_string(p) + " system");
    else if (!minimal_period(Z, p, why)) r.fail("minimal_period", boxes_text(E), why);
    else {
      r.pass("minimal_period", "every proper divisor of " + std::to_string(p) + " excluded (disjoint orbit boxes)");
      conf.push_back("minimal_period");
    }
  }
  // multiplier and stability
  Ball mult;
  std::string why;
  if (!multiplier(P, Z, mult, why)) {
    r.fail("multiplier", boxes_text(E), why);
  } else {
    const json empty = json::object();
    const json& res = j.contains("results") ? j["results"] : empty;
    bool mult_ok = true;
    if (res.contains("multiplier")) {
      Interval M = interval_of(res["multiplier"], "results.multiplier");
      if (M.contains(mult)) r.pass("results.multiplier", M.str() + " contains the checker's (f^p)' = " + mult.str(17));
      else {
        mult_ok = false;
        r.fail("results.multiplier", boxes_text(E), "stated " + M.str() + " does not contain the checker's (f^p)' = " + mult.str(17));
      }
    }
    std::string st = cl.contains("stability") ? str_field(cl, "stability", "claims") : "unknown";
    Ball am = abs(mult);
    if (st == "attracting" || st == "repelling") {
      bool ok = st == "attracting" ? lt(am, Ball(1)) : gt(am, Ball(1));
      if (ok && mult_ok) {
        r.pass("stability", st + ": |(f^p)'| " + (st == "attracting" ? "< 1" : "> 1") + " proven");
        conf.push_back("stability");
      } else if (!ok) {
        r.fail("stability", boxes_text(E), "claimed " + st + " but |(f^p)'| in " + am.str(17));
      }
    } else if (st != "unknown") {
      r.fail("stability", "", "unknown stability claim \"" + st + "\"");
    }
  }
  check_stated_checks(j, {"krawczyk_uniqueness_box", "krawczyk_enclosure", "enclosure_inside_uniqueness", "minimal_period", "stability"}, conf, r);
  if (j.contains("verdict") && j["verdict"] == "proven") {
    bool all = true;
    for (const char* n : {"krawczyk_uniqueness_box", "krawczyk_enclosure", "enclosure_inside_uniqueness", "minimal_period"})
      all = all && std::find(conf.begin(), conf.end(), n) != conf.end();
    if (!all) r.fail("verdict", "", "\"proven\" needs uniqueness, enclosure, E in U and the minimal period");
  }
}

// ======================================================================== covering

namespace {

struct IMat {
  fmpz_mat_t m;
  explicit IMat(slong n) { fmpz_mat_init(m, n, n); }
  IMat(slong r, slong c) { fmpz_mat_init(m, r, c); }
  ~IMat() { fmpz_mat_clear(m); }
  IMat(const IMat&) = delete;
  IMat& operator=(const IMat&) = delete;
};

/// primitive necklaces L_n = (1/n) sum_{d | n} mu(n/d) tr(A^d), exactly.
void necklaces(const std::vector<std::vector<int>>& A, int n, fmpz_t out) {
  const slong k = slong(A.size());
  auto mobius = [](int x) {
    int mu = 1;
    for (int q = 2; q * q <= x; ++q)
      if (x % q == 0) {
        x /= q;
        if (x % q == 0) return 0;
        mu = -mu;
      }
    if (x > 1) mu = -mu;
    return mu;
  };
  fmpz_zero(out);
  IMat M(k), P(k), T(k);
  for (slong i = 0; i < k; ++i)
    for (slong jj = 0; jj < k; ++jj) fmpz_set_si(fmpz_mat_entry(M.m, i, jj), A[size_t(i)][size_t(jj)]);
  fmpz_mat_one(P.m);
  fmpz_t tr;
  fmpz_init(tr);
  for (int d = 1; d <= n; ++d) {
    fmpz_mat_mul(T.m, P.m, M.m);
    fmpz_mat_set(P.m, T.m);
    if (n % d) continue;
    fmpz_mat_trace(tr, P.m);
    int mu = mobius(n / d);
    if (mu > 0) fmpz_add(out, out, tr);
    if (mu < 0) fmpz_sub(out, out, tr);
  }
  fmpz_fdiv_q_ui(out, out, static_cast<ulong>(n));
  fmpz_clear(tr);
}

}  // namespace

void check_covering(const json& j, Report& r) {
  const json& in = field(j, "inputs", "certificate");
  Params P = params_from_json(merged_params(in, "inputs"), true, "inputs.params");
  P.model = model_of_inputs(in, "inputs");
  Consts c = make_consts(P);
  std::vector<Interval> I = intervals_of(field(j, "intervals", "certificate"), "intervals");
  const size_t k = I.size();
  if (k == 0) throw BadInput("intervals: empty");
  const json& cl = field(j, "claims", "certificate");
  const json& ej = field(cl, "edges", "claims");
  std::vector<std::vector<int>> A(k, std::vector<int>(k, 0));
  if (!ej.is_array() || ej.size() != k) throw BadInput("claims.edges: must be a " + std::to_string(k) + " x " + std::to_string(k) + " matrix");
  for (size_t a = 0; a < k; ++a) {
    if (!ej[a].is_array() || ej[a].size() != k) throw BadInput("claims.edges[" + std::to_string(a) + "]: wrong length");
    for (size_t b = 0; b < k; ++b) {
      if (!ej[a][b].is_number_integer() || (ej[a][b] != 0 && ej[a][b] != 1)) throw BadInput("claims.edges: entries must be 0 or 1");
      A[a][b] = ej[a][b].get<int>();
    }
  }
  std::vector<std::string> conf;
  auto name_of = [&](size_t i) { return "I_" + std::to_string(i + 1) + " = " + I[i].str(); };
  // order and disjoint interiors
  bool order = true;
  for (size_t i = 0; i < k; ++i) {
    order = order && arf_cmp(I[i].lo(), I[i].hi()) < 0 && arf_sgn(I[i].hi()) < 0;
    if (i + 1 < k) order = order && arf_cmp(I[i].hi(), I[i + 1].lo()) <= 0;
  }
  if (!order) {
    r.fail("intervals", "", "need lo < hi < 0, sorted, with disjoint interiors");
    return;
  }
  // continuity: verified steps on a cover of each interval
  bool cont = true;
  for (size_t i = 0; i < k && cont; ++i) {
    std::vector<Ball> stack = {I[i].ball()};
    int pieces = 0;
    bool ok = true;
    std::string why;
    while (!stack.empty() && ok) {
      Ball b = stack.back();
      stack.pop_back();
      if (++pieces > 20000) {
        ok = false;
        why = "piece limit reached: " + why;
        break;
      }
      StepProof sp = prove_step(c, b);
      if (sp.status == StepStatus::step) continue;
      if (sp.status == StepStatus::freeze) {
        ok = false;
        why = "proven to freeze for w in " + b.str(17);
        break;
      }
      why = sp.why;
      if (b.rad_d() < 1e-15) {
        ok = false;
        break;
      }
      arf_t lo, hi;
      arf_init(lo);
      arf_init(hi);
      arb_get_lbound_arf(lo, b.get(), prec());
      arb_get_ubound_arf(hi, b.get(), prec());
      Ball m = b.mid(), L = Ball::exact(lo), H = Ball::exact(hi);
      stack.push_back(union_of(m, H));
      stack.push_back(union_of(L, m));
      arf_clear(lo);
      arf_clear(hi);
    }
    if (ok) r.pass("continuity " + name_of(i), "f continuous: every w verified to step (" + std::to_string(pieces) + " piece(s))");
    else {
      r.fail("continuity", name_of(i), why);
      cont = false;
    }
  }
  if (cont) conf.push_back("continuity");
  // f at the end points
  std::vector<StepBox> Fa(k), Fb(k);
  bool ends = true;
  for (size_t i = 0; i < k; ++i) {
    Fa[i] = step_box(c, I[i].lo_ball(), true);
    Fb[i] = step_box(c, I[i].hi_ball(), true);
    if (Fa[i].status != StepStatus::step || Fb[i].status != StepStatus::step) {
      r.fail("continuity", name_of(i), "step at an end point not verified");
      ends = false;
    }
  }
  if (!ends) {
    check_stated_checks(j, {"continuity", "coverings", "endpoint_condition", "entropy_bound", "periods"}, conf, r);
    return;
  }
  if (j.contains("results") && j["results"].contains("interval_info")) {
    const json& info = j["results"]["interval_info"];
    if (!info.is_array() || info.size() != k) throw BadInput("results.interval_info: must have one entry per interval");
    for (size_t i = 0; i < k; ++i) {
      for (const char* key : {"f_lo", "f_hi"}) {
        if (!info[i].contains(key)) continue;
        Interval S = interval_of(info[i][key], "results.interval_info." + std::string(key));
        const Ball& mine = std::string(key) == "f_lo" ? Fa[i].f : Fb[i].f;
        if (S.contains(mine)) r.pass(std::string("results.interval_info[") + std::to_string(i + 1) + "]." + key, S.str() + " contains f = " + mine.str(17));
        else r.fail(std::string("results.interval_info.") + key, name_of(i), "stated " + S.str() + " does not contain the checker's f = " + mine.str(17));
      }
      if (info[i].contains("continuous") && info[i]["continuous"] == true && !cont)
        r.fail("results.interval_info.continuous", name_of(i), "claimed but not confirmed");
    }
  }
  // coverings
  auto covers = [&](size_t a, size_t b) {
    Ball aj = I[b].lo_ball(), bj = I[b].hi_ball();
    return (le(Fa[a].f, aj) && le(bj, Fb[a].f)) || (le(Fb[a].f, aj) && le(bj, Fa[a].f));
  };
  bool cov = cont;
  for (size_t a = 0; a < k; ++a)
    for (size_t b = 0; b < k; ++b)
      if (A[a][b]) {
        if (cont && covers(a, b)) r.pass("covering I_" + std::to_string(a + 1) + " => I_" + std::to_string(b + 1), "f(I_" + std::to_string(a + 1) + ") contains I_" + std::to_string(b + 1) + " (end point images, intermediate value theorem)");
        else {
          cov = false;
          r.fail("coverings", "I_" + std::to_string(a + 1) + " => I_" + std::to_string(b + 1), "f(end points) do not straddle the target (or f not continuous)");
        }
      }
  if (j.contains("results") && j["results"].contains("proven_edges")) {
    const json& pe = j["results"]["proven_edges"];
    if (!pe.is_array() || pe.size() != k) throw BadInput("results.proven_edges: must be a k x k matrix");
    for (size_t a = 0; a < k; ++a)
      for (size_t b = 0; b < k; ++b) {
        if (!pe[a].is_array() || pe[a].size() != k) throw BadInput("results.proven_edges: must be a k x k matrix");
        if (pe[a][b] == 1 && !(cont && covers(a, b))) {
          cov = false;
          r.fail("results.proven_edges", "I_" + std::to_string(a + 1) + " => I_" + std::to_string(b + 1), "stated proven, not confirmed");
        }
      }
  }
  if (cov) conf.push_back("coverings");
  // endpoint condition: every shared end point maps outside the union
  bool endpoint = true;
  for (size_t i = 0; i + 1 < k; ++i) {
    if (arf_cmp(I[i].hi(), I[i + 1].lo()) != 0) continue;
    const Ball& fe = Fb[i].f;
    for (size_t q = 0; q < k; ++q)
      if (!(lt(fe, I[q].lo_ball()) || gt(fe, I[q].hi_ball()))) endpoint = false;
  }
  if (endpoint) {
    r.pass("endpoint_condition", "every shared end point is mapped outside the union of the intervals");
    conf.push_back("endpoint_condition");
  } else {
    r.fail("endpoint_condition", "", "a shared end point may map into the union");
  }
  // entropy bound: rho(A) >= c^(1/n) by A^n v >= c v (v = (A^m + ... + A^(m+s-1)) 1), exact integers
  bool entropy = false;
  if (cl.contains("log_entropy_lower")) {
    Ball L = hex_ball(cl["log_entropy_lower"], "claims.log_entropy_lower");
    const json& sp = field(cl, "spectral", "claims");
    long m = int_field(sp, "m", "claims.spectral", 0, 10000), n = int_field(sp, "n", "claims.spectral", 1, 10000);
    long s = sp.contains("s") ? int_field(sp, "s", "claims.spectral", 1, 10000) : 1;
    std::string cn = str_field(sp, "c_num", "claims.spectral"), cd = str_field(sp, "c_den", "claims.spectral");
    fmpz_t num, den;
    fmpz_init(num);
    fmpz_init(den);
    if (fmpz_set_str(num, cn.c_str(), 10) != 0 || fmpz_set_str(den, cd.c_str(), 10) != 0 || fmpz_sgn(den) <= 0)
      throw BadInput("claims.spectral.c_num/c_den: must be decimal integers, c_den > 0");
    const slong kk = slong(k);
    IMat M(kk), Pw(kk), T(kk), V(kk, 1), one(kk, 1), Bv(kk, 1), tmpv(kk, 1);
    for (slong a = 0; a < kk; ++a) {
      fmpz_one(fmpz_mat_entry(one.m, a, 0));
      for (slong b = 0; b < kk; ++b) fmpz_set_si(fmpz_mat_entry(M.m, a, b), A[size_t(a)][size_t(b)]);
    }
    fmpz_mat_one(Pw.m);
    for (long q = 0; q < m; ++q) {
      fmpz_mat_mul(T.m, Pw.m, M.m);
      fmpz_mat_set(Pw.m, T.m);
    }
    fmpz_mat_zero(V.m);
    for (long q = 0; q < s; ++q) {  // V += A^(m+q) 1
      fmpz_mat_mul(tmpv.m, Pw.m, one.m);
      fmpz_mat_add(V.m, V.m, tmpv.m);
      fmpz_mat_mul(T.m, Pw.m, M.m);
      fmpz_mat_set(Pw.m, T.m);
    }
    fmpz_mat_set(Bv.m, V.m);
    for (long q = 0; q < n; ++q) {
      fmpz_mat_mul(tmpv.m, M.m, Bv.m);
      fmpz_mat_set(Bv.m, tmpv.m);
    }
    bool sub = !fmpz_mat_is_zero(V.m) && fmpz_sgn(num) > 0;
    fmpz_t lhs, rhs;
    fmpz_init(lhs);
    fmpz_init(rhs);
    for (slong a = 0; a < kk && sub; ++a) {
      fmpz_mul(lhs, fmpz_mat_entry(Bv.m, a, 0), den);
      fmpz_mul(rhs, fmpz_mat_entry(V.m, a, 0), num);
      sub = fmpz_cmp(lhs, rhs) >= 0;
    }
    Ball cb;
    arb_fmpz_div_fmpz(cb.get(), num, den, prec());
    fmpz_clear(lhs);
    fmpz_clear(rhs);
    fmpz_clear(num);
    fmpz_clear(den);
    Ball bound = cb.pos() ? log(cb) / Ball(n) : Ball(0);
    bool need_end = false;
    for (size_t i = 0; i + 1 < k; ++i) need_end = need_end || arf_cmp(I[i].hi(), I[i + 1].lo()) == 0;
    if (!sub) r.fail("entropy_bound", "", "A^n v >= c v does not hold for the stated c = " + cn + "/" + cd);
    else if (!le(L, bound)) r.fail("entropy_bound", "", "stated log_entropy_lower " + L.str(17) + " exceeds log(c)/n = " + bound.str(17));
    else if (!(cont && cov)) r.fail("entropy_bound", "", "needs continuity and every covering");
    else if (need_end && !endpoint) r.fail("entropy_bound", "", "needs the endpoint condition (intervals share end points)");
    else {
      entropy = true;
      r.pass("entropy_bound", "h_top >= log rho(A) >= log(" + cn + "/" + cd + ")/" + std::to_string(n) + " in " + bound.str(17) + " >= stated " + L.str(17));
      conf.push_back("entropy_bound");
    }
  }
  // periods forced by the graph
  bool periods_ok = true;
  bool exact = cl.contains("exact_periods") && bool_field(cl, "exact_periods", "claims");
  if (exact && !endpoint) {
    periods_ok = false;
    r.fail("exact_periods", "", "minimal periods need the endpoint condition");
  }
  if (cl.contains("periods")) {
    const json& ps = cl["periods"];
    if (!ps.is_array()) throw BadInput("claims.periods: must be an array");
    for (size_t q = 0; q < ps.size(); ++q) {
      const std::string where = "claims.periods[" + std::to_string(q) + "]";
      int n = static_cast<int>(int_field(ps[q], "n", where, 1, 1000));
      const json& loop = field(ps[q], "loop", where);
      if (!loop.is_array()) throw BadInput(where + ".loop: must be an array");
      std::vector<int> L;
      for (auto& v : loop) {
        if (!v.is_number_integer() || v.get<int>() < 1 || v.get<int>() > int(k)) throw BadInput(where + ".loop: 1-based interval indices");
        L.push_back(v.get<int>() - 1);
      }
      bool ok = int(L.size()) == n && cov;
      for (size_t a = 0; ok && a < L.size(); ++a) ok = A[size_t(L[a])][size_t(L[(a + 1) % L.size()])] == 1;
      bool primitive = true;
      for (int d = 1; d < n && ok; ++d) {
        if (n % d) continue;
        bool rep = true;
        for (int a = 0; a < n && rep; ++a) rep = L[size_t(a)] == L[size_t((a + d) % n)];
        if (rep) primitive = false;
      }
      if (!ok) {
        periods_ok = false;
        r.fail("periods", "n = " + std::to_string(n), "the loop is not a closed walk of length n in the confirmed covering graph");
        continue;
      }
      if (exact && !primitive) {
        periods_ok = false;
        r.fail("periods", "n = " + std::to_string(n), "the loop is a power of a shorter word: it does not force minimal period n");
        continue;
      }
      if (ps[q].contains("orbit_count_lower_bound")) {
        std::string cnt = str_field(ps[q], "orbit_count_lower_bound", where);
        fmpz_t claimed, mine;
        fmpz_init(claimed);
        fmpz_init(mine);
        if (fmpz_set_str(claimed, cnt.c_str(), 10) != 0) throw BadInput(where + ".orbit_count_lower_bound: decimal integer");
        necklaces(A, n, mine);
        bool good = fmpz_cmp(claimed, mine) <= 0 && (exact || fmpz_cmp_ui(claimed, 1) <= 0);
        char* ms = fmpz_get_str(nullptr, 10, mine);
        std::string mstr = ms;
        flint_free(ms);
        fmpz_clear(claimed);
        fmpz_clear(mine);
        if (!good) {
          periods_ok = false;
          r.fail("periods", "n = " + std::to_string(n), "stated " + cnt + " orbits, the graph forces " + mstr + " primitive necklaces" + (exact ? "" : " (and counts need exact periods)"));
          continue;
        }
      }
    }
    if (periods_ok) {
      r.pass("periods", std::to_string(ps.size()) + " loop(s): closed walks of the covering graph" + std::string(exact ? ", primitive: minimal periods, orbit counts <= primitive necklaces" : ""));
      conf.push_back("periods");
    }
  }
  check_stated_checks(j, {"continuity", "coverings", "endpoint_condition", "entropy_bound", "periods"}, conf, r);
  if (j.contains("verdict") && j["verdict"] == "proven" && !(cont && cov && entropy))
    r.fail("verdict", "", "\"proven\" needs continuity, the coverings and the entropy bound");
}

}  // namespace fogcheck
