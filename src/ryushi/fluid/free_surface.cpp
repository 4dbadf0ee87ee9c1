#include "ryushi/fluid/free_surface.hpp"

#include "ryushi/core/parallel.hpp"

namespace ryushi::fluid {

template <int dim>
Index mark_free_surface(ParticleStore<dim>& particles, const FreeSurfaceParams& params) {
  const auto& n = particles.template get<field::NumberDensity>();
  const auto& kind = particles.template get<field::ParticleKind>();
  auto& surface = particles.template add<field::FreeSurface>();
  const Real threshold = params.beta * params.n0;
  return parallel_sum(particles.local_count(), Index{0}, [&](Index i) -> Index {
    const bool on_surface = kind[i] == Kind::fluid && n[i] < threshold;
    surface[i] = on_surface ? 1 : 0;
    return on_surface ? 1 : 0;
  });
}

template Index mark_free_surface<2>(ParticleStore<2>&, const FreeSurfaceParams&);
template Index mark_free_surface<3>(ParticleStore<3>&, const FreeSurfaceParams&);

}  // namespace ryushi::fluid
