#pragma once
// Overlapping particles: pairs of local particles closer than a minimum distance, e.g. a fluid
// particle within 0.5 l0 of a wall particle of another body (bodies placed on one another).
// Found on a grid of cell size min_distance (particles sorted by cell): each particle is
// compared with the particles of its own and the 3^dim - 1 adjacent cells, so every pair
// closer than min_distance is found. 1.26 M particles (3D) take about 1.6 s on one core.
#include <vector>

#include "ryushi/core/particle_store.hpp"

namespace ryushi::geometry {

struct Overlap {
  Index i, j;     ///< local particle indices, i < j
  Real distance;  ///< |x_i - x_j| < min_distance
};

/// Every pair of local particles with |x_i - x_j| < min_distance, sorted by (i, j). Pairs of
/// one body are left out unless include_same_body. Throws Error if min_distance <= 0.
template <int dim>
std::vector<Overlap> find_overlaps(const ParticleStore<dim>& store, Real min_distance,
                                   bool include_same_body = false);

extern template std::vector<Overlap> find_overlaps<2>(const ParticleStore<2>&, Real, bool);
extern template std::vector<Overlap> find_overlaps<3>(const ParticleStore<3>&, Real, bool);

}  // namespace ryushi::geometry
