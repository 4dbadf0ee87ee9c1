#include "ryushi/core/particle_store.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace ryushi {
namespace {

template <int dim>
ParticleStore<dim> make_store(int n) {
  ParticleStore<dim> s;
  for (int i = 0; i < n; ++i) {
    Vec<dim> x = Vec<dim>::Constant(static_cast<Real>(i));
    s.add_particle(x, i % 2 ? Kind::wall : Kind::fluid, i % 3);
  }
  return s;
}

TEST(ParticleStore, HasTheFourCoreFields) {
  ParticleStore<2> s;
  EXPECT_TRUE(s.has<field::Position>());
  EXPECT_TRUE(s.has<field::ParticleKind>());
  EXPECT_TRUE(s.has<field::Body>());
  EXPECT_TRUE(s.has<field::Id>());
  EXPECT_FALSE(s.has<field::Pressure>());
  EXPECT_EQ(s.size(), 0);
}

TEST(ParticleStore, AddedFieldsAreZeroAndSized) {
  auto s = make_store<3>(5);
  auto& p = s.add<field::Pressure>();
  auto& v = s.add<field::Velocity>();
  ASSERT_EQ(p.size(), 5u);
  ASSERT_EQ(v.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(p[i], 0.0);
    EXPECT_EQ(v[i], Vec<3>::Zero());
  }
  s.add_particle(Vec<3>::Ones(), Kind::solid, 7);
  EXPECT_EQ(s.get<field::Pressure>().size(), 6u);
  EXPECT_EQ(s.get<field::Body>()[5], 7);
}

TEST(ParticleStore, MissingFieldIsANamedError) {
  ParticleStore<2> s;
  try {
    (void)s.get<field::Pressure>();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pressure"), std::string::npos);
  }
}

TEST(ParticleStore, PermuteMovesEveryFieldTogether) {
  auto s = make_store<2>(6);
  auto& p = s.add<field::Pressure>();
  for (int i = 0; i < 6; ++i) p[i] = 10.0 * i;
  std::vector<Index> order = {5, 3, 1, 0, 2, 4};
  s.permute(order);
  const auto& x = s.get<field::Position>();
  const auto& id = s.get<field::Id>();
  const auto& kind = s.get<field::ParticleKind>();
  const auto& pp = s.get<field::Pressure>();
  for (int i = 0; i < 6; ++i) {
    const int old = order[i];
    EXPECT_EQ(id[i], old);
    EXPECT_EQ(x[i](0), static_cast<Real>(old));
    EXPECT_EQ(pp[i], 10.0 * old);
    EXPECT_EQ(kind[i], old % 2 ? Kind::wall : Kind::fluid);
  }
}

TEST(ParticleStore, HaloFollowsLocalParticles) {
  auto src = make_store<2>(4);
  auto s = make_store<2>(3);
  s.add_halo_particle(src, 2);
  EXPECT_EQ(s.local_count(), 3);
  EXPECT_EQ(s.halo_count(), 1);
  EXPECT_EQ(s.get<field::Position>()[3](0), 2.0);
  EXPECT_THROW(s.add_particle(Vec<2>::Zero(), Kind::fluid, 0), Error);
  EXPECT_THROW(s.permute(std::vector<Index>{0, 1, 2}), Error);
  s.clear_halo();
  EXPECT_EQ(s.size(), 3);
}

TEST(ParticleStore, CompactKeepsSelectedInOrder) {
  auto s = make_store<2>(5);
  auto kept = s.compact({true, false, true, false, true});
  EXPECT_EQ(kept, (std::vector<Index>{0, 2, 4}));
  EXPECT_EQ(s.size(), 3);
  EXPECT_EQ(s.get<field::Id>()[2], 4);
}

TEST(Kind, RoundTripsThroughStrings) {
  for (int k = 0; k < kind_count; ++k) {
    auto kind = static_cast<Kind>(k);
    EXPECT_EQ(kind_from_string(to_string(kind)), kind);
  }
  EXPECT_FALSE(kind_from_string("water").has_value());
}

}  // namespace
}  // namespace ryushi
