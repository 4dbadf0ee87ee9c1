#pragma once
// Time-step limit of the semi-implicit MPS fluid:
//
//   dt <= min( C l0 / max(u_max, u_wall),   G sqrt(l0 / |g|),   D l0^2 / nu )
//
// with the Courant number C (`courant`, default 0.2), the gravity number G (`gravity_number`,
// default 0.05), the diffusion number D (`diffusion_number`, default 0.2) of the explicit
// viscosity, u_max the largest fluid speed and u_wall the largest speed of the moving walls
// (wall_motion.hpp: a bound over the whole motion, A omega for the periodic laws, so a wall
// never crosses more than C l0 a step). The gravity limit holds where the flow is slow (water
// at rest): a particle that gravity alone accelerates for a step from rest covers G^2 l0 / 2,
// which the pressure solve must then take back. The run takes simulation.time_step instead
// when it is given, and lands on end_time (scheme/time_step.hpp).
#include <utility>

#include "ryushi/fluid/fluid_params.hpp"
#include "ryushi/scheme/context.hpp"

namespace ryushi::fluid {

/// Largest speed |u_i| of the fluid particles (needs field::Velocity).
template <int dim>
Real max_fluid_speed(const ParticleStore<dim>& particles);

/// The term of the limit that is the smallest.
enum class StepLimit { none, courant, gravity, diffusion };

/// The limit above at the largest speed `speed` (fluid or wall), and which term sets it;
/// +infinity (none) when no term applies (no speed, no gravity, no viscosity).
template <int dim>
std::pair<Real, StepLimit> time_step_limit(const MpsFluidParams<dim>& params, Real l0, Real speed);

/// The limit at the particles' largest speed and the walls' speed.
template <int dim>
Real stable_time_step(const ParticleStore<dim>& particles, const MpsFluidParams<dim>& params, Real l0,
                      Real wall_speed = 0);

/// The step the fluid takes alone at `time` (its settled start): scheme::next_time_step of the
/// limit, the fixed step and end_time of params (DomainError if nothing limits it).
template <int dim>
Real time_step(const ParticleStore<dim>& particles, const MpsFluidParams<dim>& params, Real l0, Real time,
               Real wall_speed = 0);

}  // namespace ryushi::fluid
