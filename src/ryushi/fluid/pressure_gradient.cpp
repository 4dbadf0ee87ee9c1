#include "ryushi/fluid/pressure_gradient.hpp"

#include <algorithm>

#include "ryushi/core/parallel.hpp"
#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::fluid {

template <int dim>
Vec<dim> pressure_gradient_at(const cases::Context<dim>& ctx, Index i) {
  const auto& kind = ctx.particles.template get<field::ParticleKind>();
  const auto& p = ctx.particles.template get<field::Pressure>();
  const auto x = ctx.positions();
  const Real re = ctx.gradient.re;
  const auto neighbours = ctx.neighbors.of(i);
  Real p_min = p[static_cast<std::size_t>(i)];
  operators::for_each_weighted_neighbor<dim>(i, x, neighbours, re, [&](Index j, const Vec<dim>&, Real, Real) {
    const auto l = static_cast<std::size_t>(j);
    if (has_pressure(kind[l])) p_min = std::min(p_min, p[l]);
  });
  Vec<dim> g = Vec<dim>::Zero();
  operators::for_each_weighted_neighbor<dim>(i, x, neighbours, re, [&](Index j, const Vec<dim>& dx, Real r2, Real w) {
    const auto l = static_cast<std::size_t>(j);
    if (has_pressure(kind[l])) g += (p[l] - p_min) * (w / r2) * dx;
  });
  return (Real(dim) / ctx.gradient.lattice.n0) * g;
}

template <int dim>
void correct(cases::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt) {
  auto& store = ctx.particles;
  const Index n = store.local_count();
  const auto& kind = store.template get<field::ParticleKind>();
  std::vector<Vec<dim>> du(static_cast<std::size_t>(n), Vec<dim>::Zero());
  parallel_for(n, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] == Kind::fluid) du[k] = (-dt / params.density) * pressure_gradient_at<dim>(ctx, i);
  });
  auto& x = store.template get<field::Position>();
  auto& u = store.template get<field::Velocity>();
  parallel_for(n, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    u[k] += du[k];
    x[k] += dt * du[k];
  });
}

template Vec<2> pressure_gradient_at<2>(const cases::Context<2>&, Index);
template Vec<3> pressure_gradient_at<3>(const cases::Context<3>&, Index);
template void correct<2>(cases::Context<2>&, const MpsFluidParams<2>&, Real);
template void correct<3>(cases::Context<3>&, const MpsFluidParams<3>&, Real);

}  // namespace ryushi::fluid
