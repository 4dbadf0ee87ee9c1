#pragma once
// The time step of a run, decided in one place: simulation.time_step when it is given, else
// the smallest of the limits its transient schemes report (TimeScheme::stable_time_step), and
// either way shortened to land on end_time without a sliver of a last step.
#include <string_view>

#include "ryushi/core/types.hpp"

namespace ryushi::scheme {

/// The step from `time`: `fixed` if > 0, else `limit`; then, when end_time - time < 2 dt, the
/// remainder in one step (if within round-off of dt) or two halves. DomainError naming
/// `solvers` when neither a fixed step nor a finite limit is given.
Real next_time_step(Real limit, Real fixed, Real time, Real end_time, std::string_view solvers);

}  // namespace ryushi::scheme
