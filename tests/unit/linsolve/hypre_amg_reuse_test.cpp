// The cheaper BoomerAMG settings (PMIS, fewer interpolation entries, forward/backward sweeps)
// and the hierarchy reuse of update_operator (SolverParams::amg_setup_reuse): each gives the
// sparse-LU answer of the matrix it was last given, never a stale one.
#include <gtest/gtest.h>

#include <cmath>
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

using test::lu_solution;
using test::pseudo_random;


/// -ax u_xx - ay u_yy + shift u on an n x n grid (5 points, Dirichlet): SPD, smallest
/// eigenvalue >= shift + 2 (ax + ay) (1 - cos(pi / (n + 1))).
SparseMatrix anisotropic_poisson_2d(int n, Real ax, Real ay, Real shift = 0) {
  std::vector<Eigen::Triplet<Real>> t;
  auto at = [n](int i, int j) { return j * n + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.emplace_back(at(i, j), at(i, j), 2 * ax + 2 * ay + shift);
      if (i > 0) t.emplace_back(at(i, j), at(i - 1, j), -ax);
      if (i + 1 < n) t.emplace_back(at(i, j), at(i + 1, j), -ax);
      if (j > 0) t.emplace_back(at(i, j), at(i, j - 1), -ay);
      if (j + 1 < n) t.emplace_back(at(i, j), at(i, j + 1), -ay);
    }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Real min_eigenvalue(int n, Real ax, Real ay, Real shift) {
  return shift + 2 * (ax + ay) * (1 - std::cos(M_PI / (n + 1)));
}

class HypreAmgOptions : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!hypre_available()) GTEST_SKIP() << "built without hypre";
  }
};

TEST_F(HypreAmgOptions, CheaperSettingsGiveTheLuAnswer) {
  const int n = 30;
  const SparseMatrix A = poisson_2d(n);
  const Vector b = pseudo_random(A.rows());
  const Vector x_lu = lu_solution(A, b);
  for (const std::string type : {"cg_amg", "gmres_amg", "bicgstab_amg"})
    for (int variant = 0; variant < 4; ++variant) {
      auto p = params_for(type);
      if (variant == 1) p.amg_coarsening = AmgCoarsening::pmis;
      if (variant == 2) p.amg_interpolation_max = 2;
      if (variant == 3) p.amg_smoother = AmgSmoother::forward_backward_gauss_seidel;
      auto solver = make_linear_solver(p);
      solver->set_operator(A);
      Vector x;
      const SolveReport report = solver->solve(b, x);
      EXPECT_TRUE(report.converged) << type << " variant " << variant << ": residual " << report.residual;
      EXPECT_NEAR(report.residual, relative_residual(A, b, x), 1e-15);
      EXPECT_LE((x - x_lu).norm(), 1.01 * report.residual * b.norm() / poisson_2d_min_eigenvalue(n) +
                                       1e-13 * x_lu.norm())
          << type << " variant " << variant;
    }
}

TEST_F(HypreAmgOptions, BadValuesAreRefused) {
  auto p = params_for("cg_amg");
  p.amg_setup_reuse = 0;
  EXPECT_THROW(make_linear_solver(p), InputError);
  p = params_for("cg_amg");
  p.amg_interpolation_max = 0;
  EXPECT_THROW(make_linear_solver(p), InputError);
}

