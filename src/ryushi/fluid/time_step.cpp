#include "ryushi/fluid/time_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"

namespace ryushi::fluid {

template <int dim>
Real max_fluid_speed(const ParticleStore<dim>& particles) {
  const auto& kind = particles.template get<field::ParticleKind>();
  const auto& u = particles.template get<field::Velocity>();
  return parallel_max(particles.local_count(), Real{0}, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    return kind[k] == Kind::fluid ? u[k].norm() : Real{0};
  });
}

template <int dim>
Real time_step(const ParticleStore<dim>& particles, const MpsFluidParams<dim>& params, Real l0, Real time,
               Real wall_speed) {
  Real dt = params.fixed_time_step;
  if (!(dt > 0)) {
    dt = std::numeric_limits<Real>::infinity();
    const Real speed = std::max({max_fluid_speed(particles), wall_speed, std::sqrt(params.gravity.norm() * l0)});
    if (speed > 0) dt = params.courant * l0 / speed;
    if (params.viscosity > 0) dt = std::min(dt, params.diffusion_number * l0 * l0 / params.viscosity);
    if (!std::isfinite(dt))
      throw DomainError(fmt::format("solver 'mps_fluid': no time-step limit applies at t = {} s (fluid at rest, "
                                    "no gravity, no viscosity): set simulation.time_step", time));
  }
  // Land on end_time without a sliver of a last step (the source scales with 1/dt^2). A
  // remainder within round-off of dt (time summed over many fixed steps) is one step, not two
  // halves: a halved step kicks water at rest (validation/hydrostatic/README.md).
  const Real remaining = params.end_time - time;
  if (remaining > 0 && remaining < 2 * dt) dt = remaining <= dt * (1 + 1e-9) ? remaining : remaining / 2;
  return dt;
}

template Real max_fluid_speed<2>(const ParticleStore<2>&);
template Real max_fluid_speed<3>(const ParticleStore<3>&);
template Real time_step<2>(const ParticleStore<2>&, const MpsFluidParams<2>&, Real, Real, Real);
template Real time_step<3>(const ParticleStore<3>&, const MpsFluidParams<3>&, Real, Real, Real);

}  // namespace ryushi::fluid
