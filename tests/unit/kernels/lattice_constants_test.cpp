#include "ryushi/kernels/lattice_constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace ryushi::kernels
