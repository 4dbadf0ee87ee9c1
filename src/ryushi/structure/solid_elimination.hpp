#pragma once
// Exact elimination of R and D from the static u-R-D system (method.md section 3): the
// displacement-only system the iterative solvers scale on.
//
// The R and D rows of a particle i (10) read  d_i R_i - sum_j c_ij . u_j = g_i  (d_i = 1 as
// assembled, g_i = 0), so with G the matrix of the c_ij / d_i and g the g_i / d_i,
//   (R, D) = G u + g.
// Substituting into the momentum rows A_uu u + A_uR R + A_uD D = b_u (11) gives
//   K u = b_u - A_uR g_R - A_uD g_D,   K = A_uu + A_uR G_R + A_uD G_D,
// dim unknowns per particle (block k: u_k at k*dim + a), half the unknowns of the u-R-D system
// and about 1.7 times its non-zeros (K couples particles up to 2 re apart). Discretely this is
// the Navier equation (4), mu lap u + (lambda + mu) grad div u = -f, in the MPS operators of
// (10), (11); it is exactly equivalent: the u of K u = b is the u of the full system, and the
// back-substitution rebuilds R and D from it.
#include <span>

#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {

struct EliminatedSolidSystem {
  SparseMatrix matrix;        ///< K, (blocks*dim) x (blocks*dim), row-major
  DenseVector rhs;            ///< b_u - A_uR g_R - A_uD g_D
  SparseMatrix recovery;      ///< G: row k*(size-dim) + c gives (R, D) component c of block k
  DenseVector recovery_offset;  ///< g
};

/// Eliminate R and D. Throws ryushi::Error naming the row and particle if an R or D row is
/// not of the form above: its own diagonal missing or zero, or a non-zero on another R or D
/// column. Parallel over particles (result independent of the thread count).
/// form_matrix = false: G, g and the right-hand side only (matrix left empty), for a solver
/// that applies K from A and G (apply_eliminated) instead of holding it: K has about 1.3 times
/// A's non-zeros in 3D, and forming it is a sparse product.
template <int dim>
EliminatedSolidSystem eliminate_rotation_divergence(const SolidSystem& sys, bool form_matrix = true);

/// K u without K: (R, D) = G u, then the momentum rows of sys.matrix on (u, R, D). e from
/// eliminate_rotation_divergence(sys, ...). Parallel over particles.
template <int dim>
DenseVector apply_eliminated(const SolidSystem& sys, const EliminatedSolidSystem& e, const DenseVector& u);

/// The block of K on the blocks `on` (its rows and columns of those blocks, in their order:
/// on.size()*dim square), from A's rows and G without K. e from eliminate_rotation_divergence.
template <int dim>
SparseMatrix eliminated_block(const SolidSystem& sys, const EliminatedSolidSystem& e, std::span<const Index> on);

/// The full u-R-D vector (the layout of SolidBlock<dim>) from the displacements u of the
/// eliminated system: u copied, (R, D) = G u + g.
template <int dim>
DenseVector recover_full_solution(const EliminatedSolidSystem& eliminated, const DenseVector& u);

}  // namespace ryushi::structure
