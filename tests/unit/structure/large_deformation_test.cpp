// Large deformation on moving particles ([static_solid] large_deformation, static_solid_scheme.hpp),
// by the seed's springs and by the return mapping: a bar stretched by 30 % in 30 equal steps, each step's strain
// increment taken on the configuration it starts from, gives the stress E sum_k dL / L_k (the
// incremental, logarithmic-strain answer, 0.45 % above E ln 1.3; the small-strain answer is
// 14 % above); a step that crushes a neighbourhood is an error naming the particle; the key's
// bad combinations name it.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>

#include "ryushi/case/registry.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"
#include "unit/structure/run_case.hpp"

namespace ryushi::structure {
namespace {

std::string stretched_bar(Real stretch, int increments, const std::string& method = "springs") {
  return fmt::format(R"(
[simulation]
dimension = 2
solver = "static_solid"
particle_spacing = 0.05
end_time = 1.0
domain_min = [-1.5, -0.5]
domain_max = [2.0, 0.7]
[mps]
re_laplacian = 3.0
[static_solid]
plasticity = "{2}"
large_deformation = true
increments = {1}
[output]
picture = false
interval = {3}
[materials.steel]
model = "elastic"
density = 7800.0
young = 200e9
poisson = 0.0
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
value = [{0}, 0.0]
history = "ramp"
region = {{ shape = {{ type = "rectangle", min = [0.99, -0.1], max = [1.1, 0.3] }} }}
[probes.stress]
type = "field"
field = "stress_xx"
region = {{ bodies = ["bar"] }}
[probes.end]
type = "field"
field = "position"
component = "x"
statistic = "max"
region = {{ bodies = ["bar"] }}
)",
                     stretch, increments, method, 1.0 / increments);
}

TEST(LargeDeformation, AStretchedBarTakesEachStepOnItsCurrentLength) {
  for (const std::string method : {"springs", "return_mapping"}) {
    const std::string name = "large_stretch_" + method;
    const auto summary = test::run_case(stretched_bar(0.3, 30, method), name);
    EXPECT_EQ(summary.status, "done") << method;
    const auto stress = test::probe_rows(name, "stress"), end = test::probe_rows(name, "end");
    ASSERT_EQ(stress.size(), 31u) << method;
    Real incremental = 0;
    for (int k = 0; k < 30; ++k) {
      const Real sum = 200e9 * incremental;
      EXPECT_NEAR(stress[static_cast<std::size_t>(k)].second, sum, 1e-9 * 200e9 * 0.3) << method << " step " << k;
      incremental += 0.01 / (1 + 0.01 * k);
    }
    EXPECT_NEAR(stress.back().second, 200e9 * incremental, 1e-9 * 200e9 * 0.3) << method;
    EXPECT_NEAR(stress.back().second / (200e9 * std::log(1.3)), 1.00441, 1e-5) << method;
    EXPECT_NEAR(end.back().second, 1.3, 1e-12) << method;  // the particles moved
  }
}

TEST(LargeDeformation, ACrushedNeighbourhoodNamesTheParticle) {
  try {
    test::run_case(stretched_bar(-0.95, 1), "large_crush");
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("the neighbourhood of particle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("collapsed"), std::string::npos) << e.what();
  }
  // The return mapping moves plane-strain and 3D inelastic bodies only.
  std::string text = stretched_bar(0.3, 2, "return_mapping");
  text.replace(text.find("model = \"elastic\""), 17, "model = \"elastic_plastic\"\nyield_stress = 1e9");
  try {
    test::run_case(text, "large_plane_stress");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'static_solid.large_deformation': with plasticity = \"return_mapping\""),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ryushi::structure
