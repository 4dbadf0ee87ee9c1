#pragma once
// The pressure force of the fluid on a particle that bounds it (a wall particle, a solid's wet
// face): the MPS pressure gradient in its symmetric (momentum-conserving) pair form,
//
//   F_j = V0 d/n0 sum_{i fluid, r_ij < re} (P_i + P_j) (x_j - x_i)/r_ij^2 w(r_ij),
//   V0 = l0^d,  re, n0 = re_gradient and its lattice n0,  w of equation (7),
//
// N in 3D, N/m per unit thickness in 2D. The force of fluid i on j is minus the pair's share of
// -V0 <grad P>_i with P_j - P_i replaced by P_j + P_i (the same gradient at a particle with a
// full neighbourhood, since sum_j (x_j - x_i)/r^2 w = 0 there); fluid-fluid pairs cancel
// exactly, so F summed over every boundary particle is the pressure force on the fluid,
// reversed. Over a flat wall its normal component is exactly P A for a uniform P, and the
// integral of P along the wall face for a P linear across it (a resting tank's floor carries
// the water's weight), as long as the wall layers reach re deep. One formula for the
// wall_force probe (wall_force_probe.hpp) and for the load a coupling hands a solid
// (fsi/fluid_solid_coupling.hpp): the force the fluid exerts is the load the solid receives.
#include <cmath>
#include <span>

#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::fluid {

/// F_j over the neighbours `near` of j (indices into x and p, j's own index skipped by w = 0)
/// for which is_fluid(i) holds; `scale` = V0 d/n0.
template <int dim, class IsFluid>
Vec<dim> fluid_pressure_force_on(Index j, std::span<const Vec<dim>> x, std::span<const Real> p,
                                 std::span<const Index> near, Real re, Real scale, IsFluid&& is_fluid) {
  const Real pj = p[static_cast<std::size_t>(j)];
  Vec<dim> sum = Vec<dim>::Zero();
  operators::for_each_weighted_neighbor<dim>(j, x, near, re, [&](Index i, const Vec<dim>& dx, Real r2, Real w) {
    if (is_fluid(i)) sum -= (p[static_cast<std::size_t>(i)] + pj) * (w / r2) * dx;  // dx = x_i - x_j
  });
  return scale * sum;
}

/// V0 d/n0 of the formula for spacing l0 and the n0 of re_gradient.
template <int dim>
Real pressure_force_scale(Real l0, Real n0) {
  return std::pow(l0, dim) * Real(dim) / n0;
}

}  // namespace ryushi::fluid
