// Viscoplastic and creep solids (j2_plasticity.hpp, inelastic_solid.hpp) where the answer is
// exact: each return on its own (the seed's (17); Norton's law; Kachanov-Rabotnov's damage
// integrated over a step); a bar under a constant end load, uniaxial, by both methods against
// references.md 4.1; a creep bar to rupture against references.md 4.3; the bad input of the
// models named by key.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "ryushi/case/registry.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/io/units.hpp"
#include "ryushi/structure/j2_plasticity.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"
#include "unit/structure/inelastic_materials.hpp"
#include "unit/structure/run_case.hpp"

namespace ryushi::structure {
namespace {

constexpr Real young = 200e9, poisson = 0.3, yield_stress = 200e6, hardening = 20e9, viscosity = 1e9;

J2Material viscoplastic() {
  J2Material m = J2Material::of(young, poisson, yield_stress, hardening);
  m.flow = InelasticFlow::viscoplastic;
  m.viscosity = viscosity;
  return m;
}

J2Material creep() {
  J2Material m = J2Material::of(160e9, poisson, 0, 0);
  m.flow = InelasticFlow::creep;
  m.reference_stress = 200e6;
  m.creep_rate = 1e-5 / 3600;
  m.creep_exponent = 5;
  m.damage_rate = 1.0 / 7000 / 3600;
  m.damage_stress_exponent = 4;
  m.damage_exponent = 6;
  m.critical_damage = 0.99;
  return m;
}

/// A uniaxial strain state eps_xx with the lateral strains of nu = 1/2 flow beside the elastic ones.
Tensor3 stretch(Real exx) {
  Tensor3 e = Tensor3::Zero();
  e(0, 0) = exx;
  e(1, 1) = e(2, 2) = -0.4 * exx;
  return e;
}

TEST(ViscoplasticReturn, SatisfiesTheSeedsTrapezoidRule) {
  const J2Material m = viscoplastic();
  J2State committed;
  committed.equivalent_plastic_strain = 1e-3;
  const Real dt = 0.01;
  const J2Return r = j2_return(m, stretch(3e-3), committed, dt);
  ASSERT_TRUE(r.yielded);
  const Real d_alpha = r.state.equivalent_plastic_strain - committed.equivalent_plastic_strain;
  // (17): d alpha / dt = gamma (q - sigma_Y - H (alpha_old + alpha_new) / 2).
  const Real rhs = (mises(r.stress) - yield_stress - hardening * (1e-3 + d_alpha / 2)) / viscosity;
  EXPECT_NEAR(d_alpha / dt, rhs, 1e-9 * rhs);
  // Inside the surface it is elastic; a vanishing step flows nothing.
  EXPECT_FALSE(j2_return(m, stretch(0.5e-3), J2State{}, dt).yielded);
  EXPECT_NEAR(j2_return(m, stretch(3e-3), J2State{}, 1e-30).state.equivalent_plastic_strain, 0, 1e-20);
  // Plane stress: sigma_zz freed, the return in the plane.
  Tensor3 e = Tensor3::Zero();
  e(0, 0) = 3e-3;
  e(1, 1) = -0.3 * 3e-3;
  const J2Return ps = j2_return_plane_stress(m, e, committed, dt);
  EXPECT_NEAR(ps.stress(2, 2), 0, 1e-9 * yield_stress);
  EXPECT_TRUE(ps.yielded);
}

TEST(CreepReturn, SolvesNortonsLawAndIntegratesTheDamage) {
  const J2Material m = creep();
  J2State committed;
  committed.damage = 0.3;
  const Real dt = 3600 * 50;
  const J2Return r = j2_return(m, stretch(2e-3), committed, dt);
  ASSERT_TRUE(r.yielded);
  const Real d_alpha = r.state.equivalent_plastic_strain;
  const Real rate = m.creep_rate * std::pow(mises(r.stress) / (m.reference_stress * 0.7), 5);
  EXPECT_NEAR(d_alpha, dt * rate, 1e-10 * d_alpha);
  // The damage of a constant stress: (1 - w)^(phi+1) falls linearly, to 0 at t_f.
  const Real t_f = 1 / (7 * m.damage_rate);
  EXPECT_NEAR(damage_after(m, 0, 200e6, t_f / 2), 1 - std::pow(0.5, 1.0 / 7), 1e-12);
  EXPECT_NEAR(damage_after(m, damage_after(m, 0, 200e6, t_f / 4), 200e6, t_f / 4), 1 - std::pow(0.5, 1.0 / 7), 1e-12);
  EXPECT_EQ(damage_after(m, 0, 200e6, 1.01 * t_f), 1.0);
  EXPECT_NEAR(damage_rate(m, 0.5, 200e6), m.damage_rate / std::pow(0.5, 6), 1e-12 * m.damage_rate);
}

/// A bar 0.2 x 0.04 m, the quarter x, y >= 0 on mirror planes, l0 = 0.01 m, a traction on its end.
std::string bar(const std::string& material, const std::string& method, const std::string& simulation,
                const std::string& output = "") {
  return fmt::format(R"(
[simulation]
dimension = 2
solver = "static_solid"
particle_spacing = 0.01
{2}
domain_min = [-0.02, -0.02]
domain_max = [0.12, 0.04]
[mps]
re_laplacian = 3.0
[static_solid]
plasticity = "{1}"
increments = 20
[output]
picture = false
{3}
[materials.steel]
density = 7800.0
poisson = 0.3
plane = "stress"
{0}
[bodies.bar]
kind = "solid"
material = "steel"
lattice_offset = [0.0, 0.0]
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [0.1, 0.02] }}
[boundary.mirror_x]
type = "symmetry"
normal = [-1.0, 0.0]
region = {{ bodies = ["bar"], shape = {{ type = "rectangle", min = [-0.001, -0.001], max = [0.001, 0.021] }} }}
[boundary.mirror_y]
type = "symmetry"
normal = [0.0, -1.0]
region = {{ bodies = ["bar"], shape = {{ type = "rectangle", min = [-0.001, -0.001], max = [0.101, 0.001] }} }}
[boundary.load]
type = "traction"
normal = [1.0, 0.0]
value = ["250 MPa", 0.0]
region = {{ bodies = ["bar"], shape = {{ type = "rectangle", min = [0.099, -0.001], max = [0.101, 0.021] }} }}
[probes.end]
type = "field"
field = "displacement"
component = "x"
region = {{ bodies = ["bar"], shape = {{ type = "rectangle", min = [0.099, -0.001], max = [0.101, 0.021] }} }}
)",
                     material, method, simulation, output);
}

