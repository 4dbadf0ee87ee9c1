// Probe "wall_force": exact answers for hand-built pressure fields, and the solver's water at
// rest against its weight.
#include "ryushi/fluid/wall_force_probe.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "unit/case/probe_run_util.hpp"
#include "unit/case/probe_test_util.hpp"

namespace ryushi::fluid {
namespace {

using namespace cases::test;

/// A 2D tank: fluid W x H cells at l0 on a floor at y = 0 between side walls at x = 0 and
/// x = W l0; `wall_layers` wall layers then dummies to 5 layers deep below and beside it (the
/// corners filled), side walls up to H + 2 rows. Pressure p(x) on fluid and wall, 1e9 on dummy.
template <class P>
ParticleStore<2> tank(int W, int H, int wall_layers, Real l0, P p) {
  ParticleStore<2> s;
  auto& pressure = s.add<field::Pressure>();
  for (int i = -5; i < W + 5; ++i)
    for (int j = -5; j < H + 2; ++j) {
      const Vec<2> x((i + 0.5) * l0, (j + 0.5) * l0);
      const bool fluid = i >= 0 && i < W && j >= 0 && j < H;
      if (!fluid && j >= 0 && i >= 0 && i < W) continue;   // the open top
      const int depth = std::max({-i, i - W + 1, -j, 0});  // layers outside the fluid box
      const Kind k = fluid ? Kind::fluid : depth <= wall_layers ? Kind::wall : Kind::dummy;
      const Index n = s.add_particle(x, k, fluid ? 0 : 1);
      s.get<field::Pressure>()[static_cast<std::size_t>(n)] = k == Kind::dummy ? 1e9 : p(x);
    }
  (void)pressure;
  return s;
}

io::ProbeSpec floor_probe() {
  auto spec = probe_spec("wall_force", {Kind::wall, Kind::dummy});
  spec.region.shape = io::BoxShape{{-1, -1}, {2, 0}};
  return spec;
}

TEST(WallForceProbe, HydrostaticFloorForceIsTheWeightExactly) {
  // P = rho g (H - y) on fluid and wall: the force on the floor (every wall particle below
  // y = 0, corners included) is the weight rho g H W l0^2 of the water above it, exactly (the
  // symmetric pair form integrates a linear P across the face exactly), for re = 2.1 with 2
  // wall layers and re = 3.1 with 3.
  const Real rho_g = 1000 * 9.81, l0 = 0.01;
  const int W = 12, H = 9;
  for (const auto& [re, layers] : {std::pair{2.1, 2}, std::pair{3.1, 3}}) {
    auto ctx = context<2>(
        tank(W, H, layers, l0, [&](const Vec<2>& x) { return std::max(0.0, rho_g * (H * l0 - x[1])); }), l0,
        re);
    WallForceProbe<2> probe(floor_probe(), setup2);
    const Vec<2> f = probe.force(ctx);
    const Real weight = rho_g * H * l0 * W * l0;
    EXPECT_NEAR(f[1], -weight, 1e-12 * weight) << "re = " << re;
    EXPECT_NEAR(f[0], 0, 1e-12 * weight) << "re = " << re;
    EXPECT_EQ(probe.columns(), (std::vector<std::string>{"fx", "fy"}));
    // Too few wall layers for re = 3.1 (the third is dummy, without pressure, pressure 1e9
    // ignored): the pairs of weight w(2.5 l0..3.1 l0) are missing, the force is short.
    if (layers == 3) {
      auto thin = context<2>(
          tank(W, H, 2, l0, [&](const Vec<2>& x) { return std::max(0.0, rho_g * (H * l0 - x[1])); }), l0, re);
      const Real short_by = 1 + WallForceProbe<2>(floor_probe(), setup2).force(thin)[1] / weight;
      EXPECT_GT(short_by, 1e-4);
      EXPECT_LT(short_by, 1e-2);
    }
  }
}

TEST(WallForceProbe, UniformPressureOnAFloorIn3DIsPTimesArea) {
  // A 4 x 5 x 3 block of fluid on a 3-layer wall floor reaching 3 cells beyond it, P = 2 kPa
  // everywhere: F = (0, 0, -P A), A = 4 x 5 l0^2. Walls outside the floor region: none.
  const Real l0 = 0.02, P = 2000;
  ParticleStore<3> s;
  s.add<field::Pressure>();
  for (int i = -3; i < 7; ++i)
    for (int j = -3; j < 8; ++j)
      for (int k = -3; k < 3; ++k) {
        const bool fluid = i >= 0 && i < 4 && j >= 0 && j < 5 && k >= 0;
        if (k >= 0 && !fluid) continue;
        const Index n = s.add_particle(Vec<3>((i + 0.5) * l0, (j + 0.5) * l0, (k + 0.5) * l0),
                                       fluid ? Kind::fluid : Kind::wall, 0);
        s.get<field::Pressure>()[static_cast<std::size_t>(n)] = P;
      }
  auto ctx = context<3>(std::move(s), l0);
  auto spec = probe_spec("wall_force", {Kind::wall});
  WallForceProbe<3> probe(spec, scheme::ProbeSetup{{}, l0, {0, 0, -9.81}});
  const auto f = probe.sample(ctx);
  ASSERT_EQ(f.size(), 3u);
  const Real force = P * 20 * l0 * l0;
  EXPECT_NEAR(f[2], -force, 1e-12 * force);
  EXPECT_NEAR(f[0], 0, 1e-12 * force);
  EXPECT_NEAR(f[1], 0, 1e-12 * force);
  EXPECT_EQ(probe.columns(), (std::vector<std::string>{"fx", "fy", "fz"}));
}

TEST(WallForceProbe, SidesOfASymmetricTankPushOutwardEqually) {
  // Left wall (x < 0) and right wall (x > W l0), hydrostatic P: mirror images, so fx_left =
  // -fx_right exactly, pointing outward, about rho g H^2 / 2 (within the l0 the discrete faces
  // leave uncertain at the floor and the surface).
  const Real rho_g = 1000 * 9.81, l0 = 0.01;
  const int W = 10, H = 20;
  auto ctx = context<2>(
      tank(W, H, 2, l0, [&](const Vec<2>& x) { return std::max(0.0, rho_g * (H * l0 - x[1])); }), l0);
  auto left = probe_spec("wall_force", {Kind::wall});
  left.region.shape = io::BoxShape{{-1, 0}, {0, 2}};
  auto right = left;
  right.region.shape = io::BoxShape{{W * l0, 0}, {2, 2}};
  const Vec<2> fl = WallForceProbe<2>(left, setup2).force(ctx),
               fr = WallForceProbe<2>(right, setup2).force(ctx);
  EXPECT_NEAR(fl[0], -fr[0], 1e-9 * std::abs(fr[0]));
  EXPECT_NEAR(fl[1], fr[1], 1e-9 * std::abs(fr[0]));
  const Real half_weight = 0.5 * rho_g * H * l0 * H * l0;
  fmt::print("side force {:.4f} N/m vs rho g H^2/2 = {:.4f} N/m ({:+.2f} %); vertical {:.4f} N/m\n", fr[0],
             half_weight, 100 * (fr[0] / half_weight - 1), fr[1]);
  EXPECT_GT(fr[0], 0);
  EXPECT_NEAR(fr[0], half_weight, rho_g * H * l0 * l0);  // the force of one row of l0 of wall
}

TEST(WallForceProbe, WaterAtRestPressesOnTheFloorWithItsWeight) {
  // The solver's own pressure (10 x 10 particles of water, l0 = 1 cm, dt = 1 ms, 150 steps),
  // the floor force every step against the weight rho g H W = 98.1 N/m; its mean over t in
  // [20, 150] ms is compared. The mean pressure force on water at rest balances its weight; what
  // is left is the difference between the probe's symmetric pair form and the solver's gradient,
  // and the water's momentum change. Tolerance l0/(2H) = 5 %: the depth
  // of the discrete water is known only to +-l0/2 (its top row, at H - l0/2, has P = 0), and a
  // force reading rho g (H - l0/2) W would be as right as rho g H W. Measured: -4.3 % (+0.7 % from
  // rho g (H - l0/2) W; the minimum gradient with the number-density source read -0.7 %). On the
  // square lattice (the hexagonal one's rows are not mirror-symmetric in this tank), with three
  // wall layers: the probe's pairs reach re_gradient = 3.1 l0 into the wall.
  const fs::path out = scratch("rest");
  run_tank("rest", {"output.probe_interval=0", "simulation.end_time=0.15", "bodies.water.lattice=\"square\"",
                    "bodies.tank.lattice=\"square\"", "bodies.tank.wall_layers=3"});
  const auto rows = rows_of(out / "probes" / "floor.csv");
  const Real weight = 1000 * 9.81 * 0.1 * 0.1;
  double sum = 0, lo = 1e300, hi = -1e300, fx = 0;
  int n = 0;
  for (const auto& r : rows) {
    if (r.at(0) < 0.02 - 1e-9) continue;
    sum += -r.at(2);
    lo = std::min(lo, -r.at(2));
    hi = std::max(hi, -r.at(2));
    fx = std::max(fx, std::abs(r.at(1)));
    ++n;
  }
  const double mean = sum / n;
  fmt::print(
      "floor force over {} steps in [0.02, 0.15] s: mean {:.3f} N/m vs weight {:.3f} N/m ({:+.2f} %), "
      "min {:.3f}, max {:.3f}, max |fx| {:.2e}\n",
      n, mean, weight, 100 * (mean / weight - 1), lo, hi, fx);
  EXPECT_NEAR(mean, weight, 0.05 * weight);
  EXPECT_LT(fx, 1e-6 * weight);  // mirror-symmetric tank and water
  fs::remove_all(out);
}

}  // namespace
}  // namespace ryushi::fluid
