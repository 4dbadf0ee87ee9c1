#include "ryushi/geometry/overlaps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ryushi/core/error.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"

namespace ryushi::geometry {

template <int dim>
std::vector<Overlap> find_overlaps(const ParticleStore<dim>& store, Real min_distance,
                                   bool include_same_body) {
  if (!std::isfinite(min_distance) || !(min_distance > 0))
    throw Error(fmt::format("find_overlaps: min_distance must be > 0, got {}", min_distance));
  const Index n = store.local_count();
  if (n == 0) return {};
  const auto& x = store.template get<field::Position>();
  const auto& body = store.template get<field::Body>();

  // The neighbour search at radius min_distance over the particles' bounding box: the pairs
  // closer than min_distance are exactly its neighbour pairs.
  neighbors::DomainBox<dim> box{x[0], x[0]};
  for (Index i = 0; i < n; ++i) {
    if (!x[i].allFinite())
      throw DomainError(fmt::format("find_overlaps: particle {} has a non-finite position", i));
    box.min = box.min.cwiseMin(x[i]);
    box.max = box.max.cwiseMax(x[i]);
  }
  neighbors::NeighborSearch<dim> search(box, min_distance);
  neighbors::NeighborList pairs;
  search.build(std::span<const Vec<dim>>(x.data(), static_cast<std::size_t>(n)), n, pairs);

  std::vector<Overlap> all;
  for (Index i = 0; i < n; ++i)
    for (const Index j : pairs.of(i))
      if (j > i && (include_same_body || body[i] != body[j]))
        all.push_back({i, j, (x[i] - x[j]).norm()});
  return all;  // sorted by (i, j): lists are ascending
}

template std::vector<Overlap> find_overlaps<2>(const ParticleStore<2>&, Real, bool);
template std::vector<Overlap> find_overlaps<3>(const ParticleStore<3>&, Real, bool);

}  // namespace ryushi::geometry
