#include "ryushi/neighbors/spatial_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <set>

#include "ryushi/core/error.hpp"
#include "ryushi/core/particle_store.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"
#include "unit/neighbors/point_sets.hpp"

namespace ryushi::neighbors {
namespace {

using test::box_of;
using test::random_points;

template <int dim>
void expect_cell_order(const std::vector<Vec<dim>>& x, const std::vector<Index>& order,
                       const CellGrid<dim>& grid) {
  // A permutation ...
  std::vector<Index> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<Index> iota(x.size());
  std::iota(iota.begin(), iota.end(), Index{0});
  ASSERT_EQ(sorted, iota);
  // ... in which each cell is one run, runs follow the Z curve, ties keep index order and
  // particles outside the box come last.
  // Morton order without codes (Chan's most-significant-bit comparison). In the codes, bit b
  // of axis k sits at b * dim + k, so of two axes whose differences share the top bit the
  // higher axis decides.
  auto msb_less = [](std::uint32_t a, std::uint32_t b) { return a < b && a < (a ^ b); };
  auto z_less = [&](const std::array<Index, dim>& a, const std::array<Index, dim>& b) {
    int axis = 0;
    std::uint32_t top = 0;
    for (int k = 0; k < dim; ++k) {
      const std::uint32_t diff = static_cast<std::uint32_t>(a[k] ^ b[k]);
      if (diff != 0 && !msb_less(diff, top)) {
        axis = k;
        top = diff;
      }
    }
    return a[axis] < b[axis];
  };
  bool outside_seen = false;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto& p = x[order[k - 1]];
    const auto& q = x[order[k]];
    const bool pin = grid.box().contains(p), qin = grid.box().contains(q);
    if (!pin) outside_seen = true;
    if (outside_seen) {
      EXPECT_FALSE(qin) << "particle inside the box after one outside";
      EXPECT_LT(order[k - 1], order[k]);
      continue;
    }
    if (!qin) continue;
    const auto cp = grid.coords(p), cq = grid.coords(q);
    if (cp == cq)
      EXPECT_LT(order[k - 1], order[k]) << "ties keep index order";
    else
      EXPECT_TRUE(z_less(cp, cq)) << "cells out of Z order at " << k;
  }
}

TEST(SpatialOrder, IsAStableZOrderOfCells2D) {
  const auto box = box_of<2>(0, 1);
  auto x = random_points<2>(4000, box, 11);
  x[17] = Vec<2>(2, 0.5);
  x[40] = Vec<2>(0.5, std::numeric_limits<Real>::quiet_NaN());
  const CellGrid<2> grid(box, 0.03);
  expect_cell_order<2>(x, spatial_order<2>(std::span<const Vec<2>>(x), grid), grid);
}

TEST(SpatialOrder, IsAStableZOrderOfCells3D) {
  const DomainBox<3> box{Vec<3>(-1, 0, 0), Vec<3>(1, 0.5, 3)};
  const auto x = random_points<3>(5000, box, 12);
  const CellGrid<3> grid(box, 0.1);
  expect_cell_order<3>(x, spatial_order<3>(std::span<const Vec<3>>(x), grid), grid);
}

TEST(SpatialOrder, Z2x2CellsGoInMortonOrder) {
  // Cells (0,0), (1,0), (0,1), (1,1), then the next 2x2 blocks. (Cell size 1 would give 3
  // cells of 4/3: the grid keeps cells a little wider than asked.)
  const CellGrid<2> grid(box_of<2>(0, 4), 0.99);
  ASSERT_EQ(grid.cells(0), 4);
  std::vector<Vec<2>> x = {Vec<2>(1.5, 1.5), Vec<2>(0.5, 1.5), Vec<2>(1.5, 0.5),
                           Vec<2>(0.5, 0.5), Vec<2>(2.5, 0.5), Vec<2>(0.5, 2.5)};
  EXPECT_EQ(spatial_order<2>(std::span<const Vec<2>>(x), grid), (std::vector<Index>{3, 2, 1, 0, 4, 5}));
}

template <int dim>
void expect_lists_equal_up_to_relabelling(unsigned seed, Real radius) {
  const auto box = box_of<dim>(0, 1);
  const auto x = random_points<dim>(3000, box, seed);
  ParticleStore<dim> store;
  for (const auto& p : x) store.add_particle(p, Kind::fluid, 0);
  const auto order = spatial_order<dim>(std::span<const Vec<dim>>(x), box, radius);
  store.permute(order);
  const auto& y = store.template get<field::Position>();
  NeighborSearch<dim> search(box, radius);
  NeighborList before, after;
  search.build(std::span<const Vec<dim>>(x), 3000, before);
  search.build(std::span<const Vec<dim>>(y), 3000, after);
  const auto& id = store.template get<field::Id>();
  for (Index k = 0; k < 3000; ++k) {
    ASSERT_EQ(id[k], order[k]);
    std::vector<Index> relabelled;
    for (Index j : after.of(k)) relabelled.push_back(order[j]);
    std::sort(relabelled.begin(), relabelled.end());
    const auto want = before.of(order[k]);
    ASSERT_EQ(relabelled, std::vector<Index>(want.begin(), want.end())) << "particle " << k;
  }
}

TEST(SpatialOrder, KeepsNeighbourListsUpToRelabelling) {
  expect_lists_equal_up_to_relabelling<2>(13, 0.05);
  expect_lists_equal_up_to_relabelling<3>(14, 0.12);
}

TEST(SpatialOrder, InversePermutation) {
  const std::vector<Index> order = {2, 0, 3, 1};
  EXPECT_EQ(inverse_permutation(order), (std::vector<Index>{1, 3, 0, 2}));
  EXPECT_THROW(inverse_permutation(std::vector<Index>{0, 0, 1}), DomainError);
  EXPECT_THROW(inverse_permutation(std::vector<Index>{0, 3}), DomainError);
}

}  // namespace
}  // namespace ryushi::neighbors
