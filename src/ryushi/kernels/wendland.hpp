#pragma once
// The Wendland C2 kernel (Wendland 1995), unnormalised: W(s) = (1 - s)^4 (1 + 4 s) for
// 0 <= s < 1, 0 beyond, s = r / R. Smooth (C2) at s = 0 and s = 1, positive inside. Used where
// only ratios of kernel sums matter (the kernel wave gauge, fluid/kernel_gauge.hpp), so no
// normalisation constant.
#include "ryushi/core/types.hpp"

namespace ryushi::kernels {

constexpr Real wendland_c2(Real s) {
  if (s >= 1) return 0;
  const Real a = 1 - s;
  return a * a * a * a * (1 + 4 * s);
}

}  // namespace ryushi::kernels
