#pragma once
// Particle sets for the benchmarks: a square / cubic lattice of about n particles, spacing 1,
// optionally put in spatial (Morton cell) order.
#include <benchmark/benchmark.h>

#include <cmath>
#include <span>
#include <vector>

#include "ryushi/core/types.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/neighbors/spatial_order.hpp"

namespace ryushi::bench {

/// Radius of the benchmarks, in units of l0 = 1.
inline constexpr Real radius = 2.1;

/// Lattice points per axis for about n particles.
template <int dim>
int lattice_side(std::int64_t n) {
  return static_cast<int>(std::lround(std::pow(static_cast<double>(n), 1.0 / dim)));
}

/// The lattice, in row-major order (axis 0 fastest).
template <int dim>
std::vector<Vec<dim>> lattice(int m) {
  std::vector<Vec<dim>> x;
  const std::int64_t total = dim == 2 ? std::int64_t{m} * m : std::int64_t{m} * m * m;
  x.reserve(static_cast<std::size_t>(total));
  for (std::int64_t p = 0; p < total; ++p) {
    Vec<dim> v;
    std::int64_t q = p;
    for (int k = 0; k < dim; ++k) {
      v[k] = static_cast<Real>(q % m);
      q /= m;
    }
    x.push_back(v);
  }
  return x;
}

/// A box around the lattice with a margin of one radius.
template <int dim>
neighbors::DomainBox<dim> lattice_box(int m) {
  return {Vec<dim>::Constant(-radius), Vec<dim>::Constant(m - 1 + radius)};
}

/// The lattice in Morton cell order (cells of one radius).
template <int dim>
std::vector<Vec<dim>> ordered_lattice(int m) {
  const auto x = lattice<dim>(m);
  const auto order = neighbors::spatial_order<dim>(std::span<const Vec<dim>>(x), lattice_box<dim>(m), radius);
  std::vector<Vec<dim>> y(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) y[k] = x[static_cast<std::size_t>(order[k])];
  return y;
}

/// "ns/particle": seconds per particle, shown with SI prefixes (n = nanoseconds).
inline benchmark::Counter per_particle(benchmark::State& state, std::size_t particles) {
  return benchmark::Counter(static_cast<double>(particles) * static_cast<double>(state.iterations()),
                            benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace ryushi::bench
