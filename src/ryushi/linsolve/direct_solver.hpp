#pragma once
// DirectSolver<Factorisation>: a sparse LU backend (Eigen::SparseLU, UMFPACK) behind
// LinearSolver, with the checks every direct solve shares.
//
// set_operator: A is row-equilibrated (S A, s_i = 1 / max_j |a_ij|), copied to column-major
// (both LU codes need it) and factorised P S A Q = L U. A zero row, a failed factorisation
// (zero pivot) or min |u_ii| / max |u_ii| < 10 n eps is a SolverError "singular".
// solve: x = A^-1 b, then up to 2 steps of iterative refinement x += A^-1 (b - A x) while the
// relative residual r = |b - A x| / |b| exceeds the tolerance. A is numerically singular, and
// solve throws SolverError saying so, if
//   - x has a NaN or infinity, or
//   - r > max(tolerance, sqrt(eps)) after refinement (a backward-stable LU of a regular matrix
//     leaves r ~ eps * growth), or
//   - the lower bound of the condition number kappa_inf(A) >= |A|_inf |x|_inf / |b|_inf
//     reaches 1/eps (a rigid-body mode of an unsupported body shows up this way).
// Otherwise the report has converged = (r <= tolerance) and the true r.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "ryushi/core/timer.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

/// Factorisation: an Eigen sparse LU over an Eigen column-major matrix (its MatrixType: int
/// or 64-bit indices) with compute(), info(), solve() and pivot_ratio(). The column-major
/// equilibrated copy S A is kept (UMFPACK's solve reads it); the caller's A is referenced for
/// the true residual.
template <class Factorisation>
class DirectSolver final : public LinearSolver {
 public:
  /// A is taken as singular when min |u_ii| / max |u_ii| of the LU factors of the row-
  /// equilibrated matrix is below 10 n eps. Measured (n = 1e2..4e4): singular matrices (pure
  /// Neumann Laplacian, MPS solid not held) give 4e-16..8e-13 (about n eps / 10); regular
  /// model systems (Poisson, u-R-D blocks, MPS cantilevers up to 400 x 100) give 8e-4..0.5.
  static Real singular_pivot_ratio(Index n) {
    return 10 * static_cast<Real>(n) * std::numeric_limits<Real>::epsilon();
  }

  using ColMatrix = typename Factorisation::MatrixType;

  DirectSolver(std::string name, SolverParams params) : name_(std::move(name)), params_(std::move(params)) {
    check_params(params_);
  }

  std::string name() const override { return name_; }

  using LinearSolver::set_operator;

  /// Not supported: SolverError naming the system.
  void set_operator(const SparseMatrix&, const SparseMatrix&) override {
    refuse_preconditioner_matrix(params_.system_name, name_);
  }

  void set_operator(const SparseMatrix& A) override {
    const Stopwatch t0;
    has_operator_ = false;
    check_operator(A, params_.system_name, name_);
    // Row equilibration S A, s_i = 1 / max_j |a_ij|: the solution is unchanged and the pivots
    // of S A are comparable across rows of very different physical scale.
    row_scale_.resize(A.rows());
    for (int i = 0; i < A.outerSize(); ++i) {
      Real m = 0;
      for (SparseMatrix::InnerIterator it(A, i); it; ++it) m = std::max(m, std::abs(it.value()));
      row_scale_[i] = 1 / m;
    }
    a_col_ = row_scale_.asDiagonal() * A;
    a_col_.makeCompressed();
    norm_a_ = norm_inf(A);
    lu_.compute(a_col_);
    if constexpr (requires { lu_.out_of_memory(); })
      if (lu_.out_of_memory())
        throw SolverError(fmt::format("{}: {}: the LU factors of the matrix ({} unknowns, {} non-zeros) do not fit "
                                      "in memory; use an AMG solver (gmres_amg), which needs no factors",
                                      params_.system_name, name_, A.rows(), A.nonZeros()));
    if (lu_.info() != Eigen::Success)
      throw SolverError(fmt::format("{}: {}: the matrix ({} unknowns) is singular: {}", params_.system_name,
                                    name_, A.rows(), describe_failure(lu_)),
                        SolverError::Cause::singular);
    pivot_ratio_ = lu_.pivot_ratio();
    const Real threshold = singular_pivot_ratio(static_cast<Index>(A.rows()));
    if (pivot_ratio_ < threshold)
      throw SolverError(
          fmt::format("{}: {}: the matrix ({} unknowns) is singular: smallest / largest pivot of its LU "
                      "factors {} < {}",
                      params_.system_name, name_, A.rows(), format_sci(pivot_ratio_), format_sci(threshold)),
          SolverError::Cause::singular);
    a_ = &A;
    has_operator_ = true;
    setup_seconds_ = t0.seconds();
  }

