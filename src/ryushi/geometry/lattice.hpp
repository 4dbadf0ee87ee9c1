#pragma once
// The lattices particles are generated on (kernels/lattice_constants.hpp, `Packing`):
//   x_k = s (k + offset)   (per axis),   k in Z^dim   (hexagonal: k with an even sum only),
// with the layer spacings s of the packing: square s = l0 (offset = lattice_offset; 0.5:
// cell-centred, 0: nodes); hexagonal 2D s = (a/2, a sqrt(3)/2), a = l0 sqrt(2/sqrt 3)
// (triangular), 3D s = 4^(1/3) l0 / 2 (face-centred cubic). l0^dim per particle in each.
// The lattice is anchored at the origin, not at a shape, so bodies generated with the same l0,
// packing and offset share one lattice and never overlap across a common boundary.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "ryushi/core/error.hpp"
#include "ryushi/core/types.hpp"
#include "ryushi/kernels/lattice_constants.hpp"

namespace ryushi::geometry {

/// Call f(x) for every point x_k of `lattice` with lo - s <= x_k <= hi + s (at least), in the
/// order axis 0 fastest. Throws InputError if the box holds more than `max_points` points.
template <int dim, class F>
void for_each_lattice_point(const Vec<dim>& lo, const Vec<dim>& hi, const kernels::PackingLattice<dim>& lattice,
                            const Vec<dim>& offset, F&& f, double max_points = 1.0e9) {
  std::array<std::int64_t, dim> k_lo{}, k_hi{}, k{};
  double points = lattice.even_sum ? 0.5 : 1.0;
  const Vec<dim>& s = lattice.step;
  for (int a = 0; a < dim; ++a) {
    const double from = std::floor(lo[a] / s[a] - offset[a]) - 1;
    const double to = std::ceil(hi[a] / s[a] - offset[a]) + 1;
    points *= std::max(0.0, to - from + 1);
    if (!std::isfinite(from) || !std::isfinite(to) || points > max_points)
      throw InputError("geometry: the shape spans too many lattice points at this spacing");
    // (Lattice indices as 64-bit integers: a shape so far from the origin, in spacings, has none.)
    if (std::abs(from) > 1.0e18 || std::abs(to) > 1.0e18)
      throw InputError("geometry: the shape lies too far from the origin for its spacing");
    k_lo[a] = static_cast<std::int64_t>(from);
    k_hi[a] = static_cast<std::int64_t>(to);
  }
  k = k_lo;
  while (true) {
    std::int64_t sum = 0;
    for (int a = 0; a < dim; ++a) sum += k[a];
    if (!lattice.even_sum || sum % 2 == 0) {
      Vec<dim> x;
      for (int a = 0; a < dim; ++a) x[a] = s[a] * (static_cast<Real>(k[a]) + offset[a]);
      f(x);
    }
    int a = 0;
    while (a < dim && ++k[a] > k_hi[a]) k[a] = k_lo[a], ++a;
    if (a == dim) break;
  }
}

/// The square (2D) / cubic (3D) lattice of spacing l0: x_k = l0 (k + offset).
template <int dim, class F>
void for_each_lattice_point(const Vec<dim>& lo, const Vec<dim>& hi, Real l0, const Vec<dim>& offset, F&& f,
                            double max_points = 1.0e9) {
  for_each_lattice_point<dim>(lo, hi, kernels::PackingLattice<dim>{Vec<dim>::Constant(l0), false}, offset,
                              std::forward<F>(f), max_points);
}

}  // namespace ryushi::geometry
