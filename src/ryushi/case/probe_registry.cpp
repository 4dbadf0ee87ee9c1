#include "ryushi/case/probe_registry.hpp"

#include <fmt/format.h>

#include "ryushi/case/field_probe.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/fluid/fluid_probes.hpp"
#include "ryushi/fluid/wall_force_probe.hpp"
#include "ryushi/structure/crack_probe.hpp"

namespace ryushi::cases {

std::vector<scheme::ProbeInfo> register_builtin_probes() {
  return {field_probe_info(), fluid::pressure_probe_info(), fluid::surface_elevation_probe_info(),
          fluid::surge_front_probe_info(), fluid::wall_force_probe_info(), structure::crack_length_probe_info()};
}

template <int dim>
std::unique_ptr<scheme::Probe<dim>> make_probe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup,
                                               const Registry& registry) {
  const scheme::ProbeInfo* p = registry.find_probe(spec.type);
  if (!p) throw InputError(fmt::format("{}: probe '{}': unknown type '{}'", spec.source.where(), spec.name, spec.type));
  if constexpr (dim == 2) return p->make_2d(spec, setup);
  else return p->make_3d(spec, setup);
}

template std::unique_ptr<scheme::Probe<2>> make_probe<2>(const io::ProbeSpec&, const scheme::ProbeSetup&, const Registry&);
template std::unique_ptr<scheme::Probe<3>> make_probe<3>(const io::ProbeSpec&, const scheme::ProbeSetup&, const Registry&);

}  // namespace ryushi::cases
