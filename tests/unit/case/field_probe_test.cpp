// Probe "field" (field_probe.hpp): a vector field reduced to its magnitude or to one component
// (the mean x of a body's positions: its centre of mass), against hand-built stores.
#include "ryushi/case/field_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "probe_test_util.hpp"

namespace ryushi::cases {
namespace {

using test::message_of;
using test::probe_spec;

TEST(FieldProbe, VectorFieldMagnitudeOrComponent) {
  ParticleStore<2> s;
  s.add_particle(Vec<2>(3, 4), Kind::fluid, 0);
  s.add_particle(Vec<2>(1, 0), Kind::fluid, 0);
  s.add_particle(Vec<2>(100, 100), Kind::wall, 1);  // not in the region
  auto spec = probe_spec("field", {Kind::fluid});
  spec.field = "position";
  spec.statistic = "mean";
  EXPECT_DOUBLE_EQ(FieldProbe<2>(spec, {}, 1e-9).sample(s), 3.0);  // (5 + 1) / 2
  spec.options["component"] = "x";
  EXPECT_DOUBLE_EQ(FieldProbe<2>(spec, {}, 1e-9).sample(s), 2.0);  // centre of mass x
  spec.options["component"] = "y";
  spec.statistic = "max";
  EXPECT_DOUBLE_EQ(FieldProbe<2>(spec, {}, 1e-9).sample(s), 4.0);
  spec.options["component"] = "z";
  EXPECT_NE(message_of([&] { FieldProbe<2>(spec, {}, 1e-9); }).find("key 'component': 'z' in a 2D case"),
            std::string::npos);
  spec.options["component"] = "y";
  spec.field = "id";  // a scalar field has no y
  EXPECT_NE(message_of([&] { FieldProbe<2>(spec, {}, 1e-9).sample(s); }).find("field 'id' has 1 component(s)"),
            std::string::npos);
}

}  // namespace
}  // namespace ryushi::cases
