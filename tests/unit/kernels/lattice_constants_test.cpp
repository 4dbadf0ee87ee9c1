#include "ryushi/kernels/lattice_constants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ryushi/core/error.hpp"

namespace ryushi::kernels {
namespace {

struct Row {
  int dim;
  Real re_over_l0, n0, lambda0, lap_factor;
  int neighbours;
};

// references.md section 11.1, "Reference lattice constants" (six decimals).
constexpr Row table[] = {
    {2, 2.1, 6.539697, 1.388351, 0.440558, 12},   {2, 3.1, 18.976417, 2.448472, 0.086090, 28},
    {2, 4.0, 35.609223, 3.707100, 0.030301, 44},  {3, 2.1, 14.418575, 1.701738, 0.244532, 32},
    {3, 3.1, 54.321209, 3.243422, 0.034055, 122}, {3, 4.0, 123.991565, 5.211991, 0.009284, 250},
};

LatticeConstants constants(int dim, Real re_over_l0, Real l0 = 1) {
  return dim == 2 ? lattice_constants<2>(re_over_l0, l0) : lattice_constants<3>(re_over_l0, l0);
}

TEST(LatticeConstants, MatchReferenceTableToSixDecimals) {
  constexpr Real half_unit = 0.5e-6;  // the table is rounded to 6 decimals
  for (const Row& row : table) {
    SCOPED_TRACE(testing::Message() << "dim " << row.dim << ", re/l0 " << row.re_over_l0);
    const LatticeConstants c = constants(row.dim, row.re_over_l0);
    EXPECT_NEAR(c.n0, row.n0, half_unit);
    EXPECT_NEAR(c.lambda0, row.lambda0, half_unit);
    EXPECT_NEAR(2 * row.dim / (c.lambda0 * c.n0), row.lap_factor, half_unit);
    EXPECT_EQ(c.neighbours, row.neighbours);
  }
}

TEST(LatticeConstants, N0IsScaleFreeAndLambda0ScalesWithL0Squared) {
  for (const Row& row : table) {
    for (const Real l0 : {0.37, 1e-3, 25.0}) {
      const LatticeConstants unit = constants(row.dim, row.re_over_l0);
      const LatticeConstants scaled = constants(row.dim, row.re_over_l0, l0);
      EXPECT_DOUBLE_EQ(scaled.n0, unit.n0);
      EXPECT_DOUBLE_EQ(scaled.lambda0, unit.lambda0 * l0 * l0);
      EXPECT_EQ(scaled.neighbours, unit.neighbours);
    }
  }
}

TEST(LatticeConstants, NeighbourShellIsStrict) {
  // re = 2 l0 exactly: the four (2D) / six (3D) particles at distance 2 l0 are not neighbours.
  EXPECT_EQ(lattice_constants<2>(2.0).neighbours, 8);   // 4 at 1, 4 at sqrt 2
  EXPECT_EQ(lattice_constants<3>(2.0).neighbours, 26);  // 6 at 1, 12 at sqrt 2, 8 at sqrt 3
  EXPECT_EQ(lattice_constants<2>(2.0 + 1e-9).neighbours, 12);
  // Hand sum for re = 1.5 l0 in 2D: four at r = 1 (w = 0.5), four at sqrt 2.
  const Real w_diag = 1.5 / std::sqrt(2.0) - 1;
  const LatticeConstants c = lattice_constants<2>(1.5);
  EXPECT_DOUBLE_EQ(c.n0, 4 * 0.5 + 4 * w_diag);
  EXPECT_DOUBLE_EQ(c.lambda0, (4 * 0.5 + 4 * 2 * w_diag) / c.n0);
}

TEST(LatticeConstants, RejectsRadiiWithoutNeighbours) {
  EXPECT_THROW(lattice_constants<2>(1.0), InputError);
  EXPECT_THROW(lattice_constants<3>(0.5), InputError);
  EXPECT_THROW(lattice_constants<2>(2.1, 0.0), InputError);
  EXPECT_THROW(lattice_constants<3>(std::nan(""), 1.0), InputError);
}

// --- hexagonal packing (triangular 2D, fcc 3D), against the lattices written out here ------------

/// n0, r^2-weighted sum and neighbour count over the points p of an explicit lattice patch.
template <int dim, class Points>
LatticeConstants brute_force(const Points& points, Real re) {
  Real n = 0, r2w = 0;
  int count = 0;
  for (const Vec<dim>& p : points) {
    const Real r = p.norm();
    if (r == 0 || !(r < re)) continue;
    n += re / r - 1;
    r2w += r * r * (re / r - 1);
    ++count;
  }
  return {n, r2w / n, count};
}

std::vector<Vec<2>> triangular_patch(Real l0, int m) {  // a (i + j/2, j sqrt(3)/2)
  const Real a = l0 * std::sqrt(2 / std::sqrt(3.0));
  std::vector<Vec<2>> out;
  for (int j = -m; j <= m; ++j)
    for (int i = -2 * m; i <= 2 * m; ++i) out.emplace_back(a * (i + 0.5 * j), a * std::sqrt(3.0) / 2 * j);
  return out;
}

std::vector<Vec<3>> fcc_patch(Real l0, int m) {  // cube edge c, basis 0, (c/2)(1,1,0) and cyclic
  const Real c = std::cbrt(4.0) * l0;
  const Vec<3> basis[] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Vec<3>> out;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -m; k <= m; ++k)
        for (const auto& b : basis) out.push_back(c * (Vec<3>(i, j, k) + b));
  return out;
}

TEST(LatticeConstants, HexagonalMatchesBruteForceSum) {
  for (const Real re : {1.5, 2.1, 3.1, 4.0}) {
    for (const Real l0 : {1.0, 0.01}) {
      SCOPED_TRACE(testing::Message() << "re/l0 " << re << ", l0 " << l0);
      const auto b2 = brute_force<2>(triangular_patch(l0, 8), re * l0);
      const auto c2 = lattice_constants<2>(re, l0, Packing::hexagonal);
      EXPECT_NEAR(c2.n0, b2.n0, 1e-12 * b2.n0);
      EXPECT_NEAR(c2.lambda0, b2.lambda0, 1e-12 * b2.lambda0);
      EXPECT_EQ(c2.neighbours, b2.neighbours);
      const auto b3 = brute_force<3>(fcc_patch(l0, 4), re * l0);
      const auto c3 = lattice_constants<3>(re, l0, Packing::hexagonal);
      EXPECT_NEAR(c3.n0, b3.n0, 1e-12 * b3.n0);
      EXPECT_NEAR(c3.lambda0, b3.lambda0, 1e-12 * b3.lambda0);
      EXPECT_EQ(c3.neighbours, b3.neighbours);
    }
  }
}

TEST(LatticeConstants, HexagonalShellsByHand) {
  // 2D: shells at a (6), sqrt 3 a (6), 2 a (6), sqrt 7 a (12), 3 a (6), sqrt 12 a (6),
  // sqrt 13 a (12) with a = 1.0746 l0; re = 2.1 l0 < 2 a = 2.149 l0.
  EXPECT_EQ(lattice_constants<2>(2.1, 1, Packing::hexagonal).neighbours, 12);
  EXPECT_EQ(lattice_constants<2>(3.1, 1, Packing::hexagonal).neighbours, 30);
  EXPECT_EQ(lattice_constants<2>(4.0, 1, Packing::hexagonal).neighbours, 54);
  // re = 1.5 l0: only the six at a: n0 = 6 (re/a - 1), lambda0 = a^2.
  const Real a = std::sqrt(2 / std::sqrt(3.0));
  const auto c2 = lattice_constants<2>(1.5, 1, Packing::hexagonal);
  EXPECT_DOUBLE_EQ(c2.n0, 6 * (1.5 / a - 1));
  EXPECT_NEAR(c2.lambda0, a * a, 1e-15);
  // 3D fcc: 12 at c/sqrt 2 = 1.1225 l0, 6 at c = 1.5874 l0, 24 at c sqrt(3/2) = 1.944 l0.
  const Real d1 = std::cbrt(4.0) / std::sqrt(2.0);
  const auto c3 = lattice_constants<3>(1.5, 1, Packing::hexagonal);
  EXPECT_EQ(c3.neighbours, 12);
  EXPECT_DOUBLE_EQ(c3.n0, 12 * (1.5 / d1 - 1));
  EXPECT_EQ(lattice_constants<3>(2.1, 1, Packing::hexagonal).neighbours, 12 + 6 + 24);
  // Inside the first shell: no neighbours.
  EXPECT_THROW(lattice_constants<2>(1.07, 1, Packing::hexagonal), InputError);
  EXPECT_THROW(lattice_constants<3>(1.12, 1, Packing::hexagonal), InputError);
}

TEST(LatticeConstants, PackingLatticeHasL0ToTheDimPerParticle) {
  for (const Real l0 : {1.0, 0.02}) {
    const auto h2 = packing_lattice<2>(Packing::hexagonal, l0);
    EXPECT_TRUE(h2.even_sum);
    EXPECT_NEAR(2 * h2.step.prod(), l0 * l0, 1e-15);  // half the points of the grid s
    const auto h3 = packing_lattice<3>(Packing::hexagonal, l0);
    EXPECT_NEAR(2 * h3.step.prod(), l0 * l0 * l0, 1e-15);
    const auto q3 = packing_lattice<3>(Packing::square, l0);
    EXPECT_FALSE(q3.even_sum);
    EXPECT_EQ(q3.step, Vec<3>::Constant(l0));
  }
  EXPECT_EQ(to_string(Packing::hexagonal), "hexagonal");
  EXPECT_THROW(packing_lattice<2>(Packing::hexagonal, 0), InputError);
}

}  // namespace
}  // namespace ryushi::kernels
