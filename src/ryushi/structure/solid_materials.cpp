#include "ryushi/structure/solid_materials.hpp"

#include <fmt/format.h>

#include "ryushi/core/error.hpp"
#include "ryushi/structure/solid_fields.hpp"

namespace ryushi::structure {

template <int dim>
SolidMaterials solid_materials(const io::CaseSpec& spec, const std::string& solver) {
  SolidMaterials m;
  const std::size_t n = spec.bodies.size();
  m.constants.assign(n, ElasticConstants{});
  m.density.assign(n, 0.0);
  m.solid.assign(n, false);
  bool any = false;
  for (std::size_t b = 0; b < n; ++b) {
    if (spec.bodies[b].kind != Kind::solid) continue;
    const io::MaterialSpec* mat = spec.find_material(spec.bodies[b].material);
    if (!mat || (mat->model != "elastic" && !mat->inelastic()))
      throw InputError(fmt::format("{}: body '{}': solver '{}' needs an elastic or elastic_plastic material", spec.file,
                                   spec.bodies[b].name, solver));
    m.constants[b] = elastic_constants<dim>(*mat);
    m.density[b] = mat->density;
    m.solid[b] = true;
    any = true;
  }
  if (!any)
    throw InputError(fmt::format("{}: key 'simulation.solver': '{}' needs at least one body of kind 'solid'", spec.file,
                                 solver));
  m.group.resize(n);
  for (std::size_t b = 0; b < n; ++b) m.group[b] = static_cast<int>(b);
  const auto root = [&](int b) {
    while (m.group[static_cast<std::size_t>(b)] != b) b = m.group[static_cast<std::size_t>(b)];
    return b;
  };
  for (std::size_t b = 0; b < n; ++b)
    for (const auto& name : spec.bodies[b].bonded_to) {
      const int other = spec.body_id(name);
      const auto me = static_cast<int>(b);
      const auto& p = *spec.find_material(spec.bodies[b].material);
      const auto& q = *spec.find_material(spec.bodies[static_cast<std::size_t>(other)].material);
      if (dim == 2 && p.plane != q.plane)
        throw InputError(fmt::format("{}: body '{}' (plane {}) and body '{}' (plane {}) cannot be bonded: one plane "
                                     "assumption holds for a whole structure", spec.bodies[b].bonded_to_source.where(),
                                     spec.bodies[b].name, p.plane, name, q.plane));
      m.bonded_pairs.insert({std::min(me, other), std::max(me, other)});
      const int ra = root(me), rb = root(other);
      m.group[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  for (std::size_t b = 0; b < n; ++b) m.group[b] = root(static_cast<int>(b));
  return m;
}

template <int dim>
std::vector<const ElasticConstants*> SolidMaterials::of_particles(const ParticleStore<dim>& store) const {
  const auto& kind = store.template get<ryushi::field::ParticleKind>();
  const auto& body = store.template get<ryushi::field::Body>();
  std::vector<const ElasticConstants*> out(static_cast<std::size_t>(store.local_count()), nullptr);
  const std::vector<std::uint8_t>* ruptured =
      store.template has<field::Ruptured>() ? &store.template get<field::Ruptured>() : nullptr;
  for (std::size_t k = 0; k < out.size(); ++k)
    if (kind[k] == Kind::solid && solid[static_cast<std::size_t>(body[k])] && !(ruptured && (*ruptured)[k]))
      out[k] = &constants[static_cast<std::size_t>(body[k])];
  return out;
}

template <int dim>
std::vector<Real> SolidMaterials::densities(const ParticleStore<dim>& store) const {
  const auto c = of_particles(store);
  const auto& body = store.template get<ryushi::field::Body>();
  std::vector<Real> out(c.size(), 0.0);
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k]) out[k] = density[static_cast<std::size_t>(body[k])];
  return out;
}

template <int dim>
std::set<int> SolidMaterials::bodies_present(const ParticleStore<dim>& store) const {
  const auto c = of_particles(store);
  const auto& body = store.template get<ryushi::field::Body>();
  std::set<int> out;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k]) out.insert(body[k]);
  return out;
}

template SolidMaterials solid_materials<2>(const io::CaseSpec&, const std::string&);
template SolidMaterials solid_materials<3>(const io::CaseSpec&, const std::string&);
template std::vector<const ElasticConstants*> SolidMaterials::of_particles<2>(const ParticleStore<2>&) const;
template std::vector<const ElasticConstants*> SolidMaterials::of_particles<3>(const ParticleStore<3>&) const;
template std::vector<Real> SolidMaterials::densities<2>(const ParticleStore<2>&) const;
template std::vector<Real> SolidMaterials::densities<3>(const ParticleStore<3>&) const;
template std::set<int> SolidMaterials::bodies_present<2>(const ParticleStore<2>&) const;
template std::set<int> SolidMaterials::bodies_present<3>(const ParticleStore<3>&) const;

}  // namespace ryushi::structure
