#pragma once
// Pressure Poisson equation of the semi-implicit MPS step (Koshizuka & Oka 1996;
// references.md 11.1), solved implicitly for the particles with a pressure (fluid, wall):
//
//   -<lap P>_i + alpha rho/dt^2 P_i = b_i,
//   <lap P>_i = 2d/(lambda0 n0) * sum_{j fluid or wall} (P_j - P_i) w(r_ij)   at re_laplacian,
//
// b_i from the pressure source (pressure_source.hpp), alpha the compressibility (0 = the
// original incompressible form). Boundary conditions:
//   - Dirichlet P = 0 at free-surface particles, fluid or wall, n*_i < beta n0 (a wall
//     particle no fluid covers is a free surface too), and with the neighbour-count criterion
//     (MpsFluidParams::surface_neighbor_beta, free_surface.hpp) at the fluid particles
//     mark_free_surface flagged;
//   - dummy particles have no pressure and do not enter the sums (Neumann-like);
//   - with alpha = 0, particles in a connected group without any Dirichlet neighbour (a
//     closed wall block no fluid touches) have no pressure level: P = 0, left out.
// Row i of the matrix: a_ii = sum_j c w_ij (+ alpha rho/dt^2), a_ij = -c w_ij for unknown j,
// c = 2d/(lambda0 n0); Dirichlet neighbours add to a_ii only. Symmetric positive definite:
// solved by cg_auto by default (Jacobi-CG where alpha rho/dt^2 makes the rows diagonally
// dominant enough, BoomerAMG-CG otherwise: linsolve/cg_auto.hpp).
//
// With AMG hierarchy reuse (params.solver.amg_setup_reuse > 1: keeps_every_pressure_row) every
// particle with a pressure has a row, so the size stays fixed while the free surface moves: a
// surface or isolated particle's row is d_i P_i = 0 (d_i = c n0 + alpha rho/dt^2, the diagonal
// of a full neighbourhood; no off-diagonals, nothing couples to it), which leaves the unknowns'
// equations, and so the pressure, exactly those of the reduced system. solve_pressure then calls
// LinearSolver::update_operator while the rows are the same particles (by field::Id).
#include <vector>

#include "ryushi/scheme/context.hpp"
#include "ryushi/fluid/fluid_params.hpp"
#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::fluid {

/// The role of a particle in the pressure solve.
enum class PressureRole : std::uint8_t {
  none,       ///< no pressure (dummy, solid, ...)
  surface,    ///< Dirichlet P = 0: n*_i < beta n0 (or flagged by neighbour count)
  isolated,   ///< no path to a Dirichlet particle (alpha = 0 only): P = 0, left out
  unknown,    ///< a row of the system
};

struct PressureSystem {
  linsolve::SparseMatrix matrix;
  linsolve::Vector rhs;
  std::vector<PressureRole> role;  ///< per local particle
  std::vector<Index> row;          ///< per local particle: its row, -1 if none
  std::vector<Index> particle_of;  ///< per row: the particle
  Index surface_count = 0;
  Index isolated_count = 0;
  linsolve::Vector solution;        ///< per row: the solved pressure (kept between steps)
  std::vector<std::int64_t> row_ids;  ///< per row: the particle's field::Id at the last solve
  // Work buffers of the assembly, kept so a step allocates nothing once sizes settle.
  std::vector<std::uint8_t> reached;
  std::vector<Index> queue;
  std::vector<int> length;
};

/// True when the pressure system keeps a row for every particle with a pressure (Dirichlet
/// rows included): when the solver may reuse its AMG hierarchy across steps.
inline bool keeps_every_pressure_row(const linsolve::SolverParams& solver) { return solver.amg_setup_reuse > 1; }

/// Assembles the system from field::NumberDensity (at the predicted positions) and the
/// source b (one value per local particle). Uses ctx.neighbors at the current positions.
template <int dim>
PressureSystem assemble_pressure_system(const scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params,
                                        Real dt, std::span<const Real> b);

/// The same into `sys`, reusing its storage (the time step keeps one system between steps).
template <int dim>
void assemble_pressure_system(const scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt,
                              std::span<const Real> b, PressureSystem& sys);

/// Solves the system with `solver` (set_operator on sys.matrix, which must stay alive until the
/// next set_operator) (warm-started from field::Pressure), writes field::Pressure
/// (0 off the system; negative values set to 0 if params.clamp_negative_pressure) and returns
/// the report. SolverError naming `when` ("step 12, t = 0.0123 s") if it does not converge.
template <int dim>
linsolve::SolveReport solve_pressure(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params,
                                     PressureSystem& system, linsolve::LinearSolver& solver,
                                     const std::string& when);

}  // namespace ryushi::fluid
