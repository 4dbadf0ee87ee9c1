// field::ExternalForce as a load of the static solid: a force F_i on each particle of a face is
// the traction F_i / l0 it spreads over the particle's face, to round-off: at the traction rows
// (surface = traction) a traction t is F_i = t l0 on every face particle; in the seed's springs
// a traction boundary gives the end particles of the face half (traction_load.hpp), so the
// same load is F_i = t l0 / 2 there. The scheme re-solves under the force now at every step,
// reusing its set-up.
#include <gtest/gtest.h>

#include <cmath>

#include "ryushi/case/particle_setup.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::structure {
namespace {

std::string beam(const std::string& surface, const std::string& load) {
  return R"(
[simulation]
dimension = 2
solver = "static_solid"
particle_spacing = 0.1
domain_min = [-1.0, -1.0]
domain_max = [2.0, 2.0]
[mps]
re_laplacian = 3.0
[static_solid]
surface = ")" + surface + R"("
[materials.steel]
model = "elastic"
density = 7800.0
young = 2.0e11
poisson = 0.3
[bodies.beam]
kind = "solid"
material = "steel"
lattice_offset = [0.0, 0.0]
shape = { type = "rectangle", min = [0.0, 0.0], max = [1.0, 0.4] }
[boundary.clamp]
type = "displacement"
region = { shape = { type = "rectangle", min = [-0.05, -0.05], max = [0.05, 0.45] } }
)" + load;
}

/// A shear traction of 1 MPa on the right face, its corners left out.
const std::string shear = R"(
[boundary.shear]
type = "traction"
normal = [1.0, 0.0]
value = [0.0, 1.0e6]
region = { shape = { type = "rectangle", min = [0.95, 0.05], max = [1.05, 0.35] } }
)";

std::vector<Vec<2>> displacement_of(const scheme::Context<2>& ctx) {
  const auto& u = ctx.particles.get<field::Displacement>();
  return {u.begin(), u.end()};
}

TEST(ExternalLoad, AForcePerParticleIsTheTractionItSpreads) {
  for (const std::string surface : {"traction", "springs"}) {
    // The traction boundary.
    const auto with_traction = cases::parse_case(beam(surface, shear), "a.toml");
    auto a = cases::make_context<2>(with_traction, cases::build_particles<2>(with_traction).particles);
    StaticSolidScheme<2> by_traction(with_traction);
    ryushi::scheme::start(by_traction, a);
    const auto expected = displacement_of(a);

    // The same load as forces F = t l0 on the same particles, solved by a step.
    const auto plain = cases::parse_case(beam(surface, ""), "b.toml");
    auto b = cases::make_context<2>(plain, cases::build_particles<2>(plain).particles);
    StaticSolidScheme<2> by_force(plain);
    ryushi::scheme::start(by_force, b);
    auto& force = b.particles.add<field::ExternalForce>();
    const auto& x = b.particles.get<field::Position>();
    Index loaded = 0;
    Real total = 0;
    for (std::size_t k = 0; k < force.size(); ++k)
      if (x[k].x() > 0.95 && x[k].y() > 0.05 && x[k].y() < 0.35) {
        const bool end = std::abs(x[k].y() - 0.2) > 0.05;
        force[k] = Vec<2>(0, 1.0e6 * 0.1 * (surface == "springs" && end ? 0.5 : 1.0));
        total += force[k].y();
        ++loaded;
      }
    ASSERT_EQ(loaded, 3);
    scheme::NoExchange<2> none;
    by_force.step(b, 0, none);
    const auto got = displacement_of(b);
    ASSERT_EQ(got.size(), expected.size());
    Real largest = 0, diff = 0;
    for (std::size_t k = 0; k < got.size(); ++k) {
      largest = std::max(largest, expected[k].norm());
      diff = std::max(diff, (got[k] - expected[k]).norm());
    }
    EXPECT_GT(largest, 1e-7) << surface;
    EXPECT_LT(diff, 1e-9 * largest) << surface;
    const auto stats = by_force.statistics();
    EXPECT_NEAR(stats.at("external_load_y"), total, 1e-6) << surface;
    EXPECT_EQ(stats.at("solves"), 2) << surface;

    // Removing the force gives back the unloaded beam.
    for (auto& f : force) f.setZero();
    by_force.step(b, 0, none);
    for (const auto& v : displacement_of(b)) EXPECT_LT(v.norm(), 1e-9 * largest) << surface;
  }
}

}  // namespace
}  // namespace ryushi::structure
