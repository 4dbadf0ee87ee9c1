// Every backend solves the model systems of model_problems.hpp: the reported residual is the
// true one and below the tolerance, and the error to the manufactured solution x* stays within
// the rigorous bound of error_bounds.hpp (residual / sigma_min plus rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "error_bounds.hpp"
#include "support/model_problems.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "unit/linsolve/solver_test_params.hpp"
#include "ryushi/linsolve/umfpack.hpp"

namespace ryushi::linsolve {
namespace {

using test::params_for;

/// x* = a smooth field x (1 - x) e^y sin(3 y) on the n x n interior grid of the unit square.
Vector smooth_field(int n) {
  const Real h = 1.0 / (n + 1);
  Vector x(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Real px = (i + 1) * h, py = (j + 1) * h;
      x[i + n * j] = px * (1 - px) * std::exp(py) * std::sin(3 * py) + 0.1 * px;
    }
  return x;
}

/// A deterministic non-smooth vector with entries in [-1, 1].
using test::pseudo_random;

class Backend : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "umfpack" && !umfpack_available()) GTEST_SKIP() << "built without UMFPACK";
  }

  /// Solves A x = fl(A x*) and checks residual and error against the bound.
  void check_solves(const SparseMatrix& A, const Vector& x_star, Real sigma_min) {
    auto solver = make_linear_solver(params_for(GetParam()));
    EXPECT_EQ(solver->name(), GetParam());
    solver->set_operator(A);
    const Vector b = A * x_star;
    Vector x;
    const SolveReport report = solver->solve(b, x);
    ASSERT_EQ(x.size(), b.size());
    EXPECT_TRUE(report.converged);
    // (cg_auto names the backend it chose: "cg_auto/cg_amg".)
    EXPECT_EQ(report.solver.substr(0, GetParam().size()), GetParam());
    EXPECT_EQ(report.tolerance, 1e-10);
    EXPECT_GE(report.iterations, 1);
    EXPECT_GE(report.setup_seconds, 0);
    EXPECT_GE(report.solve_seconds, 0);
    const Real true_residual = (b - A * x).norm() / b.norm();
    EXPECT_LE(true_residual, 1e-10);
    EXPECT_NEAR(report.residual, true_residual, 1e-3 * true_residual + 1e-18);
    const Real error = (x - x_star).norm();
    EXPECT_LE(error, test::error_bound(A, b, x, x_star, sigma_min))
        << "relative error " << error / x_star.norm();
  }
};

TEST_P(Backend, Poisson5Point50x50ManufacturedSolution) {
  const int n = 50;
  const SparseMatrix A = poisson_2d(n);
  check_solves(A, smooth_field(n), poisson_2d_min_eigenvalue(n));
}

/// The backends for non-symmetric matrices (cg_ic refuses them: failures_test.cpp).
class NonSymmetricBackend : public Backend {};

TEST_P(NonSymmetricBackend, ConvectionDiffusionNonSymmetric) {
  const int n = 20;  // cell Peclet numbers 0.71 and 0.48: strongly non-symmetric, stable
  const SparseMatrix A = convection_diffusion_2d(n, 30.0, -20.0);
  ASSERT_GT(max_asymmetry(A), 10.0);
  check_solves(A, smooth_field(n), test::smallest_singular_value(A));
}

TEST_P(NonSymmetricBackend, URDBlockSystemFiniteDifferences) {
  const SparseMatrix A = urd_block_2d(9, 7, 1.0, 1.5);
  ASSERT_EQ(A.rows(), 4 * 9 * 7);
  check_solves(A, pseudo_random(A.rows()), test::smallest_singular_value(A));
}

TEST_P(NonSymmetricBackend, URDBlockSystemMPSCantilever) {
  const SparseMatrix A = urd_mps_cantilever_2d(12, 5, 1.0, 0.6);
  check_solves(A, pseudo_random(A.rows()), test::smallest_singular_value(A));
}

TEST_P(Backend, ZeroRightHandSideGivesZero) {
  auto solver = make_linear_solver(params_for(GetParam()));
  const SparseMatrix A = poisson_2d(10);
  solver->set_operator(A);
  Vector x = Vector::Ones(100);
  const SolveReport report = solver->solve(Vector::Zero(100), x);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.residual, 0);
  EXPECT_EQ(x.norm(), 0);
}

TEST_P(Backend, OperatorCanBeReplaced) {
  // The same solver object, a second operator: the answer belongs to the second one.
  auto solver = make_linear_solver(params_for(GetParam()));
  const SparseMatrix first = poisson_2d(10);
  solver->set_operator(first);
  const SparseMatrix A = poisson_2d(12);
  const Vector x_star = smooth_field(12);
  solver->set_operator(A);
  Vector x;
  const SolveReport report = solver->solve(A * x_star, x);
  EXPECT_TRUE(report.converged);
  EXPECT_LE((x - x_star).norm(), test::error_bound(A, A * x_star, x, x_star, poisson_2d_min_eigenvalue(12)));
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, Backend,
                         ::testing::Values("sparse_lu", "umfpack", "bicgstab_ilut", "gmres_ilut", "cg_ic", "cg_jacobi",
                                           "cg_auto"),
                         [](const auto& info) { return info.param; });

INSTANTIATE_TEST_SUITE_P(NonSymmetricBuiltins, NonSymmetricBackend,
                         ::testing::Values("sparse_lu", "umfpack", "bicgstab_ilut", "gmres_ilut"),
                         [](const auto& info) { return info.param; });

TEST(ModelProblems, PoissonMinEigenvalueMatchesDense) {
  for (int n : {3, 8}) {
    const Eigen::MatrixXd dense = Eigen::MatrixXd(poisson_2d(n));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense);
    EXPECT_NEAR(eig.eigenvalues().minCoeff(), poisson_2d_min_eigenvalue(n),
                1e-12 * eig.eigenvalues().maxCoeff());
  }
}

TEST(ModelProblems, MPSCantileverHasRigidModesWhenFree) {
  // Free body: rigid translation (1, 0) and rotation u = theta (-y, x), R = 2 theta, D = 0 are
  // null vectors (method.md eq. 10-12), so A has exact zero singular values up to round-off.
  const int nx = 6, ny = 4;
  const SparseMatrix A = urd_mps_cantilever_2d(nx, ny, 1.0, 0.5, 0);
  Vector translation = Vector::Zero(A.rows()), rotation = Vector::Zero(A.rows());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = i + nx * j;
      translation[4 * k] = 1;
      rotation[4 * k] = -j;
      rotation[4 * k + 1] = i;
      rotation[4 * k + 2] = 2;
    }
  EXPECT_LT((A * translation).norm(), 1e-13 * translation.norm());
  EXPECT_LT((A * rotation).norm(), 1e-13 * rotation.norm());
  // Clamped: the same vectors are not null any more.
  const SparseMatrix clamped = urd_mps_cantilever_2d(nx, ny, 1.0, 0.5, 2);
  EXPECT_GT((clamped * translation).norm(), 0.1);
}

}  // namespace
}  // namespace ryushi::linsolve
