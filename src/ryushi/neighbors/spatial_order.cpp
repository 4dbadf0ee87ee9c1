#include "ryushi/neighbors/spatial_order.hpp"

#include <fmt/format.h>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"

namespace ryushi::neighbors {

// Counting sort of the particles by Morton cell id (stable); outsiders get id count().
template <int dim>
std::vector<Index> spatial_order(std::span<const Vec<dim>> x, const CellGrid<dim>& grid) {
  const Index n = static_cast<Index>(x.size());
  std::vector<Index> cell(static_cast<std::size_t>(n));
  parallel_for(n, [&](Index i) {
    cell[static_cast<std::size_t>(i)] = grid.box().contains(x[i]) ? grid.id(x[i]) : grid.count();
  });
  std::vector<Index> start(static_cast<std::size_t>(grid.count()) + 2, 0);
  for (const Index c : cell) ++start[static_cast<std::size_t>(c) + 1];
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<Index> order(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
    order[static_cast<std::size_t>(start[static_cast<std::size_t>(cell[i])]++)] = i;
  return order;
}

std::vector<Index> new_indices(std::span<const Index> order, Index old_count) {
  std::vector<Index> index(static_cast<std::size_t>(old_count), -1);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Index p = order[k];
    if (p < 0 || p >= old_count || index[static_cast<std::size_t>(p)] >= 0)
      throw DomainError(fmt::format("reordering: entry {} ({}) is out of [0, {}) or given twice", k, p, old_count));
    index[static_cast<std::size_t>(p)] = static_cast<Index>(k);
  }
  return index;
}

std::vector<Index> inverse_permutation(std::span<const Index> order) {
  const std::size_t n = order.size();
  std::vector<Index> inverse(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    const Index p = order[k];
    if (p < 0 || static_cast<std::size_t>(p) >= n || inverse[static_cast<std::size_t>(p)] >= 0)
      throw DomainError(
          fmt::format("reordering: entry {} ({}) makes the order no permutation of [0, {})", k, p, n));
    inverse[static_cast<std::size_t>(p)] = static_cast<Index>(k);
  }
  return inverse;
}

template std::vector<Index> spatial_order<2>(std::span<const Vec<2>>, const CellGrid<2>&);
template std::vector<Index> spatial_order<3>(std::span<const Vec<3>>, const CellGrid<3>&);

}  // namespace ryushi::neighbors
