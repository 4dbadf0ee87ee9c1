#pragma once
// The materials of the solid bodies: one set of elastic constants and a density per body,
// looked up through each particle's field::Body, so they follow the particles wherever the
// store moves them (no array indexed by particle is kept).
#include <set>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/structure/elastic_constants.hpp"

namespace ryushi::structure {

struct SolidMaterials {
  std::vector<ElasticConstants> constants;  ///< per body (zero for bodies that are not solid)
  std::vector<Real> density;                ///< per body, kg/m^3
  std::vector<bool> solid;                  ///< per body: of kind solid

  /// The constants of each local particle now (nullptr for particles that are not solid).
  template <int dim>
  std::vector<const ElasticConstants*> of_particles(const ParticleStore<dim>& store) const;
  /// The density of each local particle now (0 for particles that are not solid).
  template <int dim>
  std::vector<Real> densities(const ParticleStore<dim>& store) const;
  /// The ids of the solid bodies that have particles.
  template <int dim>
  std::set<int> bodies_present(const ParticleStore<dim>& store) const;
};

/// Whether each particle of `material` (SolidMaterials::of_particles) is solid: an unknown of
/// the system.
inline std::vector<bool> in_system(const std::vector<const ElasticConstants*>& material) {
  std::vector<bool> out(material.size());
  for (std::size_t k = 0; k < material.size(); ++k) out[k] = material[k] != nullptr;
  return out;
}

/// The materials of the case's solid bodies. InputError naming the body when its material is
/// not "elastic"; naming `solver` when the case has no solid body.
template <int dim>
SolidMaterials solid_materials(const io::CaseSpec& spec, const std::string& solver);

}  // namespace ryushi::structure
