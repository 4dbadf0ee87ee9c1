#pragma once
// Point sets for the neighbour tests: lattices and seeded random clouds.
#include <random>
#include <vector>

#include "ryushi/core/types.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"

namespace ryushi::neighbors::test {

/// A square / cubic lattice of m^dim points with spacing l0, starting at `origin`.
template <int dim>
std::vector<Vec<dim>> lattice(int m, Real l0, Real origin = 0) {
  std::vector<Vec<dim>> x;
  const int total = dim == 2 ? m * m : m * m * m;
  for (int p = 0; p < total; ++p) {
    Vec<dim> v;
    int q = p;
    for (int k = 0; k < dim; ++k) {
      v[k] = origin + l0 * (q % m);
      q /= m;
    }
    x.push_back(v);
  }
  return x;
}

/// n points uniformly in the box.
template <int dim>
std::vector<Vec<dim>> random_points(int n, const DomainBox<dim>& box, unsigned seed) {
  std::mt19937 gen(seed);
  std::vector<Vec<dim>> x(static_cast<std::size_t>(n));
  for (auto& v : x)
    for (int k = 0; k < dim; ++k) v[k] = std::uniform_real_distribution<Real>(box.min[k], box.max[k])(gen);
  return x;
}

template <int dim>
DomainBox<dim> box_of(Real lo, Real hi) {
  return {Vec<dim>::Constant(lo), Vec<dim>::Constant(hi)};
}

inline bool same_lists(const NeighborList& a, const NeighborList& b) {
  return a.offsets == b.offsets && a.indices == b.indices;
}

}  // namespace ryushi::neighbors::test
