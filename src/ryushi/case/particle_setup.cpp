#include "ryushi/case/particle_setup.hpp"

#include "ryushi/case/memory_estimate.hpp"
#include "ryushi/kernels/lattice_constants.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "ryushi/geometry/body_generator.hpp"
#include "ryushi/geometry/overlaps.hpp"
#include "ryushi/geometry/region.hpp"
#include "ryushi/geometry/shape.hpp"
#include "ryushi/neighbors/spatial_order.hpp"

namespace ryushi::cases {
namespace {

template <int dim>
scheme::Radius make_radius(Real re_over_l0, Real l0, kernels::Packing packing) {
  return scheme::Radius{re_over_l0 * l0, kernels::lattice_constants<dim>(re_over_l0, l0, packing)};
}

/// The packing of the Context's n0 and lambda0: that of the fluid bodies (walls take the
/// fluid's by default); the solids' when there is no fluid (the static solid takes its own,
/// StaticSolidScheme); square when there are neither.
kernels::Packing reference_packing(const io::CaseSpec& spec) {
  if (const auto fluid = spec.packing_of(Kind::fluid)) return *fluid;
  return spec.packing_of(Kind::solid).value_or(kernels::Packing::square);
}

using geometry::to_vec;
using neighbors::format_point;

template <int dim>
void check_domain(const io::CaseSpec& spec, const ParticleStore<dim>& store) {
  const auto box = domain_box<dim>(spec);
  const auto& x = store.template get<field::Position>();
  const auto& body = store.template get<field::Body>();
  for (Index i = 0; i < store.local_count(); ++i) {
    if (box.contains(x[i])) continue;
    const auto& b = spec.bodies[static_cast<std::size_t>(body[i])];
    throw InputError(fmt::format(
        "{}: body '{}' has a particle at {} outside the domain {} (simulation.domain_min/max)",
        b.source.where(), b.name, format_point<dim>(x[i]), neighbors::format_box(box)));
  }
}

/// Particles of two bodies closer than half a particle spacing (one body inside the other),
/// and particles of one body closer than coincident_fraction of their spacing (a CSV row twice,
/// fill rules that overlap): InputError naming both.
template <int dim>
void check_overlaps(const io::CaseSpec& spec, const ParticleStore<dim>& store) {
  const Real l0 = spec.simulation.particle_spacing;
  const auto pairs = geometry::find_overlaps(store, 0.5 * l0, true);
  if (pairs.empty()) return;
  const auto& x = store.template get<field::Position>();
  const auto& body = store.template get<field::Body>();
  const auto& id = store.template get<field::Id>();
  const auto spacing = [&](Index i) {
    return store.template has<field::Spacing>() ? store.template get<field::Spacing>()[static_cast<std::size_t>(i)] : l0;
  };
  const auto body_of = [&](Index i) -> const io::BodySpec& { return spec.bodies[static_cast<std::size_t>(body[i])]; };
  std::size_t across = 0;
  const geometry::Overlap* first_across = nullptr;
  for (const auto& o : pairs) {
    if (body[o.i] != body[o.j]) {
      if (!first_across) first_across = &o;
      ++across;
      continue;
    }
    const Real h = std::min(spacing(o.i), spacing(o.j));
    if (o.distance >= coincident_fraction * h) continue;
    const auto& b = body_of(o.i);
    throw InputError(fmt::format(
        "{}: body '{}': particles {} at {} and {} at {} are {:.3g} m apart, closer than {} of their spacing "
        "{:.3g} m (a particle given twice: a repeated CSV row, or fill rules that overlap)",
        b.source.where(), b.name, id[o.i], format_point<dim>(x[o.i]), id[o.j], format_point<dim>(x[o.j]), o.distance,
        coincident_fraction, h));
  }
  if (!first_across) return;
  const auto& o = *first_across;
  const auto& a = body_of(o.i);
  const auto& b = body_of(o.j);
  throw InputError(fmt::format(
      "{}: bodies '{}' and '{}' overlap: {} pairs of particles closer than half a particle spacing, "
      "e.g. {} and {} ({:.3g} m apart); move one body or open its wall",
      b.source.where(), a.name, b.name, across, format_point<dim>(x[o.i]), format_point<dim>(x[o.j]), o.distance));
}

template <int dim>
void apply_initial_conditions(const io::CaseSpec& spec, ParticleStore<dim>& store) {
  const auto ids = geometry::body_ids(spec);
  const Real tol = 1e-9 * spec.simulation.particle_spacing;
  for (const auto& bc : spec.boundaries) {
    if (bc.type != "initial_velocity") continue;
    const geometry::Region<dim> region(bc.region, ids, tol);
    const Vec<dim> v = to_vec<dim>(bc.values.at("value"), "value");
    auto& velocity = store.template add<field::Velocity>();
    const auto selected = region.select(store);
    if (selected.empty())
      throw InputError(fmt::format("{}: boundary '{}' selects no particle", bc.source.where(), bc.name));
    for (Index i : selected) velocity[i] = v;
  }
}

}  // namespace

std::vector<io::TypeSchema> generic_boundary_types() {
  return {{"initial_velocity", {{"value", io::KeySchema::Value::vector, io::dims::velocity, true, {}, ""}}}};
}

Real neighbor_radius(const io::CaseSpec& spec) {
  const auto& m = spec.mps;
  return spec.simulation.particle_spacing * std::max({m.re_number_density, m.re_gradient, m.re_laplacian});
}

template <int dim>
neighbors::DomainBox<dim> domain_box(const io::CaseSpec& spec) {
  return {to_vec<dim>(spec.simulation.domain_min, "simulation.domain_min"),
          to_vec<dim>(spec.simulation.domain_max, "simulation.domain_max")};
}

template <int dim>
scheme::Context<dim> make_context(const io::CaseSpec& spec, ParticleStore<dim> particles) {
  const Real l0 = spec.simulation.particle_spacing;
  const auto& m = spec.mps;
  const kernels::Packing packing = reference_packing(spec);
  return scheme::Context<dim>(std::move(particles), neighbors::NeighborSearch<dim>(domain_box<dim>(spec), neighbor_radius(spec)),
                              l0, make_radius<dim>(m.re_number_density, l0, packing),
                              make_radius<dim>(m.re_gradient, l0, packing), make_radius<dim>(m.re_laplacian, l0, packing));
}

template <int dim>
ParticleSetup<dim> build_particles(const io::CaseSpec& spec) {
  ParticleSetup<dim> setup;
  const MemoryBudget budget = memory_budget(spec);
  try {
    setup.bodies =
        geometry::generate_bodies<dim>(spec, setup.particles, static_cast<std::size_t>(budget.max_particles()));
  } catch (const geometry::ParticleLimitError&) {
    throw InputError(fmt::format(
        "{}: key 'simulation.particle_spacing': the bodies make more than {:.4g} particles, the most that fit in {} "
        "for this case's solvers ({:.3g} kB a particle there, case/memory_estimate.hpp); a larger spacing "
        "(simulation.particle_spacing = {:g} m, or a body's spacing) makes fewer",
        spec.file, budget.max_particles(), budget.limit_source,
        budget.bytes(budget.max_particles()) / std::max(1.0, budget.max_particles()) / 1e3,
        spec.simulation.particle_spacing));
  }
  for (std::size_t b = 0; b < spec.bodies.size(); ++b)
    if (setup.bodies[b].total() == 0)
      throw InputError(fmt::format("{}: body '{}' generates no particle (shape smaller than its spacing?)",
                                   spec.bodies[b].source.where(), spec.bodies[b].name));
  check_domain(spec, setup.particles);
  check_overlaps(spec, setup.particles);
  apply_initial_conditions(spec, setup.particles);

  const auto& x = setup.particles.template get<field::Position>();
  const auto box = domain_box<dim>(spec);
  const auto order =
      neighbors::spatial_order<dim>(std::span<const Vec<dim>>(x.data(), x.size()), box, neighbor_radius(spec));
  setup.particles.permute(order);
  return setup;
}

template neighbors::DomainBox<2> domain_box<2>(const io::CaseSpec&);
template neighbors::DomainBox<3> domain_box<3>(const io::CaseSpec&);
template scheme::Context<2> make_context<2>(const io::CaseSpec&, ParticleStore<2>);
template scheme::Context<3> make_context<3>(const io::CaseSpec&, ParticleStore<3>);
template ParticleSetup<2> build_particles<2>(const io::CaseSpec&);
template ParticleSetup<3> build_particles<3>(const io::CaseSpec&);

}  // namespace ryushi::cases
