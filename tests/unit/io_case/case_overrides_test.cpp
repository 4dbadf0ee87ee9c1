#include "ryushi/io/case_overrides.hpp"

#include <gtest/gtest.h>

#include "case_test_util.hpp"

namespace ryushi::io {
namespace {

using test::error_of;
using test::small_case;

CaseSpec with(const std::vector<std::string>& overrides) {
  return cases::parse_case(small_case, "case.toml", overrides);
}

TEST(CaseOverrides, NumberStringBoolAndUnits) {
  EXPECT_EQ(with({"simulation.end_time=2.5"}).simulation.end_time, 2.5);
  EXPECT_EQ(with({"simulation.end_time = 3"}).simulation.end_time, 3.0);
  EXPECT_DOUBLE_EQ(with({"simulation.end_time=\"300 ms\""}).simulation.end_time, 0.3);
  EXPECT_DOUBLE_EQ(with({"simulation.particle_spacing=5 mm"}).simulation.particle_spacing, 0.005);
  EXPECT_EQ(with({"simulation.name=\"quoted\""}).simulation.name, "quoted");
  EXPECT_EQ(with({"simulation.name=bare_word"}).simulation.name, "bare_word");
  EXPECT_EQ(with({"output.picture=false"}).output.picture, false);
  // Later overrides win.
  EXPECT_EQ(with({"simulation.end_time=1", "simulation.end_time=4"}).simulation.end_time, 4.0);
}

TEST(CaseOverrides, ArraysAndInlineTables) {
  EXPECT_EQ(with({"simulation.gravity=[0, -9.81]"}).simulation.gravity, (Point{0, -9.81}));
  EXPECT_EQ(with({"output.fields=[\"kind\", \"pressure\"]"}).output.fields,
            (std::vector<std::string>{"kind", "pressure"}));
  const CaseSpec c = with({"bodies.water.shape={ type = \"circle\", center = [0.5, 0.3], radius = 0.1 }"});
  const auto& ball = std::get<BallShape>(*c.find_body("water")->shape);
  EXPECT_EQ(ball.center, (Point{0.5, 0.3}));
  EXPECT_EQ(ball.radius, 0.1);
}

TEST(CaseOverrides, CreatesKeysAndTables) {
  // No [output] and no [mps] in the file.
  EXPECT_EQ(with({"output.interval=0.1"}).output.interval, 0.1);
  EXPECT_EQ(with({"mps.re_laplacian=3.1"}).mps.re_laplacian, 3.1);
  const CaseSpec c = with({"bodies.drop.kind=fluid", "bodies.drop.material=water",
                           "bodies.drop.shape.type=circle", "bodies.drop.shape.center=[0.5, 0.5]",
                           "bodies.drop.shape.radius=0.05"});
  ASSERT_NE(c.find_body("drop"), nullptr);
  EXPECT_EQ(std::get<BallShape>(*c.find_body("drop")->shape).radius, 0.05);
  EXPECT_EQ(c.find_body("drop")->source.file, "--set");
  EXPECT_EQ(c.body_id("drop"), 2);  // bodies from --set come after the file's
}

TEST(CaseOverrides, InsideASubTable) {
  const CaseSpec c = with({"bodies.water.shape.max=[0.5, 0.4]", "bodies.tank.shape.min=[-0.01, 0]"});
  EXPECT_EQ(std::get<BoxShape>(*c.find_body("water")->shape).max, (Point{0.5, 0.4}));
  EXPECT_EQ(std::get<BoxShape>(*c.find_body("water")->shape).min, (Point{0, 0}));
  EXPECT_EQ(std::get<BoxShape>(*c.find_body("tank")->shape).min, (Point{-0.01, 0}));
}

TEST(CaseOverrides, OverriddenValuesAreValidatedAndNamedAsSet) {
  EXPECT_EQ(error_of(small_case, {"simulation.dimension=5"}),
            "--set: key 'simulation.dimension': must be 2 or 3 (got 5)");
  const std::string unknown = error_of(small_case, {"simulation.end_tim=1"});
  EXPECT_EQ(unknown, "--set: key 'simulation.end_tim': unknown key (did you mean 'end_time'?)");
  const std::string shape = error_of(small_case, {"bodies.water.shape.max=[0.5]"});
  EXPECT_EQ(shape.rfind("--set: key 'bodies.water.shape.max': has 1 components, expected 2", 0), 0u)
      << shape;
  // A table made by --set: its missing keys are named as --set too, not a file line.
  EXPECT_EQ(error_of(small_case, {"bodies.drop.kind=fluid"}),
            "--set: key 'bodies.drop.material': missing required key (expected a string)");
  const std::string unit = error_of(small_case, {"materials.steel.young=5 mm"});
  EXPECT_EQ(unit.rfind("--set: key 'materials.steel.young': unit 'mm' has dimension m", 0), 0u)
      << unit;
}

TEST(CaseOverrides, MalformedOverridesNameTheOverride) {
  auto expect_bad = [](const std::string& o, const std::string& what) {
    const std::string e = error_of(small_case, {o});
    EXPECT_EQ(e.rfind("--set '" + o + "': ", 0), 0u) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  expect_bad("simulation.end_time", "expected KEY=VALUE");
  expect_bad("simulation.end_time=", "not a valid TOML value");
  expect_bad("simulation.gravity=[0, -9.81", "not a valid TOML value");
  expect_bad("simulation.name=\"open", "not a valid TOML value");
  expect_bad("simulation.dimension.x=1", "'simulation.dimension' is not a table");
  expect_bad("simulation..end_time=1", "not a dotted key");
  expect_bad("=1", "not a dotted key");
}

TEST(CaseOverrides, ApplyReturnsTheKeys) {
  toml::table t;
  const auto keys = apply_overrides(t, {"a.b.c=1", "a.d=x"});
  EXPECT_EQ(keys, (std::vector<std::string>{"a.b.c", "a.d"}));
  EXPECT_EQ(t.at_path("a.b.c").value<int>(), 1);
  EXPECT_EQ(t.at_path("a.d").value<std::string>(), "x");
  EXPECT_EQ(t.at_path("a.b.c").node()->source().begin.line, 0u);  // no file position
}

}  // namespace
}  // namespace ryushi::io
