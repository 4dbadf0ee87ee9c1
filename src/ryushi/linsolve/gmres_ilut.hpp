#pragma once
// "gmres_ilut": restarted GMRES(m) from Eigen's unsupported IterativeSolvers, preconditioned by
// Eigen::IncompleteLUT (SolverParams::ilut_drop_tolerance, ilut_fill_factor; m =
// gmres_restart). Minimises |b - A x| over the Krylov space, so its residual never grows
// within a cycle; for the non-symmetric static-solid system. See iterative_solver.hpp.
#include <memory>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_gmres_ilut(const SolverParams& params);

}  // namespace ryushi::linsolve
