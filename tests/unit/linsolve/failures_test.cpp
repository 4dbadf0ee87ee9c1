// How the backends fail: singular matrices are SolverErrors saying "singular" and naming the
// system; iterative non-convergence is reported (converged = false, the iterations and true
// residual) and require_converged turns it into a SolverError with those figures; bad names
// and parameters are InputErrors.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "ryushi/core/error.hpp"
#include "support/model_problems.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/linsolve/umfpack.hpp"

namespace ryushi::linsolve {
namespace {

/// msg contains part (with the message in the failure output).
::testing::AssertionResult has(const std::string& msg, const std::string& part) {
  if (msg.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << msg << "' lacks '" << part << "'";
}

SolverParams params_for(const std::string& type) {
  SolverParams p;
  p.type = type;
  p.system_name = "static solid 'beam'";
  return p;
}

/// Runs f, expects a SolverError, returns its message.
template <class F>
std::string solver_error_of(F&& f) {
  try {
    f();
  } catch (const SolverError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SolverError thrown";
  return {};
}

class Direct : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "umfpack" && !umfpack_available()) GTEST_SKIP() << "built without UMFPACK";
  }
  /// set_operator + solve with b = 1; the SolverError message.
  std::string singular_message(const SparseMatrix& A) {
    return solver_error_of([&] {
      auto solver = make_linear_solver(params_for(GetParam()));
      solver->set_operator(A);
      Vector x;
      solver->solve(Vector::Ones(A.rows()), x);
    });
  }
};

TEST_P(Direct, PureNeumannLaplacianIsSingular) {
  for (int n : {5, 30, 60}) {
    const std::string msg = singular_message(neumann_poisson_2d(n));
    EXPECT_TRUE(has(msg, "static solid 'beam'"));
    EXPECT_TRUE(has(msg, GetParam()));
    EXPECT_TRUE(has(msg, "singular"));
  }
}

TEST_P(Direct, SolidNotHeldAgainstRigidMotionIsSingular) {
  for (int nx : {8, 40}) {
    const std::string msg = singular_message(urd_mps_cantilever_2d(nx, 6, 1.0, 0.5, 0));
    EXPECT_TRUE(has(msg, "singular"));
  }
}

TEST_P(Direct, ZeroRowIsSingularAndNamed) {
  SparseMatrix A = poisson_2d(6);
  A.prune([](int row, int, Real) { return row != 17; });
  const std::string msg = singular_message(A);
  EXPECT_TRUE(has(msg, "singular"));
  EXPECT_TRUE(has(msg, "row 17"));
}

TEST_P(Direct, StructurallySingularIsSingular) {
  // Rows 0 and 1 couple only columns 0 and 1 as [1 2; 2 4]: rank deficient, no zero row.
  std::vector<Eigen::Triplet<Real, int>> t = {{0, 0, 1}, {0, 1, 2}, {1, 0, 2}, {1, 1, 4}};
  for (int i = 2; i < 10; ++i) t.emplace_back(i, i, 1.0 + i);
  SparseMatrix A(10, 10);
  A.setFromTriplets(t.begin(), t.end());
  EXPECT_TRUE(has(singular_message(A), "singular"));
}

TEST_P(Direct, ReportsTrueResidualAndOneBackSubstitution) {
  auto solver = make_linear_solver(params_for(GetParam()));
  const SparseMatrix A = urd_mps_cantilever_2d(20, 6, 1.0, 0.5);
  solver->set_operator(A);
  const Vector b = urd_mps_gravity_2d(20, 6, 1.0);
  Vector x;
  const SolveReport r = solver->solve(b, x);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_DOUBLE_EQ(r.residual, (b - A * x).norm() / b.norm());
  EXPECT_LE(r.residual, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(DirectBackends, Direct, ::testing::Values("sparse_lu", "umfpack"),
                         [](const auto& info) { return info.param; });

class Iterative : public ::testing::TestWithParam<std::string> {};

TEST_P(Iterative, CappedAtThreeIterationsReportsNonConvergence) {
  SolverParams p = params_for(GetParam());
  p.max_iterations = 3;
  p.tolerance = 1e-15;
  p.ilut_drop_tolerance = 1e-2;
  auto solver = make_linear_solver(p);
  const SparseMatrix A = poisson_2d(50);
  solver->set_operator(A);
  const Vector b = Vector::Ones(A.rows());
  Vector x;
  const SolveReport r = solver->solve(b, x);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_DOUBLE_EQ(r.residual, (b - A * x).norm() / b.norm());
  EXPECT_GT(r.residual, 1e-15);
  EXPECT_GT(x.norm(), 0);  // the three iterations are in x
  const std::string msg = solver_error_of([&] { require_converged(r, p.system_name); });
  // (cg_auto reports the backend it chose: "cg_auto/cg_amg".)
  EXPECT_EQ(r.solver.substr(0, GetParam().size()), GetParam());
  EXPECT_TRUE(has(msg, "static solid 'beam': " + r.solver +
                           " did not converge: it reached its iteration budget (3 iterations) with "
                           "relative residual " +
                           format_sci(r.residual) + " > tolerance 1e-15"));
}

TEST_P(Iterative, ZeroRowIsSingularAtSetOperator) {
  SparseMatrix A = poisson_2d(6);
  A.prune([](int row, int, Real) { return row != 5; });
  auto solver = make_linear_solver(params_for(GetParam()));
  const std::string msg = solver_error_of([&] { solver->set_operator(A); });
  EXPECT_TRUE(has(msg, "singular"));
  EXPECT_TRUE(has(msg, "row 5"));
  try {
    solver->set_operator(A);
  } catch (const SolverError& e) {
    EXPECT_EQ(e.cause(), SolverError::Cause::singular);
  }
}

TEST_P(Iterative, NonFiniteRightHandSideNamesItsRow) {
  auto solver = make_linear_solver(params_for(GetParam()));
  const SparseMatrix A = poisson_2d(6);
  solver->set_operator(A);
  Vector b = Vector::Ones(A.rows());
  b[7] = std::numeric_limits<Real>::quiet_NaN();
  Vector x;
  try {
    solver->solve(b, x);
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.cause(), SolverError::Cause::non_finite_rhs);
    EXPECT_EQ(e.row(), 7);
    EXPECT_TRUE(has(e.what(), "the right-hand side has nan at row 7 (of 36)")) << e.what();
  }
}

TEST_P(Iterative, WarmStartFromTheSolutionNeedsNoIteration) {
  SolverParams p = params_for(GetParam());
  p.warm_start = true;
  auto solver = make_linear_solver(p);
  const SparseMatrix A = poisson_2d(20);
  solver->set_operator(A);
  const Vector b = Vector::Ones(A.rows());
  Vector x;
  const SolveReport first = solver->solve(b, x);
  ASSERT_TRUE(first.converged);
  EXPECT_GT(first.iterations, 0);
  const SolveReport second = solver->solve(b, x);
  EXPECT_TRUE(second.converged);
  EXPECT_EQ(second.iterations, 0);
}

INSTANTIATE_TEST_SUITE_P(IterativeBackends, Iterative,
                         ::testing::Values("bicgstab_ilut", "gmres_ilut", "cg_ic", "cg_jacobi", "cg_auto"),
                         [](const auto& info) { return info.param; });

TEST(RequireConverged, MessageHasSystemSolverIterationsResidualTolerance) {
  SolveReport r;
  r.converged = false;
  r.iterations = 10000;
  r.residual = 3.2e-4;
  r.tolerance = 1e-10;
  r.solver = "bicgstab_ilut";
  EXPECT_EQ(solver_error_of([&] { require_converged(r, "static solid 'beam'"); }),
            "static solid 'beam': bicgstab_ilut did not converge: it reached its iteration budget (10000 "
            "iterations) with relative residual 3.2e-4 > tolerance 1e-10");
  try {
    require_converged(r, "s");
  } catch (const SolverError& e) {
    EXPECT_EQ(e.cause(), SolverError::Cause::not_converged);
  }
  r.converged = true;
  EXPECT_NO_THROW(require_converged(r, "static solid 'beam'"));
}

TEST(FormatSci, ShortScientific) {
  EXPECT_EQ(format_sci(3.2e-4), "3.2e-4");
  EXPECT_EQ(format_sci(1e-10), "1e-10");
  EXPECT_EQ(format_sci(2500), "2.5e3");
  EXPECT_EQ(format_sci(0), "0e0");
}

TEST(Registry, UnknownNameIsInputErrorListingKnownNames) {
  SolverParams p = params_for("superlu");
  try {
    make_linear_solver(p);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(has(msg, "'superlu'"));
    EXPECT_TRUE(has(msg, "static solid 'beam'"));
    for (const auto& name : builtin_solver_names()) EXPECT_TRUE(has(msg, name));
  }
  EXPECT_EQ(builtin_solver_names(),
            (std::vector<std::string>{"bicgstab_amg", "bicgstab_ilut", "cg_amg", "cg_auto", "cg_ic", "cg_jacobi", "gmres_amg",
                                      "gmres_ilut", "sparse_lu", "umfpack"}));
}

TEST(Registry, CustomBackendCanBeAdded) {
  SolverRegistry r;
  register_builtin_solvers(r);
  r.add("my_lu", [](const SolverParams& p) {
    SolverParams q = p;
    q.type = "sparse_lu";
    return make_linear_solver(q);
  });
  EXPECT_TRUE(r.contains("my_lu"));
  EXPECT_EQ(r.make(params_for("my_lu"))->name(), "sparse_lu");
}

TEST(Params, OutOfRangeIsInputErrorNamingKey) {
  const auto key_of_error = [](SolverParams p) -> std::string {
    try {
      make_linear_solver(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  SolverParams p = params_for("gmres_ilut");
  p.tolerance = 0;
  EXPECT_TRUE(has(key_of_error(p), "'tolerance'"));
  p = params_for("bicgstab_ilut");
  p.max_iterations = 0;
  EXPECT_TRUE(has(key_of_error(p), "'max_iterations'"));
  p = params_for("gmres_ilut");
  p.gmres_restart = 0;
  EXPECT_TRUE(has(key_of_error(p), "'gmres_restart'"));
  p = params_for("bicgstab_ilut");
  p.ilut_fill_factor = 0;
  EXPECT_TRUE(has(key_of_error(p), "'ilut_fill_factor'"));
  p = params_for("sparse_lu");
  p.ilut_drop_tolerance = -1;
  EXPECT_TRUE(has(key_of_error(p), "'ilut_drop_tolerance'"));
  p = params_for("sparse_lu");  // checked by every backend, so also in builds without hypre
  p.amg_drop_tolerance = 1;
  EXPECT_TRUE(has(key_of_error(p), "'amg_drop_tolerance'"));
  p = params_for("cg_auto");
  p.auto_jacobi_iterations = -1;
  EXPECT_TRUE(has(key_of_error(p), "'auto_jacobi_iterations'"));
}

TEST(Misuse, SolveBeforeSetOperatorAndWrongSizes) {
  for (const std::string type : {"sparse_lu", "bicgstab_ilut"}) {
    auto solver = make_linear_solver(params_for(type));
    Vector x;
    EXPECT_TRUE(has(solver_error_of([&] { solver->solve(Vector::Ones(4), x); }), "before set_operator"));
    const SparseMatrix A = poisson_2d(2);
    solver->set_operator(A);
    EXPECT_TRUE(has(solver_error_of([&] { solver->solve(Vector::Ones(5), x); }), "5 entries"));
    SparseMatrix rect(3, 4);
    rect.insert(0, 0) = 1;
    EXPECT_TRUE(has(solver_error_of([&] { solver->set_operator(rect); }), "square"));
  }
}

TEST(Misuse, NonFiniteEntryIsNamed) {
  SparseMatrix A = poisson_2d(4);
  A.coeffRef(6, 7) = std::numeric_limits<Real>::quiet_NaN();
  for (const std::string type : {"sparse_lu", "gmres_ilut"}) {
    auto solver = make_linear_solver(params_for(type));
    EXPECT_TRUE(has(solver_error_of([&] { solver->set_operator(A); }), "nan at row 6, column 7"));
  }
}

TEST(CgIc, RefusesNonSymmetricMatrix) {
  const SparseMatrix A = convection_diffusion_2d(8, 30, 0);
  for (const std::string type : {"cg_ic", "cg_jacobi", "cg_auto"}) {
    auto solver = make_linear_solver(params_for(type));
    const std::string m = solver_error_of([&] { solver->set_operator(A); });
    // (cg_auto: the message of the backend it chose.)
    EXPECT_TRUE(has(m, type == "cg_auto" ? "needs a symmetric matrix" : type + " needs a symmetric matrix")) << m;
  }
}

TEST(CgIc, IndefiniteMatrixDoesNotConverge) {
  // -A is symmetric negative definite: CG may not be used; the IC shift hides the failure of
  // the factorisation, so the report (or the preconditioner check) must say so.
  SparseMatrix A = -poisson_2d(10);
  auto solver = make_linear_solver(params_for("cg_ic"));
  try {
    solver->set_operator(A);
    Vector x;
    const SolveReport r = solver->solve(Vector::Ones(100), x);
    if (r.converged) {
      EXPECT_LE((Vector::Ones(100) - A * x).norm() / 10.0, 1e-10);
    }
  } catch (const SolverError& e) {
    EXPECT_TRUE(has(std::string(e.what()), "positive definite"));
  }
}

}  // namespace
}  // namespace ryushi::linsolve
