#pragma once
// Particles of one body from its spec (geometry/lattice.hpp gives the lattice x_k = l0 (k + offset),
// or the hexagonal packing's (body.lattice): triangular 2D, face-centred cubic 3D, l0^dim per
// particle, field::Spacing l0 either way). Layers are counted by distance in units of l0 for both
// packings (hexagonal 2D: the 2 + 2 default layers are 2 + 2 rows of a sqrt(3)/2 = 0.93 l0 below a
// floor; 3D fcc layers are 0.79 l0 apart: 2 l0 holds 3 layers of them).
//
// Placement inside: every lattice point with signed_distance <= 1e-9 l0 gets the body's kind.
//   A wall body is layered from its boundary inwards, by depth = -layer_distance:
//   depth < wall_layers l0 -> wall, depth < (wall_layers + dummy_layers) l0 -> dummy, deeper
//   points are dropped (an obstacle needs no interior). With wall_layers = dummy_layers = 0 a
//   wall body is filled with wall particles.
// Placement outside (a tank around a cavity shape), with d = layer_distance (max-norm for
//   boxes and cylinders, so corners are filled square):
//   0 < d <= wall_layers l0 -> wall, d <= (wall_layers + dummy_layers) l0 -> dummy.
//   open_sides (rectangle/box only) drop every point beyond that face: "ymax" removes the
//   shell above the cavity's top face, and the side walls end at the top face's height
//   (points with y <= max y are kept). Only wall bodies can be placed outside.
// Line: n = round(length / l0) + 1 (>= 2) particles from start to end, both included, at the
//   spacing length / (n - 1), reported in GenerationReport::spacing.
// CSV (csv_file instead of shape): see geometry/particle_csv.hpp. The path is used as given
//   (io/case_body_reader already resolves it against the case file's directory).
//
// Every particle gets field::Spacing (the body's spacing, the line's adjusted one, or the CSV
// column); field::Velocity is set when body.initial_velocity is given. Body id = `body_id`.
// wall_layers and dummy_layers are used by wall bodies only.
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include <limits>

#include "ryushi/geometry/particle_batch.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::geometry {

/// Generate the particles of `body` (id `body_id`) into `store`. `default_spacing` is
/// simulation.particle_spacing, used when body.spacing is 0. Throws InputError starting with
/// body.source.where() on an invalid body (and leaves the store unchanged); ParticleLimitError
/// when the body makes more than `limit` particles (checked as they are made).
template <int dim>
GenerationReport generate_body(const io::BodySpec& body, int body_id, Real default_spacing,
                               ParticleStore<dim>& store,
                               std::size_t limit = std::numeric_limits<std::size_t>::max());

/// Every body of the case in order (body id = index in spec.bodies), at
/// simulation.particle_spacing by default; one report per body; ParticleLimitError when they
/// make more than `max_particles` together.
template <int dim>
std::vector<GenerationReport> generate_bodies(const io::CaseSpec& spec, ParticleStore<dim>& store,
                                              std::size_t max_particles = std::numeric_limits<std::size_t>::max());

/// The particles `generate_body` would add, without a store.
template <int dim>
ParticleBatch<dim> body_particles(const io::BodySpec& body, Real default_spacing,
                                  std::size_t limit = std::numeric_limits<std::size_t>::max());

extern template GenerationReport generate_body<2>(const io::BodySpec&, int, Real, ParticleStore<2>&, std::size_t);
extern template GenerationReport generate_body<3>(const io::BodySpec&, int, Real, ParticleStore<3>&, std::size_t);
extern template std::vector<GenerationReport> generate_bodies<2>(const io::CaseSpec&, ParticleStore<2>&, std::size_t);
extern template std::vector<GenerationReport> generate_bodies<3>(const io::CaseSpec&, ParticleStore<3>&, std::size_t);
extern template ParticleBatch<2> body_particles<2>(const io::BodySpec&, Real, std::size_t);
extern template ParticleBatch<3> body_particles<3>(const io::BodySpec&, Real, std::size_t);

}  // namespace ryushi::geometry
