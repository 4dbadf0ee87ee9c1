#include "ryushi/linsolve/linear_solver.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"

namespace ryushi::linsolve {

LinearSolver::~LinearSolver() = default;

void LinearSolver::set_operator(const SparseMatrix&, const SparseMatrix&) {
  refuse_preconditioner_matrix("linear system", name());
}

void refuse_preconditioner_matrix(const std::string& system, const std::string& solver) {
  throw SolverError(fmt::format("{}: {} cannot build its preconditioner from a separate matrix (only gmres_amg, "
                                "bicgstab_amg and cg_amg can): use set_operator(A)", system, solver));
}

std::string format_sci(Real x) {
  if (!std::isfinite(x)) return fmt::format("{}", x);
  std::string s = fmt::format("{:.1e}", x);  // "3.2e-04", "1.0e-10"
  const auto e = s.find('e');
  std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
  if (mantissa.size() > 2 && mantissa.substr(mantissa.size() - 2) == ".0")
    mantissa.resize(mantissa.size() - 2);
  std::string sign;
  if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+')) {
    if (exponent[0] == '-') sign = "-";
    exponent.erase(0, 1);
  }
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return mantissa + "e" + sign + exponent;
}

void require_converged(const SolveReport& report, const std::string& system) {
  if (report.converged) return;
  throw SolverError(fmt::format("{}: {} did not converge: it reached its iteration budget ({} iterations) with "
                                "relative residual {} > tolerance {}",
                                system, report.solver, report.iterations, format_sci(report.residual),
                                format_sci(report.tolerance)),
                    SolverError::Cause::not_converged);
}

void check_operator(const SparseMatrix& A, const std::string& system, const std::string& solver) {
  if (A.rows() != A.cols() || A.rows() == 0)
    throw SolverError(fmt::format("{}: {}: the matrix must be square and non-empty, got {} x {}", system,
                                  solver, A.rows(), A.cols()));
  // One parallel pass: per row, its first non-finite entry's column (-1: none) and whether it
  // has a non-zero; then the first offending row, in order, names the error.
  const auto rows = static_cast<Index>(A.outerSize());
  std::vector<int> bad_column(static_cast<std::size_t>(rows), -1);
  std::vector<char> nonzero(static_cast<std::size_t>(rows), 0);
  parallel_for(rows, [&](Index i) {
    const auto r = static_cast<std::size_t>(i);
    for (SparseMatrix::InnerIterator it(A, static_cast<int>(i)); it; ++it) {
      if (!std::isfinite(it.value())) {
        bad_column[r] = static_cast<int>(it.index());
        return;
      }
      if (it.value() != 0) nonzero[r] = 1;
    }
  });
  for (Index i = 0; i < rows; ++i) {
    const auto r = static_cast<std::size_t>(i);
    if (bad_column[r] >= 0)
      throw SolverError(fmt::format("{}: {}: the matrix has {} at row {}, column {}", system, solver,
                                    A.coeff(static_cast<int>(i), bad_column[r]), i, bad_column[r]));
  }
  for (Index i = 0; i < rows; ++i)
    if (!nonzero[static_cast<std::size_t>(i)])
      throw SolverError(
          fmt::format("{}: {}: the matrix is singular: row {} (of {}) is zero", system, solver, i, A.rows()),
          SolverError::Cause::singular);
}

void check_preconditioner_matrix(const SparseMatrix& A, const SparseMatrix& P, const std::string& system,
                                 const std::string& solver) {
  if (P.rows() != A.rows() || P.cols() != A.cols())
    throw SolverError(fmt::format("{}: {}: the preconditioner matrix is {} x {}, the matrix {} x {}: they must "
                                  "have the same unknowns", system, solver, P.rows(), P.cols(), A.rows(), A.cols()));
  check_operator(P, system + " (preconditioner matrix)", solver);
}

