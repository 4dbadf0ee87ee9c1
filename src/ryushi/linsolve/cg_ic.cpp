#include "ryushi/linsolve/cg_ic.hpp"

#include <Eigen/IterativeLinearSolvers>

#include "ryushi/linsolve/iterative_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_cg_ic(const SolverParams& params) {
  using Krylov =
      Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                               Eigen::IncompleteCholesky<Real, Eigen::Lower, Eigen::NaturalOrdering<int>>>;
  return std::make_unique<IterativeSolver<Krylov>>(
      "cg_ic", params, IterativeSolver<Krylov>::Configure{},
      [](const SparseMatrix& A, const SolverParams& p) {
        require_symmetric(A, p.system_name, "cg_ic", "bicgstab_ilut or gmres_ilut");
      });
}

}  // namespace ryushi::linsolve
