#pragma once
// The materials of the solid bodies: one set of elastic constants and a density per body,
// looked up through each particle's field::Body, so they follow the particles wherever the
// store moves them (no array indexed by particle is kept).
#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/structure/elastic_constants.hpp"

namespace ryushi::structure {

struct SolidMaterials {
  std::vector<ElasticConstants> constants;  ///< per body (zero for bodies that are not solid)
  std::vector<Real> density;                ///< per body, kg/m^3
  std::vector<bool> solid;                  ///< per body: of kind solid
  /// Pairs of bodies (a < b) bonded where they touch (body key bonded_to).
  std::set<std::pair<int, int>> bonded_pairs;
  /// Per body: the smallest body id of the bodies it is bonded to, directly or through others
  /// (the bodies that move as one).
  std::vector<int> group;

  /// Whether particles of bodies a and b are bonded (the same body, or a bonded pair).
  bool bonded(int a, int b) const { return a == b || bonded_pairs.count({std::min(a, b), std::max(a, b)}) > 0; }

  /// The constants of each local particle now (nullptr for particles that are not solid, and
  /// for those that have ruptured: field::Ruptured).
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
/// not "elastic"; naming `solver` when the case has no solid body; naming `bonded_to` when
/// two bonded bodies differ in their plane assumption (stress, strain).
template <int dim>
SolidMaterials solid_materials(const io::CaseSpec& spec, const std::string& solver);

}  // namespace ryushi::structure
