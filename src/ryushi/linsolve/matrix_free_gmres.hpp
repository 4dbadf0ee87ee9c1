#pragma once
// Restarted GMRES(m) from Eigen's unsupported IterativeSolvers on an operator given only by its
// action v -> A v: without a preconditioner (Jacobian-free Newton-Krylov: the inelastic solid's
// load step passes an operator already preconditioned), or right-preconditioned by an action
// r -> M^-1 r (an AMG V-cycle: hypre_amg.hpp's AmgVCycle), so that the residual GMRES minimises
// is A's own.
#include <functional>
#include <string>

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

/// Solves A x = b from the x given (a warm start; resized to zero if its size differs) to
/// |b - A x| <= params.tolerance |b|, iterating on A M^-1 (GMRES(params.gmres_restart), at
/// most params.max_iterations in all). The true residual is computed when GMRES stops, and the
/// solve resumed from x while it is above the tolerance and falling (at most 5 passes), as the
/// other iterative backends do. The report names `name`; converged false is not an exception.
SolveReport preconditioned_gmres(const std::function<Vector(const Vector&)>& apply,
                                 const std::function<Vector(const Vector&)>& precondition, const Vector& b,
                                 Vector& x, const SolverParams& params, const std::string& name);

}  // namespace ryushi::linsolve
