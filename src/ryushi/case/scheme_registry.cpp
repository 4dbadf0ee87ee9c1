#include "ryushi/case/scheme_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "ryushi/case/registry.hpp"
#include "ryushi/case/scheme_particles_only.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/fluid/mps_fluid_scheme.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::cases {

std::vector<scheme::SchemeInfo> register_builtin_schemes() {
  return {particles_only_scheme_info(), structure::static_solid_scheme_info(), fluid::mps_fluid_scheme_info()};
}

template <int dim>
std::unique_ptr<scheme::TimeScheme<dim>> make_scheme(const io::CaseSpec& spec, const Registry& registry) {
  const auto& solvers = spec.simulation.solvers;
  if (solvers.size() != 1)
    throw InputError(fmt::format("{}: key 'simulation.solver': one solver per run (got '{}')", spec.file,
                                 spec.solver_label()));
  const scheme::SchemeInfo* s = registry.find_scheme(solvers.front());
  if (!s)
    throw InputError(fmt::format("{}: key 'simulation.solver': unknown solver '{}' (known: {})", spec.file,
                                 solvers.front(), fmt::join(registry.scheme_names(), ", ")));
  if constexpr (dim == 2) return s->make_2d(spec);
  else return s->make_3d(spec);
}

template std::unique_ptr<scheme::TimeScheme<2>> make_scheme<2>(const io::CaseSpec&, const Registry&);
template std::unique_ptr<scheme::TimeScheme<3>> make_scheme<3>(const io::CaseSpec&, const Registry&);

}  // namespace ryushi::cases
