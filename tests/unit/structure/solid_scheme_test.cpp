// Solver "static_solid" through a case file: patch test, rigid-motion errors.
#include <gtest/gtest.h>


#include "ryushi/case/simulation.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"
#include "unit/structure/run_case.hpp"

namespace ryushi::structure {
namespace {

std::string block_case(const std::string& boundaries) {
  return R"(
[simulation]
dimension = 2
solver = "static_solid"
particle_spacing = 0.1
domain_min = [-1.0, -1.0]
domain_max = [2.0, 2.0]
[mps]
re_laplacian = 3.0
[output]
picture = false
[materials.steel]
model = "elastic"
density = 7800.0
young = 2.0e11
poisson = 0.3
[bodies.block]
kind = "solid"
material = "steel"
lattice_offset = [0.0, 0.0]
shape = { type = "rectangle", min = [0.0, 0.0], max = [1.0, 0.6] }
)" + boundaries;
}

/// A traction 1 MPa along +x on the block's face x = 1.
const std::string pull_right = R"(
[boundary.pull]
type = "traction"
normal = [1.0, 0.0]
value = [1.0e6, 0.0]
region = { shape = { type = "rectangle", min = [0.95, -0.05], max = [1.05, 0.65] } }
)";

using test::run_case;

TEST(StaticSolidScheme, UnheldBodyIsAnInputErrorNamingIt) {
  try {
    run_case(block_case(""), "unheld");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'block' is not held against rigid motion"), std::string::npos)
        << e.what();
  }
}

TEST(StaticSolidScheme, SpacingAboveParticleSpacingNamesTheFileAndKey) {
  std::string text = block_case(R"(
[boundary.left]
type = "displacement"
region = { shape = { type = "rectangle", min = [-0.1, -0.1], max = [0.1, 0.7] } }
)");
  text.replace(text.find("lattice_offset"), 0, "spacing = 0.2\n");
  try {
    run_case(text, "coarse_body");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coarse_body.toml: key 'simulation.particle_spacing': solid particle"), std::string::npos) << what;
    EXPECT_NE(what.find("has spacing 0.2 m"), std::string::npos) << what;
  }
}

TEST(StaticSolidScheme, PartlyHeldBodyIsAnInputErrorNamingTheFreeMotionWhateverTheSolver) {
  // u_x = 0 on the left face only: the body may still translate in y. A direct solver would
  // find the system singular; an iterative one would return an arbitrary translation.
  const std::string bc = R"(
[boundary.left]
type = "displacement"
components = "x"
region = { shape = { type = "rectangle", min = [-0.05, -0.05], max = [0.05, 0.65] } }
)" + pull_right;
  for (const std::string solver : {"sparse_lu", "bicgstab_ilut", "gmres_ilut"}) {
    try {
      run_case(block_case(bc) + "[static_solid]\nlinear_solver = \"" + solver + "\"\n", "partly_held");
      ADD_FAILURE() << solver << ": expected InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("body 'block' is not held against rigid motion: its prescribed "
                                           "displacements leave it free to translate along y;"),
                std::string::npos) << solver << ": " << e.what();
    }
  }
}

TEST(StaticSolidScheme, AnIterativeSolveOutOfIterationsSaysSoAndWhatToChange) {
  const std::string bc = R"(
[boundary.left]
type = "displacement"
region = { shape = { type = "rectangle", min = [-0.05, -0.05], max = [0.05, 0.65] } }
[static_solid]
linear_solver = "bicgstab_ilut"
max_iterations = 1
tolerance = 1e-14
)" + pull_right;
  try {
    run_case(block_case(bc), "budget");
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.cause(), SolverError::Cause::not_converged);
    EXPECT_NE(what.find("reached its iteration budget (1 iterations)"), std::string::npos) << what;
    EXPECT_NE(what.find("(static_solid.max_iterations = 1: raise it"), std::string::npos) << what;
    EXPECT_EQ(what.find("rigid motion"), std::string::npos) << what;
  }
}

TEST(StaticSolidScheme, SummaryHasSolverStatistics) {
  const std::string bc = R"(
[boundary.left]
type = "displacement"
region = { shape = { type = "rectangle", min = [-0.05, -0.05], max = [0.05, 0.65] } }
)" + pull_right;
  const auto s = run_case(block_case(bc), "stats");
  EXPECT_EQ(s.statistics.at("unknowns"), 11 * 7 * 4);
  EXPECT_GT(s.statistics.at("non_zeros"), 0);
  EXPECT_LT(s.statistics.at("residual"), 1e-10);
  EXPECT_EQ(s.statistics.at("boundary_particles.pull"), 7);
}

