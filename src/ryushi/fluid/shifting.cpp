#include "ryushi/fluid/shifting.hpp"

#include "ryushi/core/parallel.hpp"
#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::fluid {

template <int dim>
Vec<dim> concentration_gradient_at(const scheme::Context<dim>& ctx, Index i) {
  Vec<dim> g = Vec<dim>::Zero();
  operators::for_each_weighted_neighbor<dim>(i, ctx.positions(), ctx.neighbors.of(i), ctx.gradient.re,
                                             [&](Index, const Vec<dim>& dx, Real r2, Real w) { g += (w / r2) * dx; });
  return (Real(dim) / ctx.gradient.lattice.n0) * g;
}

template <int dim>
Real shift_particles(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params) {
  if (!(params.shifting > 0)) return 0;
  auto& store = ctx.particles;
  const Index n = store.local_count();
  const auto& kind = store.template get<field::ParticleKind>();
  const auto& surface = store.template get<field::FreeSurface>();
  const Real scale = -params.shifting * ctx.l0 * ctx.l0;
  std::vector<Vec<dim>> dx(static_cast<std::size_t>(n), Vec<dim>::Zero());
  const Real largest = parallel_max(n, Real{0}, [&](Index i) -> Real {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::fluid) return 0;
    const Vec<dim> g = concentration_gradient_at<dim>(ctx, i);
    Vec<dim> d = scale * g;
    const Real g2 = g.squaredNorm();
    if (surface[k] && g2 > 0) d -= (d.dot(g) / g2) * g;
    dx[k] = d;
    return d.norm();
  });
  auto& x = store.template get<field::Position>();
  parallel_for(n, [&](Index i) { x[static_cast<std::size_t>(i)] += dx[static_cast<std::size_t>(i)]; });
  return largest;
}

template Vec<2> concentration_gradient_at<2>(const scheme::Context<2>&, Index);
template Vec<3> concentration_gradient_at<3>(const scheme::Context<3>&, Index);
template Real shift_particles<2>(scheme::Context<2>&, const MpsFluidParams<2>&);
template Real shift_particles<3>(scheme::Context<3>&, const MpsFluidParams<3>&);

}  // namespace ryushi::fluid
