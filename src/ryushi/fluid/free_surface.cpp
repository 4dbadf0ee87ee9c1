#include "ryushi/fluid/free_surface.hpp"

#include "ryushi/core/parallel.hpp"
#include "ryushi/operators/number_density.hpp"

namespace ryushi::fluid {

template <int dim>
Index mark_free_surface(ParticleStore<dim>& particles, const FreeSurfaceParams& params,
                        const neighbors::NeighborList& neighbors, Real re) {
  const auto& n = particles.template get<field::NumberDensity>();
  const auto& kind = particles.template get<field::ParticleKind>();
  const auto& x = particles.template get<field::Position>();
  auto& surface = particles.template add<field::FreeSurface>();
  const Real threshold = params.beta * params.n0;
  const Real count_threshold = params.neighbor_beta * params.neighbors0;
  const bool by_count = params.neighbor_beta > 0;
  const std::span<const Vec<dim>> positions(x.data(), x.size());
  return parallel_sum(particles.local_count(), Index{0}, [&](Index i) -> Index {
    const bool on_surface =
        kind[i] == Kind::fluid &&
        (n[i] < threshold ||
         (by_count && operators::neighbor_count_at<dim>(i, positions, neighbors.of(i), re) < count_threshold));
    surface[i] = on_surface ? 1 : 0;
    return on_surface ? 1 : 0;
  });
}

template Index mark_free_surface<2>(ParticleStore<2>&, const FreeSurfaceParams&, const neighbors::NeighborList&, Real);
template Index mark_free_surface<3>(ParticleStore<3>&, const FreeSurfaceParams&, const neighbors::NeighborList&, Real);

}  // namespace ryushi::fluid
