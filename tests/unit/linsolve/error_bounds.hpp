#pragma once
// Rigorous bounds for the solver tests. For b = fl(A x*) computed in floating point,
// delta = b - A x* and any x,
//   |x - x*|_2 = |A^-1 (A x - b + delta)|_2 <= (|b - A x|_2 + |delta|_2) / sigma_min(A),
// sigma_min the smallest singular value (the smallest eigenvalue for SPD A). Rounding of a
// sparse row product with k terms: |fl(sum) - sum| <= gamma_k sum |terms|,
// gamma_k = k eps / (1 - k eps) (Higham, Accuracy and Stability of Numerical Algorithms,
// eq. 3.11); it bounds |delta| and the error of the computed residual alike.
#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "ryushi/linsolve/sparse_matrix.hpp"

namespace ryushi::linsolve::test {

/// |gamma_(k+1) (|A| |y| + |c|)|_2: bounds the rounding of fl(c - A y) (c = 0: of fl(A y)).
inline Real rounding_bound(const SparseMatrix& A, const Vector& y, const Vector& c) {
  const Real eps = std::numeric_limits<Real>::epsilon();
  Vector bound(A.rows());
  for (int i = 0; i < A.outerSize(); ++i) {
    Real s = std::abs(c[i]);
    int k = 1;
    for (SparseMatrix::InnerIterator it(A, i); it; ++it, ++k)
      s += std::abs(it.value()) * std::abs(y[it.index()]);
    bound[i] = k * eps / (1 - k * eps) * s;
  }
  return bound.norm() * (1 + 1e-12);
}

/// Smallest singular value by a dense SVD (small matrices only).
inline Real smallest_singular_value(const SparseMatrix& A) {
  Eigen::BDCSVD<Eigen::MatrixXd> svd{Eigen::MatrixXd(A)};
  return svd.singularValues().minCoeff();
}

/// The bound on |x - x*|_2 above, for b = fl(A x*).
inline Real error_bound(const SparseMatrix& A, const Vector& b, const Vector& x, const Vector& x_star,
                        Real sigma_min) {
  const Vector zero = Vector::Zero(b.size());
  const Real residual = (b - A * x).norm() + rounding_bound(A, x, b);
  const Real delta = rounding_bound(A, x_star, zero);
  return (residual + delta) / sigma_min * (1 + 1e-12);
}

}  // namespace ryushi::linsolve::test