const std::string viscoplastic_steel(test::viscoplastic_steel);
const std::string creep_steel(test::creep_steel);

TEST(Viscoplastic, BarUnderAConstantLoadFollowsTheUniaxialSolution) {
  // references.md 4.1: delta(t) = L (sigma0/E + (sigma0 - sigma_Y)/H (1 - exp(-gamma H t))),
  // tau = 0.05 s. Both methods integrate (17) by the trapezoid rule: at dt = tau/10 the
  // viscoplastic part is off by 0.026 % at 2 tau (validation/viscoplastic_bar); 0.1 % of delta allowed.
  const auto exact = [](Real t) { return 0.1 * (250e6 / young + 50e6 / hardening * (1 - std::exp(-t / 0.05))); };
  for (const std::string method : {"return_mapping", "springs"}) {
    const std::string name = "vp_bar_" + method;
    const auto summary = test::run_case(bar(viscoplastic_steel, method, "end_time = 0.1\n", "interval = 0.005"), name);
    EXPECT_EQ(summary.status, "done") << method;
    const auto rows = test::probe_rows(name, "end");
    ASSERT_EQ(rows.size(), 21u) << method;
    EXPECT_NEAR(rows.front().second, exact(0), 1e-9 * exact(0)) << method;  // elastic at t = 0
    for (const auto& [t, delta] : rows) EXPECT_NEAR(delta, exact(t), 1e-3 * exact(t)) << method << " t " << t;
  }
}

TEST(Creep, BarCreepsToRuptureAtTheAnalyticTime) {
  // references.md 4.3 at sigma = reference stress: t_f = 1 / ((phi + 1) damage_rate) = 1000/7 h;
  // the run stops with the event "rupture" when the damage reaches 0.99, t_f (1 - 0.01^7).
  const Real t_f = 3600 * 1000.0 / 7;
  std::string text = bar(creep_steel, "return_mapping", "end_time = \"200 h\"\n", "interval = \"1 h\"");
  const auto summary = test::run_case(text, "creep_bar");
  EXPECT_EQ(summary.status, "rupture");
  EXPECT_NE(summary.info.at("event").find("reached the critical damage"), std::string::npos);
  EXPECT_NEAR(summary.simulated_time, t_f, 0.02 * t_f);
  // The creep strain before rupture: eps_f (1 - (1 - t/t_f)^((phi+1-n)/(phi+1))), eps_f = rate /
  // (damage_rate (phi + 1 - n)) = 5e-3.
  for (const auto& [t, delta] : test::probe_rows("creep_bar", "end")) {
    if (t > 0.9 * t_f) break;
    const Real creep = 5e-3 * (1 - std::pow(1 - t / t_f, 2.0 / 7));
    EXPECT_NEAR(delta / 0.1 - 250e6 / 160e9, creep, 0.02 * creep + 1e-12) << "t " << t;
  }
}

/// The text of a file (empty where it cannot be read).
std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Replaces the one occurrence of `from` in `text` by `to` (a failure where there is none).
void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

