#pragma once
// Fracture of creep-damaged solids (the criterion, docs/case-format.md `critical_damage`):
// a particle whose damage reaches critical_damage has ruptured and keeps no bond (a bond breaks
// when the larger damage of its two particles reaches the critical value; element deletion in
// FE terms). Bonds are never made across an initial crack (geometry::Crack). What is left of a
// body falls apart into the connected parts of its bonds: a part its prescribed displacements
// do not hold against rigid motion breaks loose; where it carries no load it leaves the system
// (its particles frozen, field::Ruptured = 2), where it does the body has separated under load:
// the rupture of the specimen.
#include <stdexcept>
#include <string>
#include <vector>

#include "ryushi/neighbors/bond_list.hpp"
#include "ryushi/structure/solid_boundary.hpp"

namespace ryushi::structure {

/// A connected part of the bonds that its prescribed displacements do not hold.
struct LooseFragment {
  std::vector<Index> particles;
  bool loaded = false;              ///< a traction or body force acts on one of its particles
  std::vector<std::string> free;    ///< its free rigid motions, in words (rigid_modes.hpp)
};

/// The parts of the bond graph over the particles with `in_system` that are not held.
template <int dim>
std::vector<LooseFragment> loose_fragments(const neighbors::BondList<dim>& bonds, const std::vector<bool>& in_system,
                                           std::span<const Vec<dim>> x, const SolidLoads<dim>& loads);

/// Thrown by the solid's build when a loaded part breaks loose: the body has separated.
struct Separation : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace ryushi::structure
