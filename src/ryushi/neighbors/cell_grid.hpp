#pragma once
// CellGrid<dim>: a uniform grid of cells over a DomainBox, each cell at least `cell_size` wide
// along every axis, so all neighbours within cell_size of a particle lie in its own cell or
// one of the 3^dim - 1 cells around it.
//
// Cell widths are h_k = (max_k - min_k) / n_k with n_k = floor((max_k - min_k) /
// (cell_size (1 + 1e-8))), at least 1; the small margin keeps the "one cell away" guarantee
// under rounding of (x - min) / h. If that grid would exceed max_cells cells, the cells are
// made coarser (still wider than cell_size).
//
// Cells have two numbers: linear() is row-major (axis 0 fastest), id() is the cell's rank along
// the Morton (Z-order) curve: cells sorted by their interleaved coordinate bits, bit b of axis
// k at bit b * dim + k. Cell ids are what the neighbour search bins by and what
// spatial_order sorts by, so particles put in spatial order are in the search's own order.
#include <array>
#include <cstdint>
#include <vector>

#include "ryushi/neighbors/domain_box.hpp"

namespace ryushi::neighbors {

template <int dim>
class CellGrid {
 public:
  static_assert(SpaceDimension<dim>);
  using Coords = std::array<Index, dim>;
  static constexpr std::int64_t default_max_cells = std::int64_t{1} << 22;
  /// Largest number of cells along one axis (so Morton codes fit in 64 bits).
  static constexpr Index max_cells_per_axis = dim == 2 ? (Index{1} << 24) : (Index{1} << 21);

  CellGrid() = default;
  /// Throws InputError for a cell size that is not positive and finite, DomainError for a box
  /// that is not finite or has max < min.
  CellGrid(const DomainBox<dim>& box, Real cell_size, std::int64_t max_cells = default_max_cells);

  const DomainBox<dim>& box() const { return box_; }
  /// Total number of cells.
  Index count() const { return count_; }
  /// Cells along axis k.
  Index cells(int k) const { return n_[k]; }
  /// 1 / h_k (0 along an axis of zero extent).
  Real inverse_width(int k) const { return inv_h_[k]; }

  /// Cell coordinates of a point inside the box.
  Coords coords(const Vec<dim>& x) const {
    Coords c;
    for (int k = 0; k < dim; ++k) {
      const Index ck = static_cast<Index>((x[k] - box_.min[k]) * inv_h_[k]);
      c[k] = ck < n_[k] ? ck : n_[k] - 1;
    }
    return c;
  }
  /// Row-major cell number.
  Index linear(const Coords& c) const {
    Index l = c[dim - 1];
    for (int k = dim - 2; k >= 0; --k) l = l * n_[k] + c[k];
    return l;
  }
  /// Morton rank of a cell, in [0, count()).
  Index id(const Coords& c) const { return id_of_linear_[static_cast<std::size_t>(linear(c))]; }
  /// Morton rank of the cell of a point inside the box.
  Index id(const Vec<dim>& x) const { return id(coords(x)); }
  /// Position of x inside its cell ck along axis k, in cell widths ([0, 1] up to rounding).
  Real fraction(const Vec<dim>& x, int k, Index ck) const {
    return (x[k] - box_.min[k]) * inv_h_[k] - static_cast<Real>(ck);
  }

  /// Interleaved coordinate bits of a cell.
  static std::uint64_t morton_code(const Coords& c);

 private:
  DomainBox<dim> box_;
  Coords n_{};
  std::array<Real, dim> inv_h_{};
  Index count_ = 0;
  std::vector<Index> id_of_linear_;
};

extern template class CellGrid<2>;
extern template class CellGrid<3>;

}  // namespace ryushi::neighbors
