#include "ryushi/neighbors/bond_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "ryushi/core/error.hpp"
#include "ryushi/core/particle_store.hpp"
#include "ryushi/neighbors/brute_force.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"
#include "ryushi/neighbors/spatial_order.hpp"
#include "unit/neighbors/point_sets.hpp"

namespace ryushi::neighbors {
namespace {

using test::box_of;
using test::lattice;
using test::random_points;

/// Every bond is seen from both ends with the same id, partners ascending, ids unique.
template <int dim>
void expect_consistent(const BondList<dim>& bonds) {
  std::vector<int> seen(static_cast<std::size_t>(bonds.bond_count()), 0);
  for (Index i = 0; i < bonds.particle_count(); ++i) {
    const auto partners = bonds.partners(i);
    const auto ids = bonds.bonds_of(i);
    ASSERT_EQ(partners.size(), ids.size());
    ASSERT_TRUE(std::is_sorted(partners.begin(), partners.end()));
    std::size_t k = 0;
    bonds.for_each_bond(i, [&](Index j, Index b) {
      EXPECT_EQ(j, partners[k]);
      EXPECT_EQ(b, ids[k]);
      ++k;
      const auto& e = bonds.ends(b);
      EXPECT_LT(e[0], e[1]);
      EXPECT_EQ(e[0], std::min(i, j));
      EXPECT_EQ(e[1], std::max(i, j));
      ++seen[static_cast<std::size_t>(b)];
      // j sees the same bond back.
      const auto pj = bonds.partners(j);
      const auto it = std::lower_bound(pj.begin(), pj.end(), i);
      ASSERT_TRUE(it != pj.end() && *it == i);
      EXPECT_EQ(bonds.bonds_of(j)[static_cast<std::size_t>(it - pj.begin())], b);
    });
  }
  for (int s : seen) EXPECT_EQ(s, 2);
  for (Index b = 1; b < bonds.bond_count(); ++b) EXPECT_LT(bonds.ends(b - 1), bonds.ends(b));
}

TEST(BondList, FromNeighboursIsSymmetricWithReferenceLengths) {
  const auto x = lattice<2>(12, 0.5);
  NeighborSearch<2> search(box_of<2>(0, 5.5), 1.05);
  NeighborList nl;
  search.build(std::span<const Vec<2>>(x), 144, nl);
  const auto bonds = BondList<2>::from_neighbors(nl, std::span<const Vec<2>>(x));
  EXPECT_EQ(bonds.particle_count(), 144);
  EXPECT_EQ(2 * static_cast<std::size_t>(bonds.bond_count()), nl.entries());
  expect_consistent(bonds);
  for (Index i = 0; i < 144; ++i) {
    const auto want = nl.of(i);
    const auto got = bonds.partners(i);
    EXPECT_TRUE(std::equal(want.begin(), want.end(), got.begin(), got.end()));
  }
  const auto& length = bonds.get<bond_field::ReferenceLength>();
  const auto& broken = bonds.get<bond_field::Broken>();
  for (Index b = 0; b < bonds.bond_count(); ++b) {
    const auto [i, j] = bonds.ends(b);
    EXPECT_EQ(length[b], (x[j] - x[i]).norm());
    EXPECT_EQ(broken[b], 0);
  }
}

TEST(BondList, HaloNeighboursAndFilteredPairsMakeNoBonds) {
  const auto x = random_points<3>(600, box_of<3>(0, 1), 21);
  NeighborSearch<3> search(box_of<3>(0, 1), 0.2);
  NeighborList nl;
  search.build(std::span<const Vec<3>>(x), 400, nl);  // 200 halo particles
  auto same_parity = [](Index i, Index j) { return (i % 2) == (j % 2); };
  const auto bonds = BondList<3>::from_neighbors(nl, std::span<const Vec<3>>(x), same_parity);
  expect_consistent(bonds);
  std::size_t want = 0;
  for (Index i = 0; i < 400; ++i)
    for (Index j : nl.of(i)) want += (j < 400 && same_parity(i, j)) ? 1 : 0;
  EXPECT_EQ(2 * static_cast<std::size_t>(bonds.bond_count()), want);
  for (Index b = 0; b < bonds.bond_count(); ++b) {
    EXPECT_LT(bonds.ends(b)[1], 400);
    EXPECT_TRUE(same_parity(bonds.ends(b)[0], bonds.ends(b)[1]));
  }
}

TEST(BondList, FromPositionsMatchesBruteForcePairs) {
  const auto x = random_points<2>(700, box_of<2>(-1, 1), 22);
  const auto bonds = BondList<2>::from_positions(std::span<const Vec<2>>(x), 0.11);
  const auto nl = brute_force_neighbors<2>(std::span<const Vec<2>>(x), 700, 0.11);
  std::vector<std::array<Index, 2>> want;
  for (Index i = 0; i < 700; ++i)
    for (Index j : nl.of(i))
      if (i < j) want.push_back({i, j});
  ASSERT_EQ(bonds.bond_count(), static_cast<Index>(want.size()));
  for (Index b = 0; b < bonds.bond_count(); ++b) EXPECT_EQ(bonds.ends(b), want[b]);
  expect_consistent(bonds);
}

TEST(BondList, PairsAreNormalisedAndChecked) {
  const std::vector<Vec<2>> x = {Vec<2>(0, 0), Vec<2>(3, 4), Vec<2>(0, 1)};
  const BondList<2> bonds(3, {{1, 0}, {0, 1}, {2, 1}}, std::span<const Vec<2>>(x));
  ASSERT_EQ(bonds.bond_count(), 2);
  EXPECT_EQ(bonds.ends(0), (std::array<Index, 2>{0, 1}));
  EXPECT_EQ(bonds.ends(1), (std::array<Index, 2>{1, 2}));
  EXPECT_EQ(bonds.get<bond_field::ReferenceLength>()[0], 5.0);
  EXPECT_THROW(BondList<2>(3, {{0, 3}}, std::span<const Vec<2>>(x)), DomainError);
  EXPECT_THROW(BondList<2>(3, {{1, 1}}, std::span<const Vec<2>>(x)), DomainError);
  EXPECT_THROW((void)bonds.get<bond_field::PlasticStrain>(), Error);
}

template <int dim>
void expect_fields_survive_permutation(unsigned seed) {
  const auto box = box_of<dim>(0, 1);
  const auto x = random_points<dim>(1500, box, seed);
  ParticleStore<dim> store;
  for (const auto& p : x) store.add_particle(p, Kind::solid, 0);
  auto bonds = BondList<dim>::from_positions(std::span<const Vec<dim>>(x), dim == 2 ? 0.06 : 0.13);
  const Index n_bonds = bonds.bond_count();
  // Per-bond values that identify the bond by the ids of its particles.
  auto tag = [](std::int64_t a, std::int64_t b) {
    return static_cast<Real>(std::min(a, b) * 10000 + std::max(a, b));
  };
  auto& strain = bonds.template add<bond_field::PlasticStrain>();
  auto& broken = bonds.template get<bond_field::Broken>();
  const auto& id0 = store.template get<field::Id>();
  for (Index b = 0; b < n_bonds; ++b) {
    strain[b] = tag(id0[bonds.ends(b)[0]], id0[bonds.ends(b)[1]]);
    broken[b] = static_cast<std::uint8_t>(b % 7 == 0);
  }
  std::set<std::array<std::int64_t, 3>> broken_before;
  for (Index b = 0; b < n_bonds; ++b)
    broken_before.insert({id0[bonds.ends(b)[0]], id0[bonds.ends(b)[1]], broken[b]});

  // A spatial order, then a random shuffle.
  std::vector<Index> shuffle(1500);
  std::iota(shuffle.begin(), shuffle.end(), Index{0});
  std::shuffle(shuffle.begin(), shuffle.end(), std::mt19937(seed));
  for (const auto& order : {spatial_order<dim>(std::span<const Vec<dim>>(x), box, 0.1), shuffle}) {
    store.permute(order);
    bonds.permute(order);
    ASSERT_EQ(bonds.bond_count(), n_bonds);
    expect_consistent(bonds);
    const auto& id = store.template get<field::Id>();
    const auto& y = store.template get<field::Position>();
    const auto& s = bonds.template get<bond_field::PlasticStrain>();
    const auto& len = bonds.template get<bond_field::ReferenceLength>();
    const auto& br = bonds.template get<bond_field::Broken>();
    std::set<std::array<std::int64_t, 3>> broken_after;
    for (Index b = 0; b < n_bonds; ++b) {
      const auto [i, j] = bonds.ends(b);
      EXPECT_EQ(s[b], tag(id[i], id[j]));
      EXPECT_EQ(len[b], (y[j] - y[i]).norm());
      broken_after.insert({std::min(id[i], id[j]), std::max(id[i], id[j]), br[b]});
    }
    EXPECT_EQ(broken_after, broken_before);
  }
  EXPECT_THROW(bonds.permute(std::vector<Index>(10, 0)), DomainError);
}

TEST(BondList, FieldsSurviveAPermutation) {
  expect_fields_survive_permutation<2>(23);
  expect_fields_survive_permutation<3>(24);
}

}  // namespace
}  // namespace ryushi::neighbors
