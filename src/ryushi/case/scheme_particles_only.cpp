#include "ryushi/case/scheme_particles_only.hpp"

#include "ryushi/fluid/free_surface.hpp"
#include "ryushi/operators/number_density.hpp"

namespace ryushi::cases {

template <int dim>
void ParticlesOnlyScheme<dim>::prepare(scheme::Context<dim>& ctx) {
  ctx.particles.template add<field::NumberDensity>();
  ctx.particles.template add<field::FreeSurface>();
}

template <int dim>
void ParticlesOnlyScheme<dim>::initialize(scheme::Context<dim>& ctx) {
  ctx.update_neighbors();
  auto& n = ctx.particles.template get<field::NumberDensity>();
  operators::number_density<dim>(ctx.positions(), ctx.neighbors, ctx.number_density.re,
                                 std::span<Real>(n.data(), static_cast<std::size_t>(ctx.particles.local_count())));
  const auto& lattice = ctx.number_density.lattice;
  const Index surface = fluid::mark_free_surface(
      ctx.particles, fluid::FreeSurfaceParams{lattice.n0, beta_, neighbor_beta_, lattice.neighbours}, ctx.neighbors,
      ctx.number_density.re);
  stats_["n0"] = ctx.number_density.lattice.n0;
  stats_["free_surface_particles"] = static_cast<double>(surface);
  stats_["neighbour_entries"] = static_cast<double>(ctx.neighbors.entries());
}

scheme::SchemeInfo particles_only_scheme_info() {
  return scheme::scheme_info<ParticlesOnlyScheme>(
      {"none", "", nullptr, {}}, "no time march: the particles, their number density and free surface");
}

template class ParticlesOnlyScheme<2>;
template class ParticlesOnlyScheme<3>;

}  // namespace ryushi::cases
