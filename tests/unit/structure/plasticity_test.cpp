// Elastic-plastic solids (inelastic_solid.hpp, j2_plasticity.hpp) and load histories
// (load_history.hpp) where the answer is exact: the radial return on its own; a bar in plane
// stress stretched past yield by a ramped end displacement (uniform stress: sigma = E eps, then
// sigma_Y + E H (eps - eps_Y) / (E + H)) by both methods; an elastic bar under a ramped traction
// (u proportional to the ramp); a traction past the limit load ends the run as "no_equilibrium".
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ryushi/case/particle_setup.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/structure/j2_plasticity.hpp"
#include "ryushi/structure/solid_fields.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"
#include "unit/structure/run_case.hpp"

namespace ryushi::structure {
namespace {

constexpr Real young = 200e9, poisson = 0.3, yield_stress = 200e6;

TEST(J2Return, ElasticInsideTheSurfaceRadialOnIt) {
  const J2Material m = J2Material::of(young, poisson, yield_stress, 0);
  Tensor3 e = Tensor3::Zero();
  e(0, 1) = e(1, 0) = 0.5 * yield_stress / (std::sqrt(3.0) * m.mu);  // pure shear at the yield point
  const J2Return at = j2_return(m, 0.999 * e, J2State{});
  EXPECT_FALSE(at.yielded);
  EXPECT_NEAR(at.stress(0, 1), 0.999 * yield_stress / std::sqrt(3.0), 1e-6 * yield_stress);
  const J2Return past = j2_return(m, 3 * e, J2State{});
  EXPECT_TRUE(past.yielded);
  EXPECT_NEAR(mises(past.stress), yield_stress, 1e-9 * yield_stress);
  EXPECT_NEAR(past.stress(0, 1), yield_stress / std::sqrt(3.0), 1e-9 * yield_stress);  // the direction kept
  EXPECT_NEAR(past.state.plastic_strain.trace(), 0, 1e-18);
  // alpha = sqrt(2/3 eps_p : eps_p); shear: eps_p,xy = 2 e_y, alpha = 2/sqrt(3) |eps_p,xy|.
  EXPECT_NEAR(past.state.equivalent_plastic_strain, 2 / std::sqrt(3.0) * past.state.plastic_strain(0, 1), 1e-15);
  // Hardening: the surface grows with alpha.
  const J2Material h = J2Material::of(young, poisson, yield_stress, 20e9);
  const J2Return hard = j2_return(h, 3 * e, J2State{});
  EXPECT_NEAR(mises(hard.stress), yield_stress + 20e9 * hard.state.equivalent_plastic_strain, 1e-9 * yield_stress);
}

TEST(J2Return, PlaneStressFindsTheStrainThatFreesSigmaZZ) {
  const J2Material m = J2Material::of(young, poisson, yield_stress, 20e9);
  Tensor3 e = Tensor3::Zero();
  e(0, 0) = 3 * yield_stress / young;
  e(1, 1) = -poisson * e(0, 0);
  Real ezz = 0;
  const J2Return r = j2_return_plane_stress(m, e, J2State{}, 0, &ezz);
  EXPECT_NEAR(r.stress(2, 2), 0, 1e-9 * yield_stress);
  EXPECT_TRUE(r.yielded);
  EXPECT_LT(ezz, 0);
}

/// A bar [0, 1] x [0, 0.2] in plane stress: x = 0 held along x (one particle also along y), x = 1
/// moved to `strain` x 1 with a ramp over the run.
std::string bar(const std::string& method, Real hardening, Real strain, const std::string& extra = "") {
  return fmt::format(R"(
[simulation]
dimension = 2
solver = "static_solid"
particle_spacing = 0.05
end_time = 1.0
domain_min = [-0.5, -0.5]
domain_max = [1.5, 0.7]
[mps]
re_laplacian = 3.0
[static_solid]
plasticity = "{0}"
increments = 6
[output]
picture = false
interval = 0.1666666666666667
[materials.steel]
model = "elastic_plastic"
density = 7800.0
young = {1}
poisson = {2}
yield_stress = {3}
hardening = {4}
[bodies.bar]
kind = "solid"
material = "steel"
lattice_offset = [0.0, 0.0]
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [1.0, 0.2] }}
[boundary.left]
type = "displacement"
components = "x"
region = {{ shape = {{ type = "rectangle", min = [-0.1, -0.1], max = [0.01, 0.3] }} }}
[boundary.pin]
type = "displacement"
components = "y"
region = {{ shape = {{ type = "rectangle", min = [-0.1, -0.1], max = [0.01, 0.01] }} }}
[boundary.right]
type = "displacement"
components = "x"
value = [{5}, 0.0]
history = "ramp"
region = {{ shape = {{ type = "rectangle", min = [0.99, -0.1], max = [1.1, 0.3] }} }}
[probes.stress]
type = "field"
field = "stress_xx"
region = {{ bodies = ["bar"] }}
[probes.spread]
type = "field"
field = "stress_xx"
statistic = "max"
region = {{ bodies = ["bar"] }}
{6})",
                     method, young, poisson, yield_stress, hardening, strain, extra);
}

