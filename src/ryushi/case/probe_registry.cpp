#include "ryushi/case/probe_registry.hpp"

#include <fmt/format.h>

#include "ryushi/case/field_probe.hpp"
#include "ryushi/fluid/fluid_probes.hpp"
#include "ryushi/fluid/wall_force_probe.hpp"

namespace ryushi::cases {

template <int dim>
std::unique_ptr<scheme::Probe<dim>> make_probe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup) {
  if (spec.type == "field") return std::make_unique<FieldProbe<dim>>(spec, setup.body_ids, 1e-9 * setup.l0);
  if (spec.type == "pressure") return std::make_unique<fluid::PressureProbe<dim>>(spec, setup);
  if (spec.type == "surface_elevation") return std::make_unique<fluid::SurfaceElevationProbe<dim>>(spec, setup);
  if (spec.type == "surge_front") return std::make_unique<fluid::SurgeFrontProbe<dim>>(spec, setup);
  if (spec.type == "wall_force") return std::make_unique<fluid::WallForceProbe<dim>>(spec, setup);
  throw InputError(
      fmt::format("{}: probe '{}': unknown type '{}'", spec.source.where(), spec.name, spec.type));
}

template std::unique_ptr<scheme::Probe<2>> make_probe<2>(const io::ProbeSpec&, const scheme::ProbeSetup&);
template std::unique_ptr<scheme::Probe<3>> make_probe<3>(const io::ProbeSpec&, const scheme::ProbeSetup&);

}  // namespace ryushi::cases
