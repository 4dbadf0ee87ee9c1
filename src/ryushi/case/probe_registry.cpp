#include <fmt/format.h>

#include "ryushi/case/field_probe.hpp"
#include "ryushi/case/fluid_probes.hpp"
#include "ryushi/case/probe.hpp"
#include "ryushi/case/wall_force_probe.hpp"

namespace ryushi::cases {

Real probe_number(const io::ProbeSpec& spec, const std::string& key, Real fallback) {
  const auto it = spec.values.find(key);
  return it == spec.values.end() || it->second.empty() ? fallback : it->second.front();
}

template <int dim>
std::unique_ptr<Probe<dim>> make_probe(const io::ProbeSpec& spec, const ProbeSetup& setup) {
  if (spec.type == "field") return std::make_unique<FieldProbe<dim>>(spec, setup.body_ids, 1e-9 * setup.l0);
  if (spec.type == "pressure") return std::make_unique<PressureProbe<dim>>(spec, setup);
  if (spec.type == "surface_elevation") return std::make_unique<SurfaceElevationProbe<dim>>(spec, setup);
  if (spec.type == "surge_front") return std::make_unique<SurgeFrontProbe<dim>>(spec, setup);
  if (spec.type == "wall_force") return std::make_unique<WallForceProbe<dim>>(spec, setup);
  throw InputError(
      fmt::format("{}: probe '{}': unknown type '{}'", spec.source.where(), spec.name, spec.type));
}

template std::unique_ptr<Probe<2>> make_probe<2>(const io::ProbeSpec&, const ProbeSetup&);
template std::unique_ptr<Probe<3>> make_probe<3>(const io::ProbeSpec&, const ProbeSetup&);

}  // namespace ryushi::cases
