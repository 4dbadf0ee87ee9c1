#include "ryushi/linsolve/gmres_ilut.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <unsupported/Eigen/IterativeSolvers>

#include "ryushi/linsolve/iterative_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_gmres_ilut(const SolverParams& params) {
  using Krylov = Eigen::GMRES<SparseMatrix, Eigen::IncompleteLUT<Real, int>>;
  return std::make_unique<IterativeSolver<Krylov>>(
      "gmres_ilut", params,
      [](Krylov& k, const SolverParams& p) {
        k.preconditioner().setDroptol(p.ilut_drop_tolerance);
        k.preconditioner().setFillfactor(p.ilut_fill_factor);
        k.set_restart(p.gmres_restart);
      },
      IterativeSolver<Krylov>::Check{}, params.gmres_restart);
}

}  // namespace ryushi::linsolve
