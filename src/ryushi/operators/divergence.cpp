#include "ryushi/operators/divergence.hpp"

#include <algorithm>

#include "ryushi/core/parallel.hpp"

namespace ryushi::operators {

template <int dim>
void divergence(std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                const neighbors::NeighborList& nl, Real re, Real n0, std::span<Real> out) {
  check_pass_sizes("divergence", x.size(), nl, u.size(), out.size());
  const Real factor = Real(dim) / n0;
  parallel_for(nl.size(), [&](Index i) {
    out[static_cast<std::size_t>(i)] = factor * divergence_sum_at<dim>(i, x, u, nl.of(i), re);
  });
}

template <int dim>
void pair_divergence(std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                     const neighbors::NeighborList& nl, Real re, std::span<const Real> n,
                     std::span<Real> out) {
  check_pass_sizes("pair_divergence", x.size(), nl, u.size(), std::min(out.size(), n.size()));
  parallel_for(nl.size(), [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    out[k] = detail::own_density_factor<dim>(n[k]) * divergence_sum_at<dim>(i, x, u, nl.of(i), re);
  });
}

#define RYUSHI_INSTANTIATE(dim)                                                                   \
  template void divergence<dim>(std::span<const Vec<dim>>, std::span<const Vec<dim>>,             \
                                const neighbors::NeighborList&, Real, Real, std::span<Real>);     \
  template void pair_divergence<dim>(std::span<const Vec<dim>>, std::span<const Vec<dim>>,        \
                                     const neighbors::NeighborList&, Real, std::span<const Real>, \
                                     std::span<Real>);
RYUSHI_INSTANTIATE(2)
RYUSHI_INSTANTIATE(3)
#undef RYUSHI_INSTANTIATE

}  // namespace ryushi::operators
