#pragma once
// MPS Laplacians of a scalar or vector field (method.md section 1, references.md 11.1).
//
// Fluid form (Koshizuka & Oka 1996), lambda0 = sum r^2 w / sum w on the lattice:
//   <lap phi>_i = 2d/(lambda0 n0) * sum_{j != i} (phi_j - phi_i) w(r_ij)
//
// Solid form, seed equation (9):
//   <lap u>_i = 2d/n0 * sum_{j != i} (u_j - u_i)/r_ij^2 w(r_ij)
//
// Both are exact for quadratic fields at an interior particle of the square/cubic lattice (the
// second moments of the lattice are isotropic, the odd ones vanish, so cubic fields are exact
// too); the error of a quartic field is O(l0^2) and non-zero.
#include <span>

#include "ryushi/core/types.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"
#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::operators {

/// Fluid form at particle i; T is Real or Vec<dim> (component-wise).
template <int dim, class T>
inline T laplacian_at(Index i, std::span<const Vec<dim>> x, std::span<const T> phi,
                      std::span<const Index> neighbours, Real re, Real n0, Real lambda0) {
  const T phi_i = phi[static_cast<std::size_t>(i)];
  T s = detail::zero<T>();
  for_each_weighted_neighbor<dim>(i, x, neighbours, re,
                                  [&](Index j, const Vec<dim>&, Real, Real w) {
                                    s += (phi[static_cast<std::size_t>(j)] - phi_i) * w;
                                  });
  return (2 * Real(dim) / (lambda0 * n0)) * s;
}

/// Solid form (9) at particle i; T is Real or Vec<dim> (component-wise).
template <int dim, class T>
inline T laplacian_solid_at(Index i, std::span<const Vec<dim>> x, std::span<const T> u,
                            std::span<const Index> neighbours, Real re, Real n0) {
  const T u_i = u[static_cast<std::size_t>(i)];
  T s = detail::zero<T>();
  for_each_weighted_neighbor<dim>(i, x, neighbours, re,
                                  [&](Index j, const Vec<dim>&, Real r2, Real w) {
                                    s += (u[static_cast<std::size_t>(j)] - u_i) * (w / r2);
                                  });
  return (2 * Real(dim) / n0) * s;
}

/// out[i] = fluid-form <lap phi>_i for the local particles i in [0, nl.size()).
template <int dim>
void laplacian(std::span<const Vec<dim>> x, std::span<const Real> phi,
               const neighbors::NeighborList& nl, Real re, Real n0, Real lambda0,
               std::span<Real> out);
template <int dim>
void laplacian(std::span<const Vec<dim>> x, std::span<const Vec<dim>> phi,
               const neighbors::NeighborList& nl, Real re, Real n0, Real lambda0,
               std::span<Vec<dim>> out);

/// out[i] = solid-form (9) <lap u>_i for the local particles i in [0, nl.size()).
template <int dim>
void laplacian_solid(std::span<const Vec<dim>> x, std::span<const Real> u,
                     const neighbors::NeighborList& nl, Real re, Real n0, std::span<Real> out);
template <int dim>
void laplacian_solid(std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                     const neighbors::NeighborList& nl, Real re, Real n0, std::span<Vec<dim>> out);

}  // namespace ryushi::operators
