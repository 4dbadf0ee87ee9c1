#pragma once
// Build the particles of a case: every body's generator, the overlap and domain checks, the
// initial conditions, and a spatial (Morton) reordering so neighbours sit close in memory.
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/geometry/particle_batch.hpp"
#include "ryushi/io/case_schema.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/scheme/context.hpp"

namespace ryushi::cases {

template <int dim>
struct ParticleSetup {
  ParticleStore<dim> particles;
  std::vector<geometry::GenerationReport> bodies;  ///< one per case body, in case order
};

/// The boundary types every solver accepts: "initial_velocity" (the velocity of the region's
/// particles at the start).
std::vector<io::TypeSchema> generic_boundary_types();

/// The case's domain box (simulation.domain_min/max).
template <int dim>
neighbors::DomainBox<dim> domain_box(const io::CaseSpec& spec);

/// The neighbour-search radius of a case: the largest MPS radius, in metres. The spatial order
/// of build_particles uses cells of this size, the neighbour search's own grid, so the search
/// takes its fast (already sorted) path.
Real neighbor_radius(const io::CaseSpec& spec);

/// The run's Context over `particles`: the domain, the neighbour search at the largest radius,
/// and the MPS radii of [mps] with the lattice constants of the bodies' packing (InputError
/// when fluid and solid bodies use different packings).
template <int dim>
scheme::Context<dim> make_context(const io::CaseSpec& spec, ParticleStore<dim> particles);

/// Two particles of one body closer than this fraction of their spacing (the smaller of the
/// two) coincide: no generated arrangement comes so close (a square lattice's nearest pair is
/// 1 spacing, a hexagonal one's 1.07-1.12).
inline constexpr Real coincident_fraction = 0.25;

/// Throws InputError naming the body (and file/line) when bodies overlap (two particles of
/// different bodies closer than half a spacing), two particles of one body coincide (closer
/// than coincident_fraction of their spacing), a particle lies outside the domain, or a body
/// generates no particle.
template <int dim>
ParticleSetup<dim> build_particles(const io::CaseSpec& spec);

}  // namespace ryushi::cases
