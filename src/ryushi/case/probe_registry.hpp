#pragma once
// The built-in probe types (one line each in register_builtin_probes), and the factory that
// builds the probe of a [probes.NAME] table.
#include <memory>
#include <vector>

#include "ryushi/scheme/scheme_info.hpp"

namespace ryushi::cases {

struct Registry;

/// "field" (field_probe.hpp), "pressure", "surface_elevation", "surge_front"
/// (fluid/fluid_probes.hpp), "wall_force" (fluid/wall_force_probe.hpp), "crack_length"
/// (structure/crack_probe.hpp).
std::vector<scheme::ProbeInfo> register_builtin_probes();

/// The probe of spec.type; InputError naming the probe for invalid keys (a non-positive
/// radius, a zero direction, ...) or an unknown type. Key presence and vector lengths are
/// checked by the reader.
template <int dim>
std::unique_ptr<scheme::Probe<dim>> make_probe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup,
                                               const Registry& registry);

}  // namespace ryushi::cases