TEST_F(HypreAmgOptions, ReusedHierarchySolvesTheNewMatrixNotTheOldOne) {
  // Operator 1: isotropic Poisson. Operator 2, the same size: strongly anisotropic with a
  // shift, and another right-hand side. With reuse the V-cycle is operator 1's, yet the answer
  // must be operator 2's (the old answer is far from it: asserted). The old hierarchy suits
  // operator 2 badly (isotropic coarsening of an anisotropic operator), so the reused solve
  // takes more iterations than a fresh one; that solve exceeds 1.5x the first solve's count,
  // so the next update_operator rebuilds: then the count is the fresh one's again.
  const int n = 32;
  const SparseMatrix A1 = anisotropic_poisson_2d(n, 1, 1);
  const SparseMatrix A2 = anisotropic_poisson_2d(n, 1, 0.01, 0.001);
  const Vector b1 = pseudo_random(A1.rows(), 1.0), b2 = pseudo_random(A1.rows(), 2.0);
  const Vector x1_lu = lu_solution(A1, b1), x2_lu = lu_solution(A2, b2);
  ASSERT_GT((x1_lu - x2_lu).norm(), 0.5 * x2_lu.norm());
  const Real sigma2 = min_eigenvalue(n, 1, 0.01, 0.001);
  for (const std::string type : {"cg_amg", "gmres_amg"}) {
    auto fresh = make_linear_solver(params_for(type));
    fresh->set_operator(A2);
    Vector x;
    const int fresh_iterations = fresh->solve(b2, x).iterations;

    auto p = params_for(type);
    p.amg_setup_reuse = 10;
    auto solver = make_linear_solver(p);
    solver->set_operator(A1);
    Vector y;
    const SolveReport first = solver->solve(b1, y);
    ASSERT_TRUE(first.converged);
    EXPECT_LE((y - x1_lu).norm(), 1.01 * first.residual * b1.norm() / min_eigenvalue(n, 1, 1, 0) + 1e-13 * x1_lu.norm());
    solver->update_operator(A2);
    const SolveReport reused = solver->solve(b2, y);
    EXPECT_TRUE(reused.converged) << type << ": residual " << reused.residual;
    EXPECT_NEAR(reused.residual, relative_residual(A2, b2, y), 1e-15);
    EXPECT_LE((y - x2_lu).norm(), 1.01 * reused.residual * b2.norm() / sigma2 + 1e-13 * x2_lu.norm()) << type;
    EXPECT_GT(reused.iterations, std::max(1.5 * first.iterations, first.iterations + 2.0))
        << type << ": the hierarchy was rebuilt instead of reused (fresh: " << fresh_iterations << ")";
    EXPECT_GT(reused.iterations, fresh_iterations) << type;
    // Too many iterations: rebuilt for A2 now, the fresh solver's count (same matrix, same start).
    solver->update_operator(A2);
    Vector z;
    const SolveReport rebuilt = solver->solve(b2, z);
    EXPECT_EQ(rebuilt.iterations, fresh_iterations) << type;
    EXPECT_LE((z - x2_lu).norm(), 1.01 * rebuilt.residual * b2.norm() / sigma2 + 1e-13 * x2_lu.norm()) << type;
  }
}

TEST_F(HypreAmgOptions, ReuseRebuildsForAnotherSizeAndAfterKOperators) {
  auto p = params_for("cg_amg");
  p.amg_setup_reuse = 2;
  auto solver = make_linear_solver(p);
  const SparseMatrix A = anisotropic_poisson_2d(24, 1, 1), B = anisotropic_poisson_2d(20, 1, 0.01, 0.001);
  Vector x;
  solver->update_operator(A);  // nothing to reuse yet: a set-up
  ASSERT_TRUE(solver->solve(pseudo_random(A.rows()), x).converged);
  solver->update_operator(B);  // another size: rebuilt, B's answer
  const Vector b = pseudo_random(B.rows(), 3.0);
  SolveReport report = solver->solve(b, x);
  EXPECT_TRUE(report.converged);
  EXPECT_LE((x - lu_solution(B, b)).norm(), 1.01 * report.residual * b.norm() / min_eigenvalue(20, 1, 0.01, 0.001) +
                                                1e-13 * x.norm());
  // After B's set-up: B2 = B + I reuses B's hierarchy (the 2nd operator), the 3rd is rebuilt.
  const SparseMatrix B2 = anisotropic_poisson_2d(20, 1, 0.01, 1.001);
  for (int k = 0; k < 2; ++k) {
    solver->update_operator(B2);
    report = solver->solve(b, x);
    EXPECT_TRUE(report.converged);
    EXPECT_LE((x - lu_solution(B2, b)).norm(), 1.01 * report.residual * b.norm() / 1.001 + 1e-13 * x.norm());
  }
}

}  // namespace
}  // namespace ryushi::linsolve
