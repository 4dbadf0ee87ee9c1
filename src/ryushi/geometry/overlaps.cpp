#include "ryushi/geometry/overlaps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"

namespace ryushi::geometry {
namespace {

template <int dim>
struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, dim>& c) const {
    std::uint64_t h = 0;
    for (std::int64_t v : c) {  // splitmix64 of each coordinate, combined
      std::uint64_t z = h + static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      h = z ^ (z >> 31);
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

template <int dim>
std::vector<Overlap> find_overlaps(const ParticleStore<dim>& store, Real min_distance, bool include_same_body) {
  if (!std::isfinite(min_distance) || !(min_distance > 0))
    throw Error(fmt::format("find_overlaps: min_distance must be > 0, got {}", min_distance));
  using Cell = std::array<std::int64_t, dim>;
  const Index n = store.local_count();
  const auto& x = store.template get<field::Position>();
  const auto& body = store.template get<field::Body>();

  std::vector<Cell> cell(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    for (int a = 0; a < dim; ++a) {
      const Real c = std::floor(x[i][a] / min_distance);
      if (!std::isfinite(c) || std::abs(c) > 1e15)
        throw DomainError(fmt::format("find_overlaps: particle {} at a non-finite or far position", i));
      cell[static_cast<std::size_t>(i)][static_cast<std::size_t>(a)] = static_cast<std::int64_t>(c);
    }
  }
  // Particles sorted by cell; `range` maps a cell to its [begin, end) in `order`.
  std::vector<Index> order(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    return cell[static_cast<std::size_t>(a)] < cell[static_cast<std::size_t>(b)];
  });
  std::unordered_map<Cell, std::pair<Index, Index>, CellHash<dim>> range;
  range.reserve(order.size());
  for (Index s = 0; s < n;) {
    const Cell& c = cell[static_cast<std::size_t>(order[static_cast<std::size_t>(s)])];
    Index e = s + 1;
    while (e < n && cell[static_cast<std::size_t>(order[static_cast<std::size_t>(e)])] == c) ++e;
    range.emplace(c, std::make_pair(s, e));
    s = e;
  }

  std::vector<std::vector<Overlap>> found(static_cast<std::size_t>(std::max(1, num_threads())));
  const Real r2 = min_distance * min_distance;
  parallel_chunks(n, [&](Index begin, Index end, int chunk) {
    auto& out = found[static_cast<std::size_t>(chunk)];
    for (Index i = begin; i < end; ++i) {
      const Cell& ci = cell[static_cast<std::size_t>(i)];
      std::array<int, dim> d;
      d.fill(-1);
      while (true) {
        Cell c = ci;
        for (int a = 0; a < dim; ++a) c[static_cast<std::size_t>(a)] += d[static_cast<std::size_t>(a)];
        const auto found_cell = range.find(c);
        const auto [lo, hi] = found_cell == range.end() ? std::make_pair(0, 0) : found_cell->second;
        for (Index s = lo; s < hi; ++s) {
          const Index j = order[static_cast<std::size_t>(s)];
          if (j <= i || (!include_same_body && body[i] == body[j])) continue;
          const Real dist2 = (x[i] - x[j]).squaredNorm();
          if (dist2 < r2) out.push_back({i, j, std::sqrt(dist2)});
        }
        int a = 0;
        while (a < dim && ++d[static_cast<std::size_t>(a)] > 1) d[static_cast<std::size_t>(a)] = -1, ++a;
        if (a == dim) break;
      }
    }
  });
  std::vector<Overlap> all;
  for (auto& f : found) all.insert(all.end(), f.begin(), f.end());
  std::sort(all.begin(), all.end(), [](const Overlap& a, const Overlap& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  return all;
}

template std::vector<Overlap> find_overlaps<2>(const ParticleStore<2>&, Real, bool);
template std::vector<Overlap> find_overlaps<3>(const ParticleStore<3>&, Real, bool);

}  // namespace ryushi::geometry
