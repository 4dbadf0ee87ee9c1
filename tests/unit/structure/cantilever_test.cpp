// The seed's cantilever (17 x 9 particles, L = 2D, re = 3.0 l0) with the exact displacement on
// 4 clamp columns and the parabolic end shear, with the seed's surface treatment "springs"
// (surface particles just have fewer springs): -18.9 % at 17 x 9 (quadratic R/D rows),
// converging at first order. The treatment "traction" (surface_rows_test.cpp) converges at
// second order; validation/cantilever compares both with the seed's 1 % claim.
#include <gtest/gtest.h>

#include "cantilever_fixture.hpp"

namespace ryushi::structure::test {

TEST(Cantilever, SeedResolutionCounts) {
  const auto r = solve_cantilever();
  EXPECT_EQ(r.beam_particles, 153);
  EXPECT_EQ(r.clamp_particles, 36);
  EXPECT_NEAR(r.tip_exact, 1.25e-3, 1e-15);
  // Stiffer than exact, within 25 % at the seed's resolution.
  EXPECT_LT(r.tip, r.tip_exact);
  EXPECT_GT(r.tip, 0.75 * r.tip_exact);
}

TEST(Cantilever, TipErrorConvergesAtFirstOrder) {
  Real previous = 0;
  for (int nx : {17, 33}) {  // 65 and 129 columns: validation/cantilever (full)
    const auto r = solve_cantilever({.nx = nx});
    const Real error = std::abs(r.tip - r.tip_exact) / r.tip_exact;
    if (previous > 0) {
      EXPECT_GT(previous / error, 1.8) << "nx " << nx;  // first order: ratio 2 (measured 2.5)
      EXPECT_LT(previous / error, 3.0) << "nx " << nx;
    }
    previous = error;
  }
}

TEST(Cantilever, QuadraticRowsBeatTheSeedForm) {
  const auto q = solve_cantilever({.form = RotationDivergenceForm::quadratic});
  const auto m = solve_cantilever({.form = RotationDivergenceForm::mps});
  EXPECT_LT(q.l2_error, m.l2_error);
}

}  // namespace ryushi::structure::test
