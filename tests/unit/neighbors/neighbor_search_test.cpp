#include "ryushi/neighbors/neighbor_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/neighbors/brute_force.hpp"
#include "ryushi/neighbors/spatial_order.hpp"
#include "unit/neighbors/point_sets.hpp"

namespace ryushi::neighbors {
namespace {

using test::box_of;
using test::lattice;
using test::random_points;
using test::same_lists;

template <int dim>
NeighborList search(const std::vector<Vec<dim>>& x, Index n_local, Real radius, const DomainBox<dim>& box,
                    OutsidePolicy policy = OutsidePolicy::error) {
  NeighborSearch<dim> s(box, radius, policy);
  NeighborList nl;
  s.build(std::span<const Vec<dim>>(x), n_local, nl);
  return nl;
}

/// x in spatial order: the search's fast path (sorted arrays == particles).
template <int dim>
std::vector<Vec<dim>> spatial_order_of(const std::vector<Vec<dim>>& x, const CellGrid<dim>& grid) {
  const auto order = spatial_order<dim>(std::span<const Vec<dim>>(x), grid);
  std::vector<Vec<dim>> y;
  for (Index k : order) y.push_back(x[static_cast<std::size_t>(k)]);
  return y;
}

template <int dim>
void expect_matches_brute_force(const std::vector<Vec<dim>>& x, Index n_local, Real radius,
                                const DomainBox<dim>& box) {
  const NeighborList got = search<dim>(x, n_local, radius, box);
  const NeighborList want = brute_force_neighbors<dim>(std::span<const Vec<dim>>(x), n_local, radius);
  ASSERT_EQ(got.size(), n_local);
  ASSERT_EQ(got.offsets, want.offsets) << "dim " << dim << " radius " << radius;
  ASSERT_EQ(got.indices, want.indices) << "dim " << dim << " radius " << radius;
}

// Integer spacing: pair distances are exact, so pairs at exactly 2, 3 or 4 l0 sit on the radius
// and must be left out (strict inequality).
TEST(NeighborSearch, LatticeMatchesBruteForce2D) {
  const auto x = lattice<2>(24, 1.0);
  for (Real r : {1.0, 1.5, 2.0, 2.1, 3.0, 4.0})
    expect_matches_brute_force<2>(x, 24 * 24, r, box_of<2>(0, 23));
}

TEST(NeighborSearch, LatticeMatchesBruteForce3D) {
  const auto x = lattice<3>(10, 1.0);
  for (Real r : {1.0, 2.0, 2.1, 3.0, 4.0}) expect_matches_brute_force<3>(x, 1000, r, box_of<3>(0, 9));
}

// Spacing 0.1 (not representable): the same floating-point expression must decide the pairs
// near the radius in both the search and the oracle.
TEST(NeighborSearch, InexactLatticeMatchesBruteForce) {
  const auto x2 = lattice<2>(30, 0.1, -1.3);
  for (Real r : {0.21, 0.3, 0.4}) expect_matches_brute_force<2>(x2, 900, r, box_of<2>(-1.3, 1.7));
  const auto x3 = lattice<3>(10, 0.1, 0.7);
  for (Real r : {0.21, 0.3, 0.4}) expect_matches_brute_force<3>(x3, 1000, r, box_of<3>(0.7, 1.7));
}

TEST(NeighborSearch, SpatiallyOrderedLatticeMatchesBruteForce) {
  const auto x2 = lattice<2>(24, 1.0);
  for (Real r : {2.0, 2.1, 3.0, 4.0})
    expect_matches_brute_force<2>(spatial_order_of(x2, CellGrid<2>(box_of<2>(0, 23), r)), 24 * 24, r,
                                  box_of<2>(0, 23));
  const auto x3 = lattice<3>(10, 1.0);
  for (Real r : {2.0, 2.1, 3.0, 4.0})
    expect_matches_brute_force<3>(spatial_order_of(x3, CellGrid<3>(box_of<3>(0, 9), r)), 1000, r,
                                  box_of<3>(0, 9));
}

TEST(NeighborSearch, LatticeNeighbourCountsAtTheCentre) {
  // 2.1 l0: 12 neighbours in 2D, 32 in 3D; 4.0 l0 (exact, strict): 44 in 2D.
  const auto x2 = lattice<2>(11, 1.0);
  const Index centre2 = 5 + 11 * 5;
  EXPECT_EQ(search<2>(x2, 121, 2.1, box_of<2>(0, 10)).of(centre2).size(), 12u);
  EXPECT_EQ(search<2>(x2, 121, 4.0, box_of<2>(0, 10)).of(centre2).size(), 44u);
  const auto x3 = lattice<3>(7, 1.0);
  const Index centre3 = 3 + 7 * (3 + 7 * 3);
  EXPECT_EQ(search<3>(x3, 343, 2.1, box_of<3>(0, 6)).of(centre3).size(), 32u);
}

TEST(NeighborSearch, RandomMatchesBruteForce) {
  const auto box2 = box_of<2>(-0.5, 2.0);
  const auto x2 = random_points<2>(3000, box2, 1);
  for (Real r : {0.01, 0.05, 0.13, 0.4, 3.0}) expect_matches_brute_force<2>(x2, 3000, r, box2);
  const DomainBox<3> box3{Vec<3>(0, 0, 0), Vec<3>(1, 2, 0.5)};
  const auto x3 = random_points<3>(2500, box3, 2);
  for (Real r : {0.05, 0.1, 0.27, 0.6}) expect_matches_brute_force<3>(x3, 2500, r, box3);
}

TEST(NeighborSearch, HaloParticlesAreCandidatesButGetNoList) {
  const auto box = box_of<2>(0, 1);
  const auto x = random_points<2>(2000, box, 3);
  expect_matches_brute_force<2>(x, 1200, 0.07, box);
  expect_matches_brute_force<2>(x, 0, 0.07, box);
  const auto x3 = random_points<3>(1500, box_of<3>(0, 1), 4);
  expect_matches_brute_force<3>(x3, 700, 0.15, box_of<3>(0, 1));
}

TEST(NeighborSearch, DegenerateAndTinyDomains) {
  // All particles in one cell (box smaller than the radius) and particles on the box faces.
  const auto x = random_points<3>(300, box_of<3>(0, 1), 5);
  expect_matches_brute_force<3>(x, 300, 2.0, box_of<3>(0, 1));
  std::vector<Vec<2>> edge = {Vec<2>(0, 0), Vec<2>(1, 1), Vec<2>(1, 0), Vec<2>(0, 1), Vec<2>(0.5, 1)};
  expect_matches_brute_force<2>(edge, 5, 0.6, box_of<2>(0, 1));
  expect_matches_brute_force<2>(edge, 5, 0.5, box_of<2>(0, 1));
  // A flat box (zero extent along y).
  std::vector<Vec<2>> line;
  for (int i = 0; i < 50; ++i) line.push_back(Vec<2>(0.1 * i, 2.0));
  expect_matches_brute_force<2>(line, 50, 0.25, DomainBox<2>{Vec<2>(0, 2), Vec<2>(5, 2)});
  expect_matches_brute_force<2>(std::vector<Vec<2>>{}, 0, 0.25, box_of<2>(0, 1));
}

TEST(NeighborSearch, ThreadCountDoesNotChangeTheList) {
  const auto box = box_of<3>(0, 1);
  const auto x = random_points<3>(5000, box, 6);
  const int threads = num_threads();
  set_num_threads(1);
  const auto one = search<3>(x, 4000, 0.12, box);
  set_num_threads(2);
  const auto two = search<3>(x, 4000, 0.12, box);
  set_num_threads(3);
  const auto three = search<3>(x, 4000, 0.12, box);
  set_num_threads(threads);
  EXPECT_TRUE(same_lists(one, two));
  EXPECT_TRUE(same_lists(one, three));
}

// The AVX2 scan (where the CPU has it) and the portable scan give the same lists, in cell
// order (sorted without a sort) and in any other order.
TEST(NeighborSearch, PortableScanMatchesVectorScan) {
  const bool avx2 = detail::avx2_scan_enabled();
  for (bool enabled : {false, true}) {
    detail::set_avx2_scan(enabled);
    const auto x = random_points<3>(2000, box_of<3>(0, 1), 15);
    expect_matches_brute_force<3>(x, 1500, 0.17, box_of<3>(0, 1));
    const auto y = random_points<2>(2000, box_of<2>(0, 1), 16);
    expect_matches_brute_force<2>(y, 2000, 0.06, box_of<2>(0, 1));
    const auto ordered = spatial_order_of(y, NeighborSearch<2>(box_of<2>(0, 1), 0.06).grid());
    expect_matches_brute_force<2>(ordered, 2000, 0.06, box_of<2>(0, 1));
    expect_matches_brute_force<2>(ordered, 1300, 0.06, box_of<2>(0, 1));  // with a halo
    const auto lat = lattice<3>(9, 1.0);
    expect_matches_brute_force<3>(spatial_order_of(lat, NeighborSearch<3>(box_of<3>(0, 8), 3.0).grid()), 729,
                                  3.0, box_of<3>(0, 8));
  }
  detail::set_avx2_scan(avx2);
}

TEST(NeighborSearch, RebuildReusesTheSearchAndGivesFreshLists) {
  const auto box = box_of<2>(0, 1);
  NeighborSearch<2> s(box, 0.05);
  NeighborList nl;
  for (unsigned seed : {7u, 8u, 9u}) {
    const auto x = random_points<2>(seed == 8 ? 500 : 1500, box, seed);
    s.build(std::span<const Vec<2>>(x), static_cast<Index>(x.size()), nl);
    EXPECT_TRUE(same_lists(
        nl, brute_force_neighbors<2>(std::span<const Vec<2>>(x), static_cast<Index>(x.size()), 0.05)));
  }
  // Same sizes again: the lists are rebuilt in place, without reallocating.
  const auto x = random_points<2>(1500, box, 9);
  const Index* indices = nl.indices.data();
  const Index* offsets = nl.offsets.data();
  s.build(std::span<const Vec<2>>(x), 1500, nl);
  EXPECT_EQ(nl.indices.data(), indices);
  EXPECT_EQ(nl.offsets.data(), offsets);
}

TEST(NeighborSearch, ParticleOutsideTheBoxIsANamedError) {
  auto x = lattice<2>(4, 0.25);
  x[5] = Vec<2>(1.25, -0.5);
  try {
    (void)search<2>(x, 16, 0.3, box_of<2>(0, 1));
    FAIL() << "expected a DomainError";
  } catch (const DomainError& e) {
    EXPECT_EQ(std::string(e.what()), "particle 5 at (1.25, -0.5) left the domain [0, 1]x[0, 1]");
  }
  // A halo particle outside is an error too.
  auto y = lattice<3>(3, 0.5);
  y.push_back(Vec<3>(0.5, 0.5, 2.0));
  EXPECT_THROW((void)search<3>(y, 27, 0.6, box_of<3>(0, 1)), DomainError);
}

TEST(NeighborSearch, NanPositionIsANamedError) {
  auto x = lattice<3>(3, 0.5);
  x[13][1] = std::numeric_limits<Real>::quiet_NaN();
  try {
    (void)search<3>(x, 27, 0.6, box_of<3>(0, 1));
    FAIL() << "expected a DomainError";
  } catch (const DomainError& e) {
    EXPECT_EQ(std::string(e.what()), "particle 13 at (0.5, nan, 0.5) left the domain [0, 1]x[0, 1]x[0, 1]");
  }
}

TEST(NeighborSearch, ExcludePolicyLeavesOutsidersOut) {
  const auto box = box_of<2>(0, 1);
  auto x = random_points<2>(800, box, 10);
  x[3] = Vec<2>(-0.01, 0.5);
  x[100] = Vec<2>(0.5, std::numeric_limits<Real>::quiet_NaN());
  x[101] = Vec<2>(std::numeric_limits<Real>::infinity(), 0.5);
  x[799] = Vec<2>(0.5, 1.0 + 1e-12);  // halo particle
  NeighborSearch<2> s(box, 0.08, OutsidePolicy::exclude);
  NeighborList nl;
  s.build(std::span<const Vec<2>>(x), 700, nl);
  EXPECT_EQ(s.excluded(), (std::vector<Index>{3, 100, 101, 799}));
  EXPECT_TRUE(nl.of(3).empty());
  EXPECT_TRUE(nl.of(100).empty());
  EXPECT_TRUE(same_lists(nl, brute_force_neighbors<2>(std::span<const Vec<2>>(x), 700, 0.08, box)));
  // Back inside: the next build forgets them.
  x[3] = Vec<2>(0.0, 0.5);
  x[100][1] = 0.3;
  x[101][0] = 1.0;
  x[799][1] = 1.0;
  s.build(std::span<const Vec<2>>(x), 700, nl);
  EXPECT_TRUE(s.excluded().empty());
  EXPECT_TRUE(same_lists(nl, brute_force_neighbors<2>(std::span<const Vec<2>>(x), 700, 0.08)));
}

TEST(NeighborSearch, BadArgumentsAreErrors) {
  EXPECT_THROW(NeighborSearch<2>(box_of<2>(0, 1), 0.0), InputError);
  EXPECT_THROW(NeighborSearch<2>(box_of<2>(0, 1), std::nan("")), InputError);
  EXPECT_THROW(NeighborSearch<3>(box_of<3>(1, 0), 0.1), DomainError);
  NeighborSearch<2> s(box_of<2>(0, 1), 0.1);
  NeighborList nl;
  const auto x = lattice<2>(3, 0.5);
  EXPECT_THROW(s.build(std::span<const Vec<2>>(x), 10, nl), DomainError);
}

TEST(NeighborSearch, ForEachNeighborVisitsTheList) {
  const auto x = lattice<2>(5, 1.0);
  const auto nl = search<2>(x, 25, 1.5, box_of<2>(0, 4));
  std::vector<Index> seen;
  for_each_neighbor(nl, 12, [&](Index j) { seen.push_back(j); });
  EXPECT_EQ(seen, (std::vector<Index>{6, 7, 8, 11, 13, 16, 17, 18}));
  seen.clear();
  for_each_neighbor<2>(nl, 0, [&](Index j) { seen.push_back(j); });
  EXPECT_EQ(seen, (std::vector<Index>{1, 5, 6}));
}

}  // namespace
}  // namespace ryushi::neighbors
