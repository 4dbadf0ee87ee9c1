#pragma once
// Box<dim>: "rectangle" (2D) / "box" (3D), the axis-aligned box [min, max].
//
//   q_a = max(min_a - x_a, x_a - max_a)          (per axis a)
//   signed_distance = |max(q, 0)| + min(max_a q_a, 0)
//   layer_distance  = max_a q_a                  (max-norm: square layers at the corners)
#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

template <int dim>
class Box final : public Shape<dim> {
 public:
  /// Throws InputError unless min < max on every axis.
  Box(const Vec<dim>& min, const Vec<dim>& max);
  Real signed_distance(const Vec<dim>& x) const override;
  Real layer_distance(const Vec<dim>& x) const override;
  BoundingBox<dim> bounding_box() const override { return {min_, max_}; }
  std::string_view name() const override { return dim == 2 ? "rectangle" : "box"; }
  const Vec<dim>& min() const { return min_; }
  const Vec<dim>& max() const { return max_; }

 private:
  Vec<dim> min_, max_;
};

extern template class Box<2>;
extern template class Box<3>;

}  // namespace ryushi::geometry
