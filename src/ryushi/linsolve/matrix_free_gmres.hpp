#pragma once
// Restarted GMRES(m) from Eigen's unsupported IterativeSolvers on an operator given only by its
// action v -> A v (Jacobian-free Newton-Krylov: the inelastic solid's load step), without a
// preconditioner (the operator passed in is already preconditioned).
#include <functional>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

struct MatrixFreeResult {
  int iterations = 0;
  Real relative_residual = 0;  ///< |b - A x| / |b|
  bool converged = false;
};

/// Solves A x = b to |b - A x| <= tolerance |b| from x = 0, in at most max_iterations, restarting
/// every `restart`. `apply(v)` returns A v for a vector of b's size.
MatrixFreeResult matrix_free_gmres(const std::function<Vector(const Vector&)>& apply, const Vector& b,
                                   Vector& x, Real tolerance, int max_iterations, int restart);

}  // namespace ryushi::linsolve
