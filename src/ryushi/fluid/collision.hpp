#pragma once
// Collision model of MPS (references.md 11.1, "as commonly implemented"): after the
// prediction, a fluid particle i and a neighbour j closer than alpha_c l0 that approach each
// other, v_n = (u_i - u_j).n_ij > 0 with n_ij = (x_j - x_i)/r_ij, lose their relative normal
// velocity up to the restitution e:
//
//   fluid j (equal masses):   u_i -= (1 + e)/2 v_n n_ij
//   wall j (immovable):       u_i -= (1 + e)   v_n n_ij
//
// and the position follows the velocity change, x_i += dt (u_i,new - u_i). For a single pair of
// fluid particles this conserves momentum and leaves the relative normal velocity -e v_n.
// Every particle sums its own corrections over its pairs from the velocities before the
// stage (each particle writes only to itself). Dummies do not collide (they sit behind walls).
// The pair loop is correct_close_pairs (close_pairs.hpp), shared with the dynamic stabilization.
#include "ryushi/scheme/context.hpp"
#include "ryushi/fluid/fluid_params.hpp"

namespace ryushi::fluid {

/// Applies the model to the fluid particles; returns the number of colliding pairs seen from
/// fluid particles (a fluid-fluid pair counts twice). Uses ctx.neighbors at any nearby positions.
template <int dim>
Index collide(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt);

}  // namespace ryushi::fluid
