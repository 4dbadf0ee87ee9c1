#pragma once
// A symmetric spring network on the solid's bonds, as the matrix an AMG preconditioner is built
// from for the eliminated (displacement-only) system K.
//
// K couples each particle to its partners' partners (R and D of a partner enter its momentum
// rows), about 160 blocks a row in 3D at re = 2.1 l0, and with traction rows its symmetric part
// is indefinite (bench/solid_3d_amg.md). The network couples bonded particles only (33 blocks a
// row there): per bond i-j of weight w and unit vector t, the block
//   k_ij = 2d/n0 w/r^2 (alpha_ij I + beta_ij t t^T),
//   alpha_ij = shear_share mu_ij,  beta_ij = (d + 2)/2 (lambda_ij + mu_ij),
// whose continuum limit is alpha lap u + beta (lap u + 2 grad div u)/(d + 2): the Navier
// operator's grad-div term exactly and its Laplacian with alpha + (lambda + mu)/2 in place of mu
// (a central-force network alone has lambda = mu; the alpha springs keep every block positive
// definite). The rows are scaled symmetrically, entry ij by re_i re_j / (2 sqrt(mu_i mu_j)), as
// K's momentum rows are by re^2/(2 mu). Prescribed components get a unit row and column.
// Mirror images across symmetry planes are left out (those rows see fewer bonds).
//
// The network is symmetric positive definite wherever the body is held, and an M-matrix-like
// nodal operator: BoomerAMG's V-cycle on it costs about a fifth of one on K's springs system.
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {

/// The network matrix for sys (assembled from in): dim rows per block, in K's numbering
/// (solid_elimination.hpp). shear_share: alpha / mu.
template <int dim>
SparseMatrix spring_network_matrix(const SolidSystemInput<dim>& in, const SolidSystem& sys, Real shear_share);

}  // namespace ryushi::structure
