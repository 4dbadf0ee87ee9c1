#include "ryushi/fluid/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ryushi/core/parallel.hpp"
#include "ryushi/scheme/time_step.hpp"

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
std::pair<Real, StepLimit> time_step_limit(const MpsFluidParams<dim>& params, Real l0, Real speed) {
  std::pair<Real, StepLimit> limit{std::numeric_limits<Real>::infinity(), StepLimit::none};
  const auto take = [&](Real dt, StepLimit by) {
    if (dt < limit.first) limit = {dt, by};
  };
  if (speed > 0) take(params.courant * l0 / speed, StepLimit::courant);
  const Real g = params.gravity.norm();
  if (g > 0) take(params.gravity_number * std::sqrt(l0 / g), StepLimit::gravity);
  if (params.viscosity > 0) take(params.diffusion_number * l0 * l0 / params.viscosity, StepLimit::diffusion);
  return limit;
}

template <int dim>
Real stable_time_step(const ParticleStore<dim>& particles, const MpsFluidParams<dim>& params, Real l0,
                      Real wall_speed) {
  return time_step_limit<dim>(params, l0, std::max(max_fluid_speed(particles), wall_speed)).first;
}

template <int dim>
Real time_step(const ParticleStore<dim>& particles, const MpsFluidParams<dim>& params, Real l0, Real time,
               Real wall_speed) {
  // (The limit is not needed under a fixed step: the largest speed is a pass over the particles.)
  const Real limit = params.fixed_time_step > 0 ? params.fixed_time_step
                                                : stable_time_step<dim>(particles, params, l0, wall_speed);
  return scheme::next_time_step(limit, params.fixed_time_step, time, params.end_time, "mps_fluid");
}

template Real max_fluid_speed<2>(const ParticleStore<2>&);
template Real max_fluid_speed<3>(const ParticleStore<3>&);
template std::pair<Real, StepLimit> time_step_limit<2>(const MpsFluidParams<2>&, Real, Real);
template std::pair<Real, StepLimit> time_step_limit<3>(const MpsFluidParams<3>&, Real, Real);
template Real stable_time_step<2>(const ParticleStore<2>&, const MpsFluidParams<2>&, Real, Real);
template Real stable_time_step<3>(const ParticleStore<3>&, const MpsFluidParams<3>&, Real, Real);
template Real time_step<2>(const ParticleStore<2>&, const MpsFluidParams<2>&, Real, Real, Real);
template Real time_step<3>(const ParticleStore<3>&, const MpsFluidParams<3>&, Real, Real, Real);

}  // namespace ryushi::fluid
