// The kernel wave gauge (fluid/kernel_gauge.hpp), the surface_elevation probe's
// method = "kernel", against lattices of known surface: flat layers (2D, 3D, at a wall), a
// long wave smaller than a spacing, continuity along a tilted surface, a drop.
#include "ryushi/fluid/kernel_gauge.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "unit/case/probe_run_util.hpp"
#include "unit/case/probe_test_util.hpp"
#include "ryushi/fluid/fluid_probes.hpp"

namespace ryushi::fluid {
namespace {

using cases::test::message_of;
using cases::test::probe_spec;

constexpr Real l0 = 0.1;
const Real hex_spacing = l0 * std::sqrt(2 / std::sqrt(3.0));  // area l0^2 per particle
const Real hex_row = hex_spacing * std::sqrt(3.0) / 2;        // 0.9306 l0

/// The 2D hexagonal packing (alternate rows shifted half a spacing) over x in (0, 4), rows
/// from the floor y = 0 while their height is at most top(x).
template <class Top>
ParticleStore<2> hexagonal_water(Top top) {
  ParticleStore<2> s;
  for (int r = 0; (r + 0.5) * hex_row < 3; ++r)
    for (Real x = r % 2 ? hex_spacing : 0.5 * hex_spacing; x < 4; x += hex_spacing)
      if ((r + 0.5) * hex_row <= top(x)) s.add_particle(Vec<2>(x, (r + 0.5) * hex_row), Kind::fluid, 0);
  return s;
}

/// 12 hexagonal rows: the cells' top at 12 rows.
ParticleStore<2> flat_water() {
  return hexagonal_water([](Real) { return 11.9 * hex_row; });
}

Real elevation(const ParticleStore<2>& s, Real x, const std::string& method) {
  auto spec = probe_spec("surface_elevation", {Kind::fluid}, {{"point", {x, 0}}, {"width", {0.6 * l0}}});
  spec.options["method"] = method;
  return SurfaceElevationProbe<2>(spec, cases::test::setup2).elevation(s);
}

TEST(KernelGauge, FlatLayerReadsTheTopOfItsCells) {
  // Square lattice, 12 rows of l0 on a floor at 0 (cells' top 1.2), 40 columns from x = 0:
  // the same reading in the middle, between columns and on the water's edge at x = 0, where
  // the wall cuts the kernel (S and S_ref alike).
  ParticleStore<2> square;
  for (int c = 0; c < 40; ++c)
    for (int r = 0; r < 12; ++r) square.add_particle(Vec<2>((c + 0.5) * l0, (r + 0.5) * l0), Kind::fluid, 0);
  for (Real x : {2.0, 2.05, 0.0}) EXPECT_NEAR(elevation(square, x, "kernel"), 1.2, l0 / 20) << x;
  EXPECT_NEAR(elevation(flat_water(), 2.0, "kernel"), 12 * hex_row, l0 / 20);
  // 3D, 20 x 20 columns of 12 rows: the middle, a wall, a corner.
  ParticleStore<3> cube;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int r = 0; r < 12; ++r) cube.add_particle(Vec<3>((i + 0.5) * l0, (j + 0.5) * l0, (r + 0.5) * l0), Kind::fluid, 0);
  auto spec = probe_spec("surface_elevation", {Kind::fluid}, {{"point", {1.0, 1.0, 0}}});
  spec.options["method"] = "kernel";
  const scheme::ProbeSetup setup3{{}, l0, {0, 0, -9.81}};
  for (const io::Point& p : {io::Point{1.0, 1.0, 0}, io::Point{0.0, 1.0, 0}, io::Point{0.0, 0.0, 0}}) {
    spec.values["point"] = p;
    EXPECT_NEAR(SurfaceElevationProbe<3>(spec, setup3).elevation(cube), 1.2, l0 / 20) << p[0] << " " << p[1];
  }
}

TEST(KernelGauge, FollowsAWaveSmallerThanASpacing) {
  // The flat hexagonal layer deformed as a long wave does it, mass conserved: (x, y) ->
  // (x + xi sin kx, y / (1 + xi k cos kx)), so the surface over x' = x + xi sin kx is
  // H / (1 + xi k cos kx): a wave of 0.022 m = 0.22 l0, the forced wave of the 2D sloshing
  // validation in spacings. The gauge follows it to a tenth of its amplitude; the
  // highest-particle reading errs by more than a quarter of it (particles cross its band).
  const Real k = std::acos(-1.0), xi = 0.02 / k, depth = 12 * hex_row;
  const auto base = flat_water();
  ParticleStore<2> wave;
  for (const auto& p : base.get<field::Position>())
    wave.add_particle(Vec<2>(p[0] + xi * std::sin(k * p[0]), p[1] / (1 + xi * k * std::cos(k * p[0]))), Kind::fluid, 0);
  const Real amplitude = depth * xi * k;
  Real kernel_error = 0, top_error = 0;
  for (Real x = 1.0; x <= 3.0; x += 0.01) {
    const Real at = x + xi * std::sin(k * x), eta = depth / (1 + xi * k * std::cos(k * x));
    kernel_error = std::max(kernel_error, std::abs(elevation(wave, at, "kernel") - eta));
    top_error = std::max(top_error, std::abs(elevation(wave, at, "top") - eta));
  }
  EXPECT_LT(kernel_error, 0.1 * amplitude);
  EXPECT_GT(top_error, 0.25 * amplitude);
}

TEST(KernelGauge, ContinuousAlongATiltedSurface) {
  // The hexagonal packing cut by a plane of slope 0.5 (a row every two columns): along x the
  // gauge changes by less than 2 x the step (no jumps), the highest-particle reading by whole rows.
  const auto tilted = hexagonal_water([](Real x) { return 0.6 + 0.5 * (x - 2); });
  const Real dx = 0.01 * l0;
  Real kernel_jump = 0, top_jump = 0;
  for (Real x = 1.5; x < 2.5; x += dx) {
    kernel_jump = std::max(kernel_jump, std::abs(elevation(tilted, x + dx, "kernel") - elevation(tilted, x, "kernel")));
    top_jump = std::max(top_jump, std::abs(elevation(tilted, x + dx, "top") - elevation(tilted, x, "top")));
  }
  EXPECT_LT(kernel_jump, 2 * dx);
  EXPECT_GT(top_jump, 0.5 * hex_row);
}

TEST(KernelGauge, ADropAboveTheSurfaceIsNotReadAsTheSurface) {
  auto drop = flat_water();
  drop.add_particle(Vec<2>(2.0, 12 * hex_row + 3 * l0), Kind::fluid, 0);
  EXPECT_NEAR(elevation(drop, 2.0, "kernel"), elevation(flat_water(), 2.0, "kernel"), l0 / 20);
  EXPECT_NEAR(elevation(drop, 2.0, "top"), 12 * hex_row + 3.5 * l0, 1e-9);  // the top method reads the drop
}

TEST(KernelGauge, EmptyLineAndErrors) {
  EXPECT_TRUE(std::isnan(kernel_surface_height({}, 0.3, 0.025)));
  EXPECT_TRUE(std::isnan(elevation(flat_water(), 5.0, "kernel")));  // 1 m beyond the water
  auto spec = probe_spec("surface_elevation", {Kind::fluid}, {{"point", {1.0, 0}}, {"radius", {0.0}}});
  spec.options["method"] = "kernel";
  std::string m = message_of([&] { SurfaceElevationProbe<2>(spec, cases::test::setup2); });
  EXPECT_NE(m.find("probe 'p': key 'radius' must be > 0"), std::string::npos) << m;
  spec.options["method"] = "sonar";
  spec.values.erase("radius");
  m = message_of([&] { SurfaceElevationProbe<2>(spec, cases::test::setup2); });
  EXPECT_NE(m.find("probe 'p': key 'method' must be \"top\" or \"kernel\""), std::string::npos) << m;
  // The case reader: the keys, their units and the method's names.
  const auto c = cases::parse_case(cases::test::tank_case(), "case.toml",
                                {"probes.eta.type=\"surface_elevation\"", "probes.eta.point=[0.05, 0]",
                                 "probes.eta.method=\"kernel\"", "probes.eta.radius=\"30 mm\"",
                                 "probes.eta.region.kinds=[\"fluid\"]"});
  const auto& eta = c.probes.back();
  EXPECT_EQ(eta.options.at("method"), "kernel");
  EXPECT_DOUBLE_EQ(eta.values.at("radius").at(0), 0.03);
  m = message_of([&] {
    cases::parse_case(cases::test::tank_case(), "case.toml",
                   {"probes.eta.type=\"surface_elevation\"", "probes.eta.point=[0.05, 0]",
                    "probes.eta.method=\"sonar\"", "probes.eta.region.kinds=[\"fluid\"]"});
  });
  EXPECT_NE(m.find("probes.eta.method"), std::string::npos) << m;
}

}  // namespace
}  // namespace ryushi::fluid