/// Uniaxial stress of the bar at total strain eps (E, sigma_Y, H).
Real uniaxial(Real eps, Real hardening) {
  const Real sigma = young * eps;
  if (sigma <= yield_stress) return sigma;
  return (young * hardening * eps + young * yield_stress) / (young + hardening);
}

TEST(Plasticity, BarPastYieldByTheReturnMapping) {
  const Real strain = 3 * yield_stress / young;
  // The iteration stops when the correction of u is below plastic_tolerance = 1e-7 of max |u|
  // (the end's 3e-3 m): the strain, a fit of u over l0 = 0.05 m, is then good to about
  // 1e-7 x 3e-3 / 0.05 and the stress to E times that, 1.2 kPa; twice that is allowed.
  const Real bound = 2 * 1e-7 * young * strain / 0.05;
  for (const Real hardening : {0.0, 20e9}) {
    const auto summary = test::run_case(bar("return_mapping", hardening, strain), "bar_rm");
    EXPECT_EQ(summary.status, "done");
    const auto mean = test::probe_rows("bar_rm", "stress"), top = test::probe_rows("bar_rm", "spread");
    ASSERT_EQ(mean.size(), 7u);
    for (std::size_t k = 1; k < mean.size(); ++k) {
      const Real expected = uniaxial(strain * mean[k].first, hardening);
      EXPECT_NEAR(mean[k].second, expected, bound) << "H " << hardening << " t " << mean[k].first;
      EXPECT_NEAR(top[k].second, expected, bound);  // uniform
    }
  }
}

TEST(Plasticity, BarPastYieldByTheSeedsSprings) {
  // The yielded springs keep E_y = 1e-3 E (the stress creeps up by E_y per unit strain) and an
  // elastic particle may end a step up to yield_overshoot = 1 % past the yield stress.
  const Real strain = 3 * yield_stress / young;
  const auto summary = test::run_case(bar("springs", 0.0, strain), "bar_springs");
  EXPECT_EQ(summary.status, "done");
  const auto mean = test::probe_rows("bar_springs", "stress");
  ASSERT_EQ(mean.size(), 7u);
  for (std::size_t k = 1; k < mean.size(); ++k) {
    const Real eps = strain * mean[k].first;
    const Real expected = uniaxial(eps, 0.0);
    const Real slack = 0.01 * yield_stress + 1e-3 * young * std::max<Real>(0, eps - yield_stress / young);
    EXPECT_NEAR(mean[k].second, expected, slack) << "t " << mean[k].first;
  }
}

