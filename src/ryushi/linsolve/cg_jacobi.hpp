#pragma once
// "cg_jacobi": Eigen::ConjugateGradient preconditioned by the diagonal (Jacobi). No set-up
// beyond the diagonal's inverse, and every operation is a mat-vec or a vector update (Eigen
// runs the row-major mat-vec on all threads), so it pays where the system is well conditioned:
// a pressure Poisson equation with a compressibility term large against the Laplacian
// (alpha rho / dt^2 a tenth of the diagonal or more: iterations then stay flat in N, ~30-40)
// or a small one. The pure Laplacian needs ~N^0.5 iterations: use cg_amg or cg_ic there.
// Symmetric positive definite systems only (the check of cg_ic). See iterative_solver.hpp.
#include <memory>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_cg_jacobi(const SolverParams& params);

}  // namespace ryushi::linsolve
