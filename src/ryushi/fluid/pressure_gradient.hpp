#pragma once
// Pressure gradient in the minimum-pressure form (Koshizuka, Nobe & Oka 1998; references.md
// 11.1) and the correction of the fluid particles' velocities and positions:
//
//   <grad P>_i = d/n0 * sum_{j fluid or wall} (P_j - P^_i) (x_j - x_i)/r_ij^2 w(r_ij),
//   P^_i = min_{j in N(i) u {i}, fluid or wall} P_j                 at re_gradient,
//   u'_i = -dt/rho <grad P>_i,    u_i = u*_i + u'_i,    x_i = x*_i + dt u'_i.
//
// Every pair force is repulsive (P_j - P^_i >= 0). Exact for a linear P at an interior
// particle of the lattice (the P^_i term sums the odd moment, which vanishes).
#include "ryushi/case/context.hpp"
#include "ryushi/fluid/fluid_params.hpp"

namespace ryushi::fluid {

/// <grad P>_i of the minimum form at fluid particle i (reads field::Pressure).
template <int dim>
Vec<dim> pressure_gradient_at(const cases::Context<dim>& ctx, Index i);

/// Applies the correction to the fluid particles.
template <int dim>
void correct(cases::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt);

}  // namespace ryushi::fluid
