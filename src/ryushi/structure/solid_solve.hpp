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
//
// AMG preconditioner from the springs system. With surface = traction the traction rows make
// the symmetric part of the 3D matrix K indefinite, and BoomerAMG's V-cycle on K diverges at
// small re (bench/solid_3d_amg.md). The springs system of the same
// input (surface = springs: the seed's row (11) at every particle; same unknowns, same
// prescribed rows, eliminated the same way) is M-matrix-like, and its V-cycle preconditions K
// well: GMRES iterates on the traction K (solution and residual are K's), the hierarchy is
// built from K_springs (linsolve::LinearSolver::set_operator(A, P)). Passing the input of sys
// as `springs_from` does this: the springs system is assembled and eliminated here, and its
// un-eliminated matrix and recovery freed before the solve (K_springs itself lives until the
// solve ends: one more matrix of K's size, about +1/3 of the peak memory of an AMG solve).
#include <memory>

#include "ryushi/linsolve/linear_solver.hpp"
#include "ryushi/structure/solid_elimination.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {

struct SolidSolveResult {
  DenseVector solution;          ///< u, R, D of every block (SolidBlock<dim> layout)
  linsolve::SolveReport report;  ///< of the system actually solved
  double elimination_seconds = 0;  ///< elimination + back-substitution (0 if not eliminated)
  Eigen::Index unknowns = 0;     ///< of the system actually solved
  Eigen::Index nonzeros = 0;     ///< of its matrix
  /// The springs preconditioner system (0 when none): its assembly and elimination time, and
  /// the non-zeros of the matrix the hierarchy was built from.
  double preconditioner_assembly_seconds = 0;
  double preconditioner_elimination_seconds = 0;
  Eigen::Index preconditioner_nonzeros = 0;
};

/// Which matrix an AMG backend builds its hierarchy from ([static_solid] amg_preconditioner).
///   automatic  springs in 3D with surface = traction and re < 3 l0, the operator otherwise;
///   springs    the springs system of the same input (whenever surface = traction);
///   operator_matrix  the matrix solved.
/// Automatic draws the line where the operator's own hierarchy starts to converge, and
/// converges faster than the springs' one: 3D from re = 3 l0 on, 2D always
/// (bench/solid_3d_amg.md has the iteration counts).
enum class AmgPreconditioner { automatic, springs, operator_matrix };

/// Whether the springs system should precondition: the backend accepts a preconditioner matrix
/// (the *_amg ones), the system has traction rows (surface = traction; a springs system is its
/// own springs system) and the choice is springs, or automatic in 3D with re_over_l0 < 3.
bool use_springs_preconditioner(int dim, Real re_over_l0, SurfaceTreatment surface, AmgPreconditioner choice,
                                const linsolve::SolverParams& params);

/// The set-up solve of one system, for as many right-hand sides as its loads take: the
/// elimination, the springs preconditioner and the factorisation (or AMG hierarchy) are done
/// once, in the constructor; solve() is one back-substitution (or one Krylov solve, warm-started
/// from the last solution). `sys` is referenced: it must outlive the solver, unchanged.
template <int dim>
class SolidSolver {
 public:
  /// `springs_from`: the input sys was assembled from, when the AMG hierarchy is to be built
  /// from its springs system (the backend must accept a preconditioner matrix, SolverError
  /// otherwise).
  SolidSolver(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
              const SolidSystemInput<dim>* springs_from = nullptr);
  /// Solve for the right-hand side sys.rhs + extra (the layout of sys.rhs; only the u rows of
  /// extra may be non-zero: external_load_rhs; empty = none). SolverError if it does not converge.
  SolidSolveResult solve(const DenseVector& extra = {});

 private:
  const SolidSystem& sys_;
  linsolve::SolverParams params_;
  bool eliminate_;
  std::unique_ptr<linsolve::LinearSolver> solver_;
  EliminatedSolidSystem eliminated_;
  SparseMatrix preconditioner_;
  SolidSolveResult setup_;   ///< the set-up's times and sizes
  DenseVector last_;         ///< the last solution of the system solved (warm start)
};

/// One solve of sys (SolidSolver(sys, params, eliminate, springs_from).solve()).
template <int dim>
SolidSolveResult solve_solid_system(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
                                    const SolidSystemInput<dim>* springs_from = nullptr);

}  // namespace ryushi::structure
