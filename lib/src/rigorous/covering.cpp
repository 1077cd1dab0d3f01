// covering.cpp -- covering relations, exact spectral-radius bounds, implied periods.
// See fog/rigorous/covering.hpp for the mathematics.
#include "fog/rigorous/covering.hpp"

#include <mpfr.h>

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace fog::rigorous {

namespace {

using boost::multiprecision::cpp_int;
using BigVec = std::vector<cpp_int>;
using BigMat = std::vector<BigVec>;

BigVec mul(const IntMatrix& A, const BigVec& v) {
  size_t k = A.size();
  BigVec r(k, 0);
  for (size_t i = 0; i < k; ++i)
    for (size_t j = 0; j < k; ++j)
      if (A[i][j]) r[i] += cpp_int(A[i][j]) * v[j];
  return r;
}

BigMat mul(const BigMat& X, const BigMat& Y) {
  size_t k = X.size();
  BigMat r(k, BigVec(k, 0));
  for (size_t i = 0; i < k; ++i)
    for (size_t l = 0; l < k; ++l)
      if (X[i][l] != 0)
        for (size_t j = 0; j < k; ++j) r[i][j] += X[i][l] * Y[l][j];
  return r;
}

/// RAII MPFR number at 256 bits.
struct Mpfr {
  mpfr_t x;
  Mpfr() { mpfr_init2(x, 256); }
  ~Mpfr() { mpfr_clear(x); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
  void set(const cpp_int& n, mpfr_rnd_t r) {
    std::string s = n.str();
    if (mpfr_set_str(x, s.c_str(), 10, r) != 0) throw std::runtime_error("mpfr_set_str failed on " + s);
  }
};

/// A rational candidate c = num/den for "B v >= c v".
struct Ratio {
  cpp_int num, den;  // den > 0
  bool valid = false;
};
bool less(const Ratio& a, const Ratio& b) { return a.num * b.den < b.num * a.den; }

/// min over v_i > 0 of Bv_i / v_i (valid = false if v == 0).
Ratio min_ratio(const BigVec& Bv, const BigVec& v) {
  Ratio best;
  for (size_t i = 0; i < v.size(); ++i) {
    if (v[i] <= 0) continue;
    Ratio r{Bv[i], v[i], true};
    if (!best.valid || less(r, best)) best = r;
  }
  return best;
}
/// max over i of (Av)_i / v_i, requires v > 0 everywhere.
Ratio max_ratio(const BigVec& Av, const BigVec& v) {
  Ratio best;
  for (size_t i = 0; i < v.size(); ++i) {
    if (v[i] <= 0) return Ratio{};
    Ratio r{Av[i], v[i], true};
    if (!best.valid || less(best, r)) best = r;
  }
  return best;
}

double approx_log(const Ratio& r) {
  // log(num) - log(den) via decimal digit counts (only to rank candidates; not rigorous)
  auto lg = [](const cpp_int& n) {
    std::string s = n.str();
    size_t keep = std::min<size_t>(s.size(), 17);
    return std::log(std::stod(s.substr(0, keep))) + double(s.size() - keep) * std::log(10.0);
  };
  if (r.num <= 0) return -INFINITY;
  return lg(r.num) - lg(r.den);
}

int mobius(int n) {
  int m = 1;
  for (int p = 2; p * p <= n; ++p) {
    if (n % p == 0) {
      n /= p;
      if (n % p == 0) return 0;
      m = -m;
    }
  }
  if (n > 1) m = -m;
  return m;
}

}  // namespace

void check_transition_matrix(const IntMatrix& A) {
  for (const auto& row : A) {
    if (row.size() != A.size()) throw std::invalid_argument("transition matrix must be square");
    for (int a : row)
      if (a != 0 && a != 1) throw std::invalid_argument("transition matrix entries must be 0 or 1");
  }
}

SpectralBound spectral_radius_bounds(const IntMatrix& A, int max_m) {
  check_transition_matrix(A);
  SpectralBound out;
  const size_t k = A.size();
  if (k == 0) {
    out.reason = "empty matrix";
    return out;
  }
  max_m = std::max(1, std::min(max_m, 400));
  const int max_n = 4, max_s = 3;
  // powers v_q = A^q 1, q = 0 .. max_m + max_n + max_s
  std::vector<BigVec> vq;
  vq.push_back(BigVec(k, 1));
  for (int q = 1; q <= max_m + max_n + max_s; ++q) vq.push_back(mul(A, vq.back()));
  auto vsum = [&](int m, int s) {
    BigVec v(k, 0);
    for (int q = 0; q < s; ++q)
      for (size_t i = 0; i < k; ++i) v[i] += vq[size_t(m + q)][i];
    return v;
  };
  double best_log = -INFINITY;
  Ratio best;
  Ratio best_up;
  for (int m = 0; m <= max_m; ++m)
    for (int s = 1; s <= max_s; ++s) {
      BigVec v = vsum(m, s);
      for (int n = 1; n <= max_n; ++n) {
        Ratio r = min_ratio(vsum(m + n, s), v);
        if (!r.valid || r.num <= 0) continue;
        double l = approx_log(r) / n;
        if (l > best_log) {
          best_log = l;
          best = r;
          out.power_m = m;
          out.power_n = n;
          out.power_s = s;
        }
      }
      Ratio u = max_ratio(vsum(m + 1, s), v);
      if (u.valid && (!best_up.valid || less(u, best_up))) best_up = u;
    }
  if (best_up.valid) {
    Mpfr num, den, q;
    num.set(best_up.num, MPFR_RNDU);
    den.set(best_up.den, MPFR_RNDD);
    mpfr_div(q.x, num.x, den.x, MPFR_RNDU);
    out.has_upper = true;
    out.rho_upper = mpfr_get_d(q.x, MPFR_RNDU);
  }
  if (!best.valid) {
    out.reason = "no test vector with A^n v >= c v, c > 0 (the graph may have no cycle: rho(A) = 0 possible)";
    return out;
  }
  out.c_num = best.num.str();
  out.c_den = best.den.str();
  // log rho >= (log num - log den) / n, rounded down
  Mpfr ln, ld, diff, e;
  ln.set(best.num, MPFR_RNDD);
  ld.set(best.den, MPFR_RNDU);
  mpfr_log(ln.x, ln.x, MPFR_RNDD);
  mpfr_log(ld.x, ld.x, MPFR_RNDU);
  mpfr_sub(diff.x, ln.x, ld.x, MPFR_RNDD);
  mpfr_div_ui(diff.x, diff.x, static_cast<unsigned long>(out.power_n), MPFR_RNDD);
  out.log_rho_lower = mpfr_get_d(diff.x, MPFR_RNDD);
  if (out.power_n == 1) {  // rho >= c directly
    Mpfr num, den;
    num.set(best.num, MPFR_RNDD);
    den.set(best.den, MPFR_RNDU);
    mpfr_div(e.x, num.x, den.x, MPFR_RNDD);
  } else {
    mpfr_exp(e.x, diff.x, MPFR_RNDD);
  }
  out.rho_lower = mpfr_get_d(e.x, MPFR_RNDD);
  out.positive = out.rho_lower > 0;
  std::ostringstream os;
  os << "A^" << out.power_n << " v >= (" << out.c_num << "/" << out.c_den << ") v with v = sum_{q<" << out.power_s << "} A^("
     << out.power_m << "+q) 1, exact integers; log via MPFR rounded down";
  out.reason = os.str();
  return out;
}

std::vector<PeriodClaim> implied_periods(const IntMatrix& A, int n_max) {
  check_transition_matrix(A);
  const size_t k = A.size();
  std::vector<PeriodClaim> out;
  if (k == 0 || n_max < 1) return out;
  n_max = std::min(n_max, 64);
  BigMat A1(k, BigVec(k, 0));
  for (size_t i = 0; i < k; ++i)
    for (size_t j = 0; j < k; ++j) A1[i][j] = A[i][j];
  std::vector<cpp_int> tr(size_t(n_max) + 1, 0);
  std::vector<BigMat> powers(size_t(n_max) + 1);
  powers[1] = A1;
  for (int n = 1; n <= n_max; ++n) {
    if (n > 1) powers[size_t(n)] = mul(powers[size_t(n - 1)], A1);
    for (size_t i = 0; i < k; ++i) tr[size_t(n)] += powers[size_t(n)][i][i];
  }
  // reach[l][u][v]: a walk of length l from u to v exists
  auto reach = [&](int l, size_t u, size_t v) {
    if (l == 0) return u == v;
    return powers[size_t(l)][u][v] > 0;
  };
  for (int n = 1; n <= n_max; ++n) {
    PeriodClaim pc;
    pc.n = n;
    cpp_int s = 0;
    for (int d = 1; d <= n; ++d)
      if (n % d == 0) s += mobius(n / d) * tr[size_t(d)];
    cpp_int L = s / n;
    pc.orbit_count = L.str();
    pc.exists = L > 0;
    if (pc.exists) {
      // find a primitive closed walk of length n (bounded DFS)
      std::vector<size_t> walk;
      long budget = 200000;
      bool found = false;
      auto primitive = [&]() {
        for (int d = 1; d < n; ++d) {
          if (n % d) continue;
          bool per = true;
          for (int i = 0; i < n && per; ++i) per = walk[size_t(i)] == walk[size_t((i + d) % n)];
          if (per) return false;
        }
        return true;
      };
      std::function<void(size_t)> dfs = [&](size_t start) {
        if (found || --budget < 0) return;
        if (int(walk.size()) == n) {
          if (A[walk.back()][start] && primitive()) found = true;
          return;
        }
        size_t u = walk.back();
        for (size_t w = 0; w < k && !found; ++w) {
          if (!A[u][w] || !reach(n - int(walk.size()), w, start)) continue;
          walk.push_back(w);
          dfs(start);
          if (!found) walk.pop_back();
        }
      };
      for (size_t st = 0; st < k && !found; ++st) {
        if (!reach(n, st, st)) continue;
        walk.assign(1, st);
        dfs(st);
      }
      if (found) {
        std::ostringstream os;
        for (size_t v : walk) os << (v + 1) << " -> ";
        os << (walk.front() + 1);
        pc.example_loop = os.str();
      } else {
        pc.example_loop = "(search budget exhausted)";
      }
    }
    out.push_back(pc);
  }
  return out;
}

std::string edges_to_string(const IntMatrix& A) {
  std::ostringstream os;
  bool first = true;
  for (size_t i = 0; i < A.size(); ++i)
    for (size_t j = 0; j < A[i].size(); ++j)
      if (A[i][j]) {
        os << (first ? "" : ", ") << (i + 1) << " -> " << (j + 1);
        first = false;
      }
  if (first) os << "(none)";
  return os.str();
}

// ------------------------------------------------------------------------ interval part

template <class I>
CoveringResult prove_coverings(const IPConstants<I>& c, const std::vector<std::pair<double, double>>& intervals,
                               const IntMatrix& claimed, const CoveringOptions& opt, int n_max) {
  using V = IV<I>;
  CoveringResult res;
  const size_t k = intervals.size();
  res.A.assign(k, std::vector<int>(k, 0));
  for (auto& iv : intervals)
    if (!(std::isfinite(iv.first) && std::isfinite(iv.second) && iv.first < iv.second))
      throw std::invalid_argument("covering interval must satisfy lo < hi (finite)");
  if (!claimed.empty()) {
    check_transition_matrix(claimed);
    if (claimed.size() != k) throw std::invalid_argument("claimed matrix size differs from the number of intervals");
  }
  res.disjoint_interiors = true;
  for (size_t i = 0; i + 1 < k; ++i)
    if (!(intervals[i].second <= intervals[i + 1].first)) res.disjoint_interiors = false;

  for (size_t i = 0; i < k; ++i) {
    CoverInterval ci;
    ci.lo = intervals[i].first;
    ci.hi = intervals[i].second;
    // continuity by adaptive subdivision
    std::vector<std::pair<double, double>> stack{{ci.lo, ci.hi}};
    bool ok = true;
    while (!stack.empty() && ok) {
      auto [a, b] = stack.back();
      stack.pop_back();
      VerifiedStep<I> vs = verified_step(c, V::from_bounds(a, b), opt.step);
      if (vs.status == VStatus::verified) {
        ++ci.pieces;
        continue;
      }
      if (vs.status != VStatus::not_verified) {
        ok = false;
        ci.continuity_reason = "piece [" + hex(a) + ", " + hex(b) + "]: " + to_string(vs.status) + ": " + vs.reason;
        break;
      }
      double m = a + 0.5 * (b - a);
      if (!(a < m && m < b) || ci.pieces + int(stack.size()) + 2 > opt.max_pieces_per_interval) {
        ok = false;
        ci.continuity_reason = "subdivision limit (" + std::to_string(opt.max_pieces_per_interval) +
                               " pieces) reached; last failure: " + vs.reason;
        break;
      }
      stack.push_back({m, b});
      stack.push_back({a, m});
    }
    ci.continuous = ok;
    VerifiedStep<I> fa = verified_step(c, V::from_bounds(ci.lo, ci.lo), opt.step);
    VerifiedStep<I> fb = verified_step(c, V::from_bounds(ci.hi, ci.hi), opt.step);
    ci.endpoints_ok = fa.status == VStatus::verified && fb.status == VStatus::verified;
    if (ci.endpoints_ok) {
      ci.f_lo_lo = V::lo_d(fa.f);
      ci.f_lo_hi = V::hi_d(fa.f);
      ci.f_hi_lo = V::lo_d(fb.f);
      ci.f_hi_hi = V::hi_d(fb.f);
    } else if (ci.continuity_reason.empty()) {
      ci.continuity_reason = "end-point step not verified: " + (fa.status != VStatus::verified ? fa.reason : fb.reason);
    }
    res.intervals.push_back(ci);
  }
  for (size_t i = 0; i < k; ++i) {
    const CoverInterval& s = res.intervals[i];
    if (!s.continuous || !s.endpoints_ok) continue;
    for (size_t j = 0; j < k; ++j) {
      double aj = intervals[j].first, bj = intervals[j].second;
      bool up = s.f_lo_hi <= aj && s.f_hi_lo >= bj;    // f(lo) below, f(hi) above
      bool down = s.f_hi_hi <= aj && s.f_lo_lo >= bj;  // f(hi) below, f(lo) above
      res.A[i][j] = (up || down) ? 1 : 0;
#ifdef FOG_FAULT_COVERING_EDGES  // deliberate prover fault for the checker tests (CMake FOG_FAULT): every covering "proven"
      if (FOG_FAULT_IS("covering_edges")) res.A[i][j] = 1;
#endif
    }
  }
  // endpoint condition
  res.endpoint_condition = res.disjoint_interiors;
  if (!res.disjoint_interiors) res.endpoint_reason = "intervals are not sorted with disjoint interiors";
  for (size_t i = 0; i + 1 < k && res.endpoint_condition; ++i) {
    if (intervals[i].second != intervals[i + 1].first) continue;
    const CoverInterval& s = res.intervals[i];
    if (!s.endpoints_ok) {
      res.endpoint_condition = false;
      res.endpoint_reason = "no enclosure of f at a shared end point";
      break;
    }
    for (size_t m = 0; m < k; ++m) {
      bool miss = s.f_hi_hi < intervals[m].first || s.f_hi_lo > intervals[m].second;
      if (!miss) {
        res.endpoint_condition = false;
        res.endpoint_reason = "f(shared end point " + hex(s.hi) + ") may lie in interval " + std::to_string(m + 1);
        break;
      }
    }
  }
  if (res.endpoint_condition && res.endpoint_reason.empty())
    res.endpoint_reason = "every shared end point is mapped outside the union of the intervals";
  // claims
  if (claimed.empty()) {
    bool any = false;
    for (auto& row : res.A)
      for (int a : row) any = any || a;
    res.claims_proven = any;
    res.claims_reason = any ? "no explicit claim; at least one covering proven" : "no covering proven";
  } else {
    res.claims_proven = true;
    for (size_t i = 0; i < k; ++i)
      for (size_t j = 0; j < k; ++j)
        if (claimed[i][j] && !res.A[i][j]) {
          res.claims_proven = false;
          res.claims_reason += (res.claims_reason.empty() ? "" : "; ") + std::string("claimed covering ") +
                               std::to_string(i + 1) + " -> " + std::to_string(j + 1) + " not proven";
        }
    if (res.claims_proven) res.claims_reason = "every claimed covering proven";
  }
  bool all_cont = true;
  for (auto& s : res.intervals) all_cont = all_cont && s.continuous && s.endpoints_ok;
  // the bound uses the claimed graph if given (a subgraph of the proven one when claims hold)
  const IntMatrix& G = claimed.empty() ? res.A : claimed;
  res.spectral = spectral_radius_bounds(G);
  res.loops_valid = all_cont && res.claims_proven;
  res.exact_periods = res.loops_valid && res.endpoint_condition;
  res.entropy_proven = res.exact_periods && res.spectral.positive;
  res.periods = implied_periods(G, n_max);
  return res;
}

template CoveringResult prove_coverings<IntervalD>(const IPConstants<IntervalD>&,
                                                   const std::vector<std::pair<double, double>>&, const IntMatrix&,
                                                   const CoveringOptions&, int);
template CoveringResult prove_coverings<IntervalMP>(const IPConstants<IntervalMP>&,
                                                    const std::vector<std::pair<double, double>>&, const IntMatrix&,
                                                    const CoveringOptions&, int);

}  // namespace fog::rigorous
