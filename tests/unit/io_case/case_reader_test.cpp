#include "ryushi/case/registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "case_test_util.hpp"

namespace ryushi::io {
namespace {

using test::data_dir;

TEST(CaseReader, SmallCaseHasDefaults) {
  const CaseSpec c = cases::parse_case(test::small_case, "dir/small.toml");
  EXPECT_EQ(c.file, "dir/small.toml");
  EXPECT_EQ(c.simulation.name, "small");  // the file's stem
  EXPECT_EQ(c.simulation.solvers, std::vector<std::string>{"none"});
  EXPECT_EQ(c.simulation.time_step, 0.0);
  EXPECT_EQ(c.simulation.gravity, (Point{0, 0}));
  EXPECT_EQ(c.mps.re_number_density, 2.1);
  EXPECT_EQ(c.mps.re_gradient, 3.1);
  EXPECT_EQ(c.mps.re_laplacian, 4.0);
  EXPECT_EQ(c.mps.surface_threshold, 0.97);
  EXPECT_EQ(c.output.interval, 0.0);
  EXPECT_TRUE(c.output.fields.empty());
  EXPECT_TRUE(c.output.picture);
  EXPECT_EQ(c.output.picture_field, "kind");
  ASSERT_EQ(c.materials.size(), 2u);  // file order
  EXPECT_EQ(c.materials[0].name, "water");
  EXPECT_EQ(c.materials[0].kinematic_viscosity, 0.0);
  EXPECT_EQ(c.materials[1].name, "steel");
  EXPECT_EQ(c.materials[1].plane, "stress");
  ASSERT_EQ(c.bodies.size(), 2u);
  const BodySpec& tank = c.bodies[0];
  EXPECT_EQ(tank.name, "tank");
  EXPECT_EQ(tank.wall_layers, 2);
  EXPECT_EQ(tank.dummy_layers, 2);
  EXPECT_EQ(tank.spacing, 0.01);
  EXPECT_EQ(tank.lattice_offset, (Point{0.5, 0.5}));
  EXPECT_TRUE(tank.material.empty());
  EXPECT_TRUE(tank.initial_velocity.empty());
  const BodySpec& water = c.bodies[1];
  EXPECT_EQ(water.wall_layers, 0);
  EXPECT_EQ(water.dummy_layers, 0);
  EXPECT_EQ(water.source.line, test::line_of(test::small_case, "[bodies.water]"));
  EXPECT_EQ(c.body_id("water"), 1);
}

TEST(CaseReader, Full2dCaseRoundTrips) {
  const std::string path = data_dir + "/full_2d.toml";
  const CaseSpec c = cases::read_case(path);
  const SimulationSpec& s = c.simulation;
  EXPECT_EQ(s.name, "dam_break");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_DOUBLE_EQ(s.particle_spacing, 0.005);
  EXPECT_DOUBLE_EQ(s.end_time, 0.2);
  EXPECT_EQ(s.time_step, 1e-4);
  EXPECT_DOUBLE_EQ(s.domain_min[0], -0.05);
  EXPECT_DOUBLE_EQ(s.domain_min[1], -0.05);
  EXPECT_EQ(s.domain_max, (Point{1.05, 0.7}));
  EXPECT_EQ(s.gravity, (Point{0, -9.81}));
  EXPECT_EQ(c.mps.re_gradient, 2.5);
  EXPECT_EQ(c.mps.re_laplacian, 3.1);
  EXPECT_EQ(c.mps.surface_threshold, 0.95);
  EXPECT_DOUBLE_EQ(c.output.interval, 0.01);
  EXPECT_EQ(c.output.fields, (std::vector<std::string>{"kind", "pressure"}));
  EXPECT_FALSE(c.output.picture);
  EXPECT_EQ(c.output.picture_field, "pressure");

  ASSERT_EQ(c.materials.size(), 2u);
  const MaterialSpec& water = *c.find_material("water");
  EXPECT_EQ(water.model, "fluid");
  EXPECT_EQ(water.density, 1000.0);
  EXPECT_EQ(water.kinematic_viscosity, 1e-6);
  const MaterialSpec& rubber = *c.find_material("rubber");
  EXPECT_EQ(rubber.model, "elastic");
  EXPECT_DOUBLE_EQ(rubber.density, 1100.0);
  EXPECT_DOUBLE_EQ(rubber.young, 10e6);
  EXPECT_EQ(rubber.poisson, 0.45);
  EXPECT_EQ(rubber.plane, "strain");

  ASSERT_EQ(c.bodies.size(), 5u);
  const std::vector<std::string> order = {"tank", "water", "gate", "block", "imported"};
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(c.bodies[i].name, order[i]);
  const BodySpec& tank = c.bodies[0];
  EXPECT_EQ(tank.kind, Kind::wall);
  EXPECT_EQ(tank.placement, Placement::outside);
  EXPECT_EQ(tank.wall_layers, 1);
  EXPECT_EQ(tank.dummy_layers, 3);
  EXPECT_EQ(tank.open_sides, (std::vector<std::string>{"ymax"}));
  ASSERT_TRUE(tank.shape && std::holds_alternative<BoxShape>(*tank.shape));
  EXPECT_EQ(std::get<BoxShape>(*tank.shape).min, (Point{0, 0}));
  EXPECT_EQ(std::get<BoxShape>(*tank.shape).max, (Point{1, 0.6}));
  EXPECT_EQ(tank.source.file, path);
  EXPECT_EQ(tank.source.line, 37);

  const BodySpec& fluid = c.bodies[1];
  EXPECT_EQ(fluid.kind, Kind::fluid);
  EXPECT_EQ(fluid.material, "water");
  ASSERT_TRUE(std::holds_alternative<PolygonShape>(*fluid.shape));
  EXPECT_EQ(std::get<PolygonShape>(*fluid.shape).vertices,
            (std::vector<Point>{{0, 0}, {0.25, 0}, {0.25, 0.5}, {0, 0.5}}));
  EXPECT_EQ(fluid.initial_velocity, (Point{0.5, 0}));

  const BodySpec& gate = c.bodies[2];
  EXPECT_EQ(gate.kind, Kind::thin_wall);
  EXPECT_DOUBLE_EQ(gate.spacing, 0.0025);
  EXPECT_EQ(gate.lattice_offset, (Point{0, 0}));
  ASSERT_TRUE(std::holds_alternative<LineShape>(*gate.shape));
  EXPECT_EQ(std::get<LineShape>(*gate.shape).start, (Point{0.3, 0}));
  EXPECT_EQ(std::get<LineShape>(*gate.shape).end, (Point{0.3, 0.4}));

  const auto& ring = std::get<AnnulusShape>(*c.bodies[3].shape);
  EXPECT_EQ(ring.center, (Point{0.7, 0.1}));
  EXPECT_DOUBLE_EQ(ring.inner_radius, 0.02);
  EXPECT_DOUBLE_EQ(ring.outer_radius, 0.05);

  const BodySpec& imported = c.bodies[4];
  EXPECT_FALSE(imported.shape.has_value());
  EXPECT_EQ(std::filesystem::path(imported.csv_file),
            (std::filesystem::path(data_dir) / "points.csv").lexically_normal());
  EXPECT_TRUE(std::filesystem::exists(imported.csv_file));

  ASSERT_EQ(c.boundaries.size(), 1u);
  const BoundarySpec& push = c.boundaries[0];
  EXPECT_EQ(push.name, "push");
  EXPECT_EQ(push.type, "initial_velocity");
  EXPECT_EQ(push.values.at("value"), (Point{1, 0}));
  EXPECT_TRUE(push.options.empty());
  ASSERT_TRUE(push.region.shape.has_value());
  const auto& ball = std::get<BallShape>(*push.region.shape);
  EXPECT_EQ(ball.center, (Point{0.1, 0.1}));
  EXPECT_DOUBLE_EQ(ball.radius, 0.05);
  EXPECT_EQ(push.region.bodies, (std::vector<std::string>{"water"}));
  EXPECT_EQ(push.region.kinds, (std::vector<Kind>{Kind::fluid}));

  ASSERT_EQ(c.probes.size(), 2u);
  EXPECT_EQ(c.probes[0].name, "mean_pressure");
  EXPECT_EQ(c.probes[0].type, "field");
  EXPECT_EQ(c.probes[0].field, "pressure");
  EXPECT_EQ(c.probes[0].statistic, "mean");
  EXPECT_FALSE(c.probes[0].region.shape.has_value());
  EXPECT_EQ(c.probes[0].region.kinds, (std::vector<Kind>{Kind::fluid, Kind::wall}));
  EXPECT_EQ(c.probes[1].statistic, "max");
  const auto& half = std::get<HalfSpaceShape>(*c.probes[1].region.shape);
  EXPECT_EQ(half.point, (Point{0, 0.3}));
  EXPECT_EQ(half.normal, (Point{0, 1}));
}

TEST(CaseReader, Full3dCaseRoundTrips) {
  const CaseSpec c = cases::read_case(data_dir + "/full_3d.toml");
  EXPECT_EQ(c.simulation.name, "full_3d");
  EXPECT_EQ(c.simulation.dimension, 3);
  EXPECT_EQ(c.simulation.gravity, (Point{0, 0, 0}));
  EXPECT_EQ(c.simulation.domain_min, (Point{-0.1, -0.1, -0.1}));
  const MaterialSpec& steel = *c.find_material("steel");
  EXPECT_DOUBLE_EQ(steel.density, 7850.0);
  EXPECT_DOUBLE_EQ(steel.young, 210e9);
  EXPECT_EQ(c.find_material("oil")->density, 900.0);
  ASSERT_EQ(c.bodies.size(), 4u);
  const auto& box = std::get<BoxShape>(*c.find_body("tank")->shape);
  EXPECT_EQ(box.max, (Point{1, 1, 1}));
  EXPECT_EQ(c.find_body("tank")->lattice_offset, (Point{0.5, 0.5, 0.5}));
  const auto& ball = std::get<BallShape>(*c.find_body("drop")->shape);
  EXPECT_EQ(ball.center, (Point{0.5, 0.5, 0.5}));
  EXPECT_EQ(ball.radius, 0.1);
  const auto& pipe = std::get<CylinderShape>(*c.find_body("pipe")->shape);
  EXPECT_EQ(pipe.center, (Point{0.2, 0.2, 0}));
  EXPECT_EQ(pipe.axis, (Point{0, 0, 1}));
  EXPECT_EQ(pipe.radius, 0.1);
  EXPECT_DOUBLE_EQ(pipe.height, 0.4);
  EXPECT_EQ(pipe.inner_radius, 0.05);
  const BodySpec& floor = *c.find_body("floor");
  EXPECT_EQ(floor.placement, Placement::inside);
  EXPECT_EQ(floor.wall_layers, 2);
  EXPECT_EQ(std::get<HalfSpaceShape>(*floor.shape).normal, (Point{0, 0, -1}));
  EXPECT_EQ(c.body_id("floor"), 3);
  EXPECT_TRUE(c.boundaries.empty());
  EXPECT_TRUE(c.probes.empty());
}

TEST(CaseReader, MissingFileIsAnInputError) {
  try {
    cases::read_case(data_dir + "/no_such_case.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_case.toml: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace ryushi::io

namespace ryushi::io {
namespace {

TEST(CaseReader, DocumentedExampleIsTheTestedCase) {
  std::ifstream doc(RYUSHI_SOURCE_DIR "/docs/case-format.md");
  ASSERT_TRUE(doc) << "docs/case-format.md missing";
  std::stringstream all;
  all << doc.rdbuf();
  const std::string text = all.str();
  const auto begin = text.find("```toml\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = text.find("```", begin + 8);
  const std::string example = text.substr(begin + 8, end - begin - 8);
  std::ifstream data(test::data_dir + "/full_2d.toml");
  std::stringstream file;
  file << data.rdbuf();
  std::string expected = file.str();
  expected = expected.substr(expected.find('\n') + 1);  // without the comment line
  EXPECT_EQ(example, expected);
}

}  // namespace
}  // namespace ryushi::io
