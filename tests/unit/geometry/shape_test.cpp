#include "ryushi/geometry/shape.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ryushi/core/error.hpp"
#include "ryushi/geometry/polygon.hpp"
#include "unit/geometry/test_support.hpp"

namespace ryushi::geometry {
namespace {

io::SourceRef where() { return {"case.toml", 12, "bodies.block.shape"}; }

using test::input_error;

const io::PolygonShape l_shape{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};

TEST(Shape, PolygonSignedDistanceAtKnownPoints) {
  for (bool reversed : {false, true}) {
    io::PolygonShape spec = l_shape;
    if (reversed) std::reverse(spec.vertices.begin(), spec.vertices.end());
    const auto s = make_shape<2>(spec, where());
    EXPECT_EQ(s->name(), "polygon");
    EXPECT_NEAR(s->signed_distance({0.5, 0.5}), -0.5, 1e-15);
    EXPECT_NEAR(s->signed_distance({1.5, 0.9}), -0.1, 1e-15);
    EXPECT_NEAR(s->signed_distance({0.2, 1.7}), -0.2, 1e-15);
    EXPECT_NEAR(s->signed_distance({1.5, 1.5}), 0.5, 1e-15);             // in the notch: two edges
    EXPECT_NEAR(s->signed_distance({2.5, 1.5}), std::sqrt(0.5), 1e-15);  // beyond the corner (2, 1)
    EXPECT_NEAR(s->signed_distance({1.2, 1.5}), 0.2, 1e-15);             // in the notch: edge x = 1
    EXPECT_NEAR(s->signed_distance({3.0, 0.5}), 1.0, 1e-15);
    EXPECT_NEAR(s->signed_distance({-1.0, -1.0}), std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(s->signed_distance({2.0, 0.5}), 0.0, 1e-15);
    const auto box = s->bounding_box();
    EXPECT_EQ(box.min, Vec<2>(0, 0));
    EXPECT_EQ(box.max, Vec<2>(2, 2));
  }
}

TEST(Shape, NonSimplePolygonIsRejected) {
  const io::PolygonShape bowtie{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}};
  const auto msg = input_error([&] { make_shape<2>(bowtie, where()); });
  EXPECT_NE(msg.find("case.toml:12"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cross"), std::string::npos) << msg;
  const io::PolygonShape two{{{0, 0}, {1, 1}}};
  EXPECT_THROW(make_shape<2>(two, where()), InputError);
  const io::PolygonShape fold{{{0, 0}, {2, 0}, {1, 0}, {1, 1}}};  // edges 0 and 1 overlap
  EXPECT_THROW(make_shape<2>(fold, where()), InputError);
}

TEST(Shape, CylinderSignedDistanceAtKnownPoints) {
  // Base centre origin, axis z, radius 1, height 2; then the same cylinder turned so that its
  // axis is u and the x axis goes to v: point (r, 0, t) maps to c + r v + t u.
  const Vec<3> u = Vec<3>(1, 2, 2) / 3.0, v = Vec<3>(2, -2, 1) / 3.0;  // orthonormal
  const Vec<3> c(0.3, -0.2, 0.5);
  for (bool turned : {false, true}) {
    const Vec<3> axis = turned ? Vec<3>(3 * u) : Vec<3>(0, 0, 1);
    const Vec<3> base = turned ? c : Vec<3>::Zero();
    const auto at = [&](Real r, Real t) -> Vec<3> {
      return turned ? Vec<3>(c + r * v + t * u) : Vec<3>(r, 0, t);
    };
    const io::CylinderShape solid{{base[0], base[1], base[2]}, {axis[0], axis[1], axis[2]}, 1.0, 2.0, 0.0};
    const auto s = make_shape<3>(solid, where());
    EXPECT_NEAR(s->signed_distance(at(2.0, 1.0)), 1.0, 1e-14);
    EXPECT_NEAR(s->signed_distance(at(0.0, 3.0)), 1.0, 1e-14);
    EXPECT_NEAR(s->signed_distance(at(2.0, 3.0)), std::sqrt(2.0), 1e-14);
    EXPECT_NEAR(s->signed_distance(at(0.0, 1.0)), -1.0, 1e-14);
    EXPECT_NEAR(s->signed_distance(at(0.5, 1.0)), -0.5, 1e-14);
    EXPECT_NEAR(s->signed_distance(at(0.5, 0.2)), -0.2, 1e-14);
    EXPECT_NEAR(s->layer_distance(at(2.0, 3.0)), 1.0, 1e-14);  // max-norm at the rim
    io::CylinderShape tube_spec = solid;
    tube_spec.inner_radius = 0.5;
    const auto tube = make_shape<3>(tube_spec, where());
    EXPECT_NEAR(tube->signed_distance(at(0.0, 1.0)), 0.5, 1e-14);  // on the axis, in the hole
    EXPECT_NEAR(tube->signed_distance(at(0.75, 1.0)), -0.25, 1e-14);
    EXPECT_NEAR(tube->signed_distance(at(0.9, 1.0)), -0.1, 1e-14);
    EXPECT_NEAR(tube->signed_distance(at(0.2, 3.0)), std::hypot(0.3, 1.0), 1e-14);
  }
  // Bounding box of the axis-z cylinder is exact.
  const auto s = make_shape<3>(io::CylinderShape{{0, 0, 0}, {0, 0, 5}, 1.0, 2.0, 0.0}, where());
  EXPECT_TRUE(s->bounding_box().min.isApprox(Vec<3>(-1, -1, 0)));
  EXPECT_TRUE(s->bounding_box().max.isApprox(Vec<3>(1, 1, 2)));
}

TEST(Shape, BoxBallAnnulusHalfSpaceLine) {
  const auto box = make_shape<2>(io::BoxShape{{0, 0}, {1, 0.5}}, where());
  EXPECT_EQ(box->name(), "rectangle");
  EXPECT_DOUBLE_EQ(box->signed_distance({0.5, 0.1}), -0.1);
  EXPECT_DOUBLE_EQ(box->signed_distance({2.0, 1.5}), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(box->layer_distance({2.0, 1.5}), 1.0);
  EXPECT_EQ(make_shape<3>(io::BoxShape{{0, 0, 0}, {1, 1, 1}}, where())->name(), "box");
  const auto ball = make_shape<3>(io::BallShape{{1, 1, 1}, 0.5}, where());
  EXPECT_EQ(ball->name(), "sphere");
  EXPECT_DOUBLE_EQ(ball->signed_distance({1, 1, 3}), 1.5);
  const auto ring = make_shape<2>(io::AnnulusShape{{0, 0}, 1.0, 2.0}, where());
  EXPECT_DOUBLE_EQ(ring->signed_distance({0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(ring->signed_distance({1.25, 0}), -0.25);
  EXPECT_DOUBLE_EQ(ring->signed_distance({0, -3}), 1.0);
  const auto half = make_shape<3>(io::HalfSpaceShape{{0, 0, 1}, {0, 0, -2}}, where());
  EXPECT_DOUBLE_EQ(half->signed_distance({5, 5, 0.25}), -0.75);
  EXPECT_DOUBLE_EQ(half->signed_distance({5, 5, 3}), 2.0);
  EXPECT_FALSE(half->bounding_box().bounded());
  const auto line = make_shape<2>(io::LineShape{{0, 0}, {1, 0}}, where());
  EXPECT_DOUBLE_EQ(line->signed_distance({0.5, 0.25}), 0.25);
  EXPECT_DOUBLE_EQ(line->signed_distance({2, 0}), 1.0);
}

TEST(Shape, WrongDimensionIsRejectedNamingTheSource) {
  const std::vector<std::string> messages = {
      input_error([] { make_shape<3>(l_shape, where()); }),
      input_error([] {
        make_shape<3>(io::AnnulusShape{{0, 0, 0}, 1, 2}, where());
      }),
      input_error([] {
        make_shape<2>(io::CylinderShape{{0, 0}, {0, 1}, 1, 1, 0}, where());
      }),
      input_error([] {
        make_shape<2>(io::BoxShape{{0, 0, 0}, {1, 1, 1}}, where());
      }),
      input_error([] {
        make_shape<3>(io::BallShape{{0, 0}, 1}, where());
      }),
      input_error([] {
        make_shape<2>(io::LineShape{{0, 0}, {1, 0, 0}}, where());
      }),
  };
  for (const auto& m : messages) EXPECT_EQ(m.rfind("case.toml:12: key 'bodies.block.shape'", 0), 0u) << m;
  EXPECT_NE(messages[0].find("polygon"), std::string::npos);
  EXPECT_NE(messages[2].find("cylinder"), std::string::npos);
}

TEST(Shape, InvalidSizesAreRejected) {
  EXPECT_THROW(make_shape<2>(io::BoxShape{{0, 0}, {1, 0}}, where()), InputError);
  EXPECT_THROW(make_shape<2>(io::BallShape{{0, 0}, 0.0}, where()), InputError);
  EXPECT_THROW(make_shape<2>(io::AnnulusShape{{0, 0}, 2, 1}, where()), InputError);
  EXPECT_THROW(make_shape<3>(io::CylinderShape{{0, 0, 0}, {0, 0, 0}, 1, 1, 0}, where()), InputError);
  EXPECT_THROW(make_shape<3>(io::CylinderShape{{0, 0, 0}, {0, 0, 1}, 1, 1, 1}, where()), InputError);
  EXPECT_THROW(make_shape<2>(io::HalfSpaceShape{{0, 0}, {0, 0}}, where()), InputError);
  EXPECT_THROW(make_shape<2>(io::LineShape{{1, 1}, {1, 1}}, where()), InputError);
}

}  // namespace
}  // namespace ryushi::geometry