TEST(Plasticity, TractionPastTheLimitLoadEndsTheRunAsNoEquilibrium) {
  // Perfect plasticity: a traction 1.2 sigma_Y ramped over the run has no equilibrium beyond
  // t = 1/1.2. The run ends there cleanly, its output complete.
  std::string text = bar("return_mapping", 0.0, 0.0);
  const std::string right = text.substr(text.find("[boundary.right]"), text.find("[probes.stress]") - text.find("[boundary.right]"));
  text.replace(text.find(right), right.size(), fmt::format(R"([boundary.right]
type = "traction"
normal = [1.0, 0.0]
value = [{}, 0.0]
history = "ramp"
region = {{ shape = {{ type = "rectangle", min = [0.99, -0.1], max = [1.1, 0.3] }} }}
)", 1.2 * yield_stress));
  const auto summary = test::run_case(text, "bar_limit");
  EXPECT_EQ(summary.status, "no_equilibrium");
  EXPECT_NE(summary.info.at("event").find("found no equilibrium"), std::string::npos);
  EXPECT_LT(summary.simulated_time, 1 / 1.2 + 1e-9);
  EXPECT_GT(summary.simulated_time, 1 / 1.2 - 1.0 / 6 / 256);  // to the smallest halving of a step
  const auto mean = test::probe_rows("bar_limit", "stress");
  EXPECT_NEAR(mean.back().second, yield_stress, 2e-3 * yield_stress);
  // The steps past the limit end by their stall tests, not their iteration budget: Newton hands
  // over to the fixed point, whose secant rows are refactorised a few times per step (each of
  // its iterations did before: 11 or more per step that finds no equilibrium).
  EXPECT_GT(summary.statistics.at("newton_stalls"), 0);
  const Real attempts = summary.statistics.at("step_halvings") + 1;
  EXPECT_LE(summary.statistics.at("secant_factorisations"), 5 * attempts);
}

TEST(LoadHistory, ARampScalesAnElasticBody) {
  std::string text = bar("return_mapping", 0.0, 0.0);
  text.replace(text.find("model = \"elastic_plastic\""), 25, "model = \"elastic\"");
  text.replace(text.find("yield_stress ="), text.find("[bodies.bar]") - text.find("yield_stress ="), "");
  text.replace(text.find("value = [0, 0.0]"), 16, fmt::format("value = [{}, 0.0]", 1e-4));
  const auto summary = test::run_case(text, "bar_elastic_ramp");
  EXPECT_EQ(summary.status, "done");
  const auto mean = test::probe_rows("bar_elastic_ramp", "stress");
  ASSERT_EQ(mean.size(), 7u);
  for (const auto& [t, s] : mean) EXPECT_NEAR(s, young * 1e-4 * t, 1e-6 * young * 1e-4);
}

TEST(LoadHistory, BadHistoriesNameTheKey) {
  const std::string base = bar("return_mapping", 0.0, 1e-3);
  const auto error_of = [](const std::string& text) { return test::scheme_error(text); };
  const auto with = [&](const std::string& keys) {
    std::string t = base;
    t.replace(t.find("history = \"ramp\""), 16, keys);
    return t;
  };
  EXPECT_NE(error_of(with("history = \"ramp\"\nramp_time = -1.0")).find("key 'boundary.right.ramp_time': must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(with("history = \"constant\"\nramp_time = 1.0")).find("only for history = \"ramp\""),
            std::string::npos);
  const auto table = std::filesystem::temp_directory_path() / "ryushi_history_back.csv";
  std::ofstream(table) << "time,factor\n0,0\n0.5,1\n0.4,1\n";
  EXPECT_NE(error_of(with(fmt::format("history = \"table\"\nfile = \"{}\"", table.string())))
                .find("key 'boundary.right.file':"),
            std::string::npos);
  EXPECT_NE(error_of(with(fmt::format("history = \"table\"\nfile = \"{}\"", table.string()))).find("strictly increase"),
            std::string::npos);
  const auto short_table = std::filesystem::temp_directory_path() / "ryushi_history_short.csv";
  std::ofstream(short_table) << "0,0\n0.5,1\n";
  EXPECT_NE(error_of(with(fmt::format("history = \"table\"\nfile = \"{}\"", short_table.string())))
                .find("not [0, simulation.end_time = 1] s"),
            std::string::npos);
  // A yield stress below zero names the key.
  std::string negative = base;
  negative.replace(negative.find(fmt::format("yield_stress = {}", yield_stress)),
                   fmt::format("yield_stress = {}", yield_stress).size(), "yield_stress = -1.0");
  EXPECT_NE(error_of(negative).find("key 'materials.steel.yield_stress': must be > 0"), std::string::npos)
      << error_of(negative);
}

}  // namespace
}  // namespace ryushi::structure
