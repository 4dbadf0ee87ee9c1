// The hypre BoomerAMG backends (hypre_amg.hpp): they converge to the sparse-LU answer, their
// iteration count stays nearly flat under refinement of the Poisson problem (where incomplete
// Cholesky's grows like 1/h), and they refuse what they cannot solve.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/linsolve/hypre_amg.hpp"
#include "support/model_problems.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "unit/linsolve/solver_test_params.hpp"

namespace ryushi::linsolve {
namespace {

using test::params_for;

Vector pseudo_random(Eigen::Index n) {
  Vector x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = std::sin(1.0 + 12.9898 * static_cast<Real>(i));
  return x;
}

/// Solves A x = b with `type` and with sparse LU; the two must agree to what the tolerance
/// allows: |x - x_lu| <= |A^-1| |b - A x| = residual |b| / sigma_min.
void expect_lu_answer(const std::string& type, const SparseMatrix& A, const Vector& b, Real sigma_min,
                      int block_size = 1) {
  auto p = params_for(type);
  p.block_size = block_size;
  auto solver = make_linear_solver(p);
  EXPECT_EQ(solver->name(), type);
  solver->set_operator(A);
  Vector x;
  const SolveReport report = solver->solve(b, x);
  EXPECT_TRUE(report.converged) << type << ": residual " << report.residual << ", " << report.iterations << " its";
  EXPECT_LE(report.residual, 1e-10);
  EXPECT_NEAR(report.residual, relative_residual(A, b, x), 1e-15);
  auto lu = make_linear_solver(params_for("sparse_lu"));
  lu->set_operator(A);
  Vector x_lu;
  lu->solve(b, x_lu);
  EXPECT_LE((x - x_lu).norm(), 1.01 * report.residual * b.norm() / sigma_min + 1e-13 * x_lu.norm()) << type;
}

class HypreAmg : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!hypre_available()) GTEST_SKIP() << "built without hypre";
  }
};

TEST_F(HypreAmg, EveryMethodGivesTheLuAnswerOnPoisson) {
  const int n = 40;
  const SparseMatrix A = poisson_2d(n);
  const Vector b = pseudo_random(A.rows());
  for (const std::string type : {"cg_amg", "gmres_amg", "bicgstab_amg"})
    expect_lu_answer(type, A, b, poisson_2d_min_eigenvalue(n));
}

TEST_F(HypreAmg, NonSymmetricMethodsGiveTheLuAnswerOnConvectionDiffusion) {
  const int n = 40;
  const SparseMatrix A = convection_diffusion_2d(n, 20.0, -10.0);
  const Vector b = pseudo_random(A.rows());
  // sigma_min of the convection-diffusion matrix is at least that of its symmetric part, the
  // Poisson matrix (the convection part is skew).
  for (const std::string type : {"gmres_amg", "bicgstab_amg"})
    expect_lu_answer(type, A, b, poisson_2d_min_eigenvalue(n));
}

TEST_F(HypreAmg, IterationsNearlyFlatUnderRefinement) {
  std::vector<int> amg, ic;
  for (const int n : {32, 64, 128, 256}) {
    const SparseMatrix A = poisson_2d(n);
    const Vector b = Vector::Ones(A.rows());
    for (const std::string type : {"cg_amg", "cg_ic"}) {
      auto solver = make_linear_solver(params_for(type, 1e-8));
      solver->set_operator(A);
      Vector x;
      const auto report = solver->solve(b, x);
      ASSERT_TRUE(report.converged) << type << " n = " << n;
      (type == "cg_amg" ? amg : ic).push_back(report.iterations);
    }
  }
  // h shrinks 8 times: AMG's count may grow by a few iterations, IC-CG's roughly doubles per step.
  EXPECT_LE(amg.back(), amg.front() + 4) << amg.front() << " -> " << amg.back();
  EXPECT_LE(amg.back(), 20);
  EXPECT_GE(ic.back(), 4 * ic.front()) << "the refinement is not hard enough to tell the methods apart";
}

TEST_F(HypreAmg, SystemsAmgSolvesABlockProblem) {
  // Two decoupled Poisson problems interleaved (row = 2 node + component) with a weak coupling:
  // systems AMG with block_size 2 coarsens each component on its own couplings.
  const int n = 30;
  const SparseMatrix P = poisson_2d(n);
  std::vector<Eigen::Triplet<Real>> t;
  for (int r = 0; r < P.rows(); ++r)
    for (SparseMatrix::InnerIterator it(P, r); it; ++it)
      for (int c = 0; c < 2; ++c) t.emplace_back(2 * r + c, 2 * static_cast<int>(it.col()) + c, (c + 1) * it.value());
  for (int r = 0; r < P.rows(); ++r) t.emplace_back(2 * r, 2 * r + 1, 0.1);
  SparseMatrix A(2 * P.rows(), 2 * P.rows());
  A.setFromTriplets(t.begin(), t.end());
  // sigma_min >= min eigenvalue of the diagonal blocks minus the coupling's norm.
  expect_lu_answer("gmres_amg", A, pseudo_random(A.rows()), poisson_2d_min_eigenvalue(n) - 0.1, 2);
}