TEST(Viscoplastic, SpringsSettleWhereTheStressVaries) {
  // The notched column of validation/notched_column sheared by 0.3 mm in 3 steps, small strain:
  // nine tenths of it flow from the first step, and neighbours that start and stop flowing
  // used to keep each other switching until every halving was spent (no_equilibrium at the
  // first step). Each particle now changes state at most once a step, so each step settles.
  std::string text = read_text(std::string(RYUSHI_SOURCE_DIR) + "/validation/notched_column/column.toml");
  ASSERT_FALSE(text.empty()) << "validation/notched_column/column.toml";
  const auto replace = [&](const std::string& from, const std::string& to) { replace_once(text, from, to); };
  replace("large_deformation = true", "large_deformation = false");
  replace("increments = 100", "increments = 3");
  replace("end_time = 1.0", "end_time = 0.03");
  replace("value = [0.008, 0.0]", "value = [0.0003, 0.0]");
  replace("interval = 0.25", "interval = 0.01\npicture = false");
  const auto summary = test::run_case(text, "vp_notch_springs");
  EXPECT_EQ(summary.status, "done");
  EXPECT_EQ(summary.statistics.at("step_halvings"), 0);
  EXPECT_GT(summary.statistics.at("yielded_particles"), 400);
}

TEST(Viscoplastic, ADivergingStepIsAnErrorNamingTheParticle) {
  // The column of validation/notched_column with a sharp V-notch (a 270 degree re-entrant tip)
  // instead of its flat-bottomed one, sheared 0.48 mm in 60 steps, small strain: the return
  // mapping diverges at the tips from about 0.43 mm on (validation/notched_column/README.md).
  // The step whose stress passes E stops the run with an error naming a particle, instead of
  // displacements of metres.
  std::string text = read_text(std::string(RYUSHI_SOURCE_DIR) + "/validation/notched_column/column.toml");
  ASSERT_FALSE(text.empty()) << "validation/notched_column/column.toml";
  const auto replace = [&](const std::string& from, const std::string& to) { replace_once(text, from, to); };
  replace("[0.02, 0.016], [0.017, 0.019], [0.017, 0.021], [0.02, 0.024]", "[0.02, 0.016], [0.016, 0.02], [0.02, 0.024]");
  replace("[0.0, 0.024], [0.003, 0.021], [0.003, 0.019], [0.0, 0.016]", "[0.0, 0.024], [0.004, 0.02], [0.0, 0.016]");
  replace("edge = \"6\"", "edge = \"5\"");
  replace("viscosity = \"1e7 Pa s\"", "viscosity = \"1e9 Pa s\"");
  replace("large_deformation = true", "large_deformation = false");
  replace("increments = 100", "increments = 60");
  replace("end_time = 1.0", "end_time = 0.6");
  replace("value = [0.008, 0.0]", "value = [0.00048, 0.0]");
  replace("interval = 0.25", "interval = 0.1\npicture = false");
  try {
    test::run_case(text, "vp_sharp_notch");
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("diverged: particle"), std::string::npos) << what;
    EXPECT_NE(what.find("above its Young's modulus"), std::string::npos) << what;
  }
}

TEST(InelasticMaterials, BadInputNamesTheKey) {
  const auto error_of = [](const std::string& text) { return test::scheme_error(text); };
  const auto with = [](std::string material, const std::string& from, const std::string& to) {
    material.replace(material.find(from), from.size(), to);
    return material;
  };
  const std::string vp = bar(viscoplastic_steel, "return_mapping", "end_time = 0.1\n");
  const std::string cr = bar(creep_steel, "return_mapping", "end_time = 1e6\n");
  EXPECT_EQ(error_of(vp), "");
  EXPECT_EQ(error_of(cr), "");
  EXPECT_NE(error_of(with(vp, "viscosity = \"1e9 Pa s\"", "viscosity = -1.0")).find("key 'materials.steel.viscosity': must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(with(vp, "viscosity = \"1e9 Pa s\"", "viscosity = \"1e9 Pa\"")).find("materials.steel.viscosity"),
            std::string::npos);
  EXPECT_NE(error_of(with(cr, "creep_exponent = 5", "creep_exponent = 25")).find("key 'materials.steel.creep_exponent': must be in [1, 20]"),
            std::string::npos);
  EXPECT_NE(error_of(with(cr, "damage_exponent = 6", "damage_exponent = 6\ncritical_damage = 1.0")).find("key 'materials.steel.critical_damage'"),
            std::string::npos);
  EXPECT_NE(error_of(with(vp, "viscosity", "damage_rate = 1.0\nviscosity")).find("key 'materials.steel.damage_rate'"),
            std::string::npos);
  EXPECT_NE(error_of(with(cr, "creep_rate", "yield_stress = 1e8\ncreep_rate")).find("key 'materials.steel.yield_stress'"),
            std::string::npos);
  EXPECT_NE(error_of(with(cr, "plasticity = \"return_mapping\"", "plasticity = \"springs\"")).find("key 'static_solid.plasticity'"),
            std::string::npos);
  // Rates in 1/s or 1/h, viscosity in Pa s.
  EXPECT_DOUBLE_EQ(io::parse_quantity_si("3.6 1/h", io::dims::rate), 1e-3);
  EXPECT_DOUBLE_EQ(io::parse_quantity_si("2 Hz", io::dims::rate), 2.0);
  EXPECT_DOUBLE_EQ(io::parse_quantity_si("1 GPa s", io::dims::dynamic_viscosity), 1e9);
}

}  // namespace
}  // namespace ryushi::structure
