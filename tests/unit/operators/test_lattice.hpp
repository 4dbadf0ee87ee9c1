#pragma once
// Test helpers: a square/cubic particle lattice, with its neighbour list from the brute-force
// oracle (every pair checked, strict r < re) and its reference constants.
#include <array>
#include <cmath>
#include <vector>

#include "ryushi/core/types.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/neighbors/brute_force.hpp"

namespace ryushi::test {

template <int dim>
struct Lattice {
  std::vector<Vec<dim>> x;
  /// Lattice index of each particle.
  std::vector<std::array<int, dim>> cell;
  /// Particles whose whole neighbourhood (r < re) lies in the lattice.
  std::vector<Index> interior;
  Real l0;
};

/// n^dim particles x = origin + l0 k, k in [0, n)^dim; interior for radius re_over_l0 * l0.
template <int dim>
Lattice<dim> make_lattice(int n, Real l0, const Vec<dim>& origin, Real re_over_l0) {
  Lattice<dim> lat;
  lat.l0 = l0;
  const int m = static_cast<int>(std::ceil(re_over_l0));  // conservative margin in cells
  const int total = dim == 2 ? n * n : n * n * n;
  for (int p = 0; p < total; ++p) {
    std::array<int, dim> k;
    int rest = p;
    bool inside = true;
    for (int a = 0; a < dim; ++a) {
      k[a] = rest % n;
      rest /= n;
      inside = inside && k[a] >= m && k[a] <= n - 1 - m;
    }
    Vec<dim> x = origin;
    for (int a = 0; a < dim; ++a) x[a] += l0 * k[a];
    if (inside) lat.interior.push_back(static_cast<Index>(lat.x.size()));
    lat.x.push_back(x);
    lat.cell.push_back(k);
  }
  return lat;
}

/// A lattice with its neighbour list (all particles local) and reference constants.
template <int dim>
struct LatticeSetup {
  Lattice<dim> lat;
  neighbors::NeighborList nl;
  Real re;
  kernels::LatticeConstants c;
  int n_side;
};

/// Side n leaves interior particles for the radius; the origin is off the axes on purpose.
template <int dim>
LatticeSetup<dim> make_setup(Real re_over_l0, Real l0) {
  const int m = static_cast<int>(std::ceil(re_over_l0));
  const int n = dim == 2 ? 2 * m + 5 : 2 * m + 3;
  Vec<dim> origin;
  if constexpr (dim == 2)
    origin << 0.3, -1.2;
  else
    origin << 0.3, -1.2, 0.7;
  LatticeSetup<dim> s{make_lattice<dim>(n, l0, origin, re_over_l0),
                      {},
                      re_over_l0 * l0,
                      kernels::lattice_constants<dim>(re_over_l0, l0),
                      n};
  s.nl = neighbors::brute_force_neighbors<dim>(s.lat.x, static_cast<Index>(s.lat.x.size()), s.re);
  return s;
}

/// The radii and spacings every operator test runs on.
struct RadiusSpacing {
  Real re_over_l0;
  Real l0;
};
inline constexpr RadiusSpacing radius_spacings[] = {{2.1, 1.0},  {3.0, 1.0},  {4.0, 1.0},
                                                    {2.1, 0.37}, {3.0, 0.37}, {4.0, 0.37}};

}  // namespace ryushi::test
