#pragma once
// Context<dim>: the state a time scheme's stages work on: the particles, their neighbour
// lists, the MPS radii and lattice constants, and the clock. Plain data; stages own no state
// that outlives a step except their own history fields in the particle store.
#include "ryushi/core/particle_store.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"

namespace ryushi::cases {

/// An MPS interaction radius with the constants of its reference lattice.
struct Radius {
  Real re = 0;                        ///< m
  kernels::LatticeConstants lattice;  ///< n0, lambda0 (m^2), neighbour count at this re
};

template <int dim>
struct Context {
  ParticleStore<dim> particles;
  neighbors::NeighborSearch<dim> search;  ///< at the largest radius below
  neighbors::NeighborList neighbors;      ///< for local particles, radius = search.radius()
  Real l0 = 0;                            ///< reference particle spacing, m
  Radius number_density;                  ///< re for n_i and the free surface
  Radius gradient;                        ///< re for gradients
  Radius laplacian;                       ///< re for Laplacians
  Real time = 0;                          ///< s
  long step = 0;

  /// Rebuild the neighbour lists from the current positions (errors name a particle that
  /// left the domain).
  void update_neighbors() {
    const auto& x = particles.template get<field::Position>();
    search.build(std::span<const Vec<dim>>(x.data(), x.size()), particles.local_count(), neighbors);
  }
  std::span<const Vec<dim>> positions() const {
    const auto& x = particles.template get<field::Position>();
    return {x.data(), x.size()};
  }
};

}  // namespace ryushi::cases
