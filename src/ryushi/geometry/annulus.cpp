#include "ryushi/geometry/annulus.hpp"

#include <algorithm>
#include <cmath>

#include "ryushi/core/error.hpp"
#include "ryushi/geometry/arc.hpp"
#include "ryushi/geometry/line_segment.hpp"

namespace ryushi::geometry {

Annulus::Annulus(const Vec<2>& center, Real inner_radius, Real outer_radius, Real start_angle, Real sweep)
    : center_(center), inner_(inner_radius), outer_(outer_radius), start_(start_angle), sweep_(sweep) {
  if (!center.allFinite() || !std::isfinite(inner_) || !std::isfinite(outer_) || !(inner_ >= 0) ||
      !(inner_ < outer_))
    throw InputError("annulus: need 0 <= inner_radius < outer_radius");
  if (!std::isfinite(start_) || !(sweep_ > 0) || !(sweep_ <= 2 * std::numbers::pi + 1e-12))
    throw InputError("annulus: the sector's angles need start < end <= start + 360 degrees");
  sweep_ = std::min(sweep_, 2 * std::numbers::pi);
}

Real Annulus::signed_distance(const Vec<2>& x) const {
  const Vec<2> d = x - center_;
  const Real r = d.norm();
  if (!sector()) return std::abs(r - 0.5 * (outer_ + inner_)) - 0.5 * (outer_ - inner_);
  const auto ray = [&](Real angle, Real radius) {
    return Vec<2>(center_ + radius * Vec<2>(std::cos(angle), std::sin(angle)));
  };
  const Real end = start_ + sweep_;
  const Real dist = std::min({arc_distance(x, center_, inner_, start_, sweep_),
                              arc_distance(x, center_, outer_, start_, sweep_),
                              segment_distance<2>(x, ray(start_, inner_), ray(start_, outer_)),
                              segment_distance<2>(x, ray(end, inner_), ray(end, outer_))});
  const bool inside = r >= inner_ && r <= outer_ && angle_in_range(d, start_, sweep_);
  return inside ? -dist : dist;
}

}  // namespace ryushi::geometry
