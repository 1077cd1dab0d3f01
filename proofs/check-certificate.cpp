// check-certificate -- SAME-CODE re-run of a proof certificate (JSON) written by
// prove-periodic-orbit / prove-horseshoe / prove-default / prove-step / prove-cascade: it calls the
// library's own verified_step / Krawczyk / cascade code, in another precision. It catches rounding
// problems of the binary64 prover, not a wrong model or algorithm (that is fog-check's job: an
// independent implementation in Arb).
//
// It re-runs the checks on the STORED boxes (never the search) in a different arithmetic from the
// IntervalD prover: IntervalMP (MPFI) at 128 bits by default. Its own Krawczyk evaluation, its own
// covering/IVT test, an independent exact check of the spectral-radius witness (A^n v >= c v in
// big integers, log rounded down with MPFR) and a check that every claimed loop is a primitive
// closed walk of the claimed graph. Exit 0 only if every claim re-verifies; 1 = rejected (reason
// printed); 2 = usage error. Cascade certificates (kind "cascade", prove-cascade):
// every level, window, Feigenbaum ratio and horseshoe is re-derived in IntervalMP from the exact
// inputs and the stored boxes, see common/check_cascade.hpp.
#include <mpfr.h>

#include <CLI/CLI.hpp>
#include <boost/multiprecision/cpp_int.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "fog/rigorous/certificate.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/krawczyk.hpp"
#include "fog/rigorous/verified_step.hpp"
#include "common/check_cascade.hpp"
#include "common/proof_runs.hpp"

