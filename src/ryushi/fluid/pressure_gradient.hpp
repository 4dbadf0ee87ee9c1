#pragma once
// Pressure gradient and the correction of the fluid particles' velocities and positions
// (references.md 11.1), in one of two forms (MpsFluidParams::pressure_gradient):
//
//   "minimum" (Koshizuka, Nobe & Oka 1998; the default):
//     <grad P>_i = d/n0 * sum_{j fluid or wall} (P_j - P^_i) (x_j - x_i)/r_ij^2 w(r_ij),
//     P^_i = min_{j in N(i) u {i}, fluid or wall} P_j                 at re_gradient;
//     every pair force is repulsive (P_j - P^_i >= 0); exact for a linear P at an interior
//     particle of the lattice (the P^_i term sums the odd moment, which vanishes).
//   "corrected" (Khayyer & Gotoh 2011, gradient correction):
//     <grad P>_i = C_i sum_j (P_j - P_i) (x_j - x_i)/r_ij^2 w(r_ij),
//     C_i = ( sum_j w(r_ij) (x_j - x_i)(x_j - x_i)^T / r_ij^2 )^-1,
//     exact for a linear P wherever C_i exists (one-sided surface neighbourhoods included);
//     the uncorrected sum d/n0 sum_j ... where d/n0 * det(C_i^-1) < 0.1 (too few neighbours).
//   "symmetric" (the pair form of SPH, Monaghan 1992, in MPS weights):
//     <grad P>_i = d/n0 * sum_{j fluid, wall or dummy} (P_i + P_j) (x_j - x_i)/r_ij^2 w(r_ij),
//     a dummy j (no pressure of its own) taking P_j = P_i. Exact for a linear P at an interior
//     particle of a lattice (the 2 P_i term sums the odd moment, which vanishes there); the
//     fluid-fluid pair forces are equal and opposite (momentum conserved); with P clamped
//     >= 0 every pair is repulsive. Off the lattice the 2 P_i sum pushes a particle toward
//     the middle of its neighbours: the tangential stiffness the minimum form lacks, which
//     keeps a hexagonal packing at rest (validation/hydrostatic/README.md, sixth slice).
//   "minimum_corrected": C_i applied to the minimum form (P_j - P^_i);
//   "surface_corrected": that at free-surface particles (field::FreeSurface), "minimum" elsewhere.
//
//   u'_i = -dt/rho <grad P>_i,    u_i = u*_i + u'_i,    x_i = x*_i + dt u'_i.
//
// Hydrostatic stability (validation/hydrostatic/README.md): no form keeps a square lattice
// under gravity at rest (the minimum form's rows slide, the corrected one's pressure decouples
// in a checkerboard, the symmetric one pushes the square rows into a staggered packing); the
// symmetric form on a hexagonal packing does.
#include "ryushi/case/context.hpp"
#include "ryushi/fluid/fluid_params.hpp"

namespace ryushi::fluid {

/// <grad P>_i of the "minimum" form at fluid particle i (reads field::Pressure).
template <int dim>
Vec<dim> pressure_gradient_at(const cases::Context<dim>& ctx, Index i);

/// <grad P>_i of the "symmetric" form at fluid particle i (reads field::Pressure).
template <int dim>
Vec<dim> symmetric_pressure_gradient_at(const cases::Context<dim>& ctx, Index i);

/// <grad P>_i of the "corrected" form at fluid particle i (reads field::Pressure).
template <int dim>
Vec<dim> corrected_pressure_gradient_at(const cases::Context<dim>& ctx, Index i);

/// Applies the correction to the fluid particles, in the form params.pressure_gradient.
template <int dim>
void correct(cases::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt);

}  // namespace ryushi::fluid
