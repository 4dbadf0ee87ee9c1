#pragma once
// Polygon (2D): any simple polygon, convex or not, vertices in either orientation.
//
//   |signed_distance| = min over edges e of dist(x, e)       (exact Euclidean distance)
//   sign: negative where the crossing number of a ray from x is odd (even-odd rule), so the
//         vertex order (clockwise or counter-clockwise) does not matter.
#include <algorithm>
#include <vector>

#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

class Polygon final : public Shape<2> {
 public:
  /// Throws InputError for fewer than 3 vertices, a zero-length edge, or crossing edges
  /// (a non-simple polygon), naming the edges.
  explicit Polygon(std::vector<Vec<2>> vertices);
  Real signed_distance(const Vec<2>& x) const override;
  BoundingBox<2> bounding_box() const override { return box_; }
  std::string_view name() const override { return "polygon"; }
  /// Even-odd (crossing-number) inside test, without tolerance.
  bool crossing_inside(const Vec<2>& x) const;
  const std::vector<Vec<2>>& vertices() const { return vertices_; }

 private:
  std::vector<Vec<2>> vertices_;
  BoundingBox<2> box_;
};

}  // namespace ryushi::geometry
