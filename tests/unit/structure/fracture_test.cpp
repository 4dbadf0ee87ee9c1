// Cracks and fracture of creep-damaged solids (geometry/crack.hpp, structure/fracture.hpp,
// structure/crack_probe.hpp): which bonds a crack cuts; a crack outside its body and malformed
// cracks named by key; a centre-cracked plate whose crack grows from its tip to the edge, the
// run ending with the event "rupture".
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "ryushi/case/registry.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/geometry/crack.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"
#include "unit/structure/run_case.hpp"

namespace ryushi::structure {
namespace {

io::CrackSpec crack_of(std::vector<io::Point> points) { return {"c", std::move(points), {}}; }

TEST(Crack, CutsTheSegmentsThatCrossIt) {
  const geometry::Crack<2> c(crack_of({{0.0, 0.0}, {1.0, 0.0}}));
  EXPECT_TRUE(c.cuts(Vec<2>(0.5, -0.1), Vec<2>(0.5, 0.1)));
  EXPECT_TRUE(c.cuts(Vec<2>(0.2, -0.1), Vec<2>(0.4, 0.3)));
  EXPECT_TRUE(c.cuts(Vec<2>(1.0, -0.1), Vec<2>(1.0, 0.1)));   // through the tip: touching counts
  EXPECT_FALSE(c.cuts(Vec<2>(1.1, -0.1), Vec<2>(1.1, 0.1)));  // beyond the tip
  EXPECT_FALSE(c.cuts(Vec<2>(0.5, 0.1), Vec<2>(0.7, 0.2)));   // one side
  EXPECT_FALSE(c.cuts(Vec<2>(0.0, 0.1), Vec<2>(1.0, 0.1)));   // parallel
  const geometry::Crack<3> patch(crack_of({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, 0.0}, {0.0, 1.0, 0.0}}));
  EXPECT_TRUE(patch.cuts(Vec<3>(0.5, 0.5, -0.1), Vec<3>(0.5, 0.5, 0.1)));
  EXPECT_TRUE(patch.cuts(Vec<3>(0.9, 0.1, -0.1), Vec<3>(0.9, 0.1, 0.1)));  // the fan's other triangle
  EXPECT_FALSE(patch.cuts(Vec<3>(1.5, 0.5, -0.1), Vec<3>(1.5, 0.5, 0.1)));
  EXPECT_FALSE(patch.cuts(Vec<3>(0.5, 0.5, 0.1), Vec<3>(0.5, 0.6, 0.2)));
}

/// validation/creep_cracked_plate/plate.toml with its path resolved, `extra` keys appended to the plate body.
std::string plate(const std::string& crack = "cracks = { centre = { from = [0.0, 0.0], to = [0.0175, 0.0] } }") {
  std::ifstream in(std::filesystem::path(RYUSHI_SOURCE_DIR) / "validation/creep_cracked_plate/plate.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string old = "cracks = { centre = { from = [0.0, 0.0], to = [0.0175, 0.0] } }";
  s.replace(s.find(old), old.size(), crack);
  return s;
}

std::string error_of(const std::string& text) {
  try {
    const auto spec = cases::parse_case(text, "plate.toml");
    test::run_case(text, "plate_error");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Crack, BadCracksNameTheKey) {
  EXPECT_NE(error_of(plate("cracks = { centre = { from = [0.06, 0.0], to = [0.08, 0.0] } }"))
                .find("crack 'centre' of body 'plate' cuts no bond of the body"),
            std::string::npos);
  EXPECT_NE(error_of(plate("cracks = { centre = { from = [0.0, 0.0], to = [0.0, 0.0] } }"))
                .find("key 'bodies.plate.cracks.centre.to': the crack has no length"),
            std::string::npos);
  EXPECT_NE(error_of(plate("cracks = { centre = { corners = [[0.0, 0.0], [0.01, 0.0], [0.0, 0.01]] } }"))
                .find("key 'bodies.plate.cracks.centre.corners'"),
            std::string::npos);
  EXPECT_NE(error_of(plate("cracks = { centre = { from = [0.0, 0.0] } }")).find("bodies.plate.cracks.centre.to"),
            std::string::npos);
  std::string unknown = plate();
  unknown.replace(unknown.find("crack = \"centre\""), 16, "crack = \"middle\"");
  EXPECT_NE(error_of(unknown).find("key 'crack': no crack 'middle' (the cracks of the bodies: centre)"),
            std::string::npos);
}

TEST(Fracture, TheCrackGrowsToTheEdgeAndThePlateRuptures) {
  // The half plate of validation/creep_cracked_plate at l0 = 5 mm. Its crack cuts the bonds
  // across x in [0, 17.5 mm]: 4 columns of particles, each with bonds across the line.
  std::string brief = plate();
  brief.replace(brief.find("end_time = \"20000 h\""), 20, "end_time = \"1 h\"");
  std::string whole = plate("");
  whole.replace(whole.find("end_time = \"20000 h\""), 20, "end_time = \"1 h\"");
  whole.replace(whole.find("[probes.crack]"), whole.find("[probes.ruptured]") - whole.find("[probes.crack]"), "");
  const auto cracked = test::run_case(brief, "plate_cracked");
  const auto intact = test::run_case(whole, "plate_intact");
  EXPECT_GT(intact.statistics.at("bonds") - cracked.statistics.at("bonds"), 4 * 4);
  // To rupture: the particles at the crack tip go first, then the crack runs through the
  // ligament to the free edge at x = 40 mm, and the run ends with "rupture".
  const auto summary = test::run_case(plate(), "plate_creep");
  EXPECT_EQ(summary.status, "rupture");
  EXPECT_NE(summary.info.at("event").find("has no bond left to what holds it"), std::string::npos);
  const auto length = test::probe_rows("plate_creep", "crack");
  ASSERT_GT(length.size(), 3u);
  EXPECT_DOUBLE_EQ(length.front().second, 0.0175);
  EXPECT_NEAR(length.back().second, 0.04, 1e-12);
  for (std::size_t k = 1; k < length.size(); ++k) EXPECT_GE(length[k].second, length[k - 1].second);
  // Slow, then fast: the crack starts to grow after most of the life.
  Real start = 0;
  for (const auto& [t, l] : length)
    if (l > 0.0175 && start == 0) start = t;
  EXPECT_GT(start, 0.5 * summary.simulated_time);
  EXPECT_GT(summary.statistics.at("ruptured_particles"), 8);
}

}  // namespace
}  // namespace ryushi::structure
