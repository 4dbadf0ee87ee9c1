#pragma once
// Pair model of the rotation R = curl u, seed equation (10) (Chikazawa, Koshizuka & Oka 2001):
//
//   2D: R_i = d/n_i * sum_{j != i} ((u_j - u_i).s_ij)/r_ij w(r_ij),   s_ij = (-t_ij,y, t_ij,x)
//   3D: R_i = d/n_i * sum_{j != i} (t_ij x (u_j - u_i))/r_ij w(r_ij)   (a vector)
//
// with t_ij = (x_j - x_i)/r_ij and n_i the particle's own number density. In 2D
// (u_j - u_i).s_ij = t_ij x (u_j - u_i), the z-component of the 3D form. R is a scalar in 2D and
// a 3-vector in 3D (field::Rotation::type<dim>). A rigid rotation u = theta (-y, x) gives
// R = 2 theta, u = omega x x gives R = 2 omega, at an interior particle of the lattice.
#include <Eigen/Geometry>
#include <span>

#include "ryushi/core/fields.hpp"
#include "ryushi/core/types.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"
#include "ryushi/operators/pair_loop.hpp"

namespace ryushi::operators {

template <int dim>
using RotationValue = field::Rotation::type<dim>;

/// sum_j ((x_j - x_i) x (u_j - u_i))/r_ij^2 w(r_ij) at particle i (to be scaled by d/n_i).
template <int dim>
inline RotationValue<dim> rotation_sum_at(Index i, std::span<const Vec<dim>> x,
                                          std::span<const Vec<dim>> u,
                                          std::span<const Index> neighbours, Real re) {
  const Vec<dim> u_i = u[static_cast<std::size_t>(i)];
  RotationValue<dim> s = detail::zero<RotationValue<dim>>();
  for_each_weighted_neighbor<dim>(i, x, neighbours, re,
                                  [&](Index j, const Vec<dim>& dx, Real r2, Real w) {
                                    const Vec<dim> du = u[static_cast<std::size_t>(j)] - u_i;
                                    if constexpr (dim == 2)
                                      s += (dx.x() * du.y() - dx.y() * du.x()) * (w / r2);
                                    else
                                      s += dx.cross(du) * (w / r2);
                                  });
  return s;
}

/// out[i] = R_i of (10), normalised by n[i] (the number density of particle i; 0 where n[i] = 0).
template <int dim>
void rotation(std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
              const neighbors::NeighborList& nl, Real re, std::span<const Real> n,
              std::span<RotationValue<dim>> out);

}  // namespace ryushi::operators
