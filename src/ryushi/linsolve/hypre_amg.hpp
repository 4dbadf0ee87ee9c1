#pragma once
// Krylov methods preconditioned by algebraic multigrid: hypre's BoomerAMG (one V-cycle per
// application) inside hypre's own Krylov solvers, on ParCSR matrices built straight from our
// CSR (hypre_parcsr.hpp: the Krylov method multiplies with a view of A's arrays, no copy; the
// V-cycle gets one copy with the diagonal first, sparsified in the same pass).
//
//   gmres_amg      restarted GMRES (gmres_restart) + BoomerAMG     non-symmetric
//   bicgstab_amg   BiCGSTAB + BoomerAMG                            non-symmetric
//   cg_amg         preconditioned CG + BoomerAMG (symmetric V-cycle)   symmetric positive definite
//
// AMG: HMIS coarsening, extended+i interpolation (at most 4 entries per row), hybrid symmetric
// Gauss-Seidel smoothing (SolverParams::amg_coarsening, amg_interpolation_max, amg_smoother
// change them), SolverParams::amg_strong_threshold, amg_aggressive_levels. With
// block_size > 1 (unknowns interleaved per node, row = node * block_size + component) the
// systems approach: each component coarsened on its own couplings (num_functions), or with
// amg_nodal the nodes coarsened as one. The V-cycle runs on A with its small couplings dropped
// into the diagonal (SolverParams::amg_drop_tolerance, default 1 %), the Krylov method on A. Optimal for M-matrix-like operators (Poisson, the
// displacement-only elasticity system of solid_elimination.hpp): iterations nearly
// independent of the mesh size, so cost grows like the number of non-zeros.
//
// Sequential: the matrix lives on one MPI rank (MPI_COMM_SELF). MPI is initialised on first
// use if the program has not done so (no mpirun needed) and finalised at exit; hypre is built
// without OpenMP on Debian, so the AMG runs on one thread. Residual check and restarts as in
// iterative_solver.hpp: the true residual is computed after hypre stops, and the solve is
// resumed from x while it is above the tolerance and falling (at most 5 passes).
// Hierarchy reuse: update_operator(A) with SolverParams::amg_setup_reuse = k > 1 keeps the
// hierarchy of an older matrix of the same size for up to k operators (rebuilt sooner once a
// solve needs more than 1.5x, and more than 2 above, the iterations of the first solve after
// the set-up); set_operator always rebuilds. cg_amg checks A's symmetry in one parallel pass.
// A separate preconditioner matrix: set_operator(A, P) builds the hierarchy and the smoother
// from P (sparsified as above) and iterates on A, e.g. the 3D static solid with traction rows,
// whose V-cycle diverges on its own matrix and converges on the springs matrix of the same
// lattice (structure/solid_solve.hpp, bench/solid_3d_amg.md); P must have A's size (SolverError
// otherwise); cg_amg checks P's symmetry too.
// AmgVCycle: the V-cycle alone, for a Krylov method iterating on an operator that is never
// assembled (the 3D static solid's displacement-only operator, applied from its u-R-D rows).
// Optional: built when CMake finds hypre (Debian libhypre-dev; RYUSHI_HAVE_HYPRE); otherwise
// the factories throw InputError saying so.
#include <memory>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

/// True when this build has hypre.
bool hypre_available();

std::unique_ptr<LinearSolver> make_gmres_amg(const SolverParams& params);
std::unique_ptr<LinearSolver> make_bicgstab_amg(const SolverParams& params);
std::unique_ptr<LinearSolver> make_cg_amg(const SolverParams& params);

/// One BoomerAMG V-cycle on P (configured from params as above: block_size, strong threshold,
/// drop tolerance, ...), as the preconditioner of a Krylov method of our own that multiplies
/// with an operator given only by its action (matrix_free_gmres.hpp). The set-up is done in the
/// constructor (SolverError if hypre fails; InputError without hypre); apply(r, z) sets
/// z = B r for one cycle B from z = 0.
class AmgVCycle {
 public:
  AmgVCycle(const SparseMatrix& P, const SolverParams& params);
  ~AmgVCycle();
  AmgVCycle(const AmgVCycle&) = delete;
  AmgVCycle& operator=(const AmgVCycle&) = delete;
  void apply(const Vector& r, Vector& z) const;
  double setup_seconds() const { return setup_seconds_; }

 private:
  struct Hierarchy;
  std::unique_ptr<Hierarchy> h_;
  double setup_seconds_ = 0;
};

}  // namespace ryushi::linsolve
