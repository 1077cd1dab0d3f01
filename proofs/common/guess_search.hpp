// proofs/common/guess_search.hpp -- NON-RIGOROUS double-precision helpers of the proof programs:
// the model's double step map (dstep of fog/rigorous/guess_step.hpp), orbit iteration,
// a periodic-orbit guess and the critical points of f. Their output is only ever used as a
// guess that the interval code then proves or rejects; nothing here is trusted.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fog/ip_model.hpp"
#include "fog/rigorous/guess_step.hpp"

namespace fog::proofs {

// the untrusted double step (fog/rigorous/guess_step.hpp)
using fog::DStep;
using fog::dstep;

/// Iterate n steps from w0; stops at the first failure. Returns the visited points (w0 first).
inline std::vector<double> dorbit(const IPConstants<double>& c, double w0, int n,
                                  StepModel model = StepModel::small_angle) {
  std::vector<double> w{w0};
  for (int i = 0; i < n; ++i) {
    DStep s = dstep(c, w.back(), 30.0, 0.02, model);
    if (!s.ok) break;
    w.push_back(s.f);
  }
  return w;
}

/// Guess of a period-p orbit: iterate `transient` steps from w0 and take the last p points,
/// rotated to start at the smallest one. Empty if the iteration stops (freeze).
inline std::vector<double> periodic_guess(const IPConstants<double>& c, int p, double w0, int transient,
                                          std::string& note, StepModel model = StepModel::small_angle) {
  std::vector<double> w = dorbit(c, w0, transient + p, model);
  if (int(w.size()) < transient + p + 1) {
    note = "guess search: the orbit from w0 stops (freeze / no heel strike) after " + std::to_string(w.size() - 1) +
           " steps; give --guess";
    return {};
  }
  std::vector<double> g(w.end() - p, w.end());
  double drift = std::fabs(w.back() - w[w.size() - 1 - size_t(p)]);
  note = "guess search: " + std::to_string(transient) + " double steps from w0, |x_n - x_(n-p)| = " +
         std::to_string(drift) + " (untrusted)";
  std::rotate(g.begin(), std::min_element(g.begin(), g.end()), g.end());
  return g;
}

/// Zero of f' between a and b (sign change assumed), by bisection on the double f'.
inline std::optional<double> critical_point(const IPConstants<double>& c, double a, double b,
                                           StepModel model = StepModel::small_angle) {
  DStep sa = dstep(c, a, 30.0, 0.02, model), sb = dstep(c, b, 30.0, 0.02, model);
  if (!sa.ok || !sb.ok || (sa.df > 0) == (sb.df > 0)) return std::nullopt;
  for (int k = 0; k < 100 && b - a > 1e-16; ++k) {
    double m = 0.5 * (a + b);
    DStep sm = dstep(c, m, 30.0, 0.02, model);
    if (!sm.ok) return std::nullopt;
    if ((sm.df > 0) == (sa.df > 0)) a = m; else b = m;
  }
  return 0.5 * (a + b);
}

}  // namespace fog::proofs
