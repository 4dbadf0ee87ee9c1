#pragma once
// IterativeSolver<Krylov>: a preconditioned Krylov backend (Eigen BiCGSTAB, GMRES,
// ConjugateGradient) behind LinearSolver, with the checks every iterative solve shares.
//
// set_operator: checks A (square, no zero row, the backend's own check such as symmetry) and
// builds the preconditioner M ~ A (incomplete LU or Cholesky); A is referenced, not copied.
// solve: the Krylov method stops when its own residual estimate |r_k| <= tol |b|. The true
// residual |b - A x| / |b| is then computed; if it is still above the tolerance (the
// recursive residual drifted, or GMRES measured the preconditioned one) the method restarts
// from x with the remaining iterations, at most 4 times while the true residual falls.
// GMRES instead runs in chunks of one restart cycle, the true residual checked after each.
// converged = (true residual <= tolerance), iterations = sum over restarts. A breakdown (NaN
// or infinity in x) stops the solve with the last finite x.
// Not converging is reported, not thrown; require_converged() turns it into a SolverError.
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "ryushi/core/timer.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

template <class Krylov>
class IterativeSolver final : public LinearSolver {
 public:
  /// configure: sets the preconditioner's parameters (drop tolerance, fill, restart) on a
  /// fresh Krylov object. check: extra checks of A before the preconditioner is built.
  using Configure = std::function<void(Krylov&, const SolverParams&)>;
  using Check = std::function<void(const SparseMatrix&, const SolverParams&)>;

  /// check_every > 0: run the method in chunks of that many iterations and stop as soon as
  /// the true residual is below the tolerance (for restarted GMRES, chunks of one restart
  /// cycle cost nothing: each cycle starts afresh from the current x anyway).
  IterativeSolver(std::string name, SolverParams params, Configure configure, Check check = {},
                  int check_every = 0)
      : name_(std::move(name)),
        params_(std::move(params)),
        configure_(std::move(configure)),
        check_(std::move(check)),
        check_every_(check_every) {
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
    a_ = nullptr;
    check_operator(A, params_.system_name, name_);
    if (check_) check_(A, params_);
    krylov_ = std::make_unique<Krylov>();
    if (configure_) configure_(*krylov_, params_);
    krylov_->setTolerance(params_.tolerance);
    krylov_->compute(A);
    if (krylov_->info() != Eigen::Success)
      throw SolverError(
          fmt::format("{}: {}: building the preconditioner failed for the matrix ({} unknowns); the matrix "
                      "may be singular or, for cg_ic, not positive definite",
                      params_.system_name, name_, A.rows()));
    a_ = &A;
    setup_seconds_ = t0.seconds();
  }

  SolveReport solve(const Vector& b, Vector& x) override {
    const Stopwatch t0;
    SolveReport report = start_iterative_solve(a_, b, x, params_, name_, setup_seconds_);
    int remaining = params_.max_iterations;
    int restarts = 0;
    while (report.residual > params_.tolerance && remaining > 0) {
      const int budget = check_every_ > 0 ? std::min(remaining, check_every_) : remaining;
      krylov_->setMaxIterations(budget);
      Vector x_new = krylov_->solveWithGuess(b, x);
      const int spent = static_cast<int>(krylov_->iterations());
      report.iterations += spent;
      remaining -= spent;
      if (!all_finite(x_new)) break;  // breakdown: keep the last finite x
      const Real previous = report.residual;
      x = std::move(x_new);
      report.residual = relative_residual(*a_, b, x);
      // (CG minimises the energy norm and left-preconditioned GMRES |M^-1 r|: the true
      // residual need not fall. A restart that does not lower it will not help.)
      const bool progress = report.residual < previous;
      if (spent == 0) break;
      if (check_every_ > 0 ? (spent < budget && !progress) : (++restarts >= 5 || !progress)) break;
    }
    report.converged = report.residual <= params_.tolerance;
    report.solve_seconds = t0.seconds();
    return report;
  }

 private:
  std::string name_;
  SolverParams params_;
  Configure configure_;
  Check check_;
  int check_every_ = 0;
  std::unique_ptr<Krylov> krylov_;
  const SparseMatrix* a_ = nullptr;
  double setup_seconds_ = 0;
};

}  // namespace ryushi::linsolve
