#pragma once
// Reference constants of the initial particle lattice (square in 2D, cubic in 3D, spacing l0),
// summed over j != i with r_ij < re strictly (references.md 11.1):
//
//   n0      = sum_j w(r_ij)                          number density of an interior particle, (8)
//   lambda0 = sum_j r_ij^2 w(r_ij) / sum_j w(r_ij)   normalisation of the fluid Laplacian
//
// n0 and the neighbour count depend only on re/l0; lambda0 scales with l0^2.
#include "ryushi/core/types.hpp"

namespace ryushi::kernels {

struct LatticeConstants {
  /// Number density n0 (dimensionless).
  Real n0;
  /// lambda0 in physical units (length^2).
  Real lambda0;
  /// Number of neighbours of an interior particle.
  int neighbours;
};

/// Constants of the dim-dimensional lattice of spacing l0 for the radius re = re_over_l0 * l0.
/// Throws InputError if re_over_l0 <= 1 (no neighbours) or l0 <= 0.
template <int dim>
requires SpaceDimension<dim> LatticeConstants lattice_constants(Real re_over_l0, Real l0 = 1);

}  // namespace ryushi::kernels
