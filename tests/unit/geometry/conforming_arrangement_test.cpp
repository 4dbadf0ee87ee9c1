// Boundary-conforming arrangements (geometry/conforming_arrangement.hpp): every particle inside
// its shape, the boundary ones on it with the shape's outward normal, corners where two edges
// meet, every spacing at most l0, no two particles closer than half a spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ryushi/geometry/conforming_arrangement.hpp"
#include "ryushi/geometry/shape.hpp"
#include "test_support.hpp"

namespace ryushi::geometry {
namespace {

namespace place = field::boundary_place;
constexpr Real pi = std::numbers::pi;

struct Census {
  int inside = 0, edge = 0, corner = 0;
};

/// Checks every particle of `batch` against `shape`; `normal_at(x)` is the exact outward normal
/// of an edge point x (corners: the sum of their two edges').
template <class Normal>
Census check_arrangement(const ParticleBatch<2>& batch, const io::ShapeSpec& spec, Real l0, Normal&& normal_at) {
  const auto shape = make_shape<2>(spec, io::SourceRef{"case.toml", 1, "shape"});
  Census c;
  EXPECT_TRUE(batch.knows_boundary());
  EXPECT_EQ(batch.normals.size(), batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const Vec<2>& x = batch.positions[i];
    const Real d = shape->signed_distance(x);
    EXPECT_LE(d, 1e-12 * l0) << "particle " << i << " outside";
    EXPECT_LE(batch.spacings[i], l0 * (1 + 1e-12));
    EXPECT_GT(batch.spacings[i], 0.3 * l0);
    if (batch.places[i] == place::inside) {
      ++c.inside;
      EXPECT_LT(d, -0.3 * l0) << "inside particle " << i << " near the boundary";
      EXPECT_EQ(batch.normals[i], Vec<2>::Zero());
    } else {
      batch.places[i] == place::edge ? ++c.edge : ++c.corner;
      EXPECT_NEAR(d, 0, 1e-12 * l0) << "boundary particle " << i << " off the boundary";
      EXPECT_LT((batch.normals[i] - normal_at(x)).norm(), 1e-9) << "particle " << i;
    }
  }
  for (std::size_t i = 0; i < batch.size(); ++i)
    for (std::size_t j = i + 1; j < batch.size(); ++j)
      EXPECT_GT((batch.positions[i] - batch.positions[j]).norm(), 0.5 * std::min(batch.spacings[i], batch.spacings[j]))
          << i << " " << j;
  return c;
}

TEST(ConformingArrangement, QuarterRingOnAPolarGrid) {
  const Real a = 0.1, b = 0.2, l0 = 0.01;
  const io::ShapeSpec ring = io::AnnulusShape{{0, 0}, a, b, 0, pi / 2};
  const auto batch = conforming_particles(ring, Kind::solid, l0, Vec<2>::Constant(0.5));
  const auto c = check_arrangement(batch, ring, l0, [&](const Vec<2>& x) {
    const Real r = x.norm();
    Vec<2> n = Vec<2>::Zero();
    if (std::abs(r - a) < 1e-12) n -= x / r;
    if (std::abs(r - b) < 1e-12) n += x / r;
    if (std::abs(x.y()) < 1e-12) n += Vec<2>(0, -1);
    if (std::abs(x.x()) < 1e-12) n += Vec<2>(-1, 0);
    return n;
  });
  EXPECT_EQ(c.corner, 4);
  // 11 rings; ring k has ceil(pi/2 r_k / l0) arcs: 16 at r = a, 32 at r = b.
  EXPECT_EQ(c.edge, 15 + 31 + 2 * 9);
  EXPECT_NEAR(static_cast<Real>(batch.size()), pi / 4 * (b * b - a * a) / (l0 * l0), 0.15 * batch.size());
}

TEST(ConformingArrangement, WholeRingAndDiscHaveNoCorners) {
  const io::ShapeSpec ring = io::AnnulusShape{{1, 2}, 0.5, 1.0};
  const auto batch = conforming_particles(ring, Kind::solid, 0.1, Vec<2>::Constant(0.5));
  const auto c = check_arrangement(batch, ring, 0.1, [](const Vec<2>& x) {
    const Vec<2> d = x - Vec<2>(1, 2);
    return Vec<2>(d.norm() < 0.75 ? Vec<2>(-d.normalized()) : Vec<2>(d.normalized()));
  });
  EXPECT_EQ(c.corner, 0);
  EXPECT_EQ(c.edge, 32 + 63);
  const io::ShapeSpec disc = io::BallShape{{0, 0}, 1.0};
  const auto d = conforming_particles(disc, Kind::fluid, 0.1, Vec<2>::Constant(0.5));
  const auto cd = check_arrangement(d, disc, 0.1, [](const Vec<2>& x) { return Vec<2>(x.normalized()); });
  EXPECT_EQ(cd.edge, 63);
  EXPECT_EQ(d.positions.front(), Vec<2>::Zero());  // the centre particle
  // Every spacing at most l0: between the area's pi R^2 / l0^2 particles and 20 % more.
  EXPECT_GE(static_cast<Real>(d.size()), pi / 0.01);
  EXPECT_LE(static_cast<Real>(d.size()), 1.2 * pi / 0.01);
}

TEST(ConformingArrangement, QuadrilateralIsAMappedGrid) {
  const io::ShapeSpec quad = io::PolygonShape{{{1.5, 0.3}, {4.0, 0.8}, {3.4, 3.2}, {1.2, 2.4}}};
  const std::vector<Vec<2>> v = {{1.5, 0.3}, {4.0, 0.8}, {3.4, 3.2}, {1.2, 2.4}};
  const auto batch = conforming_particles(quad, Kind::solid, 0.2, Vec<2>::Constant(0.5));
  const auto c = check_arrangement(batch, quad, 0.2, [&](const Vec<2>& x) {
    Vec<2> n = Vec<2>::Zero();
    for (std::size_t e = 0; e < 4; ++e) {
      const Vec<2> d = v[(e + 1) % 4] - v[e];
      if (std::abs((x - v[e]).x() * d.y() - (x - v[e]).y() * d.x()) < 1e-9) n += Vec<2>(d.y(), -d.x()).normalized();
    }
    return n;
  });
  EXPECT_EQ(c.corner, 4);
  // ceil(2.55 / 0.2) = 13 and ceil(2.41 / 0.2) = 13 intervals: a 14 x 14 grid.
  EXPECT_EQ(batch.size(), 14u * 14u);
  EXPECT_EQ(c.edge, 4 * 12);
}

TEST(ConformingArrangement, OtherPolygonsHaveEdgeRowsAndTheLatticeInside) {
  const std::vector<Vec<2>> v = {{0, 0}, {2, 0}, {2, 1}, {1, 1.6}, {0, 1}};  // a pentagon, counter-clockwise
  io::PolygonShape spec;
  for (const auto& p : v) spec.vertices.push_back({p.x(), p.y()});
  const auto batch = conforming_particles(spec, Kind::solid, 0.1, Vec<2>::Constant(0.5));
  const auto c = check_arrangement(batch, spec, 0.1, [&](const Vec<2>& x) {
    Vec<2> n = Vec<2>::Zero();
    for (std::size_t e = 0; e < v.size(); ++e) {
      const Vec<2> a = v[e], d = v[(e + 1) % v.size()] - a;
      const Real t = (x - a).dot(d) / d.squaredNorm();
      if (t >= -1e-12 && t <= 1 + 1e-12 && std::abs((x - a).x() * d.y() - (x - a).y() * d.x()) < 1e-9)
        n += Vec<2>(d.y(), -d.x()).normalized();
    }
    return n;
  });
  EXPECT_EQ(c.corner, 5);
  EXPECT_EQ(c.edge + c.corner, 20 + 10 + 12 + 12 + 10);  // ceil(L_e / l0) per edge
}

TEST(ConformingArrangement, RectangleNodesAndRefusals) {
  const io::ShapeSpec rect = io::BoxShape{{0, 0}, {1, 0.45}};
  const auto batch = conforming_particles(rect, Kind::solid, 0.1, Vec<2>::Constant(0.5));
  EXPECT_EQ(batch.size(), 11u * 6u);  // 10 x ceil(4.5) = 5 intervals of 0.09
  EXPECT_NEAR(batch.spacings[0], std::sqrt(0.1 * 0.09), 1e-15);
  EXPECT_THROW(conforming_particles(io::HalfSpaceShape{{0, 0}, {0, 1}}, Kind::solid, 0.1, Vec<2>::Constant(0.5)),
               InputError);
  auto limited = [&] { conforming_particles(rect, Kind::solid, 0.1, Vec<2>::Constant(0.5), 10); };
  EXPECT_THROW(limited(), ParticleLimitError);
}

TEST(ConformingArrangement, SectorSignedDistanceAndArcs) {
  const auto sector = make_shape<2>(io::AnnulusShape{{0, 0}, 1, 2, 0, pi / 2}, io::SourceRef{});
  EXPECT_NEAR(sector->signed_distance({1.5, 0.2}), -0.2, 1e-15);   // nearest: the edge y = 0
  EXPECT_NEAR(sector->signed_distance({1.5, -0.5}), 0.5, 1e-15);   // below it
  EXPECT_NEAR(sector->signed_distance({-1, -1}), std::sqrt(5.0), 1e-15);  // nearest: the inner corners
  EXPECT_NEAR(sector->signed_distance({0, 0}), 1, 1e-15);
  EXPECT_NEAR(sector->signed_distance({3, 0}), 1, 1e-15);
  const auto arc = make_shape<2>(io::ArcShape{{0, 0}, 1, 0, pi / 2}, io::SourceRef{});
  EXPECT_NEAR(arc->signed_distance({0.5, 0.5 * std::sqrt(3.0)}), 0, 1e-15);
  EXPECT_NEAR(arc->signed_distance({-1, 0}), std::sqrt(2.0), 1e-15);  // nearest: the end (0, 1)
  EXPECT_THROW(make_shape<3>(io::ArcShape{{0, 0, 0}, 1, 0, pi}, io::SourceRef{}), InputError);
}

}  // namespace
}  // namespace ryushi::geometry
