#pragma once
// Particle number density, seed equation (8):
//
//   n_i = sum_{j != i} w(r_ij),   w from (7).
//
// n0 is its value at an interior particle of the initial lattice (kernels::lattice_constants).
#include <span>

#include "ryushi/core/types.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"
#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::operators {

/// n_i of equation (8) for particle i with the given neighbours.
template <int dim>
inline Real number_density_at(Index i, std::span<const Vec<dim>> x,
                              std::span<const Index> neighbours, Real re) {
  Real n = 0;
  for_each_weighted_neighbor<dim>(i, x, neighbours, re,
                                  [&](Index, const Vec<dim>&, Real, Real w) { n += w; });
  return n;
}

/// N_i: the number of neighbours of i closer than re (the pairs with w > 0; the count of
/// kernels::LatticeConstants::neighbours on the lattice).
template <int dim>
inline Index neighbor_count_at(Index i, std::span<const Vec<dim>> x, std::span<const Index> neighbours, Real re) {
  Index count = 0;
  for_each_weighted_neighbor<dim>(i, x, neighbours, re, [&](Index, const Vec<dim>&, Real, Real) { ++count; });
  return count;
}

/// n_out[i] = n_i for the local particles i in [0, nl.size()).
template <int dim>
void number_density(std::span<const Vec<dim>> x, const neighbors::NeighborList& nl, Real re,
                    std::span<Real> n_out);

}  // namespace ryushi::operators
