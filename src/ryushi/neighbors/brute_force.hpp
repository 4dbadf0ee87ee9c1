#pragma once
// Brute-force neighbour lists, O(N^2): the oracle the cell-list search is tested against.
//
// Same definition as NeighborSearch: for local i in [0, n_local), every j in [0, x.size()),
// j != i, with (x_j - x_i).squaredNorm() < radius^2, ascending. With a box, positions outside
// it (or with a NaN) take no part (empty list, nobody's neighbour), as under
// OutsidePolicy::exclude.
#include <optional>
#include <span>

#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"

namespace ryushi::neighbors {

template <int dim>
NeighborList brute_force_neighbors(std::span<const Vec<dim>> x, Index n_local, Real radius,
                                   const std::optional<DomainBox<dim>>& box = std::nullopt) {
  const Real r2 = radius * radius;
  const auto n = static_cast<Index>(x.size());
  auto inside = [&](Index i) { return !box || box->contains(x[static_cast<std::size_t>(i)]); };
  NeighborList nl;
  nl.offsets.assign(1, 0);
  for (Index i = 0; i < n_local; ++i) {
    if (inside(i))
      for (Index j = 0; j < n; ++j)
        if (j != i && inside(j) &&
            (x[static_cast<std::size_t>(j)] - x[static_cast<std::size_t>(i)]).squaredNorm() < r2)
          nl.indices.push_back(j);
    nl.offsets.push_back(static_cast<Index>(nl.indices.size()));
  }
  return nl;
}

}  // namespace ryushi::neighbors
