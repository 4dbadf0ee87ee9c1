#pragma once
// Solving the static u-R-D system (solid_system.hpp) with a linear-solver backend, either as
// assembled or after the exact elimination of R and D (solid_elimination.hpp), which halves
// the unknowns and gives the displacement-only system the AMG backends scale on.
//
//   auto result = structure::solve_solid_system<2>(sys, params, /*eliminate=*/true);
//   // result.solution: the full u-R-D vector (SolidBlock<dim> layout) in both cases
//
// params.block_size is set to the unknowns per particle of the system solved (dim eliminated,
// SolidBlock<dim>::size otherwise), so systems AMG coarsens the components of a particle
// together. Throws SolverError (linsolve::require_converged) if the solve did not converge.
#include "ryushi/linsolve/linear_solver.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {

struct SolidSolveResult {
  DenseVector solution;          ///< u, R, D of every block (SolidBlock<dim> layout)
  linsolve::SolveReport report;  ///< of the system actually solved
  double elimination_seconds = 0;  ///< elimination + back-substitution (0 if not eliminated)
  Eigen::Index unknowns = 0;     ///< of the system actually solved
  Eigen::Index nonzeros = 0;     ///< of its matrix
};

template <int dim>
SolidSolveResult solve_solid_system(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate);

}  // namespace ryushi::structure
