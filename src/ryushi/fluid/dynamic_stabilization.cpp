#include "ryushi/fluid/dynamic_stabilization.hpp"

#include <cmath>

#include "ryushi/core/parallel.hpp"

namespace ryushi::fluid {

template <int dim>
Index stabilize_pairs(cases::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt) {
  const Real d = params.dynamic_stabilization * ctx.l0;
  if (d <= 0) return 0;
  auto& store = ctx.particles;
  const Index n = store.local_count();
  auto& x = store.template get<field::Position>();
  auto& u = store.template get<field::Velocity>();
  const auto& kind = store.template get<field::ParticleKind>();
  std::vector<Vec<dim>> du(static_cast<std::size_t>(n), Vec<dim>::Zero());
  const Index pairs = parallel_sum(n, Index{0}, [&](Index i) -> Index {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::fluid) return 0;
    Index count = 0;
    for (const Index j : ctx.neighbors.of(i)) {
      const auto l = static_cast<std::size_t>(j);
      if (j == i || !has_pressure(kind[l])) continue;
      const Vec<dim> dx = x[l] - x[k];
      const Real r2 = dx.squaredNorm();
      if (r2 >= d * d || r2 <= 0) continue;
      const Real r = std::sqrt(r2);
      const Vec<dim> e = dx / r;
      const Real missing = (d - r) / dt - (u[l] - u[k]).dot(e);
      if (missing <= 0) continue;
      du[k] -= (kind[l] == Kind::fluid ? Real(0.5) : Real(1)) * missing * e;
      ++count;
    }
    return count;
  });
  parallel_for(n, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    u[k] += du[k];
    x[k] += dt * du[k];
  });
  return pairs;
}

template Index stabilize_pairs<2>(cases::Context<2>&, const MpsFluidParams<2>&, Real);
template Index stabilize_pairs<3>(cases::Context<3>&, const MpsFluidParams<3>&, Real);

}  // namespace ryushi::fluid
