#pragma once
// Fluid that leaves the domain (simulation.outside_domain = "remove_fluid"): splash thrown out
// of an open tank is deleted instead of stopping the run. Fluid particles outside the domain
// box are excluded from the neighbour lists at once (no neighbours, nobody's neighbour) and
// removed at the start of the next step, where no particle index is held; any other kind
// outside, or a non-finite coordinate, is still a DomainError (scheme/context.hpp).
#include "ryushi/scheme/context.hpp"

namespace ryushi::fluid {

/// Let fluid particles leave the domain of `ctx`.
template <int dim>
void let_fluid_leave_domain(scheme::Context<dim>& ctx);

/// Deletes the local fluid particles outside the domain (ctx.reorder); returns how many. None
/// unless let_fluid_leave_domain was called. Indices change, so call it where no particle
/// index outlives it (at the start of a step). The halo must be empty.
template <int dim>
Index remove_fluid_outside_domain(scheme::Context<dim>& ctx);

}  // namespace ryushi::fluid
