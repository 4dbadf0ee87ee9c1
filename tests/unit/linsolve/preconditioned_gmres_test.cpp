// preconditioned_gmres (matrix_free_gmres.hpp) with an operator given only by its action, and
// IncompleteLU (incomplete_lu.hpp) as its preconditioner: the answer is the sparse LU one, the
// true residual is reported, a warm start at the answer takes no iteration, and a preconditioner
// that cannot reach the tolerance in the budget gives converged = false, not an exception.
#include <gtest/gtest.h>

#include "ryushi/core/error.hpp"
#include "ryushi/linsolve/incomplete_lu.hpp"
#include "ryushi/linsolve/matrix_free_gmres.hpp"
#include "support/model_problems.hpp"
#include "unit/linsolve/solver_test_params.hpp"

namespace ryushi::linsolve {
namespace {

using test::lu_solution;
using test::params_for;
using test::pseudo_random;

TEST(PreconditionedGmres, WithAnIncompleteLuGivesTheDirectAnswerOfANonSymmetricSystem) {
  const SparseMatrix A = convection_diffusion_2d(24, 8.0, -5.0);
  const Vector b = pseudo_random(A.rows());
  const Vector exact = lu_solution(A, b);
  SolverParams p = params_for("gmres_ilut", 1e-11);
  const IncompleteLU ilu(A, p, "test system");
  EXPECT_GE(ilu.setup_seconds(), 0);
  auto apply = [&](const Vector& v) { return Vector(A * v); };
  auto precondition = [&](const Vector& r) { return ilu.solve(r); };
  Vector x;
  const SolveReport r = preconditioned_gmres(apply, precondition, b, x, p, "matrix-free test");
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.solver, "matrix-free test");
  EXPECT_LE(r.residual, 1e-11);
  EXPECT_NEAR((b - A * x).norm() / b.norm(), r.residual, 1e-14);
  EXPECT_LE((x - exact).norm(), 1e-8 * exact.norm());
  // Preconditioned: far fewer iterations than without.
  Vector y;
  const SolveReport plain = preconditioned_gmres(apply, [](const Vector& v) { return v; }, b, y, p, "plain");
  EXPECT_LT(r.iterations * 3, plain.iterations);
  // A warm start at the answer: nothing to do.
  const SolveReport again = preconditioned_gmres(apply, precondition, b, x, p, "again");
  EXPECT_EQ(again.iterations, 0);
  EXPECT_TRUE(again.converged);
}

TEST(PreconditionedGmres, ABudgetTooSmallIsReportedAsNotConverged) {
  const SparseMatrix A = poisson_2d(30);
  const Vector b = pseudo_random(A.rows());
  SolverParams p = params_for("gmres_ilut", 1e-12);
  p.max_iterations = 5;
  Vector x;
  const SolveReport r =
      preconditioned_gmres([&](const Vector& v) { return Vector(A * v); }, [](const Vector& v) { return v; }, b, x, p, "t");
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.iterations, 5);
  EXPECT_GT(r.residual, 1e-12);
  EXPECT_LT(r.residual, 1.0);
}

TEST(IncompleteLu, OfANonSquareMatrixIsASolverErrorNamingTheSystem) {
  SparseMatrix A(4, 3);
  A.insert(0, 0) = 1;
  try {
    IncompleteLU ilu(A, params_for("gmres_ilut"), "static solid 'plate'");
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("static solid 'plate'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ryushi::linsolve
