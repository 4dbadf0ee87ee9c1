// The seed's cantilever (17 x 9 particles, L = 2D, re = 3.0 l0) with the exact displacement on
// 4 clamp columns and the parabolic end shear. The seed reports a tip deflection within 1 %;
// this implementation measures -18.9 % (quadratic R/D rows) at 17 x 9, converging at first
// order (docs: validation/cantilever/README.md). These tests pin what holds exactly and the
// convergence; the 1 % target is checked (and currently fails) by validation/cantilever.
#include <gtest/gtest.h>

#include "cantilever_fixture.hpp"

namespace ryushi::structure::test {

TEST(Cantilever, SeedResolutionCounts) {
  const auto r = solve_cantilever(3.0, 4, false, 24, 12, 17);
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
    const auto r = solve_cantilever(3.0, 4, false, 24, 12, nx);
    const Real error = std::abs(r.tip - r.tip_exact) / r.tip_exact;
    if (previous > 0) {
      EXPECT_GT(previous / error, 1.8) << "nx " << nx;  // first order: ratio 2 (measured 2.5)
      EXPECT_LT(previous / error, 3.0) << "nx " << nx;
    }
    previous = error;
  }
}

TEST(Cantilever, QuadraticRowsBeatTheSeedForm) {
  const auto q = solve_cantilever(3.0, 4, false, 24, 12, 17, RotationDivergenceForm::quadratic);
  const auto m = solve_cantilever(3.0, 4, false, 24, 12, 17, RotationDivergenceForm::mps);
  EXPECT_LT(q.l2_error, m.l2_error);
}

}  // namespace ryushi::structure::test
