#pragma once
// Ball<dim>: "circle" (2D) / "sphere" (3D).  signed_distance = |x - c| - R.
#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

template <int dim>
class Ball final : public Shape<dim> {
 public:
  /// Throws InputError unless radius > 0.
  Ball(const Vec<dim>& center, Real radius);
  Real signed_distance(const Vec<dim>& x) const override { return (x - center_).norm() - radius_; }
  BoundingBox<dim> bounding_box() const override {
    return {(center_.array() - radius_).matrix(), (center_.array() + radius_).matrix()};
  }
  std::string_view name() const override { return dim == 2 ? "circle" : "sphere"; }

 private:
  Vec<dim> center_;
  Real radius_;
};

extern template class Ball<2>;
extern template class Ball<3>;

}  // namespace ryushi::geometry
