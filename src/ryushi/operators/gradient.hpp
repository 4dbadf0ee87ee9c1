#pragma once
// MPS gradient of a scalar field (Koshizuka & Oka 1996; method.md section 1, references.md 11.1):
//
//   <grad phi>_i = d/n0 * sum_{j != i} (phi_j - phi_i) (x_j - x_i)/r_ij^2 w(r_ij)
//
// and the minimum-value form used for the pressure gradient (Koshizuka et al. 1998), which
// keeps every pair force repulsive:
//
//   <grad P>_i = d/n0 * sum_{j != i} (P_j - P^_i) (x_j - x_i)/r_ij^2 w(r_ij),
//   P^_i = min_{j in N(i) u {i}} P_j.
//
// Both are exact for linear fields at an interior particle of the lattice, and (odd moments
// of the lattice vanish) for quadratic fields too; the error of a cubic field is O(l0^2).
#include <algorithm>
#include <span>

#include "ryushi/core/types.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"
#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::operators {

/// d/n0 * sum_j (phi_j - phi_ref) (x_j - x_i)/r_ij^2 w(r_ij): the gradient at particle i taken
/// against the reference value phi_ref (phi_i for the plain form, P^_i for the minimum form).
template <int dim>
inline Vec<dim> gradient_at(Index i, std::span<const Vec<dim>> x, std::span<const Real> phi,
                            std::span<const Index> neighbours, Real re, Real n0, Real phi_ref) {
  Vec<dim> g = Vec<dim>::Zero();
  for_each_weighted_neighbor<dim>(i, x, neighbours, re,
                                  [&](Index j, const Vec<dim>& dx, Real r2, Real w) {
                                    g += (phi[static_cast<std::size_t>(j)] - phi_ref) * w / r2 * dx;
                                  });
  return (Real(dim) / n0) * g;
}

/// P^_i = min_{j in N(i) u {i}} phi_j, over all listed neighbours.
inline Real neighbourhood_minimum(Index i, std::span<const Real> phi,
                                  std::span<const Index> neighbours) {
  Real m = phi[static_cast<std::size_t>(i)];
  for (const Index j : neighbours) m = std::min(m, phi[static_cast<std::size_t>(j)]);
  return m;
}

/// out[i] = <grad phi>_i (plain form) for the local particles i in [0, nl.size()).
template <int dim>
void gradient(std::span<const Vec<dim>> x, std::span<const Real> phi,
              const neighbors::NeighborList& nl, Real re, Real n0, std::span<Vec<dim>> out);

/// out[i] = <grad phi>_i in the minimum form (phi_j - P^_i) for the local particles.
template <int dim>
void gradient_min(std::span<const Vec<dim>> x, std::span<const Real> phi,
                  const neighbors::NeighborList& nl, Real re, Real n0, std::span<Vec<dim>> out);

}  // namespace ryushi::operators
