#pragma once
// The probe of a [probes.NAME] table, by its type: "field" (field_probe.hpp), "pressure",
// "surface_elevation", "surge_front" (fluid/fluid_probes.hpp), "wall_force"
// (fluid/wall_force_probe.hpp).
#include <memory>

#include "ryushi/scheme/probe.hpp"

namespace ryushi::cases {

/// The probe of spec.type; InputError naming the probe for invalid keys (a non-positive
/// radius, a zero direction, ...). Key presence and vector lengths are checked by the reader.
template <int dim>
std::unique_ptr<scheme::Probe<dim>> make_probe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup);

}  // namespace ryushi::cases
