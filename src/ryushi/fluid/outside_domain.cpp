#include "ryushi/fluid/outside_domain.hpp"

namespace ryushi::fluid {

template <int dim>
void let_fluid_leave_domain(scheme::Context<dim>& ctx) {
  ctx.let_leave_domain(Kind::fluid, "simulation.outside_domain = \"remove_fluid\" removes fluid only");
}

template <int dim>
Index remove_fluid_outside_domain(scheme::Context<dim>& ctx) {
  if (!ctx.may_leave(Kind::fluid)) return 0;
  const auto& x = ctx.particles.template get<field::Position>();
  const auto& kind = ctx.particles.template get<field::ParticleKind>();
  const Index n = ctx.particles.local_count();
  std::vector<Index> kept;
  kept.reserve(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(kind[k] == Kind::fluid && x[k].allFinite() && !ctx.search.box().contains(x[k]))) kept.push_back(i);
  }
  const Index removed = n - static_cast<Index>(kept.size());
  if (removed > 0) ctx.reorder(kept);
  return removed;
}

template void let_fluid_leave_domain<2>(scheme::Context<2>&);
template void let_fluid_leave_domain<3>(scheme::Context<3>&);
template Index remove_fluid_outside_domain<2>(scheme::Context<2>&);
template Index remove_fluid_outside_domain<3>(scheme::Context<3>&);

}  // namespace ryushi::fluid
