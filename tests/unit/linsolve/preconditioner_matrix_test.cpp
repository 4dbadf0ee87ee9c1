// LinearSolver::set_operator(A, P): the Krylov method iterates on A, the AMG hierarchy is built
// from P. The answer and the residual are A's (checked against sparse LU), P decides the
// iterations, and what cannot work is refused with a SolverError naming the system.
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

// The pair must be passed as lvalues: temporaries would dangle.
template <class M>
concept takes_temporary_preconditioner = requires(LinearSolver& s, const M& A) { s.set_operator(A, M()); };
template <class M>
concept takes_temporary_operator = requires(LinearSolver& s, const M& P) { s.set_operator(M(), P); };
template <class M>
concept takes_pair = requires(LinearSolver& s, const M& A, const M& P) { s.set_operator(A, P); };
static_assert(!takes_temporary_preconditioner<SparseMatrix>);
static_assert(!takes_temporary_operator<SparseMatrix>);
static_assert(takes_pair<SparseMatrix>);

using test::lu_solution;
using test::pseudo_random;


/// The diagonal of A as a matrix (a V-cycle built from it is a Jacobi step).
SparseMatrix diagonal_of(const SparseMatrix& A) {
  std::vector<Eigen::Triplet<Real>> t;
  for (int i = 0; i < static_cast<int>(A.rows()); ++i) t.emplace_back(i, i, A.coeff(i, i));
  SparseMatrix D(A.rows(), A.cols());
  D.setFromTriplets(t.begin(), t.end());
  return D;
}

class PreconditionerMatrix : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!hypre_available()) GTEST_SKIP() << "built without hypre";
  }
};

TEST_F(PreconditionerMatrix, CopyOfTheOperatorGivesTheSameSolve) {
  const SparseMatrix A = convection_diffusion_2d(40, 20.0, -10.0);
  const SparseMatrix P = A;  // another matrix with the same entries
  const Vector b = pseudo_random(A.rows());
  for (const std::string type : {"gmres_amg", "bicgstab_amg"}) {
    auto one = make_linear_solver(params_for(type));
    auto two = make_linear_solver(params_for(type));
    EXPECT_TRUE(two->accepts_preconditioner_matrix());
    one->set_operator(A);
    two->set_operator(A, P);
    Vector x1, x2;
    const SolveReport r1 = one->solve(b, x1), r2 = two->solve(b, x2);
    EXPECT_TRUE(r2.converged) << type;
    EXPECT_EQ(r1.iterations, r2.iterations) << type;
    EXPECT_LE((x1 - x2).norm(), 1e-14 * x1.norm()) << type;
  }
  const SparseMatrix S = poisson_2d(40), Q = S;
  auto cg = make_linear_solver(params_for("cg_amg"));
  cg->set_operator(S, Q);
  Vector x;
  EXPECT_TRUE(cg->solve(b, x).converged);
  EXPECT_LE((x - lu_solution(S, b)).norm(), 1e-8 * x.norm());
}

TEST_F(PreconditionerMatrix, ConvectionDiffusionPreconditionedOnItsDiffusionPartGivesTheLuAnswer) {
  const int n = 48;
  const SparseMatrix A = convection_diffusion_2d(n, 40.0, -25.0);  // cell Peclet 0.4, 0.26
  const SparseMatrix P = poisson_2d(n);  // A's symmetric part: the convection part is skew
  const Vector b = pseudo_random(A.rows());
  const Vector x_lu = lu_solution(A, b);
  for (const std::string type : {"gmres_amg", "bicgstab_amg"}) {
    auto solver = make_linear_solver(params_for(type));
    solver->set_operator(A, P);
    Vector x;
    const SolveReport report = solver->solve(b, x);
    EXPECT_TRUE(report.converged) << type << ": residual " << report.residual;
    EXPECT_LE(report.residual, 1e-10);
    EXPECT_NEAR(report.residual, relative_residual(A, b, x), 1e-15) << type << ": not A's residual";
    // |x - x_lu| <= |A^-1| |b - A x| <= residual |b| / sigma_min(A), sigma_min(A) >= that of P.
    EXPECT_LE((x - x_lu).norm(), 1.01 * report.residual * b.norm() / poisson_2d_min_eigenvalue(n)) << type;
  }
}

TEST_F(PreconditionerMatrix, TheHierarchyIsBuiltFromThePreconditionerMatrix) {
  // With P = diag(A) the V-cycle is a Jacobi step: same answer, many more iterations than with
  // the hierarchy of A itself (which a backend ignoring P would use).
  const SparseMatrix A = poisson_2d(24);
  const SparseMatrix D = diagonal_of(A);
  const Vector b = pseudo_random(A.rows());
  auto amg = make_linear_solver(params_for("gmres_amg"));
  auto jacobi = make_linear_solver(params_for("gmres_amg"));
  amg->set_operator(A);
  jacobi->set_operator(A, D);
  Vector x_amg, x_jacobi;
  const SolveReport r_amg = amg->solve(b, x_amg), r_jacobi = jacobi->solve(b, x_jacobi);
  EXPECT_TRUE(r_amg.converged);
  EXPECT_TRUE(r_jacobi.converged) << r_jacobi.residual;
  EXPECT_GT(r_jacobi.iterations, 4 * r_amg.iterations) << r_amg.iterations << " vs " << r_jacobi.iterations;
  EXPECT_LE((x_jacobi - lu_solution(A, b)).norm(), 1.01 * r_jacobi.residual * b.norm() / poisson_2d_min_eigenvalue(24));
}

TEST_F(PreconditionerMatrix, SizeMismatchIsAnErrorNamingTheSystem) {
  const SparseMatrix A = poisson_2d(10), P = poisson_2d(9);
  for (const std::string type : {"gmres_amg", "bicgstab_amg", "cg_amg"}) {
    auto solver = make_linear_solver(params_for(type));
    try {
      solver->set_operator(A, P);
      FAIL() << type << ": no error";
    } catch (const SolverError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("test system"), std::string::npos) << what;
      EXPECT_NE(what.find("81 x 81"), std::string::npos) << what;
      EXPECT_NE(what.find("100 x 100"), std::string::npos) << what;
    }
    Vector x;
    EXPECT_THROW(solver->solve(Vector::Ones(100), x), SolverError) << type << ": left with an operator";
  }
}

TEST_F(PreconditionerMatrix, ZeroRowOrNonSymmetricPreconditionerMatrixIsRefused) {
  const SparseMatrix A = poisson_2d(10);
  SparseMatrix Z = A;
  Z.row(17) *= 0;
  auto gmres = make_linear_solver(params_for("gmres_amg"));
  EXPECT_THROW(gmres->set_operator(A, Z), SolverError);
  const SparseMatrix N = convection_diffusion_2d(10, 30.0, 0.0);
  auto cg = make_linear_solver(params_for("cg_amg"));
  EXPECT_THROW(cg->set_operator(A, N), SolverError);
}

TEST(PreconditionerMatrixBackends, BackendsWithoutItRefuseNamingTheSystem) {
  const SparseMatrix A = poisson_2d(8), P = A;
  for (const std::string type : {"sparse_lu", "bicgstab_ilut", "gmres_ilut", "cg_ic", "cg_jacobi"}) {
    auto solver = make_linear_solver(params_for(type));
    EXPECT_FALSE(solver->accepts_preconditioner_matrix()) << type;
    try {
      solver->set_operator(A, P);
      FAIL() << type << ": no error";
    } catch (const SolverError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("test system"), std::string::npos) << what;
      EXPECT_NE(what.find(type), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace ryushi::linsolve
