// proofs/common/check_cascade.cpp -- see check_cascade.hpp (the checks and their rationale).
#include "check_cascade.hpp"

#include <mpfr.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fog/ip_model.hpp"
#include "fog/params.hpp"
#include "fog/rigorous/cascade.hpp"
#include "fog/rigorous/cascade_point.hpp"
#include "fog/rigorous/flip_normal_form.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/verified_step.hpp"
#include "fog/value.hpp"

namespace fog::proofs::cascade_check {

using nlohmann::json;
using MP = rigorous::IntervalMP;
using V = rigorous::IV<MP>;

namespace {

/// One failed item (the [FAIL] line is already printed).
struct ItemFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Checker {
 public:
  Result res;
  void pass(const std::string& name, const std::string& what) {
    ++res.passes;
    double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::printf("[PASS] %s: %s (%.2f s)\n", name.c_str(), what.c_str(), sec);
  }
  void note(const std::string& name, const std::string& what) {
    ++res.notes;
    std::printf("[NOTE] %s: %s\n", name.c_str(), what.c_str());
  }
  [[noreturn]] void fail(const std::string& name, const std::string& why) {
    std::printf("[FAIL] %s: %s\n", name.c_str(), why.c_str());
    throw ItemFailed(name + ": " + why);
  }
  /// Runs one item; a failure (or malformed data) is recorded and the next item is checked.
  template <class F>
  bool item(const std::string& name, F&& f) {
    t0_ = std::chrono::steady_clock::now();
    try {
      f();
      return true;
    } catch (const ItemFailed& e) {
      res.failures.push_back(e.what());
    } catch (const std::exception& e) {
      std::printf("[FAIL] %s: malformed entry: %s\n", name.c_str(), e.what());
      res.failures.push_back(name + ": malformed entry: " + e.what());
    }
    return false;
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

const json& need(Checker& ck, const std::string& name, const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) ck.fail(name, std::string("missing field ") + key);
  return j[key];
}
/// [lo, hi] as exact hex-float strings; throws on malformed input.
MP iv_mp(const json& j) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_string() || !j[1].is_string())
    throw std::invalid_argument("interval: expected [\"lo\", \"hi\"] hex-float strings, got " + j.dump().substr(0, 80));
  double lo = rigorous::parse_hex(j[0].get<std::string>()), hi = rigorous::parse_hex(j[1].get<std::string>());
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("interval: need finite lo <= hi");
  return V::from_bounds(lo, hi);
}
std::vector<MP> boxes_mp(Checker& ck, const std::string& name, const json& j, std::size_t n) {
  if (!j.is_array() || j.size() != n)
    ck.fail(name, "box must have " + std::to_string(n) + " components, has " + std::to_string(j.is_array() ? j.size() : 0));
  std::vector<MP> X;
  for (const auto& b : j) X.push_back(iv_mp(b));
  return X;
}
int int_field(Checker& ck, const std::string& name, const json& j, const char* key, int lo, int hi) {
  const json& v = need(ck, name, j, key);
  if (!v.is_number_integer()) ck.fail(name, std::string(key) + " must be an integer");
  int x = v.get<int>();
  if (x < lo || x > hi) ck.fail(name, std::string(key) + " = " + std::to_string(x) + " out of [" + std::to_string(lo) + ", " +
                                          std::to_string(hi) + "]");
  return x;
}
bool claims_proven(const json& e) { return e.is_object() && e.contains("proven") && e["proven"] == true; }

/// Notes keys the checker does not know (never a rejection).
void note_unknown_keys(Checker& ck, const std::string& name, const json& e, const std::set<std::string>& known) {
  if (!e.is_object()) return;
  for (auto it = e.begin(); it != e.end(); ++it)
    if (!known.count(it.key())) ck.note(name, "field '" + it.key() + "' is not re-verified by this checker (ignored)");
}

/// The checker's evidence for one verified level, available to extra checks.
struct LevelContext {
  const IPParams* P = nullptr;
  int k = 0, period = 0;
  std::vector<MP> Z;  ///< tight enclosure (x_0..x_{p-1}, phi) of the unique zero (Krawczyk, MPFI)
  std::vector<cascade::StepJet<MP>> jets;  ///< jets of the map over Z_i x Z_phi (f, f', derivatives)
  MP slope;           ///< d(multiplier)/dphi along the branch, enclosed over Z
};

/// Per-level claims beyond the Krawczyk box (keys handled here are added to `handled`):
/// "normal_form", the second (normal-form) non-degeneracy condition of the flip.
void check_level_extras(Checker& ck, const std::string& name, const json& L, const LevelContext& ctx,
                        std::set<std::string>& handled) {
  if (!L.contains("normal_form")) return;
  handled.insert("normal_form");
  // The second non-degeneracy condition of the flip: c = a^2 + b (a = g''/2, b = g'''/6 for
  // g = f^p at the flip point) re-enclosed in MPFI over the checker's own enclosure Z of the zero
  // (flip_normal_form: Taylor jets of every step with the first crossing proven by verified_step).
  const json& nf = L["normal_form"];
  const std::string nm = name + " normal_form";
  if (!nf.is_object()) ck.fail(nm, "must be an object");
  std::vector<MP> x(ctx.Z.begin(), ctx.Z.begin() + ctx.period);
  rigorous::FlipNormalForm<MP> r = rigorous::flip_normal_form<MP>(*ctx.P, x, ctx.Z.back());
  if (!r.computed) ck.fail(nm, "could not re-enclose the normal-form coefficients: " + r.reason);
  const std::pair<const char*, const MP*> fields[] = {{"c", &r.c}, {"g1", &r.g1}, {"g2", &r.g2}, {"g3", &r.g3}};
  for (const auto& [key, mine] : fields) {
    if (!nf.contains(key)) continue;
    MP stated = iv_mp(nf[key]);
    if (!V::subset(*mine, stated))
      ck.fail(nm, std::string("stated ") + key + " " + V::str(stated) + " does not contain the checker's " + V::str(*mine));
  }
  if (nf.value("nondegenerate", false) && V::possibly_zero(r.c))
    ck.fail(nm, "claims non-degenerate but 0 is in the checker's c = " + V::str(r.c));
  if (nf.value("supercritical", false) && !V::certainly_pos(r.c))
    ck.fail(nm, "claims supercritical but c > 0 is not certain: c in " + V::str(r.c));
  if (nf.value("nondegenerate", false) && nf.contains("c") && V::possibly_zero(iv_mp(nf["c"])))
    ck.fail(nm, "claims non-degenerate but the stated c contains 0");
  ck.pass(nm, "c = a^2 + b in " + V::str(r.c) +
                  (V::certainly_pos(r.c) ? " > 0: supercritical" : V::certainly_neg(r.c) ? " < 0: subcritical" : "") +
                  " (g' in " + V::str(r.g1) + ")");
}

/// Tightens an enclosure Z of the unique zero by Z <- K(Z) cap Z (valid for any box containing
/// the zero). Stops when no longer contracting.
void tighten(const IPParams& P, bool with_phi, std::vector<MP>& Z, int rounds) {
  for (int r = 0; r < rounds; ++r) {
    rigorous::KrawczykCheck<MP> c = rigorous::krawczyk_check<MP>(P, with_phi, Z);
    if (c.K.size() != Z.size()) return;
    double before = 0, after = 0;
    std::vector<MP> N(Z.size());
    for (std::size_t i = 0; i < Z.size(); ++i) {
      if (!V::intersect(c.K[i], Z[i], N[i])) return;  // impossible if Z contains the zero
      before = std::max(before, V::width(Z[i]));
      after = std::max(after, V::width(N[i]));
    }
    Z = N;
    if (!(after < 0.5 * before)) return;
  }
}

/// Schur complement d(multiplier)/dphi = e - c' A^{-1} b of the bordered Jacobian.
MP schur_slope(const cascade::ExtendedSystem<MP>& E) {
  const std::size_t p = E.a.size();
  MP Pi(1);
  for (std::size_t i = 0; i < p; ++i) Pi = Pi * E.a[i];
  MP den = Pi - MP(1), s = E.e;
  for (std::size_t i = 0; i < p; ++i) {
    // S_i = sum_{m=0}^{p-1} b_{i+m} prod_{l=m+1}^{p-1} a_{i+l} by Horner: S = b_i, then
    // S = S a_{i+m} + b_{i+m} for m = 1..p-1 (indices mod p); y_i = S_i / (Pi - 1) solves A y = b
    MP S = E.b[i];
    for (std::size_t m = 1; m < p; ++m) S = S * E.a[(i + m) % p] + E.b[(i + m) % p];
    s = s - E.c[i] * (S / den);
  }
  return s;
}

struct VerifiedLevel {
  bool ok = false;
  MP phi;  ///< the STORED phi enclosure (proven to contain phi_k once ok)
};

void check_level(Checker& ck, const std::string& name, const IPParams& P, const json& L,
                 std::map<int, VerifiedLevel>& levels) {
  int k = int_field(ck, name, L, "k", 1, 20);
  int p = 1 << (k - 1);
  if (levels.count(k)) ck.fail(name, "duplicate level");
  if (L.contains("period") && L["period"] != p) ck.fail(name, "period must be 2^(k-1) = " + std::to_string(p));
  std::vector<MP> X = boxes_mp(ck, name, need(ck, name, L, "box"), std::size_t(p) + 1);
  MP phi_stored = iv_mp(need(ck, name, L, "phi"));
  rigorous::KrawczykCheck<MP> kc = rigorous::krawczyk_check<MP>(P, true, X);
  if (!kc.inside)
    ck.fail(name, "Krawczyk K(box) not inside int(box) in IntervalMP: " + to_string(kc.status) + ": " + kc.reason);
  std::vector<MP> Z(X.size());
  for (std::size_t i = 0; i < X.size(); ++i) V::intersect(kc.K[i], X[i], Z[i]);
  tighten(P, true, Z, 2);
  const MP& phi = Z[std::size_t(p)];
  if (!V::subset(phi, phi_stored))
    ck.fail(name, "stored phi " + V::str(phi_stored) + " does not contain the checker's phi_k enclosure " + V::str(phi));
  if (p > 1 && !(V::certainly_lt(Z[0], Z[std::size_t(p / 2)]) || V::certainly_gt(Z[0], Z[std::size_t(p / 2)])))
    ck.fail(name, "minimal period " + std::to_string(p) + " not proven: x_0 and x_p/2 enclosures overlap");
  // transversality: jets over Z, Schur complement
  LevelContext ctx;
  ctx.P = &P;
  ctx.k = k;
  ctx.period = p;
  ctx.Z = Z;
  {
    IPRaw<MP> raw = ip_raw<MP>(P);
    raw.phi = phi;
    cascade::JetConstants<MP> jc(raw);
    std::vector<MP> x(Z.begin(), Z.begin() + p);
    for (int i = 0; i < p; ++i) {
      rigorous::BoxJet<MP> bj = rigorous::box_jet<MP>(jc, x[std::size_t(i)], rigorous::VerifiedStepOptions{});
      if (bj.status != rigorous::ProofStatus::verified)
        ck.fail(name, "jet over orbit point " + std::to_string(i) + ": " + bj.reason);
      ctx.jets.push_back(bj.jet);
    }
    ctx.slope = schur_slope(cascade::extended_system(x, ctx.jets));
  }
  if (V::possibly_zero(ctx.slope))
    ck.fail(name, "transversality not proven: d(multiplier)/dphi in " + V::str(ctx.slope) + " may vanish");
  if (L.contains("slope")) {
    MP stated = iv_mp(L["slope"]), tmp;
    if (!V::subset(ctx.slope, stated))
      ck.fail(name, "stated slope " + V::str(stated) + " does not contain the checker's d(multiplier)/dphi " +
                        V::str(ctx.slope) + (V::intersect(ctx.slope, stated, tmp) ? " (they only intersect)" : " (disjoint)"));
  }
  if (L.contains("transversal") && L["transversal"] != true) ck.fail(name, "claims proven but transversal is not true");
  if (L.contains("minimal_period") && L["minimal_period"] != true) ck.fail(name, "claims proven but minimal_period is not true");
  std::set<std::string> known = {"k", "period", "arithmetic", "proven", "reason", "seconds", "phi", "phi_decimal",
                                 "slope", "transversal", "minimal_period", "box"};
  check_level_extras(ck, name, L, ctx, known);
  note_unknown_keys(ck, name, L, known);
  levels[k] = {true, phi_stored};
  ck.pass(name, "unique period-" + std::to_string(p) + " orbit with multiplier -1 at phi_" + std::to_string(k) + " in " +
                    V::str(phi) + " (inside the stored " + V::str(phi_stored) + "), minimal period " + std::to_string(p) +
                    ", d(multiplier)/dphi in " + V::str(ctx.slope) + " (transversal)");
}

const VerifiedLevel& level_needed(Checker& ck, const std::string& name, const std::map<int, VerifiedLevel>& levels,
                                  int k, const char* why) {
  auto it = levels.find(k);
  if (it == levels.end() || !it->second.ok)
    ck.fail(name, std::string(why) + " needs level " + std::to_string(k) + ", which is not verified");
  return it->second;
}

void check_window(Checker& ck, const std::string& name, const IPParams& P0, const json& W,
                  const std::map<int, VerifiedLevel>& levels) {
  int w = int_field(ck, name, W, "window", 0, 19);
  int p = 1 << w;
  if (W.contains("period") && W["period"] != p) ck.fail(name, "period must be 2^window = " + std::to_string(p));
  const json& ph = need(ck, name, W, "phi");
  if (!ph.is_string()) ck.fail(name, "phi must be exact text (a JSON string)");
  IPParams P = P0;
  try {
    P.phi = Value(ph.get<std::string>());
    P.validate();
  } catch (const std::exception& e) {
    ck.fail(name, std::string("phase: ") + e.what());
  }
  std::vector<MP> X = boxes_mp(ck, name, need(ck, name, W, "box"), std::size_t(p));
  rigorous::KrawczykCheck<MP> kc = rigorous::krawczyk_check<MP>(P, false, X);
  if (!kc.inside)
    ck.fail(name, "Krawczyk K(box) not inside int(box) at phi = " + ph.get<std::string>() + ": " + to_string(kc.status) +
                      ": " + kc.reason);
  std::vector<MP> Z(X.size());
  for (std::size_t i = 0; i < X.size(); ++i) V::intersect(kc.K[i], X[i], Z[i]);
  tighten(P, false, Z, 1);
  // multiplier over Z (contains the orbit)
  rigorous::KrawczykCheck<MP> kz = rigorous::krawczyk_check<MP>(P, false, Z);
  if (kz.K.size() != Z.size()) ck.fail(name, "multiplier over the tight boxes: " + kz.reason);
  const MP& mult = kz.multiplier;
  if (!V::certainly_lt(Math<MP>::abs(mult), MP(1)))
    ck.fail(name, "attracting not proven: multiplier in " + V::str(mult));
  if (W.contains("multiplier")) {
    MP stated = iv_mp(W["multiplier"]);
    if (!V::subset(mult, stated))
      ck.fail(name, "stated multiplier " + V::str(stated) + " does not contain the checker's " + V::str(mult));
  }
  if (p > 1 && !(V::certainly_lt(Z[0], Z[std::size_t(p / 2)]) || V::certainly_gt(Z[0], Z[std::size_t(p / 2)])))
    ck.fail(name, "minimal period " + std::to_string(p) + " not proven: x_0 and x_p/2 enclosures overlap");
  MP phase = Math<MP>::from_value(P.phi);
  std::string where;
  if (w >= 1) {
    const VerifiedLevel& up = level_needed(ck, name, levels, w, "the window's upper end phi_w");
    if (!V::certainly_lt(phase, up.phi)) ck.fail(name, "phase not certainly below phi_" + std::to_string(w));
  }
  const VerifiedLevel& lo = level_needed(ck, name, levels, w + 1, "the window's lower end phi_{w+1}");
  if (!V::certainly_gt(phase, lo.phi)) ck.fail(name, "phase not certainly above phi_" + std::to_string(w + 1));
  note_unknown_keys(ck, name, W, {"window", "period", "phi", "proven", "reason", "multiplier", "box"});
  ck.pass(name, "phi = " + ph.get<std::string>() + " in (phi_" + std::to_string(w + 1) + ", " +
                    (w >= 1 ? "phi_" + std::to_string(w) : std::string("+inf")) + "): unique period-" + std::to_string(p) +
                    " orbit, minimal period " + std::to_string(p) + ", multiplier in " + V::str(mult) + " (attracting)");
}

void check_delta(Checker& ck, const std::string& name, const json& D, const std::map<int, VerifiedLevel>& levels) {
  int k = int_field(ck, name, D, "k", 2, 19);
  const MP& a = level_needed(ck, name, levels, k - 1, "delta_k").phi;
  const MP& b = level_needed(ck, name, levels, k, "delta_k").phi;
  const MP& c = level_needed(ck, name, levels, k + 1, "delta_k").phi;
  MP den = c - b;
  if (V::possibly_zero(den)) ck.fail(name, "phi_{k+1} - phi_k may vanish");
  MP d = (b - a) / den;
  MP stated = iv_mp(need(ck, name, D, "delta"));
  if (!V::subset(d, stated))
    ck.fail(name, "stated " + V::str(stated) + " does not contain the re-computed " + V::str(d));
  note_unknown_keys(ck, name, D, {"k", "delta", "decimal"});
  ck.pass(name, "(phi_k - phi_{k-1}) / (phi_{k+1} - phi_k) in " + V::str(d) + " (inside the stated interval)");
}

/// f^n over a box in IntervalMP, every step verified (box certainly < 0); false + why otherwise.
bool iterate_mp(const IPConstants<MP>& c, MP box, int n, MP& out, std::string& why) {
  for (int j = 0; j < n; ++j) {
    if (!V::certainly_neg(box)) {
      why = "iterate " + std::to_string(j) + " " + V::str(box) + " not certainly < 0";
      return false;
    }
    rigorous::VerifiedStep<MP> vs = rigorous::verified_step<MP>(c, box);
    if (vs.status != rigorous::VStatus::verified) {
      why = "iterate " + std::to_string(j) + " from " + V::str(box) + ": " + to_string(vs.status) + ": " + vs.reason;
      return false;
    }
    box = vs.f;
  }
  out = box;
  return true;
}

void check_chaos(Checker& ck, const std::string& name, const IPParams& P0, const json& C,
                 const std::map<int, VerifiedLevel>& levels) {
  const json& ph = need(ck, name, C, "phi");
  if (!ph.is_string()) ck.fail(name, "phi must be exact text (a JSON string)");
  IPParams P = P0;
  try {
    P.phi = Value(ph.get<std::string>());
    P.validate();
  } catch (const std::exception& e) {
    ck.fail(name, std::string("phase: ") + e.what());
  }
  int n = int_field(ck, name, C, "n", 1, 256);
  const json& var = need(ck, name, C, "variant");
  if (!var.is_string() || (var != "low" && var != "high")) ck.fail(name, "variant must be \"low\" or \"high\"");
  const bool high = var == "high";
  double u[4];
  const char* keys[4] = {"u1", "u2m", "u2p", "u3"};
  for (int i = 0; i < 4; ++i) {
    const json& v = need(ck, name, C, keys[i]);
    if (!v.is_string()) ck.fail(name, std::string(keys[i]) + " must be a hex-float string");
    u[i] = rigorous::parse_hex(v.get<std::string>());
  }
  if (!(u[0] < u[1] && u[1] < u[2] && u[2] < u[3] && u[3] < 0)) ck.fail(name, "need u1 < u2m < u2p < u3 < 0");
  IPConstants<MP> c = ip_constants(ip_raw<MP>(P));
  MP F[4];
  std::string why;
  for (int i = 0; i < 4; ++i)
    if (!iterate_mp(c, V::make_point(u[i]), n, F[i], why)) ck.fail(name, std::string("f^n(") + keys[i] + "): " + why);
  const MP U1 = V::make_point(u[0]), U3 = V::make_point(u[3]);
  bool cover = high ? (V::certainly_gt(F[0], U3) && V::certainly_gt(F[3], U3) && V::certainly_lt(F[1], U1) &&
                       V::certainly_lt(F[2], U1))
                    : (V::certainly_lt(F[0], U1) && V::certainly_lt(F[3], U1) && V::certainly_gt(F[1], U3) &&
                       V::certainly_gt(F[2], U3));
  if (!cover)
    ck.fail(name, std::string("covering inequalities of variant ") + (high ? "high" : "low") + " fail: f^n(u1) " +
                      V::str(F[0]) + ", f^n(u2m) " + V::str(F[1]) + ", f^n(u2p) " + V::str(F[2]) + ", f^n(u3) " + V::str(F[3]));
  if (C.contains("images")) {
    const json& im = C["images"];
    const char* ik[4] = {"f^n(u1)", "f^n(u2m)", "f^n(u2p)", "f^n(u3)"};
    for (int i = 0; i < 4; ++i) {
      MP stated = iv_mp(need(ck, name, im, ik[i]));
      if (!V::subset(F[i], stated))
        ck.fail(name, std::string("stated ") + ik[i] + " " + V::str(stated) + " does not contain the checker's " + V::str(F[i]));
    }
  }
  // continuity of f^n on I1 = [u1, u2m] and I2 = [u2p, u3]
  int pieces = 0;
  const int max_pieces = 4096;  // the bound prove_horseshoe uses
  for (auto [a, b] : {std::pair<double, double>{u[0], u[1]}, std::pair<double, double>{u[2], u[3]}}) {
    std::vector<std::pair<double, double>> stack;
    const int n0 = 16;
    for (int i = n0 - 1; i >= 0; --i) {
      double lo = (i == 0) ? a : a + (b - a) * i / n0, hi = (i == n0 - 1) ? b : a + (b - a) * (i + 1) / n0;
      stack.push_back({lo, hi});
    }
    // adjacent pieces share their end points exactly (same double expression), so they cover [a, b]
    while (!stack.empty()) {
      auto [lo, hi] = stack.back();
      stack.pop_back();
      if (++pieces > max_pieces) ck.fail(name, "continuity: piece limit " + std::to_string(max_pieces) + " reached: " + why);
      MP out;
      if (iterate_mp(c, V::from_bounds(lo, hi), n, out, why)) continue;
      double mid = 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi)) ck.fail(name, "continuity: cannot split further: " + why);
      stack.push_back({mid, hi});
      stack.push_back({lo, mid});
    }
  }
  // entropy: log(2)/n rounded down (MPFR) >= the stated bound > 0
  const json& eb = need(ck, name, C, "entropy_lower_bound");
  if (!eb.is_string()) ck.fail(name, "entropy_lower_bound must be a hex-float string");
  double stated = rigorous::parse_hex(eb.get<std::string>());
  mpfr_t L;
  mpfr_init2(L, 256);
  mpfr_const_log2(L, MPFR_RNDD);
  mpfr_div_ui(L, L, static_cast<unsigned long>(n), MPFR_RNDD);
  bool ok_bound = mpfr_cmp_d(L, stated) >= 0;
  double Ld = mpfr_get_d(L, MPFR_RNDD);
  mpfr_clear(L);
  if (!(stated > 0)) ck.fail(name, "stated entropy bound is not positive");
  if (!ok_bound) ck.fail(name, "stated entropy bound " + rigorous::hex(stated) + " exceeds log(2)/" + std::to_string(n) + " >= " + rigorous::hex(Ld));
  if (C.contains("beyond_last_level") && C["beyond_last_level"] == true) {
    int lk = int_field(ck, name, C, "last_level", 1, 20);
    const VerifiedLevel& lv = level_needed(ck, name, levels, lk, "beyond_last_level");
    if (!V::certainly_lt(Math<MP>::from_value(P.phi), lv.phi))
      ck.fail(name, "beyond_last_level: phase not certainly below phi_" + std::to_string(lk));
  }
  note_unknown_keys(ck, name, C, {"phi", "n", "variant", "u1", "u2m", "u2p", "u3", "proven", "reason", "beyond_last_level",
                                  "last_level", "entropy_lower_bound", "entropy_lower_bound_decimal", "images"});
  char buf[160];
  std::snprintf(buf, sizeof buf, "2-horseshoe of f^%d (variant %s, %d continuity pieces): h_top >= log(2)/%d >= %.17g >= stated",
                n, high ? "high" : "low", pieces, n, Ld);
  ck.pass(name, std::string(buf) + "; f^n(u1) in " + V::str(F[0]) + ", f^n(u3) in " + V::str(F[3]));
}

