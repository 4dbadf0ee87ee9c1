#include "ryushi/fluid/collision.hpp"

#include "ryushi/fluid/close_pairs.hpp"

namespace ryushi::fluid {

template <int dim>
Index collide(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt) {
  const Real e = params.restitution;
  return correct_close_pairs<dim>(ctx, params.collision_distance * ctx.l0, dt,
                                  [&](Real approach, Real) { return approach > 0 ? (1 + e) * approach : Real{0}; });
}

template Index collide<2>(scheme::Context<2>&, const MpsFluidParams<2>&, Real);
template Index collide<3>(scheme::Context<3>&, const MpsFluidParams<3>&, Real);

}  // namespace ryushi::fluid
