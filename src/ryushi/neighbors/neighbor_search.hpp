#pragma once
// NeighborSearch<dim>: uniform-grid cell list producing CSR neighbour lists.
//
// For each local particle i in [0, n_local) the list holds every j in [0, x.size()) (local and
// halo) with j != i and
//
//   (x_j - x_i).squaredNorm() < radius^2        (strict; the support of w, equation (7))
//
// in ascending j. The result does not depend on the thread count.
//
// Build, O(N): every position is binned into a CellGrid with cells >= radius by a stable
// counting sort over the Morton cell ids (a cell holds its particles in ascending index), the
// positions are copied into that order (structure of arrays), then each local particle tests
// the particles of its own and the 3^dim - 1 surrounding cells, less those farther than the
// radius from it, taken as a few contiguous ranges of the sorted arrays (cells adjacent there
// merged; distance tests in distance_scan.hpp). Each thread fills its own buffer for a
// contiguous chunk of particles (the first chunk writes straight into the output); the
// buffers are concatenated in chunk order. All buffers are kept between builds: a rebuild
// with unchanged sizes allocates nothing.
//
// Particles in spatial order (spatial_order(x, search.grid())) are the fast path: binning is
// a check and a copy, the sorted arrays are the particles themselves, consecutive particles
// share their cell's ranges, and ranges taken in order give ascending lists without a sort.
// Any other order gives the same lists (serial counting sort, lists sorted per particle).
//
// A position outside the DomainBox (or with a NaN) is a DomainError naming it under
// OutsidePolicy::error; under OutsidePolicy::exclude it is left out of the grid, gets an empty
// list and is listed by excluded().
#include <array>
#include <span>
#include <vector>

#include "ryushi/neighbors/cell_grid.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"

namespace ryushi::neighbors {

template <int dim>
class NeighborSearch {
 public:
  static_assert(SpaceDimension<dim>);

  NeighborSearch(DomainBox<dim> box, Real radius, OutsidePolicy policy = OutsidePolicy::error);

  /// Neighbours of the local particles [0, n_local) among all positions x (local, then halo).
  void build(std::span<const Vec<dim>> x, Index n_local, NeighborList& out);

  /// Indices (into x, ascending) left out by the last build under OutsidePolicy::exclude.
  const std::vector<Index>& excluded() const { return excluded_; }

  Real radius() const { return radius_; }
  const DomainBox<dim>& box() const { return grid_.box(); }
  const CellGrid<dim>& grid() const { return grid_; }
  OutsidePolicy policy() const { return policy_; }
  void set_policy(OutsidePolicy policy) { policy_ = policy; }

 private:
  void bin(std::span<const Vec<dim>> x);
  void query(std::span<const Vec<dim>> x, Index n_local, NeighborList& out);
  /// Writes the non-empty cells around c (an array of the .cpp's Cell); returns their number.
  int stencil(const typename CellGrid<dim>::Coords& c, void* cells) const;

  CellGrid<dim> grid_;
  Real radius_;
  Real r2_;
  OutsidePolicy policy_;

  std::vector<Index> cell_of_;                   ///< per position: its cell, or -1 if excluded
  std::vector<Index> cell_start_;                ///< per cell: first entry in the sorted arrays (count + 1)
  std::vector<Index> cursor_;                    ///< scatter cursors of the counting sort
  std::vector<Index> sorted_id_;                 ///< sorted entry -> position index (not kept if identity_)
  std::vector<Index> sorted_pos_;                ///< position index -> sorted entry, -1 if excluded (same)
  std::array<std::vector<Real>, dim> sorted_x_;  ///< sorted entry -> coordinate k
  std::vector<Index> excluded_;
  bool identity_ = false;                         ///< sorted entry s is particle s (particles in cell order)
  std::vector<std::vector<Index>> chunk_buffer_;  ///< per chunk > 0: its neighbour indices
  std::vector<Index> chunk_begin_, chunk_end_;
  std::vector<std::size_t> chunk_base_;
};

namespace detail {
/// The distance scan uses AVX2 where the CPU has it (runtime check). Tests switch it off to
/// check that the portable scan gives the same lists. Not thread-safe: call between builds.
void set_avx2_scan(bool enabled);
bool avx2_scan_enabled();
}  // namespace detail

extern template class NeighborSearch<2>;
extern template class NeighborSearch<3>;

}  // namespace ryushi::neighbors
