#include "ryushi/fluid/explicit_step.hpp"

#include "ryushi/core/parallel.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"
#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::fluid {

template <int dim>
void predict(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt) {
  auto& store = ctx.particles;
  const Index n = store.local_count();
  auto& x = store.template get<field::Position>();
  auto& u = store.template get<field::Velocity>();
  const auto& kind = store.template get<field::ParticleKind>();
  const auto& carrier = pressure_carriers(store);
  const std::span<const Vec<dim>> xs(x.data(), x.size());
  const Real re = ctx.laplacian.re;
  const Real c = 2 * Real(dim) / (ctx.laplacian.lattice.lambda0 * ctx.laplacian.lattice.n0);
  std::vector<Vec<dim>> acceleration(static_cast<std::size_t>(n), Vec<dim>::Zero());
  parallel_for(n, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::fluid) return;
    Vec<dim> lap = Vec<dim>::Zero();
    if (params.viscosity > 0)
      operators::for_each_weighted_neighbor<dim>(i, xs, ctx.neighbors.of(i), re,
                                                 [&](Index j, const Vec<dim>&, Real, Real w) {
                                                   const auto l = static_cast<std::size_t>(j);
                                                   if (carrier[l]) lap += (u[l] - u[k]) * w;
                                                 });
    acceleration[k] = params.viscosity * c * lap + params.gravity;
  });
  parallel_for(n, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::fluid) return;
    u[k] += dt * acceleration[k];
    x[k] += dt * u[k];
  });
}

template void predict<2>(scheme::Context<2>&, const MpsFluidParams<2>&, Real);
template void predict<3>(scheme::Context<3>&, const MpsFluidParams<3>&, Real);

}  // namespace ryushi::fluid
