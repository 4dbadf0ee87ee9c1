#include "ryushi/operators/rotation.hpp"

#include <algorithm>

#include "ryushi/core/parallel.hpp"

namespace ryushi::operators {

template <int dim>
void rotation(std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
              const neighbors::NeighborList& nl, Real re, std::span<const Real> n,
              std::span<RotationValue<dim>> out) {
  check_pass_sizes("rotation", x.size(), nl, u.size(), std::min(out.size(), n.size()));
  parallel_for(nl.size(), [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    out[k] = detail::own_density_factor<dim>(n[k]) * rotation_sum_at<dim>(i, x, u, nl.of(i), re);
  });
}

template void rotation<2>(std::span<const Vec<2>>, std::span<const Vec<2>>,
                          const neighbors::NeighborList&, Real, std::span<const Real>,
                          std::span<RotationValue<2>>);
template void rotation<3>(std::span<const Vec<3>>, std::span<const Vec<3>>,
                          const neighbors::NeighborList&, Real, std::span<const Real>,
                          std::span<RotationValue<3>>);

}  // namespace ryushi::operators