void check_rhs(const Vector& b, Index n, bool has_operator, const std::string& system,
               const std::string& solver) {
  if (!has_operator)
    throw SolverError(fmt::format("{}: {}: solve() called before set_operator()", system, solver));
  if (b.size() != n)
    throw SolverError(fmt::format("{}: {}: right-hand side has {} entries, the matrix {} rows", system,
                                  solver, b.size(), n));
  for (Index i = 0; i < n; ++i)
    if (!std::isfinite(b[i]))
      throw SolverError(fmt::format("{}: {}: the right-hand side has {} at row {} (of {})", system, solver, b[i], i, n),
                        SolverError::Cause::non_finite_rhs, static_cast<long>(i));
}

SolveReport start_iterative_solve(const SparseMatrix* A, const Vector& b, Vector& x, const SolverParams& params,
                                  const std::string& solver, double setup_seconds) {
  check_rhs(b, A ? static_cast<Index>(A->rows()) : 0, A != nullptr, params.system_name, solver);
  SolveReport report;
  report.solver = solver;
  report.tolerance = params.tolerance;
  report.setup_seconds = setup_seconds;
  const bool warm = params.warm_start && x.size() == b.size() && x.allFinite();
  if (!warm) x = Vector::Zero(b.size());
  report.residual = relative_residual(*A, b, x);
  return report;
}

void check_params(const SolverParams& p) {
  const auto bad = [&](const char* key, const std::string& why) {
    throw InputError(fmt::format("{}: linear solver '{}': key '{}': {}", p.system_name, p.type, key, why));
  };
  if (!(p.tolerance > 0 && p.tolerance < 1))
    bad("tolerance", fmt::format("must be in (0, 1), got {}", p.tolerance));
  if (p.max_iterations < 1) bad("max_iterations", fmt::format("must be >= 1, got {}", p.max_iterations));
  if (!(p.ilut_drop_tolerance >= 0 && p.ilut_drop_tolerance < 1))
    bad("ilut_drop_tolerance", fmt::format("must be in [0, 1), got {}", p.ilut_drop_tolerance));
  if (p.ilut_fill_factor < 1)
    bad("ilut_fill_factor", fmt::format("must be >= 1, got {}", p.ilut_fill_factor));
  if (p.gmres_restart < 1) bad("gmres_restart", fmt::format("must be >= 1, got {}", p.gmres_restart));
  if (p.block_size < 1) bad("block_size", fmt::format("must be >= 1, got {}", p.block_size));
  if (!(p.amg_strong_threshold >= 0 && p.amg_strong_threshold < 1))
    bad("amg_strong_threshold", fmt::format("must be in [0, 1), got {}", p.amg_strong_threshold));
  if (p.amg_aggressive_levels < 0)
    bad("amg_aggressive_levels", fmt::format("must be >= 0, got {}", p.amg_aggressive_levels));
  if (!(p.amg_drop_tolerance >= 0 && p.amg_drop_tolerance < 1))
    bad("amg_drop_tolerance", fmt::format("must be in [0, 1), got {}", p.amg_drop_tolerance));
  if (p.amg_interpolation_max < 1)
    bad("amg_interpolation_max", fmt::format("must be >= 1, got {}", p.amg_interpolation_max));
  if (p.amg_setup_reuse < 1) bad("amg_setup_reuse", fmt::format("must be >= 1, got {}", p.amg_setup_reuse));
  if (p.auto_jacobi_iterations < 0)
    bad("auto_jacobi_iterations", fmt::format("must be >= 0, got {}", p.auto_jacobi_iterations));
}

void require_symmetric(const SparseMatrix& A, const std::string& system, const std::string& solver,
                       const std::string& alternative) {
  const Real scale = max_abs_entry(A);
  const Real asym = max_asymmetry(A);
  if (asym > 1e-12 * scale)
    throw SolverError(fmt::format("{}: {} needs a symmetric matrix, but max |a_ij - a_ji| = {} (max |a_ij| = {}); use {}",
                                  system, solver, format_sci(asym), format_sci(scale), alternative));
}

}  // namespace ryushi::linsolve
