#include "ryushi/operators/gradient.hpp"

#include "ryushi/core/parallel.hpp"

namespace ryushi::operators {

template <int dim>
void gradient(std::span<const Vec<dim>> x, std::span<const Real> phi,
              const neighbors::NeighborList& nl, Real re, Real n0, std::span<Vec<dim>> out) {
  check_pass_sizes("gradient", x.size(), nl, phi.size(), out.size());
  parallel_for(nl.size(), [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    out[k] = gradient_at<dim>(i, x, phi, nl.of(i), re, n0, phi[k]);
  });
}

template <int dim>
void gradient_min(std::span<const Vec<dim>> x, std::span<const Real> phi,
                  const neighbors::NeighborList& nl, Real re, Real n0, std::span<Vec<dim>> out) {
  check_pass_sizes("gradient_min", x.size(), nl, phi.size(), out.size());
  parallel_for(nl.size(), [&](Index i) {
    const auto neighbours = nl.of(i);
    out[static_cast<std::size_t>(i)] =
        gradient_at<dim>(i, x, phi, neighbours, re, n0, neighbourhood_minimum(i, phi, neighbours));
  });
}

#define RYUSHI_INSTANTIATE(dim)                                                                 \
  template void gradient<dim>(std::span<const Vec<dim>>, std::span<const Real>,                 \
                              const neighbors::NeighborList&, Real, Real, std::span<Vec<dim>>); \
  template void gradient_min<dim>(std::span<const Vec<dim>>, std::span<const Real>,             \
                                  const neighbors::NeighborList&, Real, Real,                   \
                                  std::span<Vec<dim>>);
RYUSHI_INSTANTIATE(2)
RYUSHI_INSTANTIATE(3)
#undef RYUSHI_INSTANTIATE

}  // namespace ryushi::operators
