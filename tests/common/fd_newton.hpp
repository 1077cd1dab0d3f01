// tests/common/fd_newton.hpp -- the Newton iteration the tests use to compute reference solutions
// (flip points, period-doubling points) in mpfr: forward-difference Jacobian, Gaussian elimination
// with partial pivoting. Test-only code, independent of the library's (interval) Newton and
// Krawczyk operators.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fog::test {

/// Solves residual(X) = 0 from X: at most max_iter Newton steps with the Jacobian column j taken as
/// (residual(X + h e_j) - residual(X)) / h; returns as soon as a step has max |dX_i| < tol, throws
/// std::runtime_error("reference Newton did not converge") otherwise.
template <class T, class Residual>
std::vector<T> fd_newton(const Residual& residual, std::vector<T> X, const T& h, const T& tol, int max_iter) {
  using std::abs;
  const std::size_t n = X.size();
  for (int it = 0; it < max_iter; ++it) {
    std::vector<T> G = residual(X);
    std::vector<std::vector<T>> J(n, std::vector<T>(n));
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<T> Xh = X;
      Xh[j] += h;
      std::vector<T> Gh = residual(Xh);
      for (std::size_t i = 0; i < n; ++i) J[i][j] = (Gh[i] - G[i]) / h;
    }
    std::vector<T> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = -G[i];
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t piv = k;
      for (std::size_t i = k + 1; i < n; ++i)
        if (abs(J[i][k]) > abs(J[piv][k])) piv = i;
      std::swap(J[k], J[piv]);
      std::swap(r[k], r[piv]);
      for (std::size_t i = k + 1; i < n; ++i) {
        T l = J[i][k] / J[k][k];
        for (std::size_t j = k; j < n; ++j) J[i][j] -= l * J[k][j];
        r[i] -= l * r[k];
      }
    }
    std::vector<T> d(n);
    T nrm = 0;
    for (std::size_t k = n; k-- > 0;) {
      T s = r[k];
      for (std::size_t j = k + 1; j < n; ++j) s -= J[k][j] * d[j];
      d[k] = s / J[k][k];
      nrm = std::max(nrm, T(abs(d[k])));
    }
    for (std::size_t i = 0; i < n; ++i) X[i] += d[i];
    if (nrm < tol) return X;
  }
  throw std::runtime_error("reference Newton did not converge");
}

}  // namespace fog::test
