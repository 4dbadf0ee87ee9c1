#include "ryushi/scheme/time_step.hpp"

#include <fmt/format.h>

#include <cmath>

#include "ryushi/core/error.hpp"

namespace ryushi::scheme {

Real next_time_step(Real limit, Real fixed, Real time, Real end_time, std::string_view solvers) {
  Real dt = fixed > 0 ? fixed : limit;
  if (!std::isfinite(dt))
    throw DomainError(fmt::format("solver '{}': no time-step limit applies at t = {} s (nothing moves, no gravity, "
                                  "no viscosity): set simulation.time_step", solvers, time));
  // Land on end_time without a sliver of a last step (the fluid's pressure source scales with
  // 1/dt^2). A remainder within round-off of dt (time summed over many fixed steps) is one
  // step, not two halves: a halved step kicks water at rest (validation/hydrostatic/README.md).
  const Real remaining = end_time - time;
  if (remaining > 0 && remaining < 2 * dt) dt = remaining <= dt * (1 + 1e-9) ? remaining : remaining / 2;
  return dt;
}

}  // namespace ryushi::scheme
