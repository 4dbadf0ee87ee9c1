#include "ryushi/geometry/overlaps.hpp"

#include <random>

#include "ryushi/geometry/body_generator.hpp"
#include "unit/geometry/test_support.hpp"

namespace ryushi::geometry {
namespace {

using test::body;

template <int dim>
void expect_matches_brute_force(unsigned seed, Real min_distance, bool same_body) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<Real> u(-0.5, 0.5);
  ParticleStore<dim> s;
  for (int i = 0; i < 1500; ++i) {
    Vec<dim> x;
    for (int a = 0; a < dim; ++a) x[a] = u(gen);
    s.add_particle(x, Kind::fluid, static_cast<int>(gen() % 3));
  }
  std::vector<std::pair<Index, Index>> expected, got;
  const auto& x = s.template get<field::Position>();
  const auto& b = s.template get<field::Body>();
  for (Index i = 0; i < s.local_count(); ++i)
    for (Index j = i + 1; j < s.local_count(); ++j)
      if ((same_body || b[i] != b[j]) && (x[i] - x[j]).norm() < min_distance) expected.emplace_back(i, j);
  for (const auto& o : find_overlaps<dim>(s, min_distance, same_body)) {
    got.emplace_back(o.i, o.j);
    EXPECT_DOUBLE_EQ(o.distance, (x[o.i] - x[o.j]).norm());
  }
  EXPECT_GT(expected.size(), 10u);
  EXPECT_EQ(got, expected);
}

TEST(Overlaps, MatchBruteForce) {
  expect_matches_brute_force<2>(1, 0.02, false);
  expect_matches_brute_force<2>(2, 0.02, true);
  expect_matches_brute_force<3>(3, 0.06, false);
  expect_matches_brute_force<3>(4, 0.06, true);
}

TEST(Overlaps, WaterPlacedIntoTheTankWallIsFound) {
  auto tank = body("tank", Kind::wall, io::BoxShape{{0, 0}, {1, 0.5}});
  tank.placement = io::Placement::outside;
  tank.wall_layers = 2;
  ParticleStore<2> good;
  generate_body<2>(body("water", Kind::fluid, io::BoxShape{{0, 0}, {1, 0.4}}), 0, 0.1, good);
  generate_body<2>(tank, 1, 0.1, good);
  EXPECT_TRUE(find_overlaps<2>(good, 0.05).empty());
  EXPECT_TRUE(find_overlaps<2>(good, 0.1 * (1 - 1e-12)).empty());  // neighbours are l0 apart
  // Water on a lattice shifted by 0.3 l0 in x: its last column (x = 0.98) is 0.07 from the
  // wall column x = 1.05; every other water-wall pair is more than 0.08 apart.
  ParticleStore<2> bad;
  auto water = body("water", Kind::fluid, io::BoxShape{{0, 0}, {1, 0.4}});
  water.lattice_offset = {0.8, 0.5};
  generate_body<2>(water, 0, 0.1, bad);
  generate_body<2>(tank, 1, 0.1, bad);
  const auto o = find_overlaps<2>(bad, 0.08);
  ASSERT_EQ(o.size(), 4u);  // the 4 particles of the last water column, each with its wall
  for (const auto& p : o) {
    EXPECT_NEAR(p.distance, 0.07, 1e-12);
    EXPECT_EQ(bad.get<field::ParticleKind>()[p.i], Kind::fluid);
    EXPECT_EQ(bad.get<field::ParticleKind>()[p.j], Kind::wall);
  }
}

}  // namespace
}  // namespace ryushi::geometry
