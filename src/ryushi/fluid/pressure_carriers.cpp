#include "ryushi/fluid/pressure_carriers.hpp"

#include "ryushi/core/parallel.hpp"

namespace ryushi::fluid {

template <int dim>
Index mark_pressure_carriers(scheme::Context<dim>& ctx, Real reach) {
  auto& store = ctx.particles;
  auto& carrier = store.template add<field::PressureCarrier>();
  const auto& kind = store.template get<field::ParticleKind>();
  const auto& x = store.template get<field::Position>();
  const Real reach2 = reach * reach;
  return parallel_sum(store.local_count(), Index{0}, [&](Index i) -> Index {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::solid) {
      carrier[k] = kind[k] == Kind::fluid || kind[k] == Kind::wall;
      return 0;
    }
    bool wet = false;
    for (const Index j : ctx.neighbors.of(i)) {
      const auto l = static_cast<std::size_t>(j);
      if (kind[l] == Kind::fluid && (x[l] - x[k]).squaredNorm() < reach2) {
        wet = true;
        break;
      }
    }
    carrier[k] = wet;
    return wet ? 1 : 0;
  });
}

template Index mark_pressure_carriers<2>(scheme::Context<2>&, Real);
template Index mark_pressure_carriers<3>(scheme::Context<3>&, Real);

}  // namespace ryushi::fluid
