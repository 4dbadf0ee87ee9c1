#pragma once
// Field tags. A tag names one per-particle quantity: its value type in `dim` dimensions and
// the label used for I/O (VTU array names, probe fields). Code refers to fields only by tag.
//
// A new field is a new tag here (or beside the physics that owns it):
//   struct Temperature : ScalarField<Real> { static constexpr std::string_view label = "temperature"; };
#include <cstdint>
#include <string_view>

#include "ryushi/core/kind.hpp"
#include "ryushi/core/types.hpp"

namespace ryushi::field {

/// Base of tags whose value is the same type in every dimension.
template <class T>
struct ScalarField {
  template <int dim>
  using type = T;
};

/// Base of tags whose value is a `dim`-vector.
struct VectorField {
  template <int dim>
  using type = Vec<dim>;
};

/// Base of tags whose value is a rotation: a scalar in 2D, a vector in 3D (R = curl u).
struct RotationField {
  template <int dim>
  using type = std::conditional_t<dim == 2, Real, Vec<3>>;
};

// --- fields every store has -------------------------------------------------------------
struct Position : VectorField { static constexpr std::string_view label = "position"; };
struct ParticleKind : ScalarField<Kind> { static constexpr std::string_view label = "kind"; };
struct Body : ScalarField<std::int32_t> { static constexpr std::string_view label = "body"; };
/// Global particle id, stable under reordering (and across processes, later).
struct Id : ScalarField<std::int64_t> { static constexpr std::string_view label = "id"; };

// --- common optional fields ---------------------------------------------------------------
/// Initial particle spacing l0 of this particle (non-uniform arrangements).
struct Spacing : ScalarField<Real> { static constexpr std::string_view label = "spacing"; };
struct Velocity : VectorField { static constexpr std::string_view label = "velocity"; };
struct Pressure : ScalarField<Real> { static constexpr std::string_view label = "pressure"; };
/// Particle number density n_i, equation (8).
struct NumberDensity : ScalarField<Real> { static constexpr std::string_view label = "number_density"; };
/// 1 for particles detected on the free surface, 0 otherwise.
struct FreeSurface : ScalarField<std::uint8_t> { static constexpr std::string_view label = "free_surface"; };
struct Displacement : VectorField { static constexpr std::string_view label = "displacement"; };
struct Rotation : RotationField { static constexpr std::string_view label = "rotation"; };
struct Divergence : ScalarField<Real> { static constexpr std::string_view label = "divergence"; };
/// The force other physics exert on the particle (N; N/m per unit thickness in 2D): written by
/// a coupling (fsi/), taken as a load by the structure schemes.
struct ExternalForce : VectorField { static constexpr std::string_view label = "external_force"; };
/// The sum of the outward unit normals of the edges of its body's shape a particle lies on
/// (conforming arrangements, geometry/conforming_arrangement.hpp): a unit normal on an edge,
/// the sum of the two edges' at a corner, zero inside and where BoundaryPlace is unknown.
struct BoundaryNormal : VectorField { static constexpr std::string_view label = "boundary_normal"; };
/// Where a particle lies in its body's shape (values in boundary_place below).
struct BoundaryPlace : ScalarField<std::uint8_t> { static constexpr std::string_view label = "boundary_place"; };
namespace boundary_place {
inline constexpr std::uint8_t unknown = 0;  ///< a lattice or CSV body: the solvers detect surfaces
inline constexpr std::uint8_t inside = 1;
inline constexpr std::uint8_t edge = 2;
inline constexpr std::uint8_t corner = 3;   ///< on two edges
}  // namespace boundary_place

}  // namespace ryushi::field
