#pragma once
// Bond field tags: per-bond quantities of a BondList, named like particle field tags
// (core/fields.hpp). Bond fields must not depend on the orientation of the bond (i, j): a
// particle permutation may swap which end is i.
//
// A new bond field is a new tag here (or beside the material that owns it):
//   struct Damage : field::ScalarField<Real> { static constexpr std::string_view label = "damage"; };
#include <cstdint>
#include <string_view>

#include "ryushi/core/fields.hpp"

namespace ryushi::neighbors::bond_field {

// --- fields every bond list has ------------------------------------------------------------
/// |x_j - x_i| in the reference configuration.
struct ReferenceLength : field::ScalarField<Real> {
  static constexpr std::string_view label = "reference_length";
};
/// 1 once the bond is broken (it stays in the list, flagged), 0 otherwise.
struct Broken : field::ScalarField<std::uint8_t> {
  static constexpr std::string_view label = "broken";
};

// --- common optional fields -----------------------------------------------------------------
/// 1 once the spring has yielded (elastic-plastic: very small E), 0 otherwise.
struct Yielded : field::ScalarField<std::uint8_t> {
  static constexpr std::string_view label = "yielded";
};
/// Plastic / viscoplastic pair strain eps_vp,ij, equation (16).
struct PlasticStrain : field::ScalarField<Real> {
  static constexpr std::string_view label = "plastic_strain";
};

}  // namespace ryushi::neighbors::bond_field
