#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ryushi/case/particle_run.hpp"
#include "ryushi/case/scheme_registry.hpp"
#include "ryushi/case/progress.hpp"
#include "ryushi/core/check_finite.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/case/registry.hpp"

namespace ryushi::cases {
namespace {

namespace fs = std::filesystem;

// A free-standing 10 x 5 block of fluid at l0 = 0.1 (cell-centred lattice), re = 2.1 l0.
const char* block_case = R"(
[simulation]
name = "block"
dimension = 2
particle_spacing = 0.1
domain_min = [-1, -1]
domain_max = [2, 2]

[materials.water]
model = "fluid"
density = 1000.0

[bodies.block]
kind = "fluid"
material = "water"
lattice = "square"
shape = { type = "rectangle", min = [0, 0], max = [1.0, 0.5] }

[boundary.push]
type = "initial_velocity"
region = { shape = { type = "rectangle", min = [0, 0], max = [0.3, 0.5] } }
value = [1.5, 0]

[probes.surface]
type = "field"
field = "free_surface"
statistic = "sum"
region = { bodies = ["block"] }

[probes.fast]
type = "field"
field = "velocity"
statistic = "count"
region = { shape = { type = "rectangle", min = [0, 0], max = [0.3, 0.5] } }
)";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ryushi_case_test_" + name);
  fs::remove_all(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ParticleRun, MarksExactlyTheOuterLayerOfABlockAsFreeSurface) {
  // With re = 2.1 l0 only the outermost row misses neighbours at distance l0; the second row
  // loses only w(2 l0) = 0.05, so n = n0 - 0.05 > 0.97 n0. Perimeter of 10 x 5: 26 particles.
  const auto spec = cases::parse_case(block_case, "block.toml");
  ParticleRun<2> run(spec);
  EXPECT_EQ(run.particle_count(), 50);
  const fs::path out = scratch("block");
  RunOptions options;
  options.output_dir = out;
  options.progress = false;
  const RunResult result = run.run(options);
  EXPECT_EQ(result.summary.statistics.at("free_surface_particles"), 26);
  const auto& surface = run.context().particles.get<field::FreeSurface>();
  Index marked = 0;
  for (auto s : surface) marked += s;
  EXPECT_EQ(marked, 26);

  EXPECT_TRUE(fs::exists(out / "block.pvd"));
  EXPECT_TRUE(fs::exists(out / "snapshots" / "block_000000.vtu"));
  EXPECT_EQ(result.last_snapshot, out / "snapshots" / "block_000000.vtu");
  EXPECT_NE(slurp(out / "block.pvd").find("snapshots/block_000000.vtu"), std::string::npos);
  EXPECT_NE(slurp(out / "summary.json").find("\"particles\": 50"), std::string::npos);
  EXPECT_EQ(slurp(out / "probes" / "surface.csv"), "time,value\n0,26\n");
  // Initial velocity applied to the 3 x 5 particles of the region.
  EXPECT_EQ(slurp(out / "probes" / "fast.csv"), "time,value\n0,15\n");
  const auto& v = run.context().particles.get<field::Velocity>();
  const auto& x = run.context().particles.get<field::Position>();
  for (Index i = 0; i < run.particle_count(); ++i) EXPECT_EQ(v[i](0), x[i](0) < 0.3 ? 1.5 : 0.0);
  fs::remove_all(out);
}

TEST(ParticleRun, NeighbourCountCriterionMarksTheRowsTheNumberDensityMisses) {
  // Same block; N0 = 12 at re = 2.1 l0. The second ring misses one neighbour at 2 l0 (N = 11,
  // n = 0.992 n0: never surface by n); its corners miss two (N = 10, n = 0.985 n0). The inner row
  // (6 particles) has all 12.
  auto count_with = [](const char* beta_n) {
    const auto spec = cases::parse_case(std::string(block_case) + "\n[mps]\nsurface_neighbor_threshold = " + beta_n + "\n",
                                     "block.toml");
    ParticleRun<2> run(spec);
    RunOptions options;
    options.output_dir = scratch(std::string("block_count_") + beta_n);
    options.progress = false;
    return run.run(options).summary.statistics.at("free_surface_particles");
  };
  EXPECT_EQ(count_with("0.95"), 26 + 18);  // 11 < 11.4: the whole second ring
  EXPECT_EQ(count_with("0.85"), 26 + 4);   // 10 < 10.2 <= 11: its four corners only
  EXPECT_EQ(count_with("0.8"), 26);        // 10 >= 9.6: as by n alone
  EXPECT_EQ(count_with("1"), 26 + 18);     // every particle short of N0; the inner row is not
}

TEST(ParticleRun, ProbeOnAMissingFieldIsANamedError) {
  auto spec = cases::parse_case(block_case, "block.toml", {"probes.surface.field=pressure"});
  ParticleRun<2> run(spec);
  RunOptions options;
  options.output_dir = scratch("missing_field");
  options.progress = false;
  try {
    run.run(options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("probe 'surface': no field 'pressure'"), std::string::npos) << e.what();
  }
  fs::remove_all(options.output_dir);
}

TEST(ParticleRun, UnknownOutputFieldIsAnErrorAndNothingHalfWritten) {
  auto spec = cases::parse_case(block_case, "block.toml", {"output.fields=[\"number_density\", \"nonsense\"]"});
  ParticleRun<2> run(spec);
  RunOptions options;
  options.output_dir = scratch("bad_field");
  options.progress = false;
  EXPECT_THROW(run.run(options), Error);
  EXPECT_FALSE(fs::exists(options.output_dir / "snapshots" / "block_000000.vtu"));
  fs::remove_all(options.output_dir);
}

TEST(CheckFinite, NamesTheFieldAndParticle) {
  ParticleStore<3> s;
  for (int i = 0; i < 4; ++i) s.add_particle(Vec<3>::Constant(i), Kind::fluid, 0);
  auto& p = s.add<field::Pressure>();
  EXPECT_NO_THROW(check_finite(s, "after step 1"));
  p[2] = std::numeric_limits<Real>::quiet_NaN();
  try {
    check_finite(s, "after step 7");
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'pressure'"), std::string::npos) << m;
    EXPECT_NE(m.find("particle 2"), std::string::npos) << m;
    EXPECT_NE(m.find("after step 7"), std::string::npos) << m;
  }
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(ProgressLine::format_duration(12.34), "12.3 s");
  EXPECT_EQ(ProgressLine::format_duration(185), "3 min 05 s");
  EXPECT_EQ(ProgressLine::format_duration(3725), "1 h 02 min");
  EXPECT_EQ(ProgressLine::format_duration(-1), "?");
}

TEST(Progress, PrintsAFinalLineWithStepAndTime) {
  std::ostringstream out;
  ProgressLine progress(out, 2.0, true, false);
  progress.update(10, 0.5);  // first update prints (non-terminal: at most every 5 s)
  progress.finish(40, 2.0);
  const std::string s = out.str();
  EXPECT_NE(s.find("step      10"), std::string::npos) << s;
  EXPECT_NE(s.find("( 25.0 %)"), std::string::npos) << s;
  EXPECT_NE(s.find("step      40"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA done"), std::string::npos) << s;
}

}  // namespace
}  // namespace ryushi::cases