  SolveReport solve(const Vector& b, Vector& x) override {
    const Stopwatch t0;
    check_rhs(b, static_cast<Index>(a_col_.rows()), has_operator_, params_.system_name, name_);
    SolveReport report;
    report.solver = name_;
    report.tolerance = params_.tolerance;
    report.setup_seconds = setup_seconds_;
    const Vector sb = row_scale_.cwiseProduct(b);
    const auto residual_of = [&](const Vector& y) -> Vector { return b - (*a_) * y; };
    x = lu_.solve(sb);
    report.iterations = 1;
    check_finite(x);
    Vector r = residual_of(x);
    const Real nb = b.norm();
    const auto relative = [&](const Vector& res) { return nb > 0 ? res.norm() / nb : res.norm(); };
    report.residual = relative(r);
    for (int step = 0; step < 2 && report.residual > params_.tolerance; ++step) {
      const Vector sr = row_scale_.cwiseProduct(r);
      Vector x_new = x + Vector(lu_.solve(sr));
      check_finite(x_new);
      Vector r_new = residual_of(x_new);
      const Real res_new = relative(r_new);
      ++report.iterations;
      if (!(res_new < report.residual)) break;
      x = std::move(x_new);
      r = std::move(r_new);
      report.residual = res_new;
    }
    const Real eps = std::numeric_limits<Real>::epsilon();
    const Real nb_inf = b.lpNorm<Eigen::Infinity>();
    const Real kappa_bound = nb_inf > 0 ? norm_a_ * x.lpNorm<Eigen::Infinity>() / nb_inf : 0;
    if (report.residual > std::max(params_.tolerance, std::sqrt(eps)) || kappa_bound >= 1 / eps)
      throw SolverError(fmt::format(
          "{}: {}: the matrix ({} unknowns) is singular or nearly so: relative residual {} "
          "after the LU solve, condition number at least {}",
          params_.system_name, name_, a_col_.rows(), format_sci(report.residual), format_sci(kappa_bound)));
    report.converged = report.residual <= params_.tolerance;
    report.solve_seconds = t0.seconds();
    return report;
  }

 private:
  void check_finite(const Vector& x) const {
    if (!all_finite(x))
      throw SolverError(
          fmt::format("{}: {}: the matrix ({} unknowns) is singular: the LU solution has NaN or infinity",
                      params_.system_name, name_, a_col_.rows()));
  }

  static std::string describe_failure(const Factorisation& lu) {
    if constexpr (requires { lu.lastErrorMessage(); })
      return lu.lastErrorMessage();
    else if constexpr (requires { lu.umfpackFactorizeReturncode(); })
      return fmt::format("UMFPACK status {} (1: singular matrix)", lu.umfpackFactorizeReturncode());
    else
      return "factorisation failed";
  }

  std::string name_;
  SolverParams params_;
  ColMatrix a_col_;
  Factorisation lu_;
  Vector row_scale_;
  Real pivot_ratio_ = 0;
  const SparseMatrix* a_ = nullptr;
  bool has_operator_ = false;
  Real norm_a_ = 0;
  double setup_seconds_ = 0;
};

}  // namespace ryushi::linsolve
