#pragma once
// The MPS weight function, seed equation (7) (Koshizuka & Oka 1996):
//
//   w(r) = re/r - 1   for 0 < r < re,
//   w(r) = 0          otherwise.
//
// (The seed writes "0 < r <= re"; at r = re both branches give 0. It also writes "r > 0" for
// the second branch, a typo for "r > re".) Singular as r -> 0; particles never coincide.
#include "ryushi/core/types.hpp"

namespace ryushi::kernels {

/// w(r) of equation (7) for the radius of influence re.
constexpr Real weight(Real r, Real re) { return (r > 0 && r < re) ? re / r - 1 : Real{0}; }

}  // namespace ryushi::kernels
