#include "ryushi/operators/number_density.hpp"

#include "ryushi/core/parallel.hpp"

namespace ryushi::operators {

template <int dim>
void number_density(std::span<const Vec<dim>> x, const neighbors::NeighborList& nl, Real re,
                    std::span<Real> n_out) {
  check_pass_sizes("number_density", x.size(), nl, x.size(), n_out.size());
  parallel_for(nl.size(), [&](Index i) {
    n_out[static_cast<std::size_t>(i)] = number_density_at<dim>(i, x, nl.of(i), re);
  });
}

template void number_density<2>(std::span<const Vec<2>>, const neighbors::NeighborList&, Real,
                                std::span<Real>);
template void number_density<3>(std::span<const Vec<3>>, const neighbors::NeighborList&, Real,
                                std::span<Real>);

}  // namespace ryushi::operators