/// [static_solid] surface_fit: quadratic by default; cubic reaches the assembly (the extended
/// fits of the near-surface rows add non-zeros); a bad value names the file and key.
TEST(StaticSolidScheme, SurfaceFitKeyIsReadAndUsed) {
  const std::string bc = R"(
[boundary.left]
type = "displacement"
region = { shape = { type = "rectangle", min = [-0.05, -0.05], max = [0.05, 0.65] } }
)";
  auto with = [&](const std::string& line) {
    std::string text = block_case(bc);
    text.insert(text.find("[output]"), "[static_solid]\n" + line + "\n");
    return text;
  };
  auto settings = [](const std::string& text) {
    return cases::parse_case(text, "a.toml", {}).settings<StaticSolidSettings>("static_solid");
  };
  EXPECT_EQ(settings(block_case(bc)).surface_fit_order, 2);
  EXPECT_EQ(settings(with("surface_fit = \"cubic\"")).surface_fit_order, 3);
  EXPECT_EQ(settings(with("gradient = \"cubic\"")).gradient, RotationDivergenceForm::cubic);
  const auto quadratic = run_case(block_case(bc), "fit_quadratic");
  const auto cubic = run_case(with("surface_fit = \"cubic\""), "fit_cubic");
  EXPECT_GT(cubic.statistics.at("non_zeros"), quadratic.statistics.at("non_zeros"));
  try {
    cases::parse_case(with("surface_fit = \"quartic\""), "bad_fit.toml", {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad_fit.toml"), std::string::npos) << what;
    EXPECT_NE(what.find("surface_fit"), std::string::npos) << what;
  }
}

/// [boundary] type = "symmetry": a quarter block held by two symmetry planes solves (they stop
/// the rigid motions); a normal off the axes, a particle beyond the plane, a particle on it left
/// out of the region and two planes on one axis are input errors naming the file and boundary.
TEST(StaticSolidScheme, SymmetryPlanesAreReadAndChecked) {
  auto plane = [](const std::string& name, const std::string& normal, const std::string& lo, const std::string& hi) {
    return "[boundary." + name + "]\ntype = \"symmetry\"\nnormal = " + normal +
           "\nregion = { shape = { type = \"rectangle\", min = " + lo + ", max = " + hi + " } }\n";
  };
  const std::string sym_x = plane("sym_x", "[-1.0, 0.0]", "[-0.05, -0.05]", "[0.05, 0.65]");
  const std::string sym_y = plane("sym_y", "[0.0, -1.0]", "[-0.05, -0.05]", "[1.05, 0.05]");
  const std::string pull = pull_right;
  const auto s = run_case(block_case(sym_x + sym_y + pull), "symmetry");
  EXPECT_LT(s.statistics.at("residual"), 1e-10);
  EXPECT_EQ(s.statistics.at("boundary_particles.sym_x"), 7);
  EXPECT_EQ(s.statistics.at("boundary_particles.sym_y"), 11);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {plane("sym_x", "[-1.0, 0.5]", "[-0.05, -0.05]", "[0.05, 0.65]") + sym_y + pull, "coordinate axis"},
      {plane("sym_x", "[1.0, 0.0]", "[-0.05, -0.05]", "[0.05, 0.65]") + sym_y + pull, "beyond the plane"},
      {plane("sym_x", "[-1.0, 0.0]", "[-0.05, 0.25]", "[0.05, 0.65]") + sym_y + pull, "does not select it"},
      {plane("sym_x", "[-1.0, 0.0]", "[-0.05, -0.05]", "[0.15, 0.65]") + sym_y + pull, "off one plane"},
      {sym_x + plane("sym_x2", "[-1.0, 0.0]", "[-0.05, -0.05]", "[0.05, 0.65]") + sym_y + pull, "same axis"}};
  for (const auto& [boundaries, expected] : bad) {
    try {
      run_case(block_case(boundaries), "bad_symmetry");
      FAIL() << expected << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad_symmetry.toml"), std::string::npos) << what;
      EXPECT_NE(what.find("sym_x"), std::string::npos) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
    }
  }
}

TEST(StaticSolidScheme, Runs3DBlockUnderTractionAndGravity) {
  const std::string text = R"(
[simulation]
dimension = 3
solver = "static_solid"
particle_spacing = 0.1
domain_min = [-1.0, -1.0, -1.0]
domain_max = [2.0, 2.0, 2.0]
gravity = [0.0, 0.0, -9.81]
[mps]
re_laplacian = 2.1
[output]
picture = false
[materials.steel]
model = "elastic"
density = 7800.0
young = 2.0e11
poisson = 0.3
[bodies.block]
kind = "solid"
material = "steel"
lattice_offset = [0.0, 0.0, 0.0]
shape = { type = "box", min = [0.0, 0.0, 0.0], max = [0.5, 0.3, 0.3] }
[boundary.left]
type = "displacement"
region = { shape = { type = "box", min = [-0.05, -0.05, -0.05], max = [0.05, 0.35, 0.35] } }
[boundary.pull]
type = "traction"
normal = [1.0, 0.0, 0.0]
value = [1.0e6, 0.0, 0.0]
region = { shape = { type = "box", min = [0.45, -0.05, -0.05], max = [0.55, 0.35, 0.35] } }
)";
  const auto s = run_case(text, "block3d");
  EXPECT_EQ(s.statistics.at("unknowns"), 6 * 4 * 4 * 7);
  EXPECT_LT(s.statistics.at("residual"), 1e-10);
  EXPECT_EQ(s.statistics.at("boundary_particles.pull"), 16);
}

}  // namespace
}  // namespace ryushi::structure
