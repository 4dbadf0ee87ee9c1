#include "ryushi/fluid/collision.hpp"

#include <cmath>

#include "ryushi/core/parallel.hpp"

namespace ryushi::fluid {

template <int dim>
Index collide(cases::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt) {
  auto& store = ctx.particles;
  const Index n = store.local_count();
  auto& x = store.template get<field::Position>();
  auto& u = store.template get<field::Velocity>();
  const auto& kind = store.template get<field::ParticleKind>();
  const Real rc = params.collision_distance * ctx.l0;
  const Real rc2 = rc * rc;
  const Real e = params.restitution;
  std::vector<Vec<dim>> du(static_cast<std::size_t>(n), Vec<dim>::Zero());
  const Index pairs = parallel_sum(n, Index{0}, [&](Index i) -> Index {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::fluid || rc2 <= 0) return 0;
    Index count = 0;
    for (const Index j : ctx.neighbors.of(i)) {
      const auto l = static_cast<std::size_t>(j);
      if (!has_pressure(kind[l])) continue;
      const Vec<dim> dx = x[l] - x[k];
      const Real r2 = dx.squaredNorm();
      if (r2 >= rc2 || r2 <= 0) continue;
      const Vec<dim> normal = dx / std::sqrt(r2);
      const Real vn = (u[k] - u[l]).dot(normal);
      if (vn <= 0) continue;
      const Real share = kind[l] == Kind::fluid ? Real(0.5) : Real(1);
      du[k] -= (1 + e) * share * vn * normal;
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

template Index collide<2>(cases::Context<2>&, const MpsFluidParams<2>&, Real);
template Index collide<3>(cases::Context<3>&, const MpsFluidParams<3>&, Real);

}  // namespace ryushi::fluid
