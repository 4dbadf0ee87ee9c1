#pragma once
// Guard against silently wrong results: find the first NaN or infinity in any floating-point
// field of a store and report the field, the particle index, its id and its position.
#include <string>

#include "ryushi/core/particle_store.hpp"

namespace ryushi {

/// Throws NumericalError naming the field and particle if a float field holds a NaN/inf
/// among the local particles. `when` is added to the message ("after step 120").
template <int dim>
void check_finite(const ParticleStore<dim>& particles, const std::string& when);

}  // namespace ryushi
