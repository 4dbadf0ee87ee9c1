// The case keys of boundary-conforming bodies: shape "annulus" `angles` (a sector), body
// `arrangement` (its default and its refusals) and region `edge` (a named edge of one body's
// shape, resolved to a line or arc with its outward normal).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "case_test_util.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/io/case_shape_reader.hpp"

namespace ryushi::io {
namespace {

using test::error_of;
using test::replace;

const std::string ring_case = R"([simulation]
dimension = 2
solver = "static_solid"
particle_spacing = 0.01
domain_min = [-0.3, -0.3]
domain_max = [0.3, 0.3]

[materials.steel]
model = "elastic"
density = 7800.0
young = 210e9
poisson = 0.3

[bodies.ring]
kind = "solid"
material = "steel"
shape = { type = "annulus", center = [0.0, 0.0], inner_radius = 0.1, outer_radius = 0.2, angles = [0, 90] }

[bodies.plate]
kind = "solid"
material = "steel"
shape = { type = "polygon", vertices = [[0.21, 0.0], [0.29, 0.0], [0.29, 0.1], [0.25, 0.2]] }

[boundary.pressure]
type = "traction"
pressure = 1e6
region = { bodies = ["ring"], edge = "inner" }

[boundary.held]
type = "displacement"
region = { bodies = ["plate"], edge = "0" }
)";

CaseSpec parse(const std::string& text) { return cases::parse_case(text, "case.toml", {}); }

TEST(EdgeAndArrangement, AnnulusAnglesMakeASector) {
  const CaseSpec c = parse(ring_case);
  const auto& ring = std::get<AnnulusShape>(*c.bodies[0].shape);
  EXPECT_DOUBLE_EQ(ring.start_angle, 0);
  EXPECT_DOUBLE_EQ(ring.sweep, std::numbers::pi / 2);
  EXPECT_TRUE(ring.sector());
  const auto whole = parse(replace(ring_case, ", angles = [0, 90]", ""));
  EXPECT_FALSE(std::get<AnnulusShape>(*whole.bodies[0].shape).sector());
  for (const char* bad : {"[90, 0]", "[0, 400]", "[10]"})
    EXPECT_NE(error_of(replace(ring_case, "[0, 90]", bad)).find("bodies.ring.shape.angles"), std::string::npos) << bad;
}

TEST(EdgeAndArrangement, SolidsWithCurvedOrSlantedEdgesConformByDefault) {
  const CaseSpec c = parse(ring_case);
  EXPECT_EQ(c.bodies[0].arrangement, Arrangement::conforming);  // an annulus
  EXPECT_EQ(c.bodies[1].arrangement, Arrangement::conforming);  // a slanted polygon edge
  const auto rect = parse(replace(replace(ring_case, "edge = \"0\"", "edge = \"ymin\""), R"(shape = { type = "polygon", vertices = [[0.21, 0.0], [0.29, 0.0], [0.29, 0.1], [0.25, 0.2]] })",
                                  R"(shape = { type = "rectangle", min = [0.21, 0.0], max = [0.29, 0.1] })"));
  EXPECT_EQ(rect.bodies[1].arrangement, Arrangement::lattice);  // a rectangle keeps the lattice
  // A solid ring on the lattice would have a staircase for a surface: refused, naming the key.
  const std::string e = error_of(replace(ring_case, "kind = \"solid\"\nmaterial = \"steel\"\nshape = { type = \"annulus\"",
                                         "kind = \"solid\"\nmaterial = \"steel\"\narrangement = \"lattice\"\nshape = { type = \"annulus\""));
  EXPECT_NE(e.find("key 'bodies.ring.arrangement': a solid annulus on the lattice has a staircase"), std::string::npos) << e;
  const std::string sphere = error_of(replace(ring_case, "kind = \"solid\"\nmaterial = \"steel\"\nshape = { type = \"annulus\"",
                                              "kind = \"solid\"\nmaterial = \"steel\"\narrangement = \"conforming\"\nplacement = \"outside\"\nshape = { type = \"annulus\""));
  EXPECT_NE(sphere.find("bodies.ring"), std::string::npos) << sphere;
}

TEST(EdgeAndArrangement, AnEdgeBecomesTheRegionsPieceAndNormal) {
  const CaseSpec c = parse(ring_case);
  const RegionSpec& inner = c.boundaries[0].region;
  ASSERT_TRUE(inner.edge.has_value());
  EXPECT_EQ(inner.bodies, std::vector<std::string>{"ring"});
  const auto& arc = std::get<ArcShape>(*inner.shape);
  EXPECT_DOUBLE_EQ(arc.radius, 0.1);
  EXPECT_DOUBLE_EQ(arc.sweep, std::numbers::pi / 2);
  EXPECT_EQ(inner.edge->radial, -1);  // the inner arc's outward normal points to the centre
  const RegionSpec& held = c.boundaries[1].region;
  const auto& line = std::get<LineShape>(*held.shape);
  EXPECT_EQ(line.start, (Point{0.21, 0.0}));
  EXPECT_EQ(line.end, (Point{0.29, 0.0}));
  EXPECT_NEAR(held.edge->normal[0], 0, 1e-15);  // counter-clockwise polygon: edge 0 faces -y
  EXPECT_NEAR(held.edge->normal[1], -1, 1e-15);
}

TEST(EdgeAndArrangement, ShapeEdgesNameEveryEdgeWithItsOutwardNormal) {
  const auto sector = shape_edges(AnnulusShape{{0, 0}, 1, 2, 0, std::numbers::pi / 2}, 2);
  ASSERT_EQ(sector.size(), 4u);
  EXPECT_EQ(sector[2].spec.name, "start");  // along +x, its outside is -y
  EXPECT_NEAR(sector[2].spec.normal[1], -1, 1e-15);
  EXPECT_EQ(sector[3].spec.name, "end");  // along +y, its outside is -x
  EXPECT_NEAR(sector[3].spec.normal[0], -1, 1e-15);
  // Clockwise vertices: the normals still point out.
  const auto cw = shape_edges(PolygonShape{{{0, 0}, {0, 1}, {1, 1}, {1, 0}}}, 2);
  EXPECT_NEAR(cw[0].spec.normal[0], -1, 1e-15);  // the edge x = 0
  EXPECT_EQ(shape_edges(BoxShape{{0, 0}, {1, 1}}, 2)[1].spec.name, "xmax");
  EXPECT_TRUE(shape_edges(BoxShape{{0, 0, 0}, {1, 1, 1}}, 3).empty());
}

TEST(EdgeAndArrangement, BadEdgesNameTheKey) {
  const std::string unknown = error_of(replace(ring_case, "edge = \"inner\"", "edge = \"inside\""));
  EXPECT_NE(unknown.find("key 'boundary.pressure.region.edge': shape 'annulus' has no edge 'inside' (edges: inner, outer, "
                         "start, end)"), std::string::npos) << unknown;
  const std::string two = error_of(replace(ring_case, "bodies = [\"ring\"], edge", "bodies = [\"ring\", \"plate\"], edge"));
  EXPECT_NE(two.find("an edge belongs to one body"), std::string::npos) << two;
  const std::string both = error_of(replace(ring_case, "bodies = [\"ring\"], edge = \"inner\"",
                                            "bodies = [\"ring\"], edge = \"inner\", shape = { type = \"circle\", center = [0, 0], radius = 1 }"));
  EXPECT_NE(both.find("give either shape or edge"), std::string::npos) << both;
  const std::string none = error_of(replace(ring_case, "bodies = [\"ring\"], edge", "bodies = [\"rin\"], edge"));
  EXPECT_NE(none.find("no body 'rin'"), std::string::npos) << none;
}

}  // namespace
}  // namespace ryushi::io
