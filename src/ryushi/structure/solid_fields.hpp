#pragma once
// Particle fields recovered from a static solid solution (solid_recovery.hpp): strain and
// stress components (one field per component, as ParaView reads them), the von Mises
// equivalent stress and the deformed position x + u. Displacement, Rotation and Divergence are
// the core tags (core/fields.hpp).
#include "ryushi/core/fields.hpp"

namespace ryushi::structure::field {

using ryushi::field::ScalarField;
using ryushi::field::VectorField;

struct StrainXX : ScalarField<Real> { static constexpr std::string_view label = "strain_xx"; };
struct StrainYY : ScalarField<Real> { static constexpr std::string_view label = "strain_yy"; };
struct StrainZZ : ScalarField<Real> { static constexpr std::string_view label = "strain_zz"; };
struct StrainXY : ScalarField<Real> { static constexpr std::string_view label = "strain_xy"; };
struct StrainYZ : ScalarField<Real> { static constexpr std::string_view label = "strain_yz"; };
struct StrainXZ : ScalarField<Real> { static constexpr std::string_view label = "strain_xz"; };
struct StressXX : ScalarField<Real> { static constexpr std::string_view label = "stress_xx"; };
struct StressYY : ScalarField<Real> { static constexpr std::string_view label = "stress_yy"; };
/// Plane strain: nu (s_xx + s_yy); plane stress: 0.
struct StressZZ : ScalarField<Real> { static constexpr std::string_view label = "stress_zz"; };
struct StressXY : ScalarField<Real> { static constexpr std::string_view label = "stress_xy"; };
struct StressYZ : ScalarField<Real> { static constexpr std::string_view label = "stress_yz"; };
struct StressXZ : ScalarField<Real> { static constexpr std::string_view label = "stress_xz"; };
/// sqrt(((s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2)/2), Pa.
struct VonMises : ScalarField<Real> { static constexpr std::string_view label = "von_mises"; };
// The state of an elastic-plastic particle (inelastic_solid.hpp), kept between load steps.
struct PlasticStrainXX : ScalarField<Real> { static constexpr std::string_view label = "plastic_strain_xx"; };
struct PlasticStrainYY : ScalarField<Real> { static constexpr std::string_view label = "plastic_strain_yy"; };
struct PlasticStrainZZ : ScalarField<Real> { static constexpr std::string_view label = "plastic_strain_zz"; };
struct PlasticStrainXY : ScalarField<Real> { static constexpr std::string_view label = "plastic_strain_xy"; };
struct PlasticStrainYZ : ScalarField<Real> { static constexpr std::string_view label = "plastic_strain_yz"; };
struct PlasticStrainXZ : ScalarField<Real> { static constexpr std::string_view label = "plastic_strain_xz"; };
/// alpha = the integral of sqrt(2/3 d eps_p : d eps_p), -.
struct EquivalentPlasticStrain : ScalarField<Real> {
  static constexpr std::string_view label = "equivalent_plastic_strain";
};
/// w of Kachanov-Rabotnov's creep damage, in [0, 1]; at critical_damage the particle has ruptured.
struct Damage : ScalarField<Real> { static constexpr std::string_view label = "damage"; };
/// 1 where the particle has ruptured (its damage reached critical_damage), 2 where it broke
/// loose with a fragment that carries no load: out of the system, no bond; 0 elsewhere.
struct Ruptured : ScalarField<std::uint8_t> { static constexpr std::string_view label = "ruptured"; };
/// 1 where the particle yielded in the last load step (its stress on the yield surface; creep:
/// where it crept).
struct Yielded : ScalarField<std::uint8_t> { static constexpr std::string_view label = "yielded"; };

/// The position the solid's bonds and system were built at (its reference configuration), m.
struct ReferencePosition : VectorField { static constexpr std::string_view label = "reference_position"; };
/// x + u, m.
struct DeformedPosition : VectorField { static constexpr std::string_view label = "deformed_position"; };

}  // namespace ryushi::structure::field
