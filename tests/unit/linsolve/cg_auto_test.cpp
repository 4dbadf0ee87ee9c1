// cg_auto (linsolve/cg_auto.hpp): the diagonal excess and the Jacobi-CG iteration bound built on
// it, the backend chosen for a matrix, and a sequence of operators that switches between them.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "ryushi/core/error.hpp"
#include "ryushi/linsolve/cg_auto.hpp"
#include "ryushi/linsolve/hypre_amg.hpp"
#include "support/model_problems.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "unit/linsolve/solver_test_params.hpp"

namespace ryushi::linsolve {
namespace {

using test::params_for;
using test::pseudo_random;

/// The 5-point Poisson matrix (diagonal 4 / h^2) plus shift x (4 / h^2) on the diagonal: a
/// compressibility-like term whose share of the diagonal is shift / (1 + shift).
SparseMatrix shifted_poisson(int n, Real shift) {
  SparseMatrix A = poisson_2d(n);
  const Real d = A.coeff(0, 0);
  for (Eigen::Index i = 0; i < A.rows(); ++i) A.coeffRef(i, i) += shift * d;
  return A;
}

/// A symmetric matrix with rows of different dominance: the Poisson one with row i's diagonal
/// raised by (1.5 + sin i) x shift x 4 / h^2, so the smallest excess is set by a few rows only.
SparseMatrix uneven_poisson(int n, Real shift) {
  SparseMatrix A = poisson_2d(n);
  const Real d = A.coeff(0, 0);
  for (Eigen::Index i = 0; i < A.rows(); ++i) A.coeffRef(i, i) += (1.5 + std::sin(Real(i))) * shift * d;
  return A;
}

std::string amg_or_ic() { return hypre_available() ? "cg_auto/cg_amg" : "cg_auto/cg_ic"; }

TEST(DiagonalExcess, PoissonHasNoneAndAShiftGivesItsShare) {
  EXPECT_EQ(smallest_diagonal_excess(poisson_2d(10)), 0);  // interior rows: 4 = 1 + 1 + 1 + 1
  EXPECT_NEAR(smallest_diagonal_excess(shifted_poisson(10, 0.25)), 0.25 / 1.25, 1e-15);
  SparseMatrix A = shifted_poisson(6, 0.25);
  A.coeffRef(7, 7) = 0;  // a zero diagonal reads as no excess at all
  EXPECT_EQ(smallest_diagonal_excess(A), -std::numeric_limits<Real>::infinity());
}

TEST(JacobiBound, NoExcessNeverAndTheFormula) {
  EXPECT_EQ(predicted_jacobi_iterations(0, 1e-9), std::numeric_limits<int>::max());
  EXPECT_EQ(predicted_jacobi_iterations(-0.1, 1e-9), std::numeric_limits<int>::max());
  // r = 0.2: kappa <= 9, k = ceil(1.5 ln(2e9)) = ceil(32.1)
  EXPECT_EQ(predicted_jacobi_iterations(0.2, 1e-9), 33);
  EXPECT_LT(predicted_jacobi_iterations(0.5, 1e-9), predicted_jacobi_iterations(0.05, 1e-9));
}

TEST(JacobiBound, BoundsTheIterationsJacobiCgTakes) {
  // Jacobi-CG from x = 0 on matrices of every excess: never more iterations than the bound.
  // On the uniform shift the bound is nearly sharp (within 4x); on the uneven one it is set by
  // the least dominant rows and may be far from sharp.
  for (Real shift : {0.02, 0.1, 0.25, 1.0}) {
    for (bool uniform : {true, false}) {
      const SparseMatrix A = uniform ? shifted_poisson(60, shift) : uneven_poisson(60, shift);
      const Real r = smallest_diagonal_excess(A);
      const int bound = predicted_jacobi_iterations(r, 1e-10);
      auto jacobi = make_linear_solver(params_for("cg_jacobi"));
      jacobi->set_operator(A);
      Vector x;
      const SolveReport report = jacobi->solve(pseudo_random(A.rows()), x);
      ASSERT_TRUE(report.converged) << "shift " << shift;
      EXPECT_LE(report.iterations, bound) << "shift " << shift << ", excess " << r;
      if (uniform) EXPECT_GE(report.iterations, bound / 4) << "shift " << shift << ", excess " << r;
    }
  }
}

TEST(CgAuto, ChoosesJacobiWhereItsBoundIsSmallAndAmgOtherwise) {
  auto solver = make_linear_solver(params_for("cg_auto"));
  EXPECT_EQ(solver->name(), "cg_auto");
  const Vector b = pseudo_random(40 * 40);
  Vector x;
  for (auto [shift, expected] : {std::pair<Real, std::string>{0.25, "cg_auto/cg_jacobi"},  // bound 36
                                 {0.0, amg_or_ic()},                                       // no excess
                                 {0.002, amg_or_ic()}}) {                                   // bound 376
    const SparseMatrix A = shifted_poisson(40, shift);
    solver->set_operator(A);
    const SolveReport report = solver->solve(b, x);
    EXPECT_EQ(report.solver, expected) << "shift " << shift;
    EXPECT_TRUE(report.converged);
    EXPECT_LE(relative_residual(A, b, x), 1e-10);
  }
  SolverParams never = params_for("cg_auto");
  never.auto_jacobi_iterations = 0;
  auto amg = make_linear_solver(never);
  const SparseMatrix A = shifted_poisson(40, 1.0);
  amg->set_operator(A);
  EXPECT_EQ(amg->solve(b, x).solver, amg_or_ic());
}

TEST(CgAuto, ASequenceOfOperatorsSwitchesAndKeepsEachAnswer) {
  // update_operator as the fluid calls it, step after step, the compressibility term coming
  // and going: every answer is its own matrix's (against sparse LU).
  SolverParams p = params_for("cg_auto");
  p.warm_start = true;
  p.amg_setup_reuse = 3;
  auto solver = make_linear_solver(p);
  const Vector b = pseudo_random(30 * 30, 2.0);
  Vector x;
  int step = 0;
  for (Real shift : {0.3, 0.0, 0.0, 0.5, 0.0, 0.3}) {
    const SparseMatrix A = shifted_poisson(30, shift);
    if (step++ == 0) solver->set_operator(A);
    else solver->update_operator(A);
    const SolveReport report = solver->solve(b, x);
    EXPECT_EQ(report.solver, shift > 0 ? "cg_auto/cg_jacobi" : amg_or_ic()) << "step " << step;
    ASSERT_TRUE(report.converged);
    EXPECT_LE((x - test::lu_solution(A, b)).norm(), 1e-8 * x.norm()) << "step " << step;
  }
}

TEST(CgAuto, RefusesAPreconditionerMatrixAndASolveBeforeTheOperator) {
  auto solver = make_linear_solver(params_for("cg_auto"));
  Vector x;
  EXPECT_THROW(solver->solve(Vector::Ones(4), x), SolverError);
  const SparseMatrix A = poisson_2d(4);
  EXPECT_FALSE(solver->accepts_preconditioner_matrix());
  EXPECT_THROW(solver->set_operator(A, A), SolverError);
}

}  // namespace
}  // namespace ryushi::linsolve
