#pragma once
// spatial_order: a permutation that puts particles in cell order, cells along a Morton
// (Z-order) space-filling curve, for ParticleStore::permute. Neighbours then sit close in
// memory, which speeds up the neighbour search and every gather loop over neighbours.
//
//   order = spatial_order<dim>(x, box, cell_size);   // new particle k is old particle order[k]
//   store.permute(order);                             // every field moves with one permutation
//
// Cells are those of CellGrid<dim>(box, cell_size); within a cell particles keep their
// relative order (stable), and particles outside the box (or with a NaN) go last, in their
// original order. O(N + cells): a counting sort by CellGrid::id. Pass search.grid() to use
// the cells of a NeighborSearch (then its build finds the particles in its own order).
#include <span>
#include <vector>

#include "ryushi/neighbors/cell_grid.hpp"
#include "ryushi/neighbors/domain_box.hpp"

namespace ryushi::neighbors {

/// Morton order of the positions x over the cells of `grid`.
template <int dim>
std::vector<Index> spatial_order(std::span<const Vec<dim>> x, const CellGrid<dim>& grid);

/// Morton order over the cells of CellGrid<dim>(box, cell_size) (e.g. cell_size = re).
template <int dim>
std::vector<Index> spatial_order(std::span<const Vec<dim>> x, const DomainBox<dim>& box, Real cell_size) {
  return spatial_order<dim>(x, CellGrid<dim>(box, cell_size));
}

/// inverse[order[k]] = k: the new index of each old particle. Throws DomainError if `order`
/// is not a permutation of [0, order.size()).
std::vector<Index> inverse_permutation(std::span<const Index> order);

/// The same for an order that may also drop particles (ParticleStore::compact): the new index
/// of each of the old_count old particles, -1 for the dropped. Throws DomainError for an entry
/// out of [0, old_count) or given twice.
std::vector<Index> new_indices(std::span<const Index> order, Index old_count);

extern template std::vector<Index> spatial_order<2>(std::span<const Vec<2>>, const CellGrid<2>&);
extern template std::vector<Index> spatial_order<3>(std::span<const Vec<3>>, const CellGrid<3>&);

}  // namespace ryushi::neighbors
