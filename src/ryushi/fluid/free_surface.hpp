#pragma once
// Free-surface detection by particle number density (Koshizuka & Oka 1996):
//   particle i is on the free surface when n_i < beta * n0,
// with beta = 0.97 in 2D (0.98 is often used in 3D). Only fluid particles are marked: walls
// and dummies are never a free surface. Reads field::NumberDensity, writes field::FreeSurface.
#include "ryushi/core/particle_store.hpp"

namespace ryushi::fluid {

struct FreeSurfaceParams {
  Real n0 = 0;       ///< reference number density of the lattice
  Real beta = 0.97;  ///< threshold, in (0, 1)
};

/// Mark free-surface particles; returns how many were marked.
template <int dim>
Index mark_free_surface(ParticleStore<dim>& particles, const FreeSurfaceParams& params);

}  // namespace ryushi::fluid
