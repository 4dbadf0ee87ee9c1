#include "ryushi/geometry/cylinder.hpp"

#include <algorithm>
#include <cmath>

#include "ryushi/core/error.hpp"

namespace ryushi::geometry {

Cylinder::Cylinder(const Vec<3>& base_center, const Vec<3>& axis, Real radius, Real height, Real inner_radius)
    : center_(base_center), radius_(radius), height_(height), inner_(inner_radius) {
  const Real len = axis.norm();
  if (!base_center.allFinite() || !std::isfinite(len) || !(len > 0))
    throw InputError("cylinder: axis must be a non-zero vector");
  if (!std::isfinite(radius) || !std::isfinite(height) || !(radius > 0) || !(height > 0))
    throw InputError("cylinder: radius and height must be > 0");
  if (!std::isfinite(inner_radius) || !(inner_radius >= 0) || !(inner_radius < radius))
    throw InputError("cylinder: need 0 <= inner_radius < radius");
  axis_ = axis / len;
  // The two end discs bound the cylinder: a disc of radius R normal to a extends
  // R sqrt(1 - a_i^2) along axis i.
  const Vec<3> top = center_ + height_ * axis_;
  const Vec<3> half = radius_ * (Vec<3>::Ones() - axis_.cwiseProduct(axis_)).cwiseMax(0.0).cwiseSqrt();
  box_.min = center_.cwiseMin(top) - half;
  box_.max = center_.cwiseMax(top) + half;
}

std::pair<Real, Real> Cylinder::meridian_distances(const Vec<3>& x) const {
  const Vec<3> rel = x - center_;
  const Real t = rel.dot(axis_);
  const Real r = (rel - t * axis_).norm();
  const Real d_r =
      inner_ > 0 ? std::abs(r - 0.5 * (radius_ + inner_)) - 0.5 * (radius_ - inner_) : r - radius_;
  const Real d_a = std::abs(t - 0.5 * height_) - 0.5 * height_;
  return {d_r, d_a};
}

Real Cylinder::signed_distance(const Vec<3>& x) const {
  const auto [d_r, d_a] = meridian_distances(x);
  return std::min(std::max(d_r, d_a), 0.0) + std::hypot(std::max(d_r, 0.0), std::max(d_a, 0.0));
}

Real Cylinder::layer_distance(const Vec<3>& x) const {
  const auto [d_r, d_a] = meridian_distances(x);
  return std::max(d_r, d_a);
}

}  // namespace ryushi::geometry
