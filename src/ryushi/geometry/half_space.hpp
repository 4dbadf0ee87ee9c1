#pragma once
// HalfSpace<dim>: the points x with (x - p) . n >= 0.   signed_distance = -(x - p) . n / |n|.
// Unbounded: usable for regions, not as the shape of a body.
#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

template <int dim>
class HalfSpace final : public Shape<dim> {
 public:
  /// Throws InputError unless |normal| > 0.
  HalfSpace(const Vec<dim>& point, const Vec<dim>& normal);
  Real signed_distance(const Vec<dim>& x) const override { return -(x - point_).dot(normal_); }
  BoundingBox<dim> bounding_box() const override { return {}; }
  std::string_view name() const override { return "half_space"; }

 private:
  Vec<dim> point_, normal_;  // normal_ is a unit vector
};

extern template class HalfSpace<2>;
extern template class HalfSpace<3>;

}  // namespace ryushi::geometry
