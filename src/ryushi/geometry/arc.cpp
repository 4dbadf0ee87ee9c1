#include "ryushi/geometry/arc.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ryushi/core/error.hpp"

namespace ryushi::geometry {

bool angle_in_range(const Vec<2>& d, Real start, Real sweep) {
  if (sweep >= 2 * std::numbers::pi) return true;
  Real a = std::atan2(d.y(), d.x()) - start;
  a -= 2 * std::numbers::pi * std::floor(a / (2 * std::numbers::pi));  // [0, 2 pi)
  // Within round-off of the end angle, or of the start angle from below, counts as inside.
  constexpr Real eps = 1e-12;
  return a <= sweep + eps || a >= 2 * std::numbers::pi - eps;
}

Real arc_distance(const Vec<2>& x, const Vec<2>& c, Real r, Real start, Real sweep) {
  const Vec<2> d = x - c;
  if (angle_in_range(d, start, sweep)) return std::abs(d.norm() - r);
  const Vec<2> a = c + r * Vec<2>(std::cos(start), std::sin(start));
  const Vec<2> b = c + r * Vec<2>(std::cos(start + sweep), std::sin(start + sweep));
  return std::min((x - a).norm(), (x - b).norm());
}

Arc::Arc(const Vec<2>& center, Real radius, Real start_angle, Real sweep)
    : center_(center), radius_(radius), start_(start_angle), sweep_(sweep) {
  if (!center.allFinite() || !(radius > 0) || !std::isfinite(radius) || !std::isfinite(start_angle) ||
      !(sweep > 0) || !(sweep <= 2 * std::numbers::pi + 1e-12))
    throw InputError("arc: need radius > 0 and 0 < sweep <= 2 pi");
}

}  // namespace ryushi::geometry
