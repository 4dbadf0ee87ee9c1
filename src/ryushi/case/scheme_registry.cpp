#include "ryushi/case/scheme_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "ryushi/case/registry.hpp"
#include "ryushi/case/scheme_particles_only.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/fluid/mps_fluid_scheme.hpp"
#include "ryushi/fsi/fluid_solid_coupling.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::cases {

std::vector<scheme::SchemeInfo> register_builtin_schemes() {
  return {particles_only_scheme_info(), structure::static_solid_scheme_info(), fluid::mps_fluid_scheme_info()};
}

std::vector<scheme::CouplingInfo> register_builtin_couplings() { return {fsi::fluid_solid_coupling_info()}; }

template <int dim>
SchemeSet<dim> make_schemes(const io::CaseSpec& spec, const Registry& registry) {
  SchemeSet<dim> set;
  for (const auto& name : spec.simulation.solvers) {
    const scheme::SchemeInfo* s = registry.find_scheme(name);
    if (!s)
      throw InputError(fmt::format("{}: key 'simulation.solver': unknown solver '{}' (known: {})", spec.file, name,
                                   fmt::join(registry.scheme_names(), ", ")));
    if constexpr (dim == 2) set.schemes.push_back(s->make_2d(spec));
    else set.schemes.push_back(s->make_3d(spec));
    set.names.push_back(name);
  }
  if (!spec.coupling.empty()) {
    const scheme::CouplingInfo* c = registry.find_coupling(spec.coupling);
    if (!c) throw InputError(fmt::format("{}: unknown coupling '{}'", spec.file, spec.coupling));
    if constexpr (dim == 2) set.couplings.push_back(c->make_2d(spec));
    else set.couplings.push_back(c->make_3d(spec));
  } else if (set.schemes.size() > 1) {
    throw InputError(fmt::format("{}: key 'simulation.solver': no coupling joins {}", spec.file, spec.solver_label()));
  }
  return set;
}

template SchemeSet<2> make_schemes<2>(const io::CaseSpec&, const Registry&);
template SchemeSet<3> make_schemes<3>(const io::CaseSpec&, const Registry&);

}  // namespace ryushi::cases
