#pragma once
// MPS divergence of a vector field u (method.md section 1):
//
//   <div u>_i = d/n0 * sum_{j != i} (u_j - u_i).(x_j - x_i)/r_ij^2 w(r_ij)
//
// and the pair model D_i of seed equation (10), the same sum normalised by the particle's own
// number density n_i instead of n0 (t_ij = (x_j - x_i)/r_ij):
//
//   D_i = d/n_i * sum_{j != i} ((u_j - u_i).t_ij)/r_ij w(r_ij)
//
// Exact for linear fields u = A x at an interior lattice particle: both give trace(A).
#include <span>

#include "ryushi/core/types.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"
#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::operators {

/// sum_j (u_j - u_i).(x_j - x_i)/r_ij^2 w(r_ij) at particle i (to be scaled by d/n0 or d/n_i).
template <int dim>
inline Real divergence_sum_at(Index i, std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                              std::span<const Index> neighbours, Real re) {
  const Vec<dim> u_i = u[static_cast<std::size_t>(i)];
  Real s = 0;
  for_each_weighted_neighbor<dim>(i, x, neighbours, re,
                                  [&](Index j, const Vec<dim>& dx, Real r2, Real w) {
                                    s += (u[static_cast<std::size_t>(j)] - u_i).dot(dx) * (w / r2);
                                  });
  return s;
}

/// out[i] = <div u>_i (normalised by n0) for the local particles i in [0, nl.size()).
template <int dim>
void divergence(std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                const neighbors::NeighborList& nl, Real re, Real n0, std::span<Real> out);

/// out[i] = D_i of (10), normalised by n[i] (the number density of particle i; 0 where n[i] = 0).
template <int dim>
void pair_divergence(std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                     const neighbors::NeighborList& nl, Real re, std::span<const Real> n,
                     std::span<Real> out);

}  // namespace ryushi::operators
