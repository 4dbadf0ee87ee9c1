#pragma once
// "cg_ic": Eigen::ConjugateGradient preconditioned by Eigen::IncompleteCholesky (IC(0)-like
// with Lin-More fill, diagonal scaling and a shift if a pivot fails; natural ordering, as
// EIGEN_MPL2_ONLY excludes AMD). For symmetric positive definite systems such as the pressure
// Poisson equation: set_operator throws SolverError if A is not symmetric
// (max |a_ij - a_ji| > 1e-12 max |a_ij|). See iterative_solver.hpp.
#include <memory>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_cg_ic(const SolverParams& params);

}  // namespace ryushi::linsolve