TEST_F(HypreAmg, VCycleOnTheSparsifiedMatrixStillGivesTheAnswerOfA) {
  // Two Poisson problems coupled by 0.1 per node: amg_drop_tolerance = 0.3 drops the coupling
  // from the V-cycle's matrix (0.1 < 0.3 x 2, the largest off-diagonal of a row). The Krylov
  // method must still iterate on A: an answer of the decoupled matrix misses A's by the coupling.
  const int n = 20;
  const SparseMatrix P = poisson_2d(n);
  std::vector<Eigen::Triplet<Real>> t;
  for (int r = 0; r < P.rows(); ++r) {
    for (SparseMatrix::InnerIterator it(P, r); it; ++it)
      for (int c = 0; c < 2; ++c) t.emplace_back(2 * r + c, 2 * static_cast<int>(it.col()) + c, 2 * it.value());
    t.emplace_back(2 * r, 2 * r + 1, 0.1);
    t.emplace_back(2 * r + 1, 2 * r, 0.1);
  }
  SparseMatrix A(2 * P.rows(), 2 * P.rows());
  A.setFromTriplets(t.begin(), t.end());
  ASSERT_LT(drop_small_couplings(A, 0.3).nonZeros(), A.nonZeros());
  for (const std::string type : {"gmres_amg", "bicgstab_amg", "cg_amg"}) {
    auto p = params_for(type);
    p.block_size = 2;
    p.amg_drop_tolerance = 0.3;
    auto solver = make_linear_solver(p);
    solver->set_operator(A);
    const Vector b = pseudo_random(A.rows());
    Vector x;
    const SolveReport report = solver->solve(b, x);
    EXPECT_TRUE(report.converged) << type << ": residual " << report.residual;
    EXPECT_NEAR(report.residual, relative_residual(A, b, x), 1e-15) << type;
    auto lu = make_linear_solver(params_for("sparse_lu"));
    lu->set_operator(A);
    Vector x_lu;
    lu->solve(b, x_lu);
    // sigma_min >= 2 lambda_min(P) - 0.1
    EXPECT_LE((x - x_lu).norm(), 1.01 * report.residual * b.norm() / (2 * poisson_2d_min_eigenvalue(n) - 0.1))
        << type;
  }
}

TEST_F(HypreAmg, OperatorCanBeReplacedAndWarmStarted) {
  auto p = params_for("gmres_amg");
  p.warm_start = true;
  auto solver = make_linear_solver(p);
  const SparseMatrix A = poisson_2d(20), B = poisson_2d(24);
  solver->set_operator(A);
  Vector x;
  const Vector b = Vector::Ones(A.rows());
  ASSERT_TRUE(solver->solve(b, x).converged);
  EXPECT_EQ(solver->solve(b, x).iterations, 0);  // warm start from the answer
  solver->set_operator(B);
  Vector y;
  const auto report = solver->solve(Vector::Ones(B.rows()), y);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(y.size(), B.rows());
}

TEST_F(HypreAmg, RefusesWhatItCannotSolve) {
  auto cg = make_linear_solver(params_for("cg_amg"));
  const SparseMatrix C = convection_diffusion_2d(10, 20.0, 0.0);
  EXPECT_THROW(cg->set_operator(C), SolverError);
  auto p = params_for("gmres_amg");
  p.block_size = 3;
  auto gmres = make_linear_solver(p);
  const SparseMatrix A = poisson_2d(10);  // 100 unknowns: not whole blocks of 3
  EXPECT_THROW(gmres->set_operator(A), InputError);
  Vector x;
  auto fresh = make_linear_solver(params_for("bicgstab_amg"));
  EXPECT_THROW(fresh->solve(Vector::Ones(4), x), SolverError);  // no operator
}

TEST(HypreAmgBuild, NamesAreRegisteredInEveryBuild) {
  for (const std::string type : {"gmres_amg", "bicgstab_amg", "cg_amg"}) {
    if (hypre_available()) {
      EXPECT_EQ(make_linear_solver(params_for(type))->name(), type);
    } else {
      try {
        make_linear_solver(params_for(type));
        FAIL() << "no InputError";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not built with hypre"), std::string::npos) << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace ryushi::linsolve
