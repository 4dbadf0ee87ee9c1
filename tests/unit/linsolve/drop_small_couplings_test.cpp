// linsolve::drop_small_couplings (sparse_matrix.hpp): the sparsified copy the AMG preconditioner
// is built from. Checked entry by entry against the rule: an off-diagonal below the tolerance x
// the row's largest off-diagonal goes into the diagonal, everything else stays as it was.
// Also max_asymmetry and max_abs_entry, the symmetry check of the conjugate-gradient backends.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/model_problems.hpp"
#include "ryushi/linsolve/sparse_matrix.hpp"

namespace ryushi::linsolve {
namespace {

SparseMatrix from_dense(const Eigen::MatrixXd& d) {
  std::vector<Eigen::Triplet<Real>> t;
  for (int i = 0; i < d.rows(); ++i)
    for (int j = 0; j < d.cols(); ++j)
      if (d(i, j) != 0) t.emplace_back(i, j, d(i, j));
  SparseMatrix A(d.rows(), d.cols());
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(DropSmallCouplings, DropsBelowTheRowThresholdIntoTheDiagonal) {
  // Largest off-diagonals m = 4, 2, 1, 0.5; tolerance 0.1: a_ij goes if |a_ij| < 0.1 min(m_i, m_j).
  Eigen::MatrixXd d(4, 4);
  d << 10, -4, 0.15, -0.5,  // 0.15 stays: below 0.1 m_0 = 0.4, but not below 0.1 min(m_0, m_2) = 0.1
      -2, 8, -2, 0.01,      // 0.01 < 0.1 min(2, 0.5): dropped
      0.01, 0, 5, -1,       // 0.01 < 0.1 min(1, 4): dropped
      0.5, 0.5, 0.5, 0;     // no diagonal entry: kept whole
  const SparseMatrix S = drop_small_couplings(from_dense(d), 0.1);
  Eigen::MatrixXd expected = d;
  expected(1, 3) = 0;
  expected(1, 1) += 0.01;
  expected(2, 0) = 0;
  expected(2, 2) += 0.01;
  EXPECT_EQ(Eigen::MatrixXd(S), expected);
  EXPECT_EQ(S.nonZeros(), from_dense(d).nonZeros() - 2);  // the dropped entries are gone, not zeros
}

TEST(DropSmallCouplings, SymmetricMatrixGivesSymmetricCopy) {
  // Row maxima differ from row to row (a graded 1D chain), so a per-row rule would drop a_ij but
  // not a_ji.
  const int n = 30;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    d(i, i) = 4;
    if (i + 1 < n) d(i, i + 1) = d(i + 1, i) = -std::pow(1.3, i);
    // 0.15 x 1.3^i: below 0.1 m of row i + 2 (1.3^(i+2)), not below 0.1 m of row i: kept.
    if (i + 2 < n) d(i, i + 2) = d(i + 2, i) = -0.15 * std::pow(1.3, i);
    if (i + 3 < n) d(i, i + 3) = d(i + 3, i) = -0.01 * std::pow(1.3, i);  // dropped from both rows
  }
  const SparseMatrix S = drop_small_couplings(from_dense(d), 0.1);
  EXPECT_EQ(S.nonZeros(), from_dense(d).nonZeros() - 2 * (n - 3));
  EXPECT_EQ(max_asymmetry(S), 0);
}

TEST(DropSmallCouplings, KeepsRowSumsAndZeroToleranceIsTheIdentity) {
  const SparseMatrix A = urd_mps_cantilever_2d(8, 4, 1.0, 0.5);
  for (const Real tol : {0.01, 0.1, 0.5}) {
    const SparseMatrix S = drop_small_couplings(A, tol);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(A.cols());
    EXPECT_LE((A * ones - S * ones).lpNorm<Eigen::Infinity>(), 1e-12 * norm_inf(A)) << tol;
    EXPECT_LE(S.nonZeros(), A.nonZeros());
  }
  const SparseMatrix same = drop_small_couplings(A, 0);
  EXPECT_EQ(same.nonZeros(), A.nonZeros());
  EXPECT_EQ((same - A).norm(), 0);
}

TEST(MaxAsymmetry, AgainstTheDenseTranspose) {
  Eigen::MatrixXd d(4, 4);
  d << 4, -1, 0, 0.5,  // (0, 3) = 0.5 against (3, 0) = 0.25
      -1, 4, -2, 0,    //
      0, -2, 4, 0,     //
      0.25, 0, -3, 4;  // (3, 2) = -3 has no mirror: |a_32 - 0| = 3
  const SparseMatrix A = from_dense(d);
  EXPECT_DOUBLE_EQ(max_asymmetry(A), (d - d.transpose()).cwiseAbs().maxCoeff());
  EXPECT_DOUBLE_EQ(max_asymmetry(A), 3.0);
  EXPECT_DOUBLE_EQ(max_abs_entry(A), 4.0);
  EXPECT_EQ(max_asymmetry(poisson_2d(6)), 0.0);
  // An uncompressed matrix (room reserved per row) gives the same.
  SparseMatrix U(4, 4);
  U.reserve(Eigen::VectorXi::Constant(4, 6));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (d(i, j) != 0) U.insert(i, j) = d(i, j);
  ASSERT_FALSE(U.isCompressed());
  EXPECT_DOUBLE_EQ(max_asymmetry(U), 3.0);
  EXPECT_EQ(max_asymmetry(SparseMatrix(0, 0)), 0.0);
  EXPECT_EQ(max_abs_entry(SparseMatrix(0, 0)), 0.0);
}

}  // namespace
}  // namespace ryushi::linsolve
