#pragma once
// Scalar and vector types shared by every part of ryushi.
#include <Eigen/Core>
#include <cstdint>

namespace ryushi {

using Real = double;
/// Particle index in a store (local particles first, then the halo).
using Index = std::int32_t;

/// A point or vector in `dim` dimensions. No 3-vectors with z = 0 in 2D.
template <int dim>
using Vec = Eigen::Matrix<Real, dim, 1>;

/// The two dimensions ryushi is built for.
template <int dim>
concept SpaceDimension = (dim == 2 || dim == 3);

}  // namespace ryushi
