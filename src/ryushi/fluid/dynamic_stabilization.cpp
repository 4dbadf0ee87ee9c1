#include "ryushi/fluid/dynamic_stabilization.hpp"

#include "ryushi/fluid/close_pairs.hpp"

namespace ryushi::fluid {

template <int dim>
Index stabilize_pairs(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt) {
  const Real d = params.dynamic_stabilization * ctx.l0;
  // s_ij = (d - r)/dt - (u_j - u_i).e = (d - r)/dt + v_n.
  return correct_close_pairs<dim>(ctx, d, dt, [&](Real approach, Real r) { return (d - r) / dt + approach; });
}

template Index stabilize_pairs<2>(scheme::Context<2>&, const MpsFluidParams<2>&, Real);
template Index stabilize_pairs<3>(scheme::Context<3>&, const MpsFluidParams<3>&, Real);

}  // namespace ryushi::fluid
