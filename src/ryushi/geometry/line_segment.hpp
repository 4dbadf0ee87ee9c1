#pragma once
// LineSegment<dim>: "line", the segment [start, end] on which a row of thin-wall particles is
// placed. It has no inside: signed_distance = dist(x, segment) >= 0, so a region with a line
// shape holds the points within its tolerance of the segment.
#include <algorithm>

#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

/// Distance from x to the segment [a, b] (a point when a == b), any dimension.
template <int dim>
Real segment_distance(const Vec<dim>& x, const Vec<dim>& a, const Vec<dim>& b) {
  const Vec<dim> ab = b - a;
  const Real len2 = ab.squaredNorm();
  const Real t = len2 > 0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (x - (a + t * ab)).norm();
}

template <int dim>
class LineSegment final : public Shape<dim> {
 public:
  /// Throws InputError if start == end.
  LineSegment(const Vec<dim>& start, const Vec<dim>& end);
  Real signed_distance(const Vec<dim>& x) const override { return segment_distance<dim>(x, start_, end_); }
  BoundingBox<dim> bounding_box() const override { return {start_.cwiseMin(end_), start_.cwiseMax(end_)}; }
  std::string_view name() const override { return "line"; }
  const Vec<dim>& start() const { return start_; }
  const Vec<dim>& end() const { return end_; }
  Real length() const { return (end_ - start_).norm(); }

 private:
  Vec<dim> start_, end_;
};

extern template class LineSegment<2>;
extern template class LineSegment<3>;

}  // namespace ryushi::geometry
