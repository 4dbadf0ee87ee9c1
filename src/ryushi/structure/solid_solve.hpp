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
// AMG preconditioner from another matrix. With surface = traction the traction rows make the
// symmetric part of the 3D matrix K indefinite, and BoomerAMG's V-cycle on K diverges at small
// re (bench/solid_3d_amg.md). GMRES then iterates on the traction K (solution and residual are
// K's) with the hierarchy built from a matrix it converges on
// (linsolve::LinearSolver::set_operator(A, P)): the springs system of the same input
// (surface = springs: the seed's row (11) at every particle; same unknowns and prescribed rows,
// eliminated the same way; one more matrix of K's size) or the spring network on the bonds
// (spring_network.hpp: a fifth of K's non-zeros, symmetric positive definite). Passing the
// input of sys as `preconditioner_from` does this; the springs system's un-eliminated matrix and
// recovery are freed before the solve. With the network and gmres_amg, K is not formed at all
// and the traction rows get a preconditioner block of their own (SolidSolver below).
#include <memory>
#include <vector>

#include "ryushi/linsolve/hypre_amg.hpp"
#include "ryushi/linsolve/incomplete_lu.hpp"
#include "ryushi/linsolve/linear_solver.hpp"
#include "ryushi/structure/solid_elimination.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {

struct SolidSolveResult {
  DenseVector solution;          ///< u, R, D of every block (SolidBlock<dim> layout)
  linsolve::SolveReport report;  ///< of the system actually solved
  double elimination_seconds = 0;  ///< elimination + back-substitution (0 if not eliminated)
  Eigen::Index unknowns = 0;     ///< of the system actually solved
  Eigen::Index nonzeros = 0;     ///< of its matrix (A and G where K is applied from them)
  /// The matrix the hierarchy was built from, when not the operator's (springs system or
  /// network; 0 when none): its assembly (with the traction-row block's) and elimination time,
  /// and its non-zeros.
  double preconditioner_assembly_seconds = 0;
  double preconditioner_elimination_seconds = 0;
  Eigen::Index preconditioner_nonzeros = 0;
};

/// Which matrix an AMG backend builds its hierarchy from ([static_solid] amg_preconditioner).
///   automatic  in 3D with surface = traction: network (eliminated system), or springs (u-R-D
///              system, re < 3 l0); the operator otherwise;
///   springs    the springs system of the same input (whenever surface = traction);
///   network    the spring network on the bonds (spring_network.hpp; eliminated system only);
///   operator_matrix  the matrix solved.
/// 2D: the operator's own hierarchy converges fastest (28 GMRES iterations, 4.0 s at 1e5
/// particles, against the network's 149 and 7.7 s). 3D: the operator's V-cycle diverges below
/// re = 3 l0; the network's is the cheapest: on the cantilever of 11,564 particles, with the
/// traction-row block below, 105 iterations and 2.7 s at re = 2.1 (springs: 210 and 29 s), 120
/// and 5.7 s at re = 3.0 (operator: 115 and 15.2 s, twice the memory); bench/README.md.
enum class AmgPreconditioner { automatic, springs, network, operator_matrix };

/// The matrix the hierarchy of sys is built from, `choice` resolved: operator_matrix where the
/// backend takes no preconditioner matrix (not *_amg), the system has no traction rows, or
/// automatic picks the operator (above); else springs or network. network for a system that is
/// not eliminated is a SolverError.
AmgPreconditioner resolve_amg_preconditioner(int dim, Real re_over_l0, SurfaceTreatment surface,
                                             AmgPreconditioner choice, const linsolve::SolverParams& params,
                                             bool eliminate);

/// The set-up solve of one system, for as many right-hand sides as its loads take: the
/// elimination, the preconditioner's matrix and the factorisation (or AMG hierarchy) are done
/// once, in the constructor; solve() is one back-substitution (or one Krylov solve, warm-started
/// from the last solution). `sys` is referenced: it must outlive the solver, unchanged.
template <int dim>
class SolidSolver {
 public:
  /// `preconditioner_from`: the input sys was assembled from, when the AMG hierarchy is to be
  /// built from its springs system or spring network (`preconditioner`: springs or network;
  /// the backend must accept a preconditioner matrix, SolverError otherwise); unused where
  /// `preconditioner` is operator_matrix.
  SolidSolver(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
              const SolidSystemInput<dim>* preconditioner_from = nullptr,
              AmgPreconditioner preconditioner = AmgPreconditioner::springs);
  /// Solve for the right-hand side sys.rhs + extra (the layout of sys.rhs; only the u rows of
  /// extra may be non-zero: external_load_rhs; empty = none). SolverError if it does not converge.
  SolidSolveResult solve(const DenseVector& extra = {});
  /// The set-up's sizes and times (no solution).
  const SolidSolveResult& setup() const { return setup_; }

 private:
  const SolidSystem& sys_;
  linsolve::SolverParams params_;
  bool eliminate_;
  std::unique_ptr<linsolve::LinearSolver> solver_;
  EliminatedSolidSystem eliminated_;
  SparseMatrix preconditioner_;
  /// The network with gmres_amg: K is applied from sys's rows and G (apply_eliminated), never
  /// formed, and GMRES (matrix_free_gmres.hpp) is right-preconditioned by precondition():
  /// the V-cycle on the network plus an incomplete LU of K's block on the particles with
  /// traction rows (surface_, surface_lu_) on their residual. The V-cycle alone takes 189
  /// iterations on the 3D cantilever of 11,564 particles, the sum 105, flat in N; the
  /// multiplicative pairing V-S-V takes 45 for 2 V-cycles and 3 products of K each, no faster,
  /// and stalls where the V-cycle is weaker (2D; a network of fewer bonds): bench/README.md.
  bool factored_ = false;
  std::unique_ptr<linsolve::AmgVCycle> v_cycle_;
  std::vector<Index> surface_;  ///< blocks with traction rows
  std::unique_ptr<linsolve::IncompleteLU> surface_lu_;
  DenseVector apply(const DenseVector& u) const;  ///< K u (apply_eliminated)
  DenseVector precondition(const DenseVector& r) const;
  SolidSolveResult setup_;   ///< the set-up's times and sizes
  DenseVector last_;         ///< the last solution of the system solved (warm start)
};

/// One solve of sys (SolidSolver(sys, params, eliminate, preconditioner_from, preconditioner).solve()).
template <int dim>
SolidSolveResult solve_solid_system(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
                                    const SolidSystemInput<dim>* preconditioner_from = nullptr,
                                    AmgPreconditioner preconditioner = AmgPreconditioner::springs);

}  // namespace ryushi::structure
