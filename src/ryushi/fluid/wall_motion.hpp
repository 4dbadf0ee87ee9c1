#pragma once
// Moving walls ([boundary.NAME] type = "motion"; docs/case-format.md): the wall and dummy
// particles of a region move rigidly along a unit direction e by a time function d(t)
// (motion_law.hpp), so tanks can be shaken and wave makers driven:
//
//   x_i(t) = x_i^0 + d(t) e,      u_i(t) = d'(t) e,
//
// x_i^0 the particle's position at t = 0 (kept in field::WallReferencePosition, so it moves
// with the particle when the store is reordered). The velocity is what the viscosity (wall
// particles enter the Laplacian with their own velocity), the mixed pressure source and the
// collision model see. The particles are chosen once, at the start: a particle stays in its
// motion whatever its position later (field::WallMotionIndex).
#include <string>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/fluid/motion_law.hpp"
#include "ryushi/geometry/region.hpp"
#include "ryushi/io/case_schema.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::field {
/// Position at t = 0 of a particle moved by a wall motion (zero for the others).
struct WallReferencePosition : VectorField {
  static constexpr std::string_view label = "wall_reference_position";
};
/// 1 + the index of the particle's wall motion, 0 for particles that do not move that way.
struct WallMotionIndex : ScalarField<std::int32_t> { static constexpr std::string_view label = "wall_motion"; };
}  // namespace ryushi::field

namespace ryushi::fluid {

/// The keys of [boundary.NAME] type = "motion" (the law's keys are checked by wall_motions()).
io::TypeSchema motion_boundary_schema();

template <int dim>
struct WallMotion {
  std::string name;              ///< the boundary's name
  geometry::Region<dim> region;  ///< selects the particles at the start
  Vec<dim> direction;            ///< e, unit
  MotionLaw law;
  io::SourceRef source;
};

/// The [boundary.*] entries of type "motion" of the case. InputError naming the file, line and
/// key ('boundary.NAME.KEY') for: a zero direction; law "harmonic"/"wave_maker" without
/// `amplitude` (> 0) or without exactly one of `period`, `frequency`, `angular_frequency`
/// (> 0), or with `file`; law "table" without `file`, with any of the others, with a table that
/// cannot be read (motion_law.hpp) or that does not cover [0, simulation.end_time].
template <int dim>
std::vector<WallMotion<dim>> wall_motions(const io::CaseSpec& spec);

/// Selects each motion's particles, marks them (field::WallMotionIndex), keeps their current
/// positions as reference (field::WallReferencePosition) and places them at `time`
/// (move_walls). InputError naming the boundary if a region selects no particle, selects a
/// particle that is not a wall or dummy (fluid, solid, ...), or two regions share a particle.
template <int dim>
void attach_wall_motions(ParticleStore<dim>& particles, const std::vector<WallMotion<dim>>& motions, Real time);

/// x_i = x_i^0 + d(time) e and u_i = d'(time) e for every particle of a motion (adds
/// field::Velocity if absent). Nothing happens without motions.
template <int dim>
void move_walls(ParticleStore<dim>& particles, const std::vector<WallMotion<dim>>& motions, Real time);

/// The largest wall speed any motion reaches (MotionLaw::max_speed); 0 without motions.
template <int dim>
Real max_wall_speed(const std::vector<WallMotion<dim>>& motions);

}  // namespace ryushi::fluid
