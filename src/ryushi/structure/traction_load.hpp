#pragma once
// Traction boundary load: a traction t(x) (Pa) on a flat face of a solid, given by the
// particles on the face and its outward normal n, becomes one force per particle,
//
//   F_i = integral of t over the particle's tributary part of the face,
//
// in 2D the segment [s_i - l0/2, s_i + l0/2] of the face coordinate s = x . tau (tau = (-n_y,
// n_x)), in 3D the square [s1_i +- l0/2] x [s2_i +- l0/2] in two tangents, clipped to the
// extent of the face particles (so end and edge particles get half or a quarter). The integral
// is 5-point Gauss-Legendre per direction on the line / plane through x_i: exact for traction
// polynomials up to degree 9 (the Timoshenko parabolic shear), so sum_i F_i is the exact
// resultant. The momentum equation (11) takes it as the body force f_i = F_i / l0^dim (N/m^3).
// 2D forces are per unit thickness (N/m).
#include <functional>
#include <span>
#include <vector>

#include "ryushi/core/types.hpp"

namespace ryushi::structure {

template <int dim>
using TractionField = std::function<Vec<dim>(const Vec<dim>&)>;

/// F_i for each particle face[k] (result[k]); normal need not be unit length (normalised).
/// The face extends `margin` beyond its outermost particles (0: it ends at their centres).
/// Throws InputError if the normal is zero.
template <int dim>
std::vector<Vec<dim>> traction_forces(std::span<const Vec<dim>> x, std::span<const Index> face,
                                      const Vec<dim>& normal, Real l0, const TractionField<dim>& t,
                                      Real margin = 0);

}  // namespace ryushi::structure
