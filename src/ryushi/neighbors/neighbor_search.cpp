#include "ryushi/neighbors/neighbor_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/neighbors/distance_scan.hpp"

namespace ryushi::neighbors {

using detail::Cell;
using detail::Gap2;

namespace {

/// Sort a short, mostly ordered run in place (a particle's neighbours come as a few ascending
/// runs, one per cell).
inline void insertion_sort(Index* a, Index n) {
  for (Index p = 1; p < n; ++p) {
    const Index v = a[p];
    Index q = p;
    while (q > 0 && a[q - 1] > v) {
      a[q] = a[q - 1];
      --q;
    }
    a[q] = v;
  }
}

/// Grow a buffer geometrically to hold at least n entries (never shrinks, never clears).
inline void reserve_entries(std::vector<Index>& buf, std::size_t n) {
  if (buf.size() < n) buf.resize(std::max(n, 2 * buf.size()));
}

constexpr std::size_t padding = 4;

}  // namespace

template <int dim>
NeighborSearch<dim>::NeighborSearch(DomainBox<dim> box, Real radius, OutsidePolicy policy)
    : grid_(box, radius), radius_(radius), r2_(radius * radius), policy_(policy) {}

template <int dim>
void NeighborSearch<dim>::build(std::span<const Vec<dim>> x, Index n_local, NeighborList& out) {
  if (n_local < 0 || static_cast<std::size_t>(n_local) > x.size())
    throw DomainError(
        fmt::format("neighbour search: {} local particles but only {} positions", n_local, x.size()));
  if (x.size() > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw DomainError(fmt::format("neighbour search: {} positions exceed the index range", x.size()));
  bin(x);
  query(x, n_local, out);
}

// Bin every position into its cell (counting sort, stable) and copy positions in cell order.
template <int dim>
void NeighborSearch<dim>::bin(std::span<const Vec<dim>> x) {
  const Index n = static_cast<Index>(x.size());
  cell_of_.resize(static_cast<std::size_t>(n));
  const CellGrid<dim>& grid = grid_;
  Index* cell_of = cell_of_.data();
  parallel_for(n, [&](Index i) { cell_of[i] = grid.box().contains(x[i]) ? grid.id(x[i]) : Index{-1}; });

  const Index outside = parallel_sum(n, Index{0}, [&](Index i) { return Index{cell_of[i] < 0}; });
  excluded_.clear();
  if (outside > 0) {
    for (Index i = 0; i < n; ++i) {
      if (cell_of[i] >= 0) continue;
      if (policy_ == OutsidePolicy::error)
        throw DomainError(fmt::format("particle {} at {} left the domain {}", i, format_point<dim>(x[i]),
                                      format_box(grid_.box())));
      excluded_.push_back(i);
    }
  }

  const Index cells = grid_.count();
  const Index m = n - outside;
  // Padding: the vector scan reads up to 3 entries past a range.
  for (int k = 0; k < dim; ++k) {
    sorted_x_[k].resize(static_cast<std::size_t>(m) + padding);
    std::fill(sorted_x_[k].begin() + m, sorted_x_[k].end(), std::numeric_limits<Real>::quiet_NaN());
  }
  std::array<Real*, dim> sx;
  for (int k = 0; k < dim; ++k) sx[k] = sorted_x_[k].data();
  cell_start_.resize(static_cast<std::size_t>(cells) + 1);
  Index* start = cell_start_.data();

  // Fast path: particles already in cell order (spatial_order over this grid). The sorted
  // arrays are the particles themselves; each cell's start is where its run begins.
  identity_ = outside == 0 && parallel_sum(n > 0 ? n - 1 : 0, Index{0},
                                           [&](Index i) { return Index{cell_of[i + 1] < cell_of[i]}; }) == 0;
  if (identity_) {
    parallel_for(n + 1, [&](Index i) {
      const Index before = i > 0 ? cell_of[i - 1] : Index{-1};
      const Index here = i < n ? cell_of[i] : cells;
      for (Index c = before + 1; c <= here; ++c) start[c] = i;
    });
    parallel_for(n, [&](Index i) {
      for (int k = 0; k < dim; ++k) sx[k][i] = x[i][k];
    });
    return;  // sorted_id_ and sorted_pos_ are not used on this path
  }

  // General path: stable counting sort by cell.
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (Index i = 0; i < n; ++i)
    if (cell_of[i] >= 0) ++start[cell_of[i] + 1];
  for (Index c = 0; c < cells; ++c) start[c + 1] += start[c];
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  sorted_id_.resize(static_cast<std::size_t>(m));
  sorted_id_.resize(static_cast<std::size_t>(m) + padding, 0);
  sorted_pos_.resize(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const Index c = cell_of[i];
    const Index s = c >= 0 ? cursor_[c]++ : Index{-1};
    sorted_pos_[i] = s;
    if (s >= 0) sorted_id_[static_cast<std::size_t>(s)] = i;
  }
  const Index* id = sorted_id_.data();
  parallel_for(m, [&](Index s) {
    const Vec<dim>& p = x[id[s]];
    for (int k = 0; k < dim; ++k) sx[k][s] = p[k];
  });
}

// The non-empty cells of c and around it, ordered by their place in the sorted arrays; each
// knows its offset from c (digit k of `offset`, base 3, is o_k + 1).
template <int dim>
int NeighborSearch<dim>::stencil(const typename CellGrid<dim>::Coords& c, void* out) const {
  auto* cells = static_cast<Cell*>(out);
  constexpr int stencil_size = dim == 2 ? 9 : 27;
  const Index* start = cell_start_.data();
  int m = 0;
  for (int o = 0; o < stencil_size; ++o) {
    typename CellGrid<dim>::Coords q;
    int rest = o;
    bool inside = true;
    for (int k = 0; k < dim; ++k) {
      q[k] = c[k] + rest % 3 - 1;
      rest /= 3;
      inside = inside && q[k] >= 0 && q[k] < grid_.cells(k);
    }
    if (!inside) continue;
    const Index id = grid_.id(q);
    if (start[id] == start[id + 1]) continue;
    const Cell cell{start[id], start[id + 1], o};
    int p = m++;
    while (p > 0 && cells[p - 1].begin > cell.begin) {
      cells[p] = cells[p - 1];
      --p;
    }
    cells[p] = cell;
  }
  return m;
}

namespace {
#ifdef RYUSHI_NEIGHBORS_AVX2
bool avx2_scan = __builtin_cpu_supports("avx2");
#else
bool avx2_scan = false;
#endif
}  // namespace

// Each chunk of local particles scans, for each particle, the stencil cells of its cell
// (cached while consecutive particles share a cell) that lie within the radius of the
// particle, merging cells adjacent in the sorted arrays into one range; the accepted indices
// go to the chunk's own buffer, and the buffers are concatenated in chunk order. When the
// particles are in the search's own cell order (identity_), ranges taken in order give
// ascending lists without a sort.
template <int dim>
void NeighborSearch<dim>::query(std::span<const Vec<dim>> x, Index n_local, NeighborList& out) {
  const int max_chunks = std::max(1, num_threads());
  if (static_cast<int>(chunk_buffer_.size()) < max_chunks)
    chunk_buffer_.resize(static_cast<std::size_t>(max_chunks));
  chunk_begin_.assign(static_cast<std::size_t>(max_chunks), 0);
  chunk_end_.assign(static_cast<std::size_t>(max_chunks), 0);
  out.offsets.resize(static_cast<std::size_t>(n_local) + 1);
  out.offsets[0] = 0;
  Index* offsets = out.offsets.data() + 1;  // offsets[i] = end of particle i (chunk-relative first)

  const Real r2 = r2_;
  // A cell is skipped when its distance exceeds the radius by a safe margin, so a pair at
  // distance < radius is never lost to rounding of the cell boundaries.
  const Real prune2 = r2_ * (1 + 1e-7);
  std::array<Real, dim> h;
  for (int k = 0; k < dim; ++k) h[k] = grid_.inverse_width(k) > 0 ? 1 / grid_.inverse_width(k) : Real{0};
  const Index* cell_of = cell_of_.data();
  const Index* id = sorted_id_.data();
  const Index* sorted_pos = sorted_pos_.data();
  std::array<const Real*, dim> sx;
  for (int k = 0; k < dim; ++k) sx[k] = sorted_x_[k].data();
  const bool identity = identity_;
  const bool avx2 = avx2_scan;

  const int chunks = parallel_chunks(n_local, [&](Index b, Index e, int chunk) {
    // The first chunk writes straight into the output; the others are copied after it.
    std::vector<Index>& buffer = chunk == 0 ? out.indices : chunk_buffer_[static_cast<std::size_t>(chunk)];
    chunk_begin_[static_cast<std::size_t>(chunk)] = b;
    chunk_end_[static_cast<std::size_t>(chunk)] = e;
    std::array<Cell, dim == 2 ? 9 : 27> cells;
    int n_cells = 0;
    std::size_t candidates = 0;
    Index cached = -1;
    std::size_t k = 0;
    for (Index i = b; i < e; ++i) {
      const Index ci = cell_of[i];
      if (ci < 0) {
        offsets[i] = static_cast<Index>(k);
        continue;
      }
      const Vec<dim>& xi = x[i];
      const auto c = grid_.coords(xi);
      if (ci != cached) {
        n_cells = stencil(c, cells.data());
        candidates = 0;
        for (int p = 0; p < n_cells; ++p)
          candidates += static_cast<std::size_t>(cells[p].end - cells[p].begin);
        cached = ci;
      }
      Gap2<dim> gap2;
      for (int a = 0; a < dim; ++a) {
        const Real f = grid_.fraction(xi, a, c[a]);
        gap2[a] = {(f * h[a]) * (f * h[a]), Real{0}, ((1 - f) * h[a]) * ((1 - f) * h[a])};
      }
      reserve_entries(buffer, k + candidates + 4);
      Index* o = buffer.data();
      const std::size_t first = k;
      const Index self = identity ? i : sorted_pos[i];
#ifdef RYUSHI_NEIGHBORS_AVX2
      if (avx2)
        k = identity ? detail::collect_avx2<dim, true>(cells.data(), n_cells, gap2, prune2, sx, id, self, xi,
                                                       r2, o, k)
                     : detail::collect_avx2<dim, false>(cells.data(), n_cells, gap2, prune2, sx, id, self, xi,
                                                        r2, o, k);
      else
#endif
        k = identity
                ? detail::collect<dim, true>(cells.data(), n_cells, gap2, prune2, sx, id, self, xi, r2, o, k)
                : detail::collect<dim, false>(cells.data(), n_cells, gap2, prune2, sx, id, self, xi, r2, o,
                                              k);
      if (!identity) insertion_sort(o + first, static_cast<Index>(k - first));
      offsets[i] = static_cast<Index>(k);
    }
  });

  // Concatenate the chunk buffers in chunk order.
  std::vector<std::size_t>& base = chunk_base_;
  base.assign(static_cast<std::size_t>(chunks) + 1, 0);
  for (int c = 0; c < chunks; ++c) {
    const Index e = chunk_end_[static_cast<std::size_t>(c)];
    const Index b = chunk_begin_[static_cast<std::size_t>(c)];
    base[c + 1] = base[c] + (e > b ? static_cast<std::size_t>(offsets[e - 1]) : 0);
  }
  if (base[chunks] > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw DomainError(
        fmt::format("neighbour search: {} neighbour entries exceed the index range", base[chunks]));
  out.indices.resize(base[chunks]);
  parallel_for(chunks, [&](int c) {
    if (c == 0) return;
    const Index b = chunk_begin_[static_cast<std::size_t>(c)];
    const Index e = chunk_end_[static_cast<std::size_t>(c)];
    const Index shift = static_cast<Index>(base[c]);
    for (Index i = b; i < e; ++i) offsets[i] += shift;
    const std::size_t len = base[c + 1] - base[c];
    if (len > 0)
      std::memcpy(out.indices.data() + base[c], chunk_buffer_[static_cast<std::size_t>(c)].data(),
                  len * sizeof(Index));
  });
}

namespace detail {
void set_avx2_scan(bool enabled) {
#ifdef RYUSHI_NEIGHBORS_AVX2
  avx2_scan = enabled && __builtin_cpu_supports("avx2");
#else
  (void)enabled;
#endif
}
bool avx2_scan_enabled() { return avx2_scan; }
}  // namespace detail

template class NeighborSearch<2>;
template class NeighborSearch<3>;

}  // namespace ryushi::neighbors
