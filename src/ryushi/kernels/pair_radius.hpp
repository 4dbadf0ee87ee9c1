#pragma once
// Radius of influence for particles of different spacing (docs/non-uniform-spacing.md).
//
// Particle i of spacing l_i (field::Spacing) has its own radius at the case's ratio re/l0,
//
//   re_i  = (re/l0) l_i,
//
// and a pair i-j uses the mean of the two,
//
//   re_ij = (re_i + re_j) / 2,   w_ij = w(r_ij, re_ij)   (seed (7) with re -> re_ij),
//
// so j is a neighbour of i exactly when i is one of j (r_ij < re_ij is symmetric) and
// w_ij = w_ji: pair sums keep their antisymmetry and the bond list stays symmetric. On a
// uniform arrangement (l_i = l0) everything reduces to the single re. Because w depends on
// r/re only, the number density of a lattice of any spacing l at re = (re/l0) l is the same
// number n0(re/l0) (kernels/lattice_constants.hpp): the reference n0 of every particle is
// that lattice value, whatever its spacing.
//
// A neighbour search with one cutoff must use max_i re_i (any pair within re_ij is within
// it), then keep the pairs with r_ij < re_ij.
#include <span>

#include "ryushi/core/types.hpp"
#include "ryushi/kernels/weight.hpp"

namespace ryushi::kernels {

/// re_i = (re/l0) l_i, m.
constexpr Real particle_radius(Real re_over_l0, Real spacing) { return re_over_l0 * spacing; }

/// re_ij = (re_i + re_j) / 2, m; symmetric in i, j.
constexpr Real pair_radius(Real re_i, Real re_j) { return (re_i + re_j) / 2; }

/// True if the pair at distance r is within its pair radius (strict, like weight()).
constexpr bool within_pair_radius(Real r, Real re_i, Real re_j) { return r < pair_radius(re_i, re_j); }

/// w_ij = w(r_ij, re_ij): the weight of a pair of particles with radii re_i, re_j.
constexpr Real pair_weight(Real r, Real re_i, Real re_j) { return weight(r, pair_radius(re_i, re_j)); }

/// The cutoff a single-radius neighbour search needs: max_i re_i = (re/l0) max_i l_i
/// (0 for no particles).
inline Real search_radius(Real re_over_l0, std::span<const Real> spacing) {
  Real m = 0;
  for (const Real l : spacing) m = l > m ? l : m;
  return particle_radius(re_over_l0, m);
}

}  // namespace ryushi::kernels
