#include "ryushi/linsolve/bicgstab_ilut.hpp"

#include <Eigen/IterativeLinearSolvers>

#include "ryushi/linsolve/iterative_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_bicgstab_ilut(const SolverParams& params) {
  using Krylov = Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<Real, int>>;
  return std::make_unique<IterativeSolver<Krylov>>("bicgstab_ilut", params,
                                                   [](Krylov& k, const SolverParams& p) {
                                                     k.preconditioner().setDroptol(p.ilut_drop_tolerance);
                                                     k.preconditioner().setFillfactor(p.ilut_fill_factor);
                                                   });
}

}  // namespace ryushi::linsolve
