#include "ryushi/geometry/body_generator.hpp"

#include <Eigen/Geometry>
#include <numbers>

#include "unit/geometry/test_support.hpp"

namespace ryushi::geometry {
namespace {

using test::body;
using test::input_error;
using test::lattice_set;

TEST(BodyGenerator, RectangleAtCellCentres) {
  ParticleStore<2> s;
  const auto r = generate_body<2>(body("water", Kind::fluid, io::BoxShape{{0, 0}, {1, 0.5}}), 3, 0.1, s);
  EXPECT_EQ(r.total(), 50);
  EXPECT_EQ(r.count(Kind::fluid), 50);
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.spacing, 0.1);
  ASSERT_EQ(s.local_count(), 50);
  const auto k = lattice_set<2>(s, 0.1, 0.5);
  std::set<std::array<long, 2>> expected;
  for (long i = 0; i < 10; ++i)
    for (long j = 0; j < 5; ++j) expected.insert({i, j});
  EXPECT_EQ(k, expected);  // 0.05 .. 0.95 by 0.05 .. 0.45
  for (Index i = 0; i < s.local_count(); ++i) {
    EXPECT_EQ(s.get<field::Body>()[i], 3);
    EXPECT_EQ(s.get<field::Spacing>()[i], 0.1);
  }
  EXPECT_FALSE(s.has<field::Velocity>());
}

TEST(BodyGenerator, RectangleAtNodesIncludesTheBoundary) {
  ParticleStore<2> s;
  auto b = body("water", Kind::fluid, io::BoxShape{{0, 0}, {1, 0.5}});
  b.lattice_offset = {0, 0};
  EXPECT_EQ(generate_body<2>(b, 0, 0.1, s).total(), 66);  // 11 x 6
  std::set<std::array<long, 2>> expected;
  for (long i = 0; i <= 10; ++i)
    for (long j = 0; j <= 5; ++j) expected.insert({i, j});
  EXPECT_EQ(lattice_set<2>(s, 0.1, 0.0), expected);
}

TEST(BodyGenerator, BoxAndVelocity) {
  ParticleStore<3> s;
  auto b = body("block", Kind::solid, io::BoxShape{{0, 0, 0}, {1, 0.5, 0.3}});
  b.initial_velocity = {1, 2, 3};
  b.spacing = 0.1;
  const auto r = generate_body<3>(b, 1, 0.05, s);  // body spacing overrides the default
  EXPECT_EQ(r.count(Kind::solid), 150);
  EXPECT_EQ(lattice_set<3>(s, 0.1, 0.5).size(), 150u);
  for (Index i = 0; i < s.local_count(); ++i) EXPECT_EQ(s.get<field::Velocity>()[i], Vec<3>(1, 2, 3));
  auto bad = b;
  bad.initial_velocity = {1, 2};
  EXPECT_NE(input_error([&] { generate_body<3>(bad, 1, 0.1, s); }).find("case.toml:7"), std::string::npos);
  EXPECT_EQ(s.local_count(), 150);  // unchanged by the failed body
}

// Number of cell-centred lattice points (i + 1/2, j + 1/2) l0 with inner <= r <= outer, by
// integer arithmetic: (2i + 1)^2 + (2j + 1)^2 against (2 R / l0)^2 (given as 2R/l0).
long disc_count(long two_inner, long two_outer) {
  long n = 0;
  for (long i = -two_outer; i <= two_outer; ++i)
    for (long j = -two_outer; j <= two_outer; ++j) {
      const long q = (2 * i + 1) * (2 * i + 1) + (2 * j + 1) * (2 * j + 1);
      if (q <= two_outer * two_outer && q >= two_inner * two_inner) ++n;
    }
  return n;
}

TEST(BodyGenerator, CircleMatchesLatticeCountAndArea) {
  // R = 0.5, l0 = 0.01: (2R/l0)^2 = 10000 is not a sum of two odd squares (those are 2 mod 8),
  // so no lattice point lies on the circle and the exact count is unambiguous.
  ParticleStore<2> s;
  const Real l0 = 0.01, radius = 0.5;
  const auto r = generate_body<2>(body("drop", Kind::fluid, io::BallShape{{0, 0}, radius}), 0, l0, s);
  EXPECT_EQ(r.total(), disc_count(0, 100));
  // Cells whose centre is inside but not the whole cell (or the reverse) lie within l0/sqrt2 of
  // the circle: |N l0^2 - pi R^2| <= area of that band = 2 sqrt2 pi R l0.
  const Real area = std::numbers::pi * radius * radius;
  EXPECT_LE(std::abs(r.total() * l0 * l0 - area), 2 * std::sqrt(2.0) * std::numbers::pi * radius * l0);
}

TEST(BodyGenerator, AnnulusMatchesLatticeCount) {
  ParticleStore<2> s;
  const auto r = generate_body<2>(body("ring", Kind::solid, io::AnnulusShape{{0, 0}, 0.2, 0.5}), 0, 0.01, s);
  EXPECT_EQ(r.total(), disc_count(40, 100));
  const auto& x = s.get<field::Position>();
  for (Index i = 0; i < s.local_count(); ++i) {
    EXPECT_GE(x[i].norm(), 0.2);
    EXPECT_LE(x[i].norm(), 0.5);
  }
}

TEST(BodyGenerator, SphereMatchesLatticeCount) {
  // R = 0.5, l0 = 0.05: (2R/l0)^2 = 400; sums of three odd squares are 3 mod 8.
  ParticleStore<3> s;
  const auto r = generate_body<3>(body("ball", Kind::solid, io::BallShape{{0, 0, 0}, 0.5}), 0, 0.05, s);
  long n = 0;
  for (long i = -20; i <= 20; ++i)
    for (long j = -20; j <= 20; ++j)
      for (long k = -20; k <= 20; ++k)
        n += (2 * i + 1) * (2 * i + 1) + (2 * j + 1) * (2 * j + 1) + (2 * k + 1) * (2 * k + 1) <= 400;
  EXPECT_EQ(r.total(), n);
}

TEST(BodyGenerator, CylinderAndTube) {
  // Axis z: the count is the disc count times the number of layers.
  for (Real inner : {0.0, 0.2}) {
    ParticleStore<3> s;
    const auto r = generate_body<3>(
        body("pipe", Kind::solid, io::CylinderShape{{0, 0, 0}, {0, 0, 1}, 0.5, 0.3, inner}), 0, 0.05, s);
    EXPECT_EQ(r.total(), disc_count(std::lround(2 * inner / 0.05), 20) * 6);
  }
  // A tilted tube against a brute-force test of every lattice point of a larger box.
  const Vec<3> c(0.1, 0.2, -0.1), a = Vec<3>(1, 2, 2) / 3.0;
  ParticleStore<3> s;
  generate_body<3>(
      body("pipe", Kind::solid, io::CylinderShape{{c[0], c[1], c[2]}, {2, 4, 4}, 0.4, 0.6, 0.25}), 0, 0.05,
      s);
  std::set<std::array<long, 3>> expected;
  for (long i = -40; i <= 40; ++i)
    for (long j = -40; j <= 40; ++j)
      for (long k = -40; k <= 40; ++k) {
        const Vec<3> x = 0.05 * Vec<3>(i + 0.5, j + 0.5, k + 0.5);
        const Real t = (x - c).dot(a), r = (x - c).cross(a).norm();
        if (t >= 0 && t <= 0.6 && r >= 0.25 && r <= 0.4) expected.insert({i, j, k});
      }
  EXPECT_GT(expected.size(), 1000u);
  EXPECT_EQ(lattice_set<3>(s, 0.05, 0.5), expected);
}

TEST(BodyGenerator, LShapedPolygonEitherOrientation) {
  io::PolygonShape l_shape{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  ParticleStore<2> ccw, cw;
  generate_body<2>(body("l", Kind::fluid, l_shape), 0, 0.1, ccw);
  std::reverse(l_shape.vertices.begin(), l_shape.vertices.end());
  generate_body<2>(body("l", Kind::fluid, l_shape), 0, 0.1, cw);
  const auto a = lattice_set<2>(ccw, 0.1, 0.5), b = lattice_set<2>(cw, 0.1, 0.5);
  EXPECT_EQ(a, b);
  std::set<std::array<long, 2>> expected;  // union of [0,2]x[0,1] and [0,1]x[1,2]
  for (long i = 0; i < 20; ++i)
    for (long j = 0; j < 20; ++j)
      if (j < 10 || i < 10) expected.insert({i, j});
  EXPECT_EQ(a, expected);
  EXPECT_EQ(a.size(), 300u);
}

// Tank around the cavity [0,1] x [0,0.5], l0 = 0.1, 2 wall + 2 dummy layers (cell-centred).
io::BodySpec tank() {
  auto b = body("tank", Kind::wall, io::BoxShape{{0, 0}, {1, 0.5}});
  b.placement = io::Placement::outside;
  b.wall_layers = 2;
  b.dummy_layers = 2;
  return b;
}

TEST(BodyGenerator, ClosedTankLayersCountedByHand) {
  ParticleStore<2> s;
  const auto r = generate_body<2>(tank(), 0, 0.1, s);
  // Wall: the 14 x 9 points within 0.2 of the cavity (max-norm), less the 50 inside it.
  EXPECT_EQ(r.count(Kind::wall), 14 * 9 - 50);
  // Dummy: the 18 x 13 points within 0.4, less those within 0.2.
  EXPECT_EQ(r.count(Kind::dummy), 18 * 13 - 14 * 9);
  EXPECT_EQ(r.total(), s.local_count());
  lattice_set<2>(s, 0.1, 0.5);  // on the lattice, no duplicates
}

TEST(BodyGenerator, OpenTopTankLayersCountedByHand) {
  auto b = tank();
  b.open_sides = {"ymax"};
  ParticleStore<2> s;
  const auto r = generate_body<2>(b, 0, 0.1, s);
  // Wall: bottom 2 rows x 14 + 2 sides x 2 columns x 5 rows (side walls stop at y = 0.5).
  EXPECT_EQ(r.count(Kind::wall), 2 * 14 + 2 * 2 * 5);
  // Dummy: bottom 2 rows x 18 + 2 sides x 2 columns x 7 rows.
  EXPECT_EQ(r.count(Kind::dummy), 2 * 18 + 2 * 2 * 7);
  const auto& x = s.get<field::Position>();
  const auto& kind = s.get<field::ParticleKind>();
  Real top = -1;
  for (Index i = 0; i < s.local_count(); ++i) {
    top = std::max(top, x[i].y());
    // A wall particle is within 2 l0 of the cavity in max-norm, a dummy one within 2..4 l0.
    const Real d = std::max({-x[i].x(), x[i].x() - 1, -x[i].y()});
    EXPECT_GT(d, 0);
    EXPECT_LE(d, kind[i] == Kind::wall ? 0.2 : 0.4);
    if (kind[i] == Kind::dummy) {
      EXPECT_GT(d, 0.2);
    }
  }
  EXPECT_DOUBLE_EQ(top, 0.45);
}

TEST(BodyGenerator, TankAndWaterShareTheLatticeAtDistanceL0) {
  auto b = tank();
  b.open_sides = {"ymax"};
  ParticleStore<2> s;
  generate_body<2>(body("water", Kind::fluid, io::BoxShape{{0, 0}, {1, 0.4}}), 0, 0.1, s);
  const auto walls = generate_body<2>(b, 1, 0.1, s);
  const auto all = lattice_set<2>(s, 0.1, 0.5);  // no duplicates across the two bodies
  EXPECT_EQ(all.size(), static_cast<std::size_t>(s.local_count()));
  // Every wall particle next to the cavity (first layer) is exactly l0 from a fluid particle or
  // from the free part of the cavity; the closest wall-fluid pair is l0 apart.
  const auto& x = s.get<field::Position>();
  Real closest = 1e9;
  for (Index i = 0; i < 40; ++i)
    for (Index j = walls.first; j < s.local_count(); ++j) closest = std::min(closest, (x[i] - x[j]).norm());
  EXPECT_NEAR(closest, 0.1, 1e-12);
}

TEST(BodyGenerator, EveryBodyOfACaseInOrder) {
  io::CaseSpec c;
  c.simulation.particle_spacing = 0.1;
  c.bodies = {body("water", Kind::fluid, io::BoxShape{{0, 0}, {1, 0.4}}), tank()};
  ParticleStore<2> s;
  const auto r = generate_bodies<2>(c, s);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].total(), 40);
  EXPECT_EQ(r[1].first, 40);
  EXPECT_EQ(r[1].total(), s.local_count() - 40);
  EXPECT_EQ(s.get<field::Body>()[39], 0);
  EXPECT_EQ(s.get<field::Body>()[40], 1);
}

