#include "ryushi/geometry/annulus.hpp"

#include <cmath>

#include "ryushi/core/error.hpp"

namespace ryushi::geometry {

Annulus::Annulus(const Vec<2>& center, Real inner_radius, Real outer_radius)
    : center_(center), inner_(inner_radius), outer_(outer_radius) {
  if (!center.allFinite() || !std::isfinite(inner_) || !std::isfinite(outer_) || !(inner_ >= 0) ||
      !(inner_ < outer_))
    throw InputError("annulus: need 0 <= inner_radius < outer_radius");
}

Real Annulus::signed_distance(const Vec<2>& x) const {
  const Real r = (x - center_).norm();
  return std::abs(r - 0.5 * (outer_ + inner_)) - 0.5 * (outer_ - inner_);
}

}  // namespace ryushi::geometry
