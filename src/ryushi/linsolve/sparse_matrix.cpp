#include "ryushi/linsolve/sparse_matrix.hpp"

#include <algorithm>
#include <cmath>

namespace ryushi::linsolve {

Real relative_residual(const SparseMatrix& A, const Vector& b, const Vector& x) {
  const Real r = (b - A * x).norm();
  const Real nb = b.norm();
  return nb > 0 ? r / nb : r;
}

Real norm_inf(const SparseMatrix& A) {
  Real m = 0;
  for (int i = 0; i < A.outerSize(); ++i) {
    Real s = 0;
    for (SparseMatrix::InnerIterator it(A, i); it; ++it) s += std::abs(it.value());
    m = std::max(m, s);
  }
  return m;
}

Index first_zero_row(const SparseMatrix& A) {
  for (int i = 0; i < A.outerSize(); ++i) {
    bool any = false;
    for (SparseMatrix::InnerIterator it(A, i); it && !any; ++it) any = it.value() != 0;
    if (!any) return static_cast<Index>(i);
  }
  return -1;
}

Real max_asymmetry(const SparseMatrix& A) {
  const SparseMatrix At = A.transpose();
  const SparseMatrix d = A - At;
  Real m = 0;
  for (int k = 0; k < d.nonZeros(); ++k) m = std::max(m, std::abs(d.valuePtr()[k]));
  return m;
}

bool all_finite(const Vector& v) { return v.allFinite(); }

}  // namespace ryushi::linsolve