TEST(BodyGenerator, WallObstacleIsLayeredFromItsBoundary) {
  auto b = body("obstacle", Kind::wall, io::BoxShape{{0, 0}, {1, 1}});
  b.wall_layers = 1;
  b.dummy_layers = 1;
  ParticleStore<2> s;
  const auto r = generate_body<2>(b, 0, 0.1, s);
  EXPECT_EQ(r.count(Kind::wall), 100 - 64);  // outer ring of the 10 x 10 points
  EXPECT_EQ(r.count(Kind::dummy), 64 - 36);  // next ring; the 6 x 6 core is dropped
  b.wall_layers = b.dummy_layers = 0;
  ParticleStore<2> full;
  EXPECT_EQ(generate_body<2>(b, 0, 0.1, full).count(Kind::wall), 100);
}

TEST(BodyGenerator, LineRowFitsTheSegment) {
  ParticleStore<2> s;
  const auto r = generate_body<2>(body("plate", Kind::thin_wall, io::LineShape{{0, 0}, {0, 1}}), 2, 0.3, s);
  ASSERT_EQ(r.count(Kind::thin_wall), 4);  // round(1 / 0.3) + 1
  EXPECT_DOUBLE_EQ(r.spacing, 1.0 / 3.0);
  const auto& x = s.get<field::Position>();
  for (Index i = 0; i < 4; ++i) {
    EXPECT_NEAR(x[i].y(), i / 3.0, 1e-15);
    EXPECT_EQ(x[i].x(), 0.0);
    EXPECT_DOUBLE_EQ(s.get<field::Spacing>()[i], 1.0 / 3.0);
  }
  EXPECT_EQ(x[3], Vec<2>(0, 1));  // the end point exactly
  ParticleStore<3> s3;
  EXPECT_EQ(
      generate_body<3>(body("rod", Kind::thin_wall, io::LineShape{{0, 0, 0}, {0.3, 0.4, 0}}), 0, 0.1, s3)
          .total(),
      6);
}

