#pragma once
// "bicgstab_ilut": Eigen::BiCGSTAB preconditioned by Eigen::IncompleteLUT (ILUT: dual-threshold
// incomplete LU, Saad 1994; SolverParams::ilut_drop_tolerance, ilut_fill_factor). For the
// non-symmetric static-solid system. See iterative_solver.hpp for convergence and the report.
#include <memory>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_bicgstab_ilut(const SolverParams& params);

}  // namespace ryushi::linsolve
