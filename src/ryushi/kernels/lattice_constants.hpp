#pragma once
// Reference constants of the initial particle lattice, summed over j != i with r_ij < re
// strictly (references.md 11.1):
//
//   n0      = sum_j w(r_ij)                          number density of an interior particle, (8)
//   lambda0 = sum_j r_ij^2 w(r_ij) / sum_j w(r_ij)   normalisation of the fluid Laplacian
//
// n0 and the neighbour count depend only on re/l0; lambda0 scales with l0^2.
//
// Packings (body key `lattice`), each with the area (2D) / volume (3D) l0^dim per particle, as
// the lattice x = s (k + offset), k in Z^dim, with the layer spacings s per axis:
//   square:    s = l0 on every axis, every k (square / simple cubic lattice).
//   hexagonal: only k with k_0 + ... + k_{dim-1} even.
//     2D: s = (a/2, a sqrt(3)/2), a = l0 sqrt(2/sqrt 3) = 1.0746 l0: the triangular lattice,
//         rows a sqrt(3)/2 apart, each row shifted by a/2 against the next, nearest neighbours
//         (6) at a; each particle sits in the hollow of the two below it.
//     3D: s = c/2 on every axis, c = 4^(1/3) l0: face-centred cubic (4 particles per cube of
//         edge c), nearest neighbours (12) at c/sqrt 2 = 1.1225 l0; each layer normal to an
//         axis is a square grid sitting in the hollows of the layer below.
#include <string_view>

#include "ryushi/core/types.hpp"

namespace ryushi::kernels {

enum class Packing {
  square,     ///< square (2D) / simple cubic (3D)
  hexagonal,  ///< triangular (2D) / face-centred cubic (3D)
};

/// "square" or "hexagonal" (the case-file names).
std::string_view to_string(Packing packing);

/// The lattice of a packing: points x = step (k + offset) (per axis) for every k in Z^dim, or
/// only those with an even sum of k when `even_sum`.
template <int dim>
struct PackingLattice {
  Vec<dim> step;
  bool even_sum = false;
};

/// The lattice of `packing` with l0^dim per particle. Throws InputError if l0 <= 0.
template <int dim>
requires SpaceDimension<dim> PackingLattice<dim> packing_lattice(Packing packing, Real l0);

struct LatticeConstants {
  /// Number density n0 (dimensionless).
  Real n0;
  /// lambda0 in physical units (length^2).
  Real lambda0;
  /// Number of neighbours of an interior particle.
  int neighbours;
};

/// The largest radius a case may give, in units of l0. The cost of a step grows as (re/l0)^dim
/// per particle: 8 l0 holds ~200 neighbours in 2D and ~2100 in 3D, more than any MPS scheme
/// uses (2.1-4 l0), and keeps every lattice index of these sums far inside an int.
inline constexpr Real max_radius_over_l0 = 8;

/// Constants of the dim-dimensional lattice of `packing` (l0^dim per particle) for the radius
/// re = re_over_l0 * l0. Throws InputError if re_over_l0 <= 1 or > max_radius_over_l0, or there are no neighbours
/// within re (hexagonal: re_over_l0 <= 1.0746 in 2D, 1.1225 in 3D), or l0 <= 0.
template <int dim>
requires SpaceDimension<dim> LatticeConstants lattice_constants(Real re_over_l0, Real l0 = 1,
                                                               Packing packing = Packing::square);

}  // namespace ryushi::kernels