TEST(BodyGenerator, InvalidBodiesNameTheBody) {
  ParticleStore<2> s;
  auto half = body("floor", Kind::wall, io::HalfSpaceShape{{0, 0}, {0, 1}});
  auto outside_fluid = tank();
  outside_fluid.kind = Kind::fluid;
  auto bad_side = tank();
  bad_side.open_sides = {"top"};
  auto circle_side = body("c", Kind::wall, io::BallShape{{0, 0}, 1});
  circle_side.placement = io::Placement::outside;
  circle_side.wall_layers = 1;
  circle_side.open_sides = {"ymax"};
  auto none = body("none", Kind::fluid, io::BoxShape{{0, 0}, {1, 1}});
  none.shape.reset();
  auto tiny = body("tiny", Kind::fluid, io::BallShape{{0.0, 0.0}, 0.01});
  for (const auto* b : {&half, &outside_fluid, &bad_side, &circle_side, &none, &tiny}) {
    const auto m = input_error([&] { generate_body<2>(*b, 0, 0.1, s); });
    EXPECT_EQ(m.rfind("case.toml:7: key 'bodies." + b->name + "': body '" + b->name + "': ", 0), 0u) << m;
  }
  EXPECT_NE(input_error([&] { generate_body<2>(tank(), 0, 0.0, s); }).find("spacing"), std::string::npos);
  EXPECT_EQ(s.local_count(), 0);
}

}  // namespace
}  // namespace ryushi::geometry
