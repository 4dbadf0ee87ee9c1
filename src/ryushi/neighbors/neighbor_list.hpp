#pragma once
// NeighborList: neighbours of each local particle in compressed sparse rows (CSR).
//
// For local particles i in [0, size()), the neighbours are the j != i with
// (x_j - x_i).squaredNorm() < re^2 (strict), stored as indices[offsets[i] .. offsets[i+1]),
// sorted ascending. Neighbour indices may point past the local particles into the halo.
// Built by NeighborSearch<dim>::build (neighbor_search.hpp); brute_force.hpp is its oracle.
#include <span>
#include <vector>

#include "ryushi/core/types.hpp"

namespace ryushi::neighbors {

struct NeighborList {
  /// size() + 1 entries; offsets[0] == 0.
  std::vector<Index> offsets;
  std::vector<Index> indices;

  /// Number of local particles the list covers.
  Index size() const { return offsets.empty() ? 0 : static_cast<Index>(offsets.size() - 1); }

  /// Neighbours of local particle i.
  std::span<const Index> of(Index i) const {
    const auto b = static_cast<std::size_t>(offsets[static_cast<std::size_t>(i)]);
    const auto e = static_cast<std::size_t>(offsets[static_cast<std::size_t>(i) + 1]);
    return {indices.data() + b, e - b};
  }

  /// Total number of (directed) neighbour entries.
  std::size_t entries() const { return indices.size(); }
};

/// f(j) for every neighbour j of local particle i, in ascending j.
template <class F>
void for_each_neighbor(const NeighborList& nl, Index i, F&& f) {
  for (const Index j : nl.of(i)) f(j);
}

/// The same, with the dimension named (for_each_neighbor<dim>(nl, i, f)).
template <int dim, class F>
void for_each_neighbor(const NeighborList& nl, Index i, F&& f) {
  for (const Index j : nl.of(i)) f(j);
}

}  // namespace ryushi::neighbors
