#include "ryushi/kernels/wendland.hpp"

#include <gtest/gtest.h>

namespace ryushi::kernels {
namespace {

TEST(Wendland, IsOneAtTheCentreZeroAtTheEdgeAndFlatAtBoth) {
  static_assert(wendland_c2(0.0) == 1.0);
  EXPECT_EQ(wendland_c2(1.0), 0.0);
  EXPECT_EQ(wendland_c2(1.5), 0.0);
  EXPECT_DOUBLE_EQ(wendland_c2(0.5), 0.0625 * 3);  // (1/2)^4 (1 + 2)
  // W'(0) = 0 and W'(1) = 0 (the slope vanishes at both ends): one-sided differences, whose
  // error is h W''/2 (W''(0) = -20, W''(1) = 0).
  const Real h = 1e-6;
  EXPECT_NEAR((wendland_c2(h) - wendland_c2(0)) / h, 0, 11 * h);
  EXPECT_NEAR((wendland_c2(1) - wendland_c2(1 - h)) / h, 0, 1e-9);
  for (Real s = 0; s < 1; s += 0.125) EXPECT_GT(wendland_c2(s), wendland_c2(s + 0.125));  // decreasing
}

}  // namespace
}  // namespace ryushi::kernels
