#pragma once
// The square (2D) / cubic (3D) lattice particles are generated on:
//   x_k = l0 (k + offset),   k in Z^dim,   offset = lattice_offset (0.5: cell-centred, 0: nodes)
// The lattice is anchored at the origin, not at a shape, so bodies generated with the same l0
// and offset share one lattice and never overlap across a common boundary.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "ryushi/core/error.hpp"
#include "ryushi/core/types.hpp"

namespace ryushi::geometry {

/// Call f(x) for every lattice point x_k with lo - l0 <= x_k <= hi + l0 (at least), in the order
/// axis 0 fastest. Throws InputError if the box holds more than `max_points` lattice points.
template <int dim, class F>
void for_each_lattice_point(const Vec<dim>& lo, const Vec<dim>& hi, Real l0, const Vec<dim>& offset, F&& f,
                            double max_points = 1.0e9) {
  std::array<std::int64_t, dim> k_lo{}, k_hi{}, k{};
  double points = 1;
  for (int a = 0; a < dim; ++a) {
    const double from = std::floor(lo[a] / l0 - offset[a]) - 1;
    const double to = std::ceil(hi[a] / l0 - offset[a]) + 1;
    points *= std::max(0.0, to - from + 1);
    if (!std::isfinite(from) || !std::isfinite(to) || points > max_points)
      throw InputError("geometry: the shape spans too many lattice points at this spacing");
    k_lo[a] = static_cast<std::int64_t>(from);
    k_hi[a] = static_cast<std::int64_t>(to);
  }
  k = k_lo;
  while (true) {
    Vec<dim> x;
    for (int a = 0; a < dim; ++a) x[a] = l0 * (static_cast<Real>(k[a]) + offset[a]);
    f(x);
    int a = 0;
    while (a < dim && ++k[a] > k_hi[a]) k[a] = k_lo[a], ++a;
    if (a == dim) break;
  }
}

}  // namespace ryushi::geometry
