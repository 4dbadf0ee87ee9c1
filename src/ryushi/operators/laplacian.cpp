#include "ryushi/operators/laplacian.hpp"

#include "ryushi/core/parallel.hpp"

namespace ryushi::operators {

namespace {

template <int dim, class T>
void fluid_pass(std::span<const Vec<dim>> x, std::span<const T> phi,
                const neighbors::NeighborList& nl, Real re, Real n0, Real lambda0,
                std::span<T> out) {
  check_pass_sizes("laplacian", x.size(), nl, phi.size(), out.size());
  parallel_for(nl.size(), [&](Index i) {
    out[static_cast<std::size_t>(i)] = laplacian_at<dim, T>(i, x, phi, nl.of(i), re, n0, lambda0);
  });
}

template <int dim, class T>
void solid_pass(std::span<const Vec<dim>> x, std::span<const T> u,
                const neighbors::NeighborList& nl, Real re, Real n0, std::span<T> out) {
  check_pass_sizes("laplacian_solid", x.size(), nl, u.size(), out.size());
  parallel_for(nl.size(), [&](Index i) {
    out[static_cast<std::size_t>(i)] = laplacian_solid_at<dim, T>(i, x, u, nl.of(i), re, n0);
  });
}

}  // namespace

template <int dim>
void laplacian(std::span<const Vec<dim>> x, std::span<const Real> phi,
               const neighbors::NeighborList& nl, Real re, Real n0, Real lambda0,
               std::span<Real> out) {
  fluid_pass<dim, Real>(x, phi, nl, re, n0, lambda0, out);
}

template <int dim>
void laplacian(std::span<const Vec<dim>> x, std::span<const Vec<dim>> phi,
               const neighbors::NeighborList& nl, Real re, Real n0, Real lambda0,
               std::span<Vec<dim>> out) {
  fluid_pass<dim, Vec<dim>>(x, phi, nl, re, n0, lambda0, out);
}

template <int dim>
void laplacian_solid(std::span<const Vec<dim>> x, std::span<const Real> u,
                     const neighbors::NeighborList& nl, Real re, Real n0, std::span<Real> out) {
  solid_pass<dim, Real>(x, u, nl, re, n0, out);
}

template <int dim>
void laplacian_solid(std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                     const neighbors::NeighborList& nl, Real re, Real n0, std::span<Vec<dim>> out) {
  solid_pass<dim, Vec<dim>>(x, u, nl, re, n0, out);
}

#define RYUSHI_INSTANTIATE(dim)                                                                    \
  template void laplacian<dim>(std::span<const Vec<dim>>, std::span<const Real>,                   \
                               const neighbors::NeighborList&, Real, Real, Real, std::span<Real>); \
  template void laplacian<dim>(std::span<const Vec<dim>>, std::span<const Vec<dim>>,               \
                               const neighbors::NeighborList&, Real, Real, Real,                   \
                               std::span<Vec<dim>>);                                               \
  template void laplacian_solid<dim>(std::span<const Vec<dim>>, std::span<const Real>,             \
                                     const neighbors::NeighborList&, Real, Real, std::span<Real>); \
  template void laplacian_solid<dim>(std::span<const Vec<dim>>, std::span<const Vec<dim>>,         \
                                     const neighbors::NeighborList&, Real, Real,                   \
                                     std::span<Vec<dim>>);
RYUSHI_INSTANTIATE(2)
RYUSHI_INSTANTIATE(3)
#undef RYUSHI_INSTANTIATE

}  // namespace ryushi::operators
