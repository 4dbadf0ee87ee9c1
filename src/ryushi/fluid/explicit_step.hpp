#pragma once
// Explicit part of the semi-implicit MPS step (Koshizuka & Oka 1996): viscosity and gravity,
// then the prediction of velocities and positions of the fluid particles,
//
//   u*_i = u_i + dt (nu <lap u>_i + g),     x*_i = x_i + dt u*_i,
//
// with the fluid-form Laplacian at re_laplacian (operators/laplacian.hpp),
//   <lap u>_i = 2d/(lambda0 n0) * sum_{j fluid or wall} (u_j - u_i) w(r_ij),
// wall particles entering with their own velocity (no slip); dummies do not enter.
// Only fluid particles change.
#include "ryushi/scheme/context.hpp"
#include "ryushi/fluid/fluid_params.hpp"

namespace ryushi::fluid {

/// Needs field::Velocity. Uses ctx.neighbors (built at the current positions).
template <int dim>
void predict(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt);

}  // namespace ryushi::fluid
