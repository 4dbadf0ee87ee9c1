#include "ryushi/geometry/polygon.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "ryushi/core/error.hpp"
#include "ryushi/geometry/line_segment.hpp"

namespace ryushi::geometry {
namespace {

// Sign of the cross product (b - a) x (c - a): orientation of the triple.
int orientation(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  const Real v = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  return (v > 0) - (v < 0);
}

// c lies within the bounding box of [a, b] (used when a, b, c are collinear).
bool on_box(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  return c.x() <= std::max(a.x(), b.x()) && c.x() >= std::min(a.x(), b.x()) &&
         c.y() <= std::max(a.y(), b.y()) && c.y() >= std::min(a.y(), b.y());
}

// Closed segments [p1, p2] and [q1, q2] share at least one point.
bool segments_touch(const Vec<2>& p1, const Vec<2>& p2, const Vec<2>& q1, const Vec<2>& q2) {
  const int o1 = orientation(p1, p2, q1), o2 = orientation(p1, p2, q2);
  const int o3 = orientation(q1, q2, p1), o4 = orientation(q1, q2, p2);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_box(p1, p2, q1)) || (o2 == 0 && on_box(p1, p2, q2)) ||
         (o3 == 0 && on_box(q1, q2, p1)) || (o4 == 0 && on_box(q1, q2, p2));
}

}  // namespace

Polygon::Polygon(std::vector<Vec<2>> vertices) : vertices_(std::move(vertices)) {
  const std::size_t n = vertices_.size();
  if (n < 3) throw InputError(fmt::format("polygon: needs at least 3 vertices, got {}", n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!vertices_[i].allFinite()) throw InputError(fmt::format("polygon: vertex {} is not finite", i));
    if (vertices_[i] == vertices_[(i + 1) % n])
      throw InputError(fmt::format("polygon: vertices {} and {} coincide", i, (i + 1) % n));
  }
  // Simple polygon: non-adjacent edges share no point; adjacent edges share only their vertex
  // (they must not fold back onto each other).
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = vertices_[i];
    const Vec<2>& b = vertices_[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec<2>& c = vertices_[j];
      const Vec<2>& d = vertices_[(j + 1) % n];
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      bool bad = false;
      if (!adjacent) {
        bad = segments_touch(a, b, c, d);
      } else {
        // Shared vertex s, far ends p and q: bad when the two edges are collinear and overlap.
        const Vec<2>& s = (j == i + 1) ? b : a;
        const Vec<2>& p = (j == i + 1) ? a : b;
        const Vec<2>& q = (j == i + 1) ? d : c;
        bad = orientation(p, s, q) == 0 && (p - s).dot(q - s) > 0;
      }
      if (bad) throw InputError(fmt::format("polygon: edges {} and {} cross (not a simple polygon)", i, j));
    }
  }
  box_.min = box_.max = vertices_[0];
  for (const auto& v : vertices_) {
    box_.min = box_.min.cwiseMin(v);
    box_.max = box_.max.cwiseMax(v);
  }
}

bool Polygon::crossing_inside(const Vec<2>& x) const {
  bool inside = false;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec<2>& a = vertices_[i];
    const Vec<2>& b = vertices_[j];
    if ((a.y() > x.y()) != (b.y() > x.y())) {
      const Real x_cross = a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

Real Polygon::signed_distance(const Vec<2>& x) const {
  Real d = std::numeric_limits<Real>::infinity();
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i)
    d = std::min(d, segment_distance<2>(x, vertices_[i], vertices_[(i + 1) % n]));
  return crossing_inside(x) ? -d : d;
}

}  // namespace ryushi::geometry
