#pragma once
// Free-surface detection by particle number density (Koshizuka & Oka 1996):
//   particle i is on the free surface when n_i < beta * n0,
// with beta = 0.97 in 2D (0.98 is often used in 3D), and optionally by neighbour count (an
// auxiliary criterion of later MPS work, e.g. Tanaka & Masunaga 2010, J. Comput. Phys. 229, as
// we recall it: not checked against the paper, and references.md gives no value for beta_N, so
// the case must set it; the count does not depend on how close the neighbours are, n does):
//   also when N_i < beta_N * N0,
// N_i the number of particles of any kind closer than re (the number density's radius) to i,
// N0 that of an interior particle of the lattice (kernels::LatticeConstants::neighbours).
// Only fluid particles are marked: walls and dummies are never a free surface. Reads
// field::NumberDensity, writes field::FreeSurface.
#include "ryushi/core/particle_store.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"

namespace ryushi::fluid {

struct FreeSurfaceParams {
  Real n0 = 0;               ///< reference number density of the lattice
  Real beta = 0.97;          ///< threshold, in (0, 1)
  Real neighbor_beta = 0;    ///< beta_N of the neighbour-count criterion, in (0, 1]; 0 = off
  int neighbors0 = 0;        ///< N0, the neighbour count of an interior lattice particle
};

/// Mark free-surface particles; returns how many were marked. `neighbors` (the local
/// particles' lists) and `re` (the number density's radius) serve the neighbour-count
/// criterion only.
template <int dim>
Index mark_free_surface(ParticleStore<dim>& particles, const FreeSurfaceParams& params,
                        const neighbors::NeighborList& neighbors, Real re);

}  // namespace ryushi::fluid
