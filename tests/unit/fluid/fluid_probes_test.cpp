// The free-surface probes (pressure, surface_elevation, surge_front) against hand-built
// particle stores with known answers.
#include "ryushi/fluid/fluid_probes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "unit/case/probe_test_util.hpp"

namespace ryushi::fluid {
namespace {

using cases::test::message_of;
using cases::test::probe_spec;
using cases::test::setup2;

// --- pressure ------------------------------------------------------------------------------
TEST(PressureProbe, MeanOverTheRegionsParticlesWithinTheRadius) {
  ParticleStore<2> s;
  auto add = [&](Real x, Real y, Kind k, Real p) {
    const Index i = s.add_particle(Vec<2>(x, y), k, 0);
    s.add<field::Pressure>()[static_cast<std::size_t>(i)] = p;
  };
  add(0.5, 0.5, Kind::fluid, 1);
  add(0.6, 0.5, Kind::fluid, 3);
  add(0.5, 0.4, Kind::wall, 5);
  add(0.55, 0.5, Kind::dummy, 1000);  // no pressure: never counted
  add(0.5, 0.8, Kind::fluid, 7);      // 0.3 from the point: outside
  const io::ProbeSpec both = probe_spec("pressure", {Kind::fluid, Kind::wall, Kind::dummy},
                                        {{"point", {0.5, 0.5}}, {"radius", {0.15}}});
  EXPECT_DOUBLE_EQ(PressureProbe<2>(both, setup2).pressure(s), 3.0);  // (1 + 3 + 5) / 3
  auto fluid = both;
  fluid.region.kinds = {Kind::fluid};
  EXPECT_DOUBLE_EQ(PressureProbe<2>(fluid, setup2).pressure(s), 2.0);
  auto wide = fluid;
  wide.values["radius"] = {0.35};
  EXPECT_DOUBLE_EQ(PressureProbe<2>(wide, setup2).pressure(s), 11.0 / 3);
  auto empty = both;
  empty.values["point"] = {1.5, 1.5};
  EXPECT_TRUE(std::isnan(PressureProbe<2>(empty, setup2).pressure(s)));
}

TEST(PressureProbe, ErrorsNameTheProbe) {
  auto bad = probe_spec("pressure", {Kind::fluid}, {{"point", {0.5, 0.5}}, {"radius", {0.0}}});
  const std::string m = message_of([&] { PressureProbe<2>(bad, setup2); });
  EXPECT_NE(m.find("case.toml:7: key 'probes.p': probe 'p': key 'radius' must be > 0"), std::string::npos)
      << m;
  bad.values["radius"] = {0.1};
  ParticleStore<2> no_pressure;
  no_pressure.add_particle(Vec<2>(0.5, 0.5), Kind::fluid, 0);
  const std::string n = message_of([&] { PressureProbe<2>(bad, setup2).pressure(no_pressure); });
  EXPECT_NE(n.find("probe 'p': no field 'pressure'"), std::string::npos) << n;
}

// --- surface elevation and surge front ------------------------------------------------------
/// Columns c = 0..9 of (5 + c) fluid rows at l0 = 0.1 on a floor at y = 0 (a slope), and a wall
/// particle above them all.
ParticleStore<2> staircase() {
  ParticleStore<2> s;
  for (int c = 0; c < 10; ++c)
    for (int r = 0; r < 5 + c; ++r) s.add_particle(Vec<2>((c + 0.5) * 0.1, (r + 0.5) * 0.1), Kind::fluid, 0);
  s.add_particle(Vec<2>(0.35, 1.95), Kind::wall, 1);
  return s;
}

TEST(SurfaceElevationProbe, TopOfTheHighestFluidParticleInTheBand) {
  const auto s = staircase();
  auto spec = probe_spec("surface_elevation", {Kind::fluid, Kind::wall},
                         {{"point", {0.35, 123.0}}, {"width", {0.04}}});
  SurfaceElevationProbe<2> one_column(spec, setup2);
  EXPECT_EQ(one_column.up(), Vec<2>(0, 1));
  EXPECT_NEAR(one_column.elevation(s), 0.8, 1e-12);  // column 3: 8 rows (the wall above is not fluid)
  spec.values["point"] = {0.4, 0};
  spec.values["width"] = {0.06};
  EXPECT_NEAR(SurfaceElevationProbe<2>(spec, setup2).elevation(s), 0.9, 1e-12);  // columns 3 and 4
  spec.values.erase("width");  // default l0 = 0.1: columns 3 and 4 only (2 and 5 are 0.15 away)
  EXPECT_NEAR(SurfaceElevationProbe<2>(spec, setup2).elevation(s), 0.9, 1e-12);
  spec.values["point"] = {1.3, 0};
  EXPECT_TRUE(std::isnan(SurfaceElevationProbe<2>(spec, setup2).elevation(s)));
  spec.values["width"] = {-1};
  EXPECT_NE(message_of([&] { SurfaceElevationProbe<2>(spec, setup2); }).find("key 'width' must be > 0"),
            std::string::npos);
}

/// `follow`: the band moves with a motion boundary, p(t) = p + A sin(omega t) e (here A = 0.2,
/// omega = pi/2: columns 3, 5 and 1 at t = 0, 1, 3); an unknown boundary names the key.
TEST(SurfaceElevationProbe, FollowsAMotionBoundary) {
  const auto s = staircase();
  io::CaseSpec spec;
  spec.simulation.dimension = 2;
  spec.simulation.particle_spacing = 0.1;
  spec.simulation.end_time = 4;
  io::BoundarySpec shake;
  shake.name = "shake";
  shake.type = "motion";
  shake.options["law"] = "harmonic";
  shake.values["direction"] = {1, 0};
  shake.values["amplitude"] = {0.2};
  shake.values["angular_frequency"] = {std::acos(-1.0) / 2};
  spec.boundaries.push_back(shake);
  scheme::ProbeSetup setup = setup2;
  setup.spec = &spec;
  auto probe = probe_spec("surface_elevation", {Kind::fluid}, {{"point", {0.35, 0.0}}, {"width", {0.04}}});
  probe.options["follow"] = "shake";
  const SurfaceElevationProbe<2> p(probe, setup);
  EXPECT_NEAR(p.elevation(s, 0.0), 0.8, 1e-12);
  EXPECT_NEAR(p.elevation(s, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(p.elevation(s, 3.0), 0.6, 1e-12);
  probe.options["follow"] = "tank";
  const std::string m = message_of([&] { SurfaceElevationProbe<2>(probe, setup); });
  EXPECT_NE(m.find("key 'follow': no [boundary.tank] of type \"motion\""), std::string::npos) << m;
}

TEST(SurfaceElevationProbe, VerticalIsOppositeGravity) {
  // Gravity along -x: "up" is +x, the band is a horizontal strip around y = 0.75: rows 7 (y =
  // 0.75) are in columns 3..9; the farthest fluid centre along +x is 0.95 -> 1.0.
  const auto s = staircase();
  const auto spec = probe_spec("surface_elevation", {Kind::fluid}, {{"point", {0, 0.75}}, {"width", {0.04}}});
  SurfaceElevationProbe<2> sideways(spec, scheme::ProbeSetup{{}, 0.1, {-9.81, 0}});
  EXPECT_EQ(sideways.up(), Vec<2>(1, 0));
  EXPECT_NEAR(sideways.elevation(s), 1.0, 1e-12);
  // No gravity: the last axis.
  EXPECT_EQ(SurfaceElevationProbe<2>(spec, scheme::ProbeSetup{{}, 0.1, {0, 0}}).up(), Vec<2>(0, 1));
}

TEST(SurfaceElevationProbe, ThreeDimensionalSlopedSurface) {
  // Fluid columns over (i, j) in 6 x 6 at l0 = 0.05 with 2 + i + j rows: at (x, y) of column
  // (4, 1) the surface is (2 + 5) l0.
  ParticleStore<3> s;
  const Real l0 = 0.05;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 2 + i + j; ++k)
        s.add_particle(Vec<3>((i + 0.5) * l0, (j + 0.5) * l0, (k + 0.5) * l0), Kind::fluid, 0);
  const auto spec = probe_spec("surface_elevation", {Kind::fluid},
                               {{"point", {4.5 * l0, 1.5 * l0, 0}}, {"width", {0.4 * l0}}});
  SurfaceElevationProbe<3> probe(spec, scheme::ProbeSetup{{}, l0, {0, 0, -9.81}});
  EXPECT_NEAR(probe.elevation(s), 7 * l0, 1e-12);
}

TEST(SurgeFrontProbe, LeadingEdgeAlongTheDirection) {
  const auto s = staircase();
  auto spec = probe_spec("surge_front", {Kind::fluid}, {{"direction", {2, 0}}});
  EXPECT_NEAR(SurgeFrontProbe<2>(spec, setup2).front(s), 1.0, 1e-12);  // last column centre 0.95
  spec.values["direction"] = {-1, 0};
  EXPECT_NEAR(SurgeFrontProbe<2>(spec, setup2).front(s), -0.05 + 0.05, 1e-12);
  spec.values["direction"] = {0, 1};  // the fluid's top (the wall particle is not fluid)
  EXPECT_NEAR(SurgeFrontProbe<2>(spec, setup2).front(s), 1.4, 1e-12);
  spec.values["direction"] = {1, 1};
  EXPECT_NEAR(SurgeFrontProbe<2>(spec, setup2).front(s), (0.95 + 1.35) / std::sqrt(2.0) + 0.05, 1e-12);
  // A region near the floor: only particles with y <= 0.25 count; and a region with none.
  auto low = probe_spec("surge_front", {Kind::fluid}, {{"direction", {0, 1}}});
  low.region.shape = io::BoxShape{{-1, -1}, {2, 0.25}};
  EXPECT_NEAR(SurgeFrontProbe<2>(low, setup2).front(s), 0.3, 1e-12);
  low.region.kinds = {Kind::solid};
  EXPECT_TRUE(std::isnan(SurgeFrontProbe<2>(low, setup2).front(s)));
  spec.values["direction"] = {0, 0};
  EXPECT_NE(message_of([&] { SurgeFrontProbe<2>(spec, setup2); }).find("key 'direction' must not be zero"),
            std::string::npos);
}

}  // namespace
}  // namespace ryushi::fluid
