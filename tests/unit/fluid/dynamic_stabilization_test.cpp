// Dynamic stabilization (dynamic_stabilization.hpp) on a few particles, against the pair rule
// worked by hand.
#include <gtest/gtest.h>

#include "ryushi/fluid/dynamic_stabilization.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"

namespace ryushi::fluid {
namespace {

/// Particles at `at` (l0 = 0.01 m) with the given kinds and velocities.
scheme::Context<2> few(const std::vector<Vec<2>>& at, const std::vector<Kind>& kinds, const std::vector<Vec<2>>& u) {
  const Real l0 = 0.01;
  ParticleStore<2> store;
  for (std::size_t k = 0; k < at.size(); ++k) store.add_particle(at[k], kinds[k], 0);
  auto& v = store.add<field::Velocity>();
  for (std::size_t k = 0; k < at.size(); ++k) v[k] = u[k];
  auto radius = [&](Real r) { return scheme::Radius{r * l0, kernels::lattice_constants<2>(r, l0)}; };
  neighbors::DomainBox<2> box;
  box.min = Vec<2>(-0.1, -0.1);
  box.max = Vec<2>(0.1, 0.1);
  scheme::Context<2> ctx(std::move(store), neighbors::NeighborSearch<2>(box, 4.0 * l0), l0, radius(2.1), radius(2.1),
                         radius(4.0));
  ctx.update_neighbors();
  mark_pressure_carriers<2>(ctx, 2.5 * l0);
  return ctx;
}

TEST(DynamicStabilization, PushesACloseFluidPairBackToTheDistanceConservingMomentum) {
  // Two fluid particles 0.8 l0 apart along e = (0.6, 0.8), approaching at 0.1 m/s each; d = l0,
  // dt = 1 ms. Missing separation speed s = (d - r)/dt - (u_j - u_i).e = 2 + 0.2 = 2.2 m/s,
  // shared: du_0 = -1.1 e, du_1 = +1.1 e; positions move by dt du.
  const Vec<2> e(0.6, 0.8);
  const Real dt = 1e-3, r = 0.008;
  auto ctx = few({Vec<2>::Zero(), r * e}, {Kind::fluid, Kind::fluid}, {0.1 * e, -0.1 * e});
  MpsFluidParams<2> params;
  params.dynamic_stabilization = 1.0;
  EXPECT_EQ(stabilize_pairs<2>(ctx, params, dt), 2);
  const auto& u = ctx.particles.get<field::Velocity>();
  const auto& x = ctx.particles.get<field::Position>();
  EXPECT_LT((u[0] - (0.1 - 1.1) * e).norm(), 1e-12);
  EXPECT_LT((u[1] - (-0.1 + 1.1) * e).norm(), 1e-12);
  EXPECT_LT((u[0] + u[1]).norm(), 1e-12);  // momentum
  EXPECT_LT((x[0] - (-dt * 1.1) * e).norm(), 1e-15);
  EXPECT_LT((x[1] - (r + dt * 1.1) * e).norm(), 1e-15);
  // The pair now separates at (d - r)/dt: one more step at these velocities restores d.
  EXPECT_NEAR((u[1] - u[0]).dot(e), (0.01 - r) / dt, 1e-12);
}

TEST(DynamicStabilization, LeavesFarOrFastSeparatingPairsAloneAndWallsFixed) {
  // Fluid 0 and 1 at 1.1 l0 (beyond d = l0): untouched. Fluid 2 at 0.9 l0 above a wall
  // particle 3, separating at 2 m/s (> (d - r)/dt = 1 m/s): untouched. Fluid 4 at 0.9 l0 from
  // wall 5, at rest: takes the whole 1 m/s, the wall none.
  const Real dt = 1e-3;
  auto ctx = few({Vec<2>(0, 0), Vec<2>(0.011, 0), Vec<2>(0.05, 0.009), Vec<2>(0.05, 0), Vec<2>(-0.05, 0.009), Vec<2>(-0.05, 0)},
                 {Kind::fluid, Kind::fluid, Kind::fluid, Kind::wall, Kind::fluid, Kind::wall},
                 {Vec<2>(0.3, 0), Vec<2>(-0.3, 0), Vec<2>(0, 2), Vec<2>::Zero(), Vec<2>::Zero(), Vec<2>::Zero()});
  MpsFluidParams<2> params;
  params.dynamic_stabilization = 1.0;
  EXPECT_EQ(stabilize_pairs<2>(ctx, params, dt), 1);
  const auto& u = ctx.particles.get<field::Velocity>();
  EXPECT_EQ(u[0], Vec<2>(0.3, 0));
  EXPECT_EQ(u[1], Vec<2>(-0.3, 0));
  EXPECT_EQ(u[2], Vec<2>(0, 2));
  EXPECT_EQ(u[3], Vec<2>::Zero());
  EXPECT_LT((u[4] - Vec<2>(0, 1)).norm(), 1e-12);
  EXPECT_EQ(u[5], Vec<2>::Zero());
  params.dynamic_stabilization = 0;  // off: nothing
  EXPECT_EQ(stabilize_pairs<2>(ctx, params, dt), 0);
}

}  // namespace
}  // namespace ryushi::fluid