/// Parameters of the certificate (inputs.params, exact texts; phi is an unknown / per item).
IPParams cascade_params(const json& pj) {
  if (!pj.is_object()) throw std::invalid_argument("inputs.params is not an object");
  if (pj.contains("model") && pj["model"] != "inverted_pendulum")
    throw std::invalid_argument("params: model must be inverted_pendulum");
  if (pj.contains("phi")) throw std::invalid_argument("params: must not fix phi (the cascade's unknown)");
  auto text = [&](const char* k) -> std::string {
    if (!pj.contains(k) || !pj[k].is_string()) throw std::invalid_argument(std::string("params: missing exact text ") + k);
    return pj[k].get<std::string>();
  };
  IPParams p;
  p.g = Value(text("g"));
  p.l = Value(text("l"));
  p.m = Value(text("m"));
  p.theta_reset = Value(text("theta_reset"));
  p.f1 = Value(text("f1"));
  p.f2 = Value(text("f2"));
  p.tau_l = Value(text("tau_l"));
  p.tau_r = Value(text("tau_r"));
  p.hip_rule = parse_hip_angle_rule(text("hip_rule"));
  if (p.hip_rule == HipAngleRule::fixed) p.theta_h = Value(text("theta_h"));
  p.clock = parse_forcing_clock(text("clock"));
  p.phi = Value("-1.37");  // placeholder: replaced by the unknown / the exact phase of each item
  p.validate();
  if (p.clock != ForcingClock::per_step) throw std::invalid_argument("params: the step map needs clock per_step");
  return p;
}

}  // namespace

