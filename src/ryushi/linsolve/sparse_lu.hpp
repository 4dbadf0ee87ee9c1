#pragma once
// "sparse_lu": Eigen::SparseLU with COLAMD column ordering (supernodal LU with partial
// pivoting). No external library; the reference direct solver. See direct_solver.hpp for the
// singular-matrix checks.
#include <memory>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_sparse_lu(const SolverParams& params);

}  // namespace ryushi::linsolve
