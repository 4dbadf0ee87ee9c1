#pragma once
// Weighted least-squares derivatives of a field in one particle's neighbourhood, for rows where
// the neighbourhood is not a full lattice one (free surfaces, non-uniform spacing). With the
// bonds dx_j = x_j - x_i and the MPS weights w_j, fit
//
//   phi_j - phi_i  ~  g . dx_j                               (linear fit)
//   phi_j - phi_i  ~  g . dx_j + 1/2 dx_j^T H dx_j           (quadratic fit)
//   phi_j - phi_i  ~  ... + 1/6 T(dx_j, dx_j, dx_j)           (cubic fit)
//
// in the least-squares sense with weights w_j / |dx_j|^2. The fit is linear in the data, so it
// gives per-bond weights:
//
//   grad phi_i = sum_j (phi_j - phi_i) gradient_j,   lap phi_i = sum_j (phi_j - phi_i) laplacian_j.
//
// The linear fit is the corrected MPS gradient (the moment matrix sum w dx dx^T / r^2 inverted):
// exact for linear fields at any neighbourhood that spans the space. The quadratic fit is exact
// for quadratic fields wherever its moment matrix is regular (in 2D at least 5 bonds not on one
// conic through the particle); on an interior lattice neighbourhood its gradient equals the plain
// MPS one (odd moments vanish). Bonds with w_j = 0 get zero weights.
#include <span>
#include <vector>

#include "ryushi/core/types.hpp"

namespace ryushi::operators {

template <int dim>
struct LocalFitWeights {
  std::vector<Vec<dim>> gradient;  ///< per bond
  std::vector<Real> laplacian;     ///< per bond; empty for the linear fit
};

/// Corrected (linear-fit) gradient weights. False if the bonds do not span dim dimensions.
template <int dim>
bool linear_fit_weights(std::span<const Vec<dim>> dx, std::span<const Real> w, LocalFitWeights<dim>& out);

/// Quadratic-fit gradient and Laplacian weights; `length` scales the quadratic basis (use re)
/// so that the moment matrix is well conditioned. False if the moment matrix is singular.
template <int dim>
bool quadratic_fit_weights(std::span<const Vec<dim>> dx, std::span<const Real> w, Real length,
                           LocalFitWeights<dim>& out);

/// Number of fit coefficients (monomials of degree 1 .. order) in dim dimensions: 5 / 9 in 2D
/// and 9 / 19 in 3D for order 2 / 3.
int polynomial_fit_terms(int dim, int order);

/// Fit by the monomials of degree 1 .. order (2: the quadratic fit above; 3: also cubic terms,
/// so that gradient and Laplacian are exact for cubic fields; on an interior lattice its
/// gradient differs from the plain MPS one by the third-order bias the MPS form carries).
/// False if the moment matrix is singular (too few bonds, e.g. a 2D corner at re = 3 l0 has 8
/// bonds for 9 cubic coefficients).
template <int dim>
bool polynomial_fit_weights(std::span<const Vec<dim>> dx, std::span<const Real> w, Real length, int order,
                            LocalFitWeights<dim>& out);

/// First moment sum_j w_j dx_j / |dx_j|^2: zero on a full lattice neighbourhood, pointing into
/// the body at a free surface (minus its direction is the outward normal estimate).
template <int dim>
Vec<dim> first_moment(std::span<const Vec<dim>> dx, std::span<const Real> w);

}  // namespace ryushi::operators
