#pragma once
// The sparse matrix every linear solver of ryushi takes, and the few norms they share.
//
// Storage: compressed ROW-major (CSR), 32-bit indices. A particle method assembles one row (or
// one block of rows) per particle, so rows are the natural unit; build it with
// `A.setFromTriplets(triplets.begin(), triplets.end())` (duplicates are summed) and keep it
// compressed (setFromTriplets does). Row-major also lets Eigen run the matrix-vector product of
// the Krylov solvers on all OpenMP threads. The direct backends (SparseLU, UMFPACK) copy the
// matrix to column-major once in set_operator; that costs one extra copy of A, small beside the
// LU factors. With 32-bit indices nnz must stay below 2^31 (4e6 unknowns x 44 per row: 1.8e8).
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "ryushi/core/types.hpp"

namespace ryushi::linsolve {

using SparseMatrix = Eigen::SparseMatrix<Real, Eigen::RowMajor, int>;
using Vector = Eigen::VectorXd;

/// Relative residual |b - A x|_2 / |b|_2; |b - A x|_2 itself when b = 0.
Real relative_residual(const SparseMatrix& A, const Vector& b, const Vector& x);

/// Infinity norm of A: max_i sum_j |a_ij|.
Real norm_inf(const SparseMatrix& A);

/// Largest |a_ij| (0 for an empty matrix); one parallel pass.
Real max_abs_entry(const SparseMatrix& A);

/// Largest |a_ij - a_ji| over all entries (0 for a symmetric matrix); one parallel pass, no
/// transposed copy.
Real max_asymmetry(const SparseMatrix& A);

/// A sparsified copy of A for building a preconditioner: an off-diagonal entry a_ij with
/// |a_ij| < drop_tolerance * min(m_i, m_j), m_i the largest off-diagonal magnitude of row i, is
/// removed and added to the diagonal of its row, so every row sum is kept (a field constant per
/// unknown, the rigid translations of an elasticity operator, has the same residual under A and
/// the copy). The rule is symmetric, so a symmetric A gives a symmetric copy (cg_amg). A row with
/// no diagonal entry is kept whole. drop_tolerance in [0, 1); 0 returns A unchanged.
SparseMatrix drop_small_couplings(const SparseMatrix& A, Real drop_tolerance);

/// True if every entry of v is finite.
bool all_finite(const Vector& v);

}  // namespace ryushi::linsolve
