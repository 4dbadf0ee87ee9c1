#pragma once
// Which particles carry a pressure: the fluid's view of everything in the store. A carrier
// takes part in the pressure Poisson equation and in every sum of the step that reads a
// pressure or a neighbour's velocity (viscosity, the mixed source's divergence, the pressure
// gradient, collisions); the others only count toward the number density.
//
//   fluid, wall   always (a tank's wall layers);
//   dummy         never (behind the walls);
//   solid         where a fluid particle is closer than `reach` (MpsFluidParams::solid_wall_reach,
//                 2.5 l0): the solid's face toward the water acts as a tank's two wall layers,
//                 its deeper and its dry particles as dummies (a dry face as a wall would be a
//                 free surface, P = 0, pulling down the pressure of a thin wall's wet face);
//   thin_wall     never (a later issue: both faces).
// Kept in field::PressureCarrier (it moves with the particles); the solid part is marked anew
// after every neighbour search, the rest never changes.
#include "ryushi/core/fields.hpp"
#include "ryushi/scheme/context.hpp"

namespace ryushi::field {
/// 1 for the particles that carry a pressure (fluid/pressure_carriers.hpp), 0 for the others.
struct PressureCarrier : ScalarField<std::uint8_t> { static constexpr std::string_view label = "pressure_carrier"; };
}  // namespace ryushi::field

namespace ryushi::fluid {

/// Adds field::PressureCarrier if absent and sets it for every local particle (the solid ones
/// from ctx.neighbors, which must be current and reach `reach`, m); returns the number of
/// solid carriers.
template <int dim>
Index mark_pressure_carriers(scheme::Context<dim>& ctx, Real reach);

/// Whether particle k carries a pressure, for readers outside the step (probes): the field
/// where the fluid has marked it, else by kind (fluid, wall).
template <int dim>
bool carries_pressure(const ParticleStore<dim>& store, std::size_t k) {
  if (store.template has<field::PressureCarrier>()) return store.template get<field::PressureCarrier>()[k] != 0;
  const Kind kind = store.template get<field::ParticleKind>()[k];
  return kind == Kind::fluid || kind == Kind::wall;
}

/// The carrier flags of the store; Error naming the field when mark_pressure_carriers has not
/// been called.
template <int dim>
const std::vector<std::uint8_t>& pressure_carriers(const ParticleStore<dim>& store) {
  return store.template get<field::PressureCarrier>();
}

}  // namespace ryushi::fluid