namespace {

using namespace fog;
using namespace fog::rigorous;
using nlohmann::json;
using MP = IntervalMP;
using V = IV<MP>;
using boost::multiprecision::cpp_int;

struct Rejected : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int n_checks = 0;
void pass(const std::string& name, const std::string& what) {
  ++n_checks;
  std::printf("[PASS] %s: %s\n", name.c_str(), what.c_str());
}
[[noreturn]] void reject(const std::string& name, const std::string& why) {
  std::printf("[FAIL] %s: %s\n", name.c_str(), why.c_str());
  throw Rejected(name + ": " + why);
}

const json& field(const json& j, const char* k) {
  if (!j.is_object() || !j.contains(k)) reject("format", std::string("missing field ") + k);
  return j[k];
}

MP box_mp(const json& j) {
  auto [lo, hi] = box_from_json(j);
  return V::from_bounds(lo, hi);
}

std::vector<MP> boxes_mp(const json& j, size_t n, const char* name) {
  if (!j.is_array() || j.size() != n)
    reject("format", std::string(name) + " must have " + std::to_string(n) + " boxes (the claimed period)");
  std::vector<MP> X;
  for (auto& b : j) X.push_back(box_mp(b));
  return X;
}

/// The Krawczyk, minimal-period and stability re-checks of a periodic-orbit certificate in the
/// interval type I (IntervalMP for the closed-form model; IntervalD for the nonlinear model, whose
/// validated integrator has no IntervalMP instantiation yet).
template <class I>
I to_i(const MP& x) {
  if constexpr (std::is_same_v<I, MP>) return x;
  else return IV<I>::from_bounds(V::lo_d(x), V::hi_d(x));  // outward: contains x
}
template <class I>
void check_orbit_boxes(const IPParams& p, const ParamBox& pbox, const VerifiedStepOptions& so, int P,
                       const std::vector<I>& U, const std::vector<I>& E, const json& cl, const json& j) {
  using W = IV<I>;
  KrawczykCheck<I> ku = krawczyk_check<I>(p, false, U, so, pbox);
  if (!ku.inside) reject("krawczyk_uniqueness_box", ku.reason);
  pass("krawczyk_uniqueness_box", "K(U) strictly inside U: exactly one zero of F in U");
  // the zero lies in K(U) cap U; E must contain that, or prove itself (K(E) strictly inside E)
  // Z = K(U) cap U contains the zero, and so does every Krawczyk iterate Z <- K(Z) cap Z (K(Z)
  // contains every zero in Z): E is confirmed when an iterate lies inside it (the first iterate
  // suffices when the re-check is more precise than the prover; at the prover's precision, with
  // the checker's own centre and preconditioner, a few iterates may be needed)
  std::vector<I> Z(static_cast<std::size_t>(P));
  bool e_contains = true;
  for (int i = 0; i < P && e_contains; ++i) e_contains = W::intersect(ku.K[size_t(i)], U[size_t(i)], Z[size_t(i)]);
  bool z_ok = e_contains;
  int iterates = 1;
  for (int it = 0; z_ok; ++it) {
    e_contains = true;
    for (int i = 0; i < P && e_contains; ++i) e_contains = W::subset(Z[size_t(i)], E[size_t(i)]);
    if (e_contains || it == 4) break;
    KrawczykCheck<I> kz = krawczyk_check<I>(p, false, Z, so, pbox);
    for (int i = 0; i < P && z_ok; ++i)
      z_ok = kz.K.size() == size_t(P) && W::intersect(kz.K[size_t(i)], Z[size_t(i)], Z[size_t(i)]);
    ++iterates;
  }
  KrawczykCheck<I> ke = krawczyk_check<I>(p, false, E, so, pbox);
  if (!e_contains && !ke.inside) reject("krawczyk_enclosure", "E neither contains K(U) cap U (nor its Krawczyk iterates) nor satisfies K(E) in int(E): " + ke.reason);
  pass("krawczyk_enclosure", e_contains ? (iterates == 1 ? std::string("E contains K(U) cap U: the orbit lies in E")
                                                          : "E contains the Krawczyk iterate " + std::to_string(iterates) +
                                                                " of U: the orbit lies in E")
                                        : std::string("K(E) strictly inside E: the orbit lies in E"));
  std::string why;
  if (proven_minimal_period(E, why) != P) reject("minimal_period", why);
  pass("minimal_period", std::to_string(P) + " (every proper divisor excluded by disjoint enclosures)");
  // multiplier / stability over E
  if (ke.status == ProofStatus::domain_error || (!ke.inside && ke.K.empty()))
    reject("stability", "multiplier over E not evaluated: " + ke.reason);
  I mult = ke.multiplier;
  Stability st = classify_multiplier(mult);
  std::string claimed = field(cl, "stability").is_string() ? field(cl, "stability").get<std::string>() : "";
  if (claimed != "unknown" && claimed != to_string(st))
    reject("stability", "claimed " + claimed + ", re-computed multiplier " + W::str(mult) + " gives " + to_string(st));
  const json& res = field(j, "results");
  if (res.contains("multiplier")) {
    I stored = to_i<I>(box_mp(res["multiplier"]));
    if (!W::subset(mult, stored))
      reject("stability", "the stored multiplier enclosure " + W::str(stored) + " does not contain the re-computed " + W::str(mult));
  }
  pass("stability", "multiplier in " + W::str(mult) + ": " + to_string(st));
}

void check_periodic(const json& j) {
  IPParams p;
  try {
    p = params_from_json(field(field(j, "inputs"), "params"));
  } catch (const std::exception& e) {
    reject("parameters", e.what());
  }
  proofs::IPBox box;
  try {
    const json& in = field(j, "inputs");
    if (in.contains("param_box")) box = proofs::param_box_from_json(in["param_box"]);
    box.validate(p);
  } catch (const std::exception& e) {
    reject("parameters", std::string("parameter box: ") + e.what());
  }
  const ParamBox pbox = proofs::param_box(p, box);
  pass("parameters", std::string("exact values re-enclosed in IntervalMP") + (box.any() ? " (with parameter boxes)" : ""));
  const json& cl = field(j, "claims");
  if (!field(cl, "period").is_number_integer()) reject("format", "claims.period must be an integer");
  int P = field(cl, "period").get<int>();
  if (P < 1 || P > 64) reject("period", "claimed period out of [1, 64]");
  const json& bx = field(j, "boxes");
  std::vector<MP> U = boxes_mp(field(bx, "uniqueness"), size_t(P), "uniqueness");
  std::vector<MP> E = boxes_mp(field(bx, "enclosure"), size_t(P), "enclosure");
  if (!field(cl, "minimal_period").is_number_integer() || field(cl, "minimal_period").get<int>() != P)
    reject("minimal_period", "claimed minimal period must equal the period " + std::to_string(P));
  if (!field(cl, "unique_in_box").is_boolean() || !field(cl, "unique_in_box").get<bool>())
    reject("claims", "the certificate does not claim existence/uniqueness");
  pass("format", "period " + std::to_string(P) + ", " + std::to_string(P) + " boxes each");
  for (int i = 0; i < P; ++i)
    if (!V::subset(E[size_t(i)], U[size_t(i)])) reject("enclosure_inside_uniqueness", "E_" + std::to_string(i + 1) + " not inside U");
  pass("enclosure_inside_uniqueness", "E inside U");
  const std::string model = field(j, "inputs").value("model", std::string("ip"));
  if (model == "ip") {
    check_orbit_boxes<MP>(p, pbox, {}, P, U, E, cl, j);
  } else if (model == "ip-nonlinear") {
    VerifiedStepOptions so;
    so.model = StepModel::nonlinear;
    std::vector<IntervalD> Ud, Ed;
    for (int i = 0; i < P; ++i) {
      Ud.push_back(to_i<IntervalD>(U[size_t(i)]));
      Ed.push_back(to_i<IntervalD>(E[size_t(i)]));
    }
    pass("model", "ip-nonlinear: the Krawczyk re-check runs in IntervalD with the validated Taylor integrator");
    check_orbit_boxes<IntervalD>(p, pbox, so, P, Ud, Ed, cl, j);
  } else {
    reject("model", "unknown model '" + model + "' (ip, ip-nonlinear)");
  }
}

// ----- covering

std::vector<cpp_int> mulv(const IntMatrix& A, const std::vector<cpp_int>& v) {
  std::vector<cpp_int> r(v.size(), 0);
  for (size_t i = 0; i < A.size(); ++i)
    for (size_t k = 0; k < A.size(); ++k)
      if (A[i][k]) r[i] += v[k];
  return r;
}

void check_covering(const json& j) {
  IPParams p;
  try {
    p = params_from_json(field(field(j, "inputs"), "params"));
  } catch (const std::exception& e) {
    reject("parameters", e.what());
  }
  const std::string model = field(j, "inputs").value("model", std::string("ip"));
  if (model != "ip")
    reject("model", "'" + model + "': the covering re-check exists for the closed-form model (ip) only");
  IPConstants<MP> c = ip_constants<MP>(p);
  pass("parameters", "exact values re-enclosed in IntervalMP");
  const json& ivs = field(j, "intervals");
  if (!ivs.is_array() || ivs.empty()) reject("format", "intervals must be a non-empty array");
  std::vector<std::pair<double, double>> I;
  for (auto& b : ivs) {
    auto pr = box_from_json(b);
    if (!(pr.first < pr.second)) reject("format", "interval with lo >= hi");
    I.push_back(pr);
  }
  const size_t k = I.size();
  for (size_t i = 0; i + 1 < k; ++i)
    if (!(I[i].second <= I[i + 1].first)) reject("disjoint_interiors", "intervals not sorted with disjoint interiors");
  pass("disjoint_interiors", std::to_string(k) + " sorted intervals");
  const json& cl = field(j, "claims");
  IntMatrix A;
  try {
    A = int_matrix_from_json(field(cl, "edges"));
  } catch (const std::exception& e) {
    reject("format", e.what());
  }
  if (A.size() != k) reject("format", "edges matrix size differs from the number of intervals");
  // continuity + end-point enclosures
  std::vector<MP> flo(k), fhi(k);
  for (size_t i = 0; i < k; ++i) {
    std::vector<std::pair<double, double>> stack{I[i]};
    int pieces = 0;
    while (!stack.empty()) {
      auto [a, b] = stack.back();
      stack.pop_back();
      VerifiedStep<MP> s = verified_step(c, V::from_bounds(a, b));
      if (s.status == VStatus::verified) {
        ++pieces;
        continue;
      }
      double m = a + 0.5 * (b - a);
      if (s.status != VStatus::not_verified || !(a < m && m < b) || pieces + int(stack.size()) > 4096)
        reject("continuity", "I_" + std::to_string(i + 1) + ": piece [" + hex(a) + ", " + hex(b) + "] " +
                                 to_string(s.status) + ": " + s.reason);
      stack.push_back({m, b});
      stack.push_back({a, m});
    }
    VerifiedStep<MP> sa = verified_step(c, V::make_point(I[i].first));
    VerifiedStep<MP> sb = verified_step(c, V::make_point(I[i].second));
    if (sa.status != VStatus::verified || sb.status != VStatus::verified)
      reject("continuity", "end point step of I_" + std::to_string(i + 1) + " not verified");
    flo[i] = sa.f;
    fhi[i] = sb.f;
    pass("continuity", "I_" + std::to_string(i + 1) + ": f continuous (" + std::to_string(pieces) + " verified pieces)");
  }
  // claimed coverings by the intermediate value theorem
  int edges = 0;
  for (size_t i = 0; i < k; ++i)
    for (size_t t = 0; t < k; ++t) {
      if (!A[i][t]) continue;
      MP aj = V::make_point(I[t].first), bj = V::make_point(I[t].second);
      // f(lo) <= a_j and f(hi) >= b_j (or swapped), certainly
      auto hi_le = [](const MP& x, const MP& pt) { return mpfr_lessequal_p(&V::raw(x)->right, &V::raw(pt)->left) != 0; };
      auto lo_ge = [](const MP& x, const MP& pt) { return mpfr_greaterequal_p(&V::raw(x)->left, &V::raw(pt)->right) != 0; };
      bool up = hi_le(flo[i], aj) && lo_ge(fhi[i], bj);
      bool down = hi_le(fhi[i], aj) && lo_ge(flo[i], bj);
      if (!up && !down)
        reject("coverings", "claimed covering " + std::to_string(i + 1) + " -> " + std::to_string(t + 1) +
                                " fails: f(lo) in " + V::str(flo[i]) + ", f(hi) in " + V::str(fhi[i]));
      ++edges;
    }
  pass("coverings", std::to_string(edges) + " claimed coverings re-proven (IVT on end-point enclosures)");
  // endpoint condition
  for (size_t i = 0; i + 1 < k; ++i) {
    if (I[i].second != I[i + 1].first) continue;
    for (size_t t = 0; t < k; ++t) {
      MP J = V::from_bounds(I[t].first, I[t].second);
      if (!(V::certainly_lt(fhi[i], J) || V::certainly_gt(fhi[i], J)))
        reject("endpoint_condition", "f(shared end point of I_" + std::to_string(i + 1) + ") may lie in I_" + std::to_string(t + 1));
    }
  }
  pass("endpoint_condition", "shared end points are mapped outside the union");
  // spectral witness
  const json& sp = field(cl, "spectral");
  int m = field(sp, "m").get<int>(), n = field(sp, "n").get<int>(), s = field(sp, "s").get<int>();
  if (m < 0 || m > 1000 || n < 1 || n > 64 || s < 1 || s > 8) reject("entropy_bound", "witness powers out of range");
  cpp_int num, den;
  try {
    num = cpp_int(field(sp, "c_num").get<std::string>());
    den = cpp_int(field(sp, "c_den").get<std::string>());
  } catch (const std::exception& e) {
    reject("entropy_bound", std::string("bad rational: ") + e.what());
  }
  if (!(num > 0 && den > 0)) reject("entropy_bound", "witness c must be positive");
  std::vector<cpp_int> v(k, 0), u(k, 1);
  for (int q = 0; q < m + s; ++q) {
    if (q >= m)
      for (size_t i = 0; i < k; ++i) v[i] += u[i];
    u = mulv(A, u);
  }
  std::vector<cpp_int> w = v;
  for (int q = 0; q < n; ++q) w = mulv(A, w);
  bool nonzero = false;
  for (size_t i = 0; i < k; ++i) {
    nonzero = nonzero || v[i] > 0;
    if (w[i] * den < num * v[i]) reject("entropy_bound", "A^n v >= c v fails in component " + std::to_string(i + 1));
  }
  if (!nonzero) reject("entropy_bound", "test vector is zero");
  mpfr_t ln, ld;
  mpfr_init2(ln, 256);
  mpfr_init2(ld, 256);
  mpfr_set_str(ln, num.str().c_str(), 10, MPFR_RNDD);
  mpfr_set_str(ld, den.str().c_str(), 10, MPFR_RNDU);
  mpfr_log(ln, ln, MPFR_RNDD);
  mpfr_log(ld, ld, MPFR_RNDU);
  mpfr_sub(ln, ln, ld, MPFR_RNDD);
  mpfr_div_ui(ln, ln, static_cast<unsigned long>(n), MPFR_RNDD);
  double L = mpfr_get_d(ln, MPFR_RNDD);
  mpfr_clear(ln);
  mpfr_clear(ld);
  double claimed = parse_hex(field(cl, "log_entropy_lower").get<std::string>());
  if (!(claimed <= L)) reject("entropy_bound", "claimed " + hex(claimed) + " exceeds the re-computed bound " + hex(L));
  if (!(claimed > 0)) reject("entropy_bound", "claimed bound is not positive (no chaos claim)");
  char buf[96];
  std::snprintf(buf, sizeof buf, "h_top >= log rho(A) >= %.17g >= claimed %.17g", L, claimed);
  pass("entropy_bound", buf);
  // loops
  const json& per = field(cl, "periods");
  if (!per.is_array()) reject("format", "claims.periods must be an array");
  for (auto& pc : per) {
    int len = field(pc, "n").get<int>();
    const json& loop = field(pc, "loop");
    if (!loop.is_array() || int(loop.size()) != len || len < 1) reject("periods", "loop length differs from n");
    std::vector<int> s;
    for (auto& x : loop) {
      int v1 = x.get<int>();
      if (v1 < 1 || size_t(v1) > k) reject("periods", "loop index out of range");
      s.push_back(v1 - 1);
    }
    for (int i = 0; i < len; ++i)
      if (!A[size_t(s[size_t(i)])][size_t(s[size_t((i + 1) % len)])])
        reject("periods", "loop of length " + std::to_string(len) + " uses an unclaimed edge");
    for (int d = 1; d < len; ++d) {
      if (len % d) continue;
      bool periodic = true;
      for (int i = 0; i < len && periodic; ++i) periodic = s[size_t(i)] == s[size_t((i + d) % len)];
      if (periodic) reject("periods", "loop of length " + std::to_string(len) + " is not primitive");
    }
  }
  // orbit-count claims: L_n = (1/n) sum_{d | n} mu(n/d) tr(A^d), recomputed in big integers
  auto mobius = [](int n) {
    int mu = 1;
    for (int q = 2; q * q <= n; ++q)
      if (n % q == 0) {
        n /= q;
        if (n % q == 0) return 0;
        mu = -mu;
      }
    return n > 1 ? -mu : mu;
  };
  std::vector<cpp_int> tr(65, 0);
  {
    std::vector<std::vector<cpp_int>> P(k, std::vector<cpp_int>(k, 0)), Q;
    for (size_t i = 0; i < k; ++i) P[i][i] = 1;
    for (int d = 1; d <= 64; ++d) {
      Q.assign(k, std::vector<cpp_int>(k, 0));
      for (size_t i = 0; i < k; ++i)
        for (size_t l = 0; l < k; ++l)
          if (A[i][l])
            for (size_t t = 0; t < k; ++t) Q[i][t] += P[l][t];
      P = Q;
      for (size_t i = 0; i < k; ++i) tr[size_t(d)] += P[i][i];
    }
  }
  for (auto& pc : per) {
    if (!pc.contains("orbit_count_lower_bound")) continue;
    int len = pc["n"].get<int>();
    if (len > 64) reject("periods", "n > 64");
    cpp_int s = 0;
    for (int d = 1; d <= len; ++d)
      if (len % d == 0) s += mobius(len / d) * tr[size_t(d)];
    cpp_int L = s / len;
    if (L.str() != pc["orbit_count_lower_bound"].get<std::string>())
      reject("periods", "orbit count for n = " + std::to_string(len) + " differs from the recomputed " + L.str());
  }
  pass("periods", std::to_string(per.size()) + " primitive loops and orbit counts: periodic orbits of these minimal periods");
}

/// The parameters and parameter box of a prove-step certificate (inputs.params, "_hi" keys: box ends).
struct StepInputs {
  IPParams p;
  proofs::IPBox box;
  VerifiedStepOptions vo;
  std::string model = "ip";
};
StepInputs step_inputs(const json& j) {
  const json& in = field(j, "inputs");
  json pj = field(in, "params");
  if (!pj.is_object()) reject("parameters", "inputs.params is not an object");
  json plain = json::object(), hi = json::object();
  for (auto it = pj.begin(); it != pj.end(); ++it) {
    const std::string& k = it.key();
    if (k.size() > 3 && k.compare(k.size() - 3, 3, "_hi") == 0) hi[k] = it.value();
    else plain[k] = it.value();
  }
  if (!plain.contains("model")) plain["model"] = "inverted_pendulum";
  if (!plain.contains("theta_h")) plain["theta_h"] = "0.2";  // unused unless hip_rule == fixed (then stored)
  StepInputs s;
  try {
    s.p = params_from_json(plain);
    s.box = proofs::param_box_from_json(hi);
    s.box.validate(s.p);
  } catch (const std::exception& e) {
    reject("parameters", e.what());
  }
  if (s.p.clock != ForcingClock::per_step) reject("parameters", "the step map needs clock per_step");
  if (in.contains("max_subdivisions")) s.vo.max_subdivisions = in["max_subdivisions"].get<int>();
  if (in.contains("t_max")) s.vo.t_max = in["t_max"].get<double>();
  s.model = in.value("model", std::string("ip"));
  if (s.model == "ip-nonlinear") {
    s.vo.model = StepModel::nonlinear;
    pass("model", "ip-nonlinear: re-run in IntervalD with the validated Taylor integrator (it has no IntervalMP "
                  "instantiation)");
  } else if (s.model != "ip") {
    reject("model", "unknown model '" + s.model + "' (ip, ip-nonlinear)");
  }
  return s;
}

/// prove-step certificates: re-run the verified step on the stored inputs (exact parameter text,
/// the w box; IntervalMP for the closed-form model, IntervalD for the nonlinear one) and accept each
/// claimed enclosure only if the re-computed enclosure, itself proven, lies inside it (so the claim
/// holds); the verdict must be reproduced.
template <class I>
void check_step_in(const json& j, const StepInputs& s) {
  using W = IV<I>;
  const json& in = field(j, "inputs");
  I w;
  try {
    w = Math<I>::from_value(Value(field(in, "w").get<std::string>()));
    if (in.contains("w_hi") && !in["w_hi"].is_null())
      w = W::hull(w, Math<I>::from_value(Value(in["w_hi"].get<std::string>())));
  } catch (const std::exception& e) {
    reject("inputs", std::string("w box: ") + e.what());
  }
  IPConstants<I> c = ip_constants(boxed_raw<I>(s.p, proofs::param_box(s.p, s.box)));
  VerifiedStep<I> r = verified_step<I>(c, w, s.vo);
  std::string verdict = field(j, "verdict").get<std::string>();
  if (verdict == "verified") {
    if (r.status != VStatus::verified)
      reject("step", "claimed a verified step, the re-check gives " + to_string(r.status) + ": " + r.reason);
    pass("step", "omega < 0 on [0, T(w)] and a unique first crossing, re-proven for every w in " + W::str(w));
    const json& enc = field(j, "enclosures");
    auto check_enc = [&](const char* name, const I& x) {
      I claimed = to_i<I>(box_mp(field(enc, name)));
      if (!W::subset(x, claimed))
        reject(name, std::string("the re-computed enclosure ") + W::str(x) + " is not inside the claimed " + W::str(claimed));
      pass(name, "claimed enclosure contains the re-computed " + W::str(x));
    };
    check_enc("T", r.T);
    check_enc("f", r.f);
    check_enc("df_dw", r.df_dw);
    check_enc("dT_dw", r.dT_dw);
  } else if (verdict == "freezes") {
    if (r.status != VStatus::freezes)
      reject("freeze", "claimed a freeze, the re-check gives " + to_string(r.status) + ": " + r.reason);
    pass("freeze", "every w in " + W::str(w) + " freezes (omega reaches 0 while theta > theta_reset), re-proven");
  } else {
    reject("claims", "the certificate does not claim a proof (verdict '" + verdict + "')");
  }
}
void check_step(const json& j) {
  const StepInputs s = step_inputs(j);
  if (s.vo.model == StepModel::nonlinear) check_step_in<IntervalD>(j, s);
  else check_step_in<MP>(j, s);
}

/// prove-step --freezing-boundary certificates: the two point steps at the bracket ends a < b are
/// re-proven with the claimed, different outcomes (one verified step, one freeze).
template <class I>
void check_boundary_in(const json& j, const StepInputs& s) {
  using W = IV<I>;
  if (field(j, "verdict") != "freezing_boundary") reject("claims", "the certificate does not claim a bracket");
  const json& b = field(j, "boundary");
  if (!b.is_array() || b.size() != 2 || !b[0].is_string() || !b[1].is_string())
    reject("format", "boundary must be [a, b] (hex floats)");
  double a = 0, bb = 0;
  try {
    a = parse_hex(b[0].get<std::string>());
    bb = parse_hex(b[1].get<std::string>());
  } catch (const std::exception& e) {
    reject("format", std::string("boundary: ") + e.what());
  }
  if (!(std::isfinite(a) && std::isfinite(bb) && a < bb && bb < 0)) reject("boundary", "need finite a < b < 0");
  IPConstants<I> c = ip_constants(boxed_raw<I>(s.p, proofs::param_box(s.p, s.box)));
  const VStatus sa = verified_step<I>(c, W::make_point(a), s.vo).status;
  const VStatus sb = verified_step<I>(c, W::make_point(bb), s.vo).status;
  const std::string ca = field(j, "outcome_a").get<std::string>(), cb = field(j, "outcome_b").get<std::string>();
  auto decided = [](VStatus st) { return st == VStatus::verified || st == VStatus::freezes; };
  if (!decided(sa) || to_string(sa) != ca) reject("outcome_a", "claimed " + ca + " at a, the re-check gives " + to_string(sa));
  if (!decided(sb) || to_string(sb) != cb) reject("outcome_b", "claimed " + cb + " at b, the re-check gives " + to_string(sb));
  if (sa == sb) reject("boundary", "the same outcome at both ends: no boundary proven in between");
  pass("boundary", "re-proven: " + ca + " at a = " + b[0].get<std::string>() + ", " + cb + " at b = " +
                       b[1].get<std::string>() + ": the freezing boundary lies in [a, b]");
}
void check_boundary(const json& j) {
  const StepInputs s = step_inputs(j);
  if (s.vo.model == StepModel::nonlinear) check_boundary_in<IntervalD>(j, s);
  else check_boundary_in<MP>(j, s);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"check-certificate: SAME-CODE re-run of a proof certificate in IntervalMP (MPFI): it calls the library's "
               "own verified_step / Krawczyk / cascade code in another precision. The independent checker, with its own "
               "model in Arb ball arithmetic, is fog-check."};
  std::string path;
  unsigned bits = 128;
  app.add_option("certificate", path, "certificate JSON file")->required();
  app.add_option("--bits", bits, "MPFI precision in bits, in [64, 4096]")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "check-certificate: error: %s\n", e.what());
    return 2;
  }
  if (bits < 64 || bits > 4096) {
    std::fprintf(stderr, "check-certificate: error: invalid bits = %u: allowed [64, 4096]\n", bits);
    return 2;
  }
  try {
    ScopedMpPrecision prec(bits);
    json j;
    try {
      j = read_certificate(path);
    } catch (const std::exception& e) {
      reject("format", e.what());
    }
    if (!j.is_object() || !j.contains("schema_version") || j["schema_version"] != kCertificateSchemaVersion)
      reject("format", "schema_version must be " + std::to_string(kCertificateSchemaVersion));
    const std::string kind = j.value("kind", std::string());
    std::printf("checking %s certificate %s in IntervalMP at %u bits (prover: %s, git %s)\n", kind.c_str(), path.c_str(),
                bits, j.value("arithmetic", std::string("?")).c_str(), j.value("git_hash", std::string("?")).c_str());
    if (kind == "step") {
      check_step(j);
    } else if (kind == "freezing_boundary") {
      check_boundary(j);
    } else if (kind == "cascade") {
      proofs::cascade_check::Result r = proofs::cascade_check::check_cascade_certificate(j);
      n_checks += r.passes;
      if (!r.failures.empty()) {
        std::string all = std::to_string(r.failures.size()) + " item(s) failed:";
        for (const auto& f : r.failures) all += " [" + f + "]";
        throw Rejected(all);
      }
      if (r.notes > 0) {
        std::printf("ACCEPTED: all %d checks re-verified (%d [NOTE] lines: fields outside the checked claims)\n", n_checks,
                    r.notes);
        return 0;
      }
    } else if (kind == "periodic_orbit" || kind == "covering") {
      if (j.value("verdict", std::string()) != "proven") reject("claims", "the certificate does not claim a proof");
      if (kind == "periodic_orbit") check_periodic(j);
      else check_covering(j);
    } else {
      reject("format", "unknown kind '" + kind + "' (step, freezing_boundary, periodic_orbit, covering, cascade)");
    }
  } catch (const Rejected& e) {
    std::printf("REJECTED: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::printf("REJECTED: malformed certificate: %s\n", e.what());
    return 1;
  }
  std::printf("ACCEPTED: all %d checks re-verified\n", n_checks);
  return 0;
}
