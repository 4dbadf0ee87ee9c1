#include <fmt/format.h>
#include <fmt/ranges.h>

#include "ryushi/case/scheme_particles_only.hpp"
#include "ryushi/case/scheme_registry.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/fluid/mps_fluid_scheme.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::cases {
namespace {

template <int dim>
std::map<std::string, SchemeFactory<dim>> register_builtin_schemes() {
  std::map<std::string, SchemeFactory<dim>> r;
  r["none"] = [](const io::CaseSpec& s) { return std::make_unique<ParticlesOnlyScheme<dim>>(s); };
  r["mps_fluid"] = [](const io::CaseSpec& s) { return std::make_unique<fluid::MpsFluidScheme<dim>>(s); };
  r["static_solid"] = [](const io::CaseSpec& s) { return std::make_unique<structure::StaticSolidScheme<dim>>(s); };
  return r;
}

template <int dim>
const std::map<std::string, SchemeFactory<dim>>& registry() {
  static const auto r = register_builtin_schemes<dim>();
  return r;
}

}  // namespace

std::vector<std::string> scheme_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry<2>()) names.push_back(name);
  return names;
}

template <int dim>
std::unique_ptr<scheme::TimeScheme<dim>> make_scheme(const io::CaseSpec& spec) {
  const auto& r = registry<dim>();
  auto it = r.find(spec.simulation.solver);
  if (it == r.end())
    throw InputError(fmt::format("{}: key 'simulation.solver': unknown solver '{}' (known: {})",
                                 spec.file, spec.simulation.solver, fmt::join(scheme_names(), ", ")));
  return it->second(spec);
}

template std::unique_ptr<scheme::TimeScheme<2>> make_scheme<2>(const io::CaseSpec&);
template std::unique_ptr<scheme::TimeScheme<3>> make_scheme<3>(const io::CaseSpec&);

}  // namespace ryushi::cases