Result check_cascade_certificate(const json& j) {
  Checker ck;
  IPParams P;
  bool params_ok = ck.item("parameters", [&] {
    try {
      P = cascade_params(need(ck, "parameters", need(ck, "parameters", j, "inputs"), "params"));
    } catch (const ItemFailed&) {
      throw;
    } catch (const std::exception& e) {
      ck.fail("parameters", e.what());
    }
    ck.pass("parameters", "exact texts re-enclosed in IntervalMP (tau_l = " + P.tau_l.text() + ", tau_r = " + P.tau_r.text() +
                              ")");
  });
  if (!params_ok) return ck.res;
  // a cascade of the nonlinear model (prove-cascade --model ip-nonlinear): this same-code re-check
  // runs the closed-form step in IntervalMP, which is not that map; refused, not re-checked silently
  // in the small-angle model
  const bool nl_ok = ck.item("model", [&] {
    const std::string model = j.contains("inputs") ? j["inputs"].value("model", std::string("ip")) : "ip";
    if (model != "ip")
      ck.fail("model", "'" + model + "': the cascade re-check exists for the closed-form model (ip) only");
  });
  if (!nl_ok) return ck.res;
  ck.item("all_proven", [&] {
    if (!j.contains("all_proven") || j["all_proven"] != true)
      ck.fail("all_proven", "the certificate does not claim all_proven = true (a partial proof is not accepted)");
  });
  std::map<int, VerifiedLevel> levels;
  const json empty = json::array();
  auto list = [&](const char* key, bool required) -> const json& {
    if (!j.contains(key)) {
      if (required) ck.item(key, [&] { ck.fail(key, "missing"); });
      return empty;
    }
    if (!j[key].is_array()) {
      ck.item(key, [&] { ck.fail(key, "must be an array"); });
      return empty;
    }
    return j[key];
  };
  const json& LV = list("levels", true);
  if (LV.empty()) ck.item("levels", [&] { ck.fail("levels", "no levels"); });
  for (std::size_t i = 0; i < LV.size(); ++i) {
    const json& L = LV[i];
    std::string name = "level " + (L.is_object() && L.contains("k") ? L["k"].dump() : "#" + std::to_string(i + 1));
    if (!claims_proven(L)) {
      ck.item(name, [&] { ck.fail(name, "not claimed proven"); });
      continue;
    }
    ck.item(name, [&] { check_level(ck, name, P, L, levels); });
  }
  for (const auto& W : list("windows", false)) {
    std::string name = "window " + (W.is_object() && W.contains("window") ? W["window"].dump() : "?");
    if (!claims_proven(W)) {
      ck.item(name, [&] { ck.fail(name, "not claimed proven"); });
      continue;
    }
    ck.item(name, [&] { check_window(ck, name, P, W, levels); });
  }
  for (const auto& D : list("deltas", false)) {
    std::string name = "delta_" + (D.is_object() && D.contains("k") ? D["k"].dump() : "?");
    ck.item(name, [&] { check_delta(ck, name, D, levels); });
  }
  for (const auto& C : list("chaos", false)) {
    std::string name = "chaos phi=" + (C.is_object() && C.contains("phi") && C["phi"].is_string() ? C["phi"].get<std::string>() : "?");
    if (!claims_proven(C)) {
      ck.item(name, [&] { ck.fail(name, "not claimed proven"); });
      continue;
    }
    ck.item(name, [&] { check_chaos(ck, name, P, C, levels); });
  }
  if (j.contains("regions"))
    ck.note("regions", std::to_string(j["regions"].size()) +
                           " region classifications are outside all_proven and NOT re-verified by check-certificate");
  note_unknown_keys(ck, "certificate", j,
                    {"schema_version", "kind", "inputs", "claims", "levels", "deltas", "windows", "chaos", "regions",
                     "all_proven", "feigenbaum_delta", "phi_inf_estimate", "git_hash", "created_utc", "tool", "compiler",
                     "arithmetic", "precision_bits", "checks", "verdict"});
  return ck.res;
}

}  // namespace fog::proofs::cascade_check
