#pragma once
// Dynamic stabilization (after Tsuruta, Khayyer & Gotoh 2013, Comput. Fluids 82:158-164, "DS";
// the form below is this code's, the paper's exact coefficients were not read): a pairwise,
// momentum-conserving velocity correction applied after the pressure correction. For every
// fluid particle i and fluid or wall particle j closer than d = `dynamic_stabilization` l0,
//
//   s_ij = (d - r_ij)/dt - (u_j - u_i).e_ij,    e_ij = (x_j - x_i)/r_ij,
//   du_i = - sum_{j: r_ij < d, s_ij > 0} c_ij s_ij e_ij,   c_ij = 1/2 (j fluid), 1 (j wall),
//   u_i += du_i,   x_i += dt du_i:
//
// after it the pair separates at (d - r_ij)/dt, the speed that restores d within one step
// (pairs that already separate that fast are untouched). Fluid pairs share it equally (momentum conserved);
// walls do not move. Inactive while every pair is at least d apart (the packing at rest: the
// hexagonal lattice's spacing is 1.075 l0), so it does not change the linear stability of the
// rest state; it caps the growth of the rearranging motion once particles come closer than d
// (validation/hydrostatic/README.md). The pair loop is correct_close_pairs
// (close_pairs.hpp), shared with the collision model.
#include "ryushi/scheme/context.hpp"
#include "ryushi/fluid/fluid_params.hpp"

namespace ryushi::fluid {

/// Applies the correction at distance params.dynamic_stabilization l0 (nothing if 0); returns
/// the number of corrected (i, j) pairs counted from each fluid side. Uses ctx.neighbors (any
/// list that holds every pair closer than d).
template <int dim>
Index stabilize_pairs(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt);

}  // namespace ryushi::fluid
