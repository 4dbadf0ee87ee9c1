#include "ryushi/kernels/weight.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ryushi::kernels {
namespace {

TEST(Weight, IsReOverRMinusOneInsideAndZeroOutside) {
  static_assert(weight(1.0, 2.0) == 1.0);  // usable in constant expressions
  EXPECT_DOUBLE_EQ(weight(0.5, 2.1), 2.1 / 0.5 - 1);
  EXPECT_DOUBLE_EQ(weight(1.0, 3.0), 2.0);
  EXPECT_DOUBLE_EQ(weight(0.37 * 2, 0.37 * 4), 1.0);  // depends only on r/re
  EXPECT_EQ(weight(2.1, 2.1), 0.0);                   // strict r < re
  EXPECT_EQ(weight(2.2, 2.1), 0.0);
  EXPECT_EQ(weight(0.0, 2.1), 0.0);  // no self-weight
  EXPECT_EQ(weight(-1.0, 2.1), 0.0);
  EXPECT_GT(weight(std::nextafter(2.1, 0.0), 2.1), 0.0);
}

}  // namespace
}  // namespace ryushi::kernels
