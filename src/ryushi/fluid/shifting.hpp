#pragma once
// Particle shifting (Lind et al. 2012, Fickian form; the MPS form of Duan et al. 2017): after
// the correction, every fluid particle away from the free surface moves down the gradient of
// the particle concentration C = n/n0,
//
//   delta x_i = -a l0^2 <grad C>_i,
//   <grad C>_i = d/n0 * sum_{j any kind} (x_j - x_i)/r_ij^2 w(r_ij)      at re_gradient,
//
// a = `mps_fluid.shifting` (0 = off). Walls and dummies count (they make a wall neighbourhood
// complete). At a free-surface particle (field::FreeSurface) the component along the surface
// normal n = -<grad C>/|<grad C>| is removed, so the surface does not spread; velocities are
// not changed. Each particle writes only its own position.
#include "ryushi/scheme/context.hpp"
#include "ryushi/fluid/fluid_params.hpp"

namespace ryushi::fluid {

/// <grad C>_i of the formula above (any kind of neighbour).
template <int dim>
Vec<dim> concentration_gradient_at(const scheme::Context<dim>& ctx, Index i);

/// Shifts the fluid particles by delta x_i; returns the largest |delta x_i|. Needs
/// field::FreeSurface; uses ctx.neighbors at nearby positions.
template <int dim>
Real shift_particles(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params);

}  // namespace ryushi::fluid
