#include "ryushi/neighbors/cell_grid.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numeric>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"

namespace ryushi::neighbors {

template <int dim>
CellGrid<dim>::CellGrid(const DomainBox<dim>& box, Real cell_size, std::int64_t max_cells) : box_(box) {
  if (!(cell_size > 0) || !std::isfinite(cell_size))
    throw InputError(
        fmt::format("neighbour search: cell size / radius {} must be positive and finite", cell_size));
  for (int k = 0; k < dim; ++k)
    if (!std::isfinite(box.min[k]) || !std::isfinite(box.max[k]) || !(box.max[k] >= box.min[k]))
      throw DomainError("neighbour search: the domain " + format_box(box) + " is not a finite box");
  Real h = cell_size * (1 + 1e-8);
  for (;;) {
    std::int64_t total = 1;
    for (int k = 0; k < dim; ++k) {
      const Real extent = box.max[k] - box.min[k];
      const Real n = std::floor(extent / h);
      n_[k] = n < 1 ? 1 : (n > max_cells_per_axis ? max_cells_per_axis : static_cast<Index>(n));
      inv_h_[k] = extent > 0 ? static_cast<Real>(n_[k]) / extent : Real{0};
      total *= n_[k];
    }
    if (total <= max_cells) {
      count_ = static_cast<Index>(total);
      break;
    }
    h *= 1.25;  // coarser cells, still wider than cell_size
  }

  // Morton ranks: sort the cells by code (LSD radix sort, 11 bits per pass).
  int bits = 1;
  for (int k = 0; k < dim; ++k)
    while ((Index{1} << bits) < n_[k]) ++bits;
  const int code_bits = bits * dim;
  std::vector<std::uint64_t> code(static_cast<std::size_t>(count_));
  parallel_for(count_, [&](Index l) {
    Coords c;
    Index q = l;
    for (int k = 0; k < dim; ++k) {
      c[k] = q % n_[k];
      q /= n_[k];
    }
    code[static_cast<std::size_t>(l)] = morton_code(c);
  });
  constexpr int digit_bits = 11;
  constexpr std::size_t radix = std::size_t{1} << digit_bits;
  std::vector<Index> order(static_cast<std::size_t>(count_)), next(order.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::vector<std::uint64_t> key = code, next_key(code.size());
  std::vector<std::size_t> count(radix);
  for (int shift = 0; shift < code_bits; shift += digit_bits) {
    std::fill(count.begin(), count.end(), 0);
    for (const auto k : key) ++count[(k >> shift) & (radix - 1)];
    std::exclusive_scan(count.begin(), count.end(), count.begin(), std::size_t{0});
    for (std::size_t p = 0; p < key.size(); ++p) {
      const std::size_t to = count[(key[p] >> shift) & (radix - 1)]++;
      next[to] = order[p];
      next_key[to] = key[p];
    }
    order.swap(next);
    key.swap(next_key);
  }
  id_of_linear_.resize(order.size());
  for (std::size_t r = 0; r < order.size(); ++r)
    id_of_linear_[static_cast<std::size_t>(order[r])] = static_cast<Index>(r);
}

template <int dim>
std::uint64_t CellGrid<dim>::morton_code(const Coords& c) {
  std::uint64_t key = 0;
  for (int b = 0; b < (dim == 2 ? 24 : 21); ++b)
    for (int k = 0; k < dim; ++k)
      key |= static_cast<std::uint64_t>((static_cast<std::uint32_t>(c[k]) >> b) & 1u) << (b * dim + k);
  return key;
}

template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace ryushi::neighbors
