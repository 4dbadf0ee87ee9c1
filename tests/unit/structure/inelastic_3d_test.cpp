// The inelastic solids in 3D where the answer is exact: an eighth of a bar on three mirror
// planes under uniaxial stress. Elastic-plastic past yield by the return mapping (perfect and
// hardening); viscoplastic under a constant end load by both methods against references.md
// 4.1; creep to rupture against references.md 4.3. The 2D twins: plasticity_test.cpp and
// viscoplastic_creep_test.cpp.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "ryushi/linsolve/hypre_amg.hpp"

#include "unit/structure/inelastic_materials.hpp"
#include "unit/structure/run_case.hpp"

namespace ryushi::structure {
namespace {

constexpr Real young = 200e9, yield_stress = 200e6;

/// The eighth x, y, z >= 0 of a bar 0.2 x 0.04 x 0.04 m (11 x 5 x 5 particles with its mirror
/// faces), its end x = 0.1 loaded by `load` (a [boundary.end] body), probes of the end's u_x and of
/// the mean and largest stress_xx.
std::string bar3d(const std::string& material, const std::string& method, const std::string& simulation,
                  const std::string& load, const std::string& output = "") {
  return fmt::format(R"(
[simulation]
dimension = 3
solver = "static_solid"
particle_spacing = 0.01
{2}
domain_min = [-0.02, -0.02, -0.02]
domain_max = [0.12, 0.04, 0.04]
[mps]
re_laplacian = 3.0
[static_solid]
plasticity = "{1}"
linear_solver = "sparse_lu"
increments = 20
[output]
picture = false
{4}
[materials.steel]
density = 7800.0
poisson = 0.3
{0}
[bodies.bar]
kind = "solid"
material = "steel"
lattice_offset = [0.0, 0.0, 0.0]
shape = {{ type = "box", min = [0.0, 0.0, 0.0], max = [0.1, 0.02, 0.02] }}
[boundary.mirror_x]
type = "symmetry"
normal = [-1.0, 0.0, 0.0]
region = {{ bodies = ["bar"], shape = {{ type = "box", min = [-0.001, -0.001, -0.001], max = [0.001, 0.021, 0.021] }} }}
[boundary.mirror_y]
type = "symmetry"
normal = [0.0, -1.0, 0.0]
region = {{ bodies = ["bar"], shape = {{ type = "box", min = [-0.001, -0.001, -0.001], max = [0.101, 0.001, 0.021] }} }}
[boundary.mirror_z]
type = "symmetry"
normal = [0.0, 0.0, -1.0]
region = {{ bodies = ["bar"], shape = {{ type = "box", min = [-0.001, -0.001, -0.001], max = [0.101, 0.021, 0.001] }} }}
[boundary.end]
{3}
region = {{ bodies = ["bar"], shape = {{ type = "box", min = [0.099, -0.001, -0.001], max = [0.101, 0.021, 0.021] }} }}
[probes.end]
type = "field"
field = "displacement"
component = "x"
region = {{ bodies = ["bar"], shape = {{ type = "box", min = [0.099, -0.001, -0.001], max = [0.101, 0.021, 0.021] }} }}
[probes.stress]
type = "field"
field = "stress_xx"
region = {{ bodies = ["bar"] }}
[probes.spread]
type = "field"
field = "stress_xx"
statistic = "max"
region = {{ bodies = ["bar"] }}
)",
                     material, method, simulation, load, output);
}

TEST(Inelastic3D, BarPastYieldByTheReturnMapping) {
  // The end moved to 3 sigma_Y / E (x 0.1 m) by a ramp in 20 steps: sigma = E eps to the yield
  // point, then sigma_Y + E H / (E + H) (eps - sigma_Y / E). The iteration stops at a correction
  // of 1e-7 max |u|: the strain is good to ~1e-7 x 3e-3 m / 0.01 m and the stress to E times that.
  const Real strain = 3 * yield_stress / young;
  const Real bound = 2 * 1e-7 * young * strain * 0.1 / 0.01;
  for (const Real hardening : {0.0, 20e9}) {
    const std::string material = fmt::format(
        "model = \"elastic_plastic\"\nyoung = {}\nyield_stress = {}\nhardening = {}", young, yield_stress, hardening);
    const std::string load =
        fmt::format("type = \"displacement\"\ncomponents = \"x\"\nvalue = [{}, 0.0, 0.0]\nhistory = \"ramp\"", strain * 0.1);
    const auto summary = test::run_case(bar3d(material, "return_mapping", "end_time = 1.0\n", load, "probe_interval = 0.05"), "ep_bar_3d");
    EXPECT_EQ(summary.status, "done") << "H " << hardening;
    const auto mean = test::probe_rows("ep_bar_3d", "stress"), top = test::probe_rows("ep_bar_3d", "spread");
    ASSERT_EQ(mean.size(), 21u);
    for (std::size_t k = 1; k < mean.size(); ++k) {
      const Real eps = strain * mean[k].first;
      const Real expected = young * eps <= yield_stress
                                ? young * eps
                                : yield_stress + young * hardening / (young + hardening) * (eps - yield_stress / young);
      EXPECT_NEAR(mean[k].second, expected, bound) << "H " << hardening << " t " << mean[k].first;
      EXPECT_NEAR(top[k].second, expected, bound) << "H " << hardening << " t " << mean[k].first;  // uniform
    }
  }
}

TEST(Inelastic3D, BarStretchedByAThirdOnMovingParticles) {
  // Large deformation by the return mapping: the end moved by 30 % in 30 steps, each step's
  // strain dL / L_k on the length it starts from. Uniaxial and radial, the return is exact over
  // any steps: sigma = the uniaxial curve at sum_k dL / L_k (0.2624 where the small strain is 0.3).
  // Also by gmres_amg (each step's rows solved on the spring network's hierarchy with the
  // traction-row block, solid_solve.hpp) to a tolerance of 1e-10.
  const Real hardening = 20e9;
  const std::string material = fmt::format(
      "model = \"elastic_plastic\"\nyoung = {}\nyield_stress = {}\nhardening = {}", young, yield_stress, hardening);
  const std::string load = "type = \"displacement\"\ncomponents = \"x\"\nvalue = [0.03, 0.0, 0.0]\nhistory = \"ramp\"";
  std::vector<std::string> solvers = {"sparse_lu"};
  if (linsolve::hypre_available()) solvers.push_back("gmres_amg");
  for (const std::string& solver : solvers) {
    std::string text = bar3d(material, "return_mapping", "end_time = 1.0\n", load, "probe_interval = 0.1");
    text.replace(text.find("increments = 20"), 15, "increments = 30\nlarge_deformation = true");
    text.replace(text.find("linear_solver = \"sparse_lu\""), 27,
                 fmt::format("linear_solver = \"{}\"\ntolerance = 1e-10\neliminate = true", solver));
    const auto summary = test::run_case(text, "ep_bar_3d_large");
    EXPECT_EQ(summary.status, "done") << solver;
    if (solver == "gmres_amg") {
      EXPECT_GT(summary.statistics.at("preconditioner_non_zeros"), 0);
    }
    const auto mean = test::probe_rows("ep_bar_3d_large", "stress"), top = test::probe_rows("ep_bar_3d_large", "spread");
    ASSERT_EQ(mean.size(), 11u) << solver;
    Real eps = 0;
    for (std::size_t k = 1; k < mean.size(); ++k) {
      for (int s = 0; s < 3; ++s) eps += 0.001 / (0.1 + 0.001 * static_cast<Real>(3 * (k - 1) + s));
      const Real expected = yield_stress + young * hardening / (young + hardening) * (eps - yield_stress / young);
      EXPECT_NEAR(mean[k].second, expected, 1e-6 * expected) << solver << " t " << mean[k].first;
      EXPECT_NEAR(top[k].second, expected, 1e-6 * expected) << solver << " t " << mean[k].first;  // uniform
    }
  }
}

TEST(Inelastic3D, ViscoplasticBarUnderAConstantLoadFollowsTheUniaxialSolution) {
  // references.md 4.1, as the 2D bar: delta(t) = L (sigma0/E + (sigma0 - sigma_Y)/H (1 - exp(-t/tau))),
  // tau = 0.05 s, dt = tau/10: the trapezoid rule's error 0.026 % at 2 tau; 0.1 % allowed.
  const auto exact = [](Real t) { return 0.1 * (250e6 / young + 50e6 / 20e9 * (1 - std::exp(-t / 0.05))); };
  const std::string material(test::viscoplastic_steel);
  const std::string load = "type = \"traction\"\nnormal = [1.0, 0.0, 0.0]\nvalue = [\"250 MPa\", 0.0, 0.0]";
  for (const std::string method : {"return_mapping", "springs"}) {
    const std::string name = "vp_bar_3d_" + method;
    const auto summary =
        test::run_case(bar3d(material, method, "end_time = 0.1\n", load, "probe_interval = 0.005"), name);
    EXPECT_EQ(summary.status, "done") << method;
    const auto rows = test::probe_rows(name, "end");
    ASSERT_EQ(rows.size(), 21u) << method;
    EXPECT_NEAR(rows.front().second, exact(0), 1e-6 * exact(0)) << method;  // elastic at t = 0
    for (const auto& [t, delta] : rows) EXPECT_NEAR(delta, exact(t), 1e-3 * exact(t)) << method << " t " << t;
  }
}

TEST(Inelastic3D, CreepBarRupturesAtTheAnalyticTime) {
  // references.md 4.3 at sigma = reference stress: t_f = 1 / ((phi + 1) damage_rate) = 1000/7 h;
  // the run stops with the event "rupture" at damage 0.99, t_f (1 - 0.01^7); 2 % allowed (the
  // tolerance of validation/creep_smooth).
  const Real t_f = 3600 * 1000.0 / 7;
  const std::string material(test::creep_steel);
  const std::string load = "type = \"traction\"\nnormal = [1.0, 0.0, 0.0]\nvalue = [\"250 MPa\", 0.0, 0.0]";
  const auto summary = test::run_case(bar3d(material, "return_mapping", "end_time = \"200 h\"\n", load), "creep_bar_3d");
  EXPECT_EQ(summary.status, "rupture");
  EXPECT_NEAR(summary.simulated_time, t_f, 0.02 * t_f);
}

}  // namespace
}  // namespace ryushi::structure
