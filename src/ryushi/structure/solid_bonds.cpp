#include "ryushi/structure/solid_bonds.hpp"

#include <fmt/format.h>

#include <cmath>

#include "ryushi/core/error.hpp"
#include "ryushi/kernels/pair_radius.hpp"

namespace ryushi::structure {

template <int dim>
std::vector<Real> particle_radii(const ParticleStore<dim>& store, const std::vector<bool>& in_system, Real re,
                                 Real l0, const std::string& case_file) {
  if (!store.template has<field::Spacing>()) return {};
  const auto& spacing = store.template get<field::Spacing>();
  bool uniform = true;
  for (std::size_t i = 0; i < in_system.size(); ++i) {
    if (!in_system[i]) continue;
    if (spacing[i] > l0 * (1 + 1e-9))
      throw InputError(fmt::format("{}: key 'simulation.particle_spacing': solid particle {} (id {}) has spacing {} m, "
                                   "larger than particle_spacing = {} m: set particle_spacing to the largest spacing "
                                   "of the arrangement (it sets the neighbour search radius)", case_file, i,
                                   store.template get<field::Id>()[i], spacing[i], l0));
    uniform = uniform && std::abs(spacing[i] - l0) <= 1e-9 * l0;
  }
  if (uniform) return {};
  std::vector<Real> radius(in_system.size(), re);
  for (std::size_t i = 0; i < in_system.size(); ++i)
    if (in_system[i]) radius[i] = kernels::particle_radius(re / l0, spacing[i]);
  return radius;
}

template <int dim>
neighbors::BondList<dim> solid_bonds(const scheme::Context<dim>& ctx, const std::vector<bool>& in_system,
                                     std::span<const Real> radius, const std::function<bool(int, int)>& bonded,
                                     const std::function<bool(Index, Index)>& cut) {
  const Real re = ctx.laplacian.re;
  const auto x = ctx.positions();
  const auto& body = ctx.particles.template get<field::Body>();
  auto radius_of = [&](std::size_t i) { return radius.empty() ? re : radius[i]; };
  return neighbors::BondList<dim>::from_neighbors(ctx.neighbors, x, [&](Index i, Index j) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    return in_system[a] && in_system[b] && bonded(body[a], body[b]) &&
           kernels::within_pair_radius((x[b] - x[a]).norm(), radius_of(a), radius_of(b)) && !(cut && cut(i, j));
  });
}

template std::vector<Real> particle_radii<2>(const ParticleStore<2>&, const std::vector<bool>&, Real, Real,
                                             const std::string&);
template std::vector<Real> particle_radii<3>(const ParticleStore<3>&, const std::vector<bool>&, Real, Real,
                                             const std::string&);
template neighbors::BondList<2> solid_bonds<2>(const scheme::Context<2>&, const std::vector<bool>&, std::span<const Real>,
                                               const std::function<bool(int, int)>&,
                                               const std::function<bool(Index, Index)>&);
template neighbors::BondList<3> solid_bonds<3>(const scheme::Context<3>&, const std::vector<bool>&, std::span<const Real>,
                                               const std::function<bool(int, int)>&,
                                               const std::function<bool(Index, Index)>&);

}  // namespace ryushi::structure
