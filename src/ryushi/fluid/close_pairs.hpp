#pragma once
// The pairwise velocity correction shared by the collision model (collision.hpp) and the
// dynamic stabilization (dynamic_stabilization.hpp): for every fluid particle i and every
// particle j that carries a pressure (fluid or wall) closer than `distance`, with
// e_ij = (x_j - x_i)/r_ij and the approach speed v_n = (u_i - u_j).e_ij, the rule gives the
// normal speed s_ij to take away (nothing when s_ij <= 0), shared equally by two fluid
// particles, all of it for a wall:
//
//   du_i = - sum_j c_ij s_ij e_ij,   c_ij = 1/2 (j fluid), 1 (j wall);   u_i += du_i,  x_i += dt du_i.
//
// Every particle sums its corrections from the velocities before the stage (each particle
// writes only to itself). Returns the number of corrected pairs counted from each fluid side.
#include <cmath>
#include <vector>

#include "ryushi/scheme/context.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"

namespace ryushi::fluid {

/// rule(v_n, r_ij) -> s_ij.
template <int dim, class Rule>
Index correct_close_pairs(scheme::Context<dim>& ctx, Real distance, Real dt, Rule&& rule) {
  if (!(distance > 0)) return 0;
  auto& store = ctx.particles;
  const Index n = store.local_count();
  auto& x = store.template get<field::Position>();
  auto& u = store.template get<field::Velocity>();
  const auto& kind = store.template get<field::ParticleKind>();
  const auto& carrier = pressure_carriers(store);
  const Real d2 = distance * distance;
  std::vector<Vec<dim>> du(static_cast<std::size_t>(n), Vec<dim>::Zero());
  const Index pairs = parallel_sum(n, Index{0}, [&](Index i) -> Index {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::fluid) return 0;
    Index count = 0;
    for (const Index j : ctx.neighbors.of(i)) {
      const auto l = static_cast<std::size_t>(j);
      if (j == i || !carrier[l]) continue;
      const Vec<dim> dx = x[l] - x[k];
      const Real r2 = dx.squaredNorm();
      if (r2 >= d2 || r2 <= 0) continue;
      const Real r = std::sqrt(r2);
      const Vec<dim> e = dx / r;
      const Real s = rule((u[k] - u[l]).dot(e), r);
      if (s <= 0) continue;
      du[k] -= (kind[l] == Kind::fluid ? Real(0.5) : Real(1)) * s * e;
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

}  // namespace ryushi::fluid
