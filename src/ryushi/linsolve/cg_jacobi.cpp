#include "ryushi/linsolve/cg_jacobi.hpp"

#include <Eigen/IterativeLinearSolvers>

#include "ryushi/linsolve/iterative_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_cg_jacobi(const SolverParams& params) {
  using Krylov = Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<Real>>;
  return std::make_unique<IterativeSolver<Krylov>>(
      "cg_jacobi", params, IterativeSolver<Krylov>::Configure{},
      [](const SparseMatrix& A, const SolverParams& p) {
        require_symmetric(A, p.system_name, "cg_jacobi", "bicgstab_ilut or gmres_ilut");
      });
}

}  // namespace ryushi::linsolve
