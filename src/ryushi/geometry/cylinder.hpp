#pragma once
// Cylinder (3D) along an arbitrary axis: base centre c, unit axis a, height h, radius R;
// inner_radius R_i > 0 makes a tube. In the meridian coordinates of x,
//   t = (x - c) . a,   r = |(x - c) - t a|,
//   d_r = r - R                                  (solid cylinder)
//   d_r = |r - (R + R_i)/2| - (R - R_i)/2        (tube)
//   d_a = |t - h/2| - h/2
//   signed_distance = min(max(d_r, d_a), 0) + |(max(d_r, 0), max(d_a, 0))|   (exact)
//   layer_distance  = max(d_r, d_a)              (max-norm in (r, t): square layers at the rims)
#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

class Cylinder final : public Shape<3> {
 public:
  /// Throws InputError unless |axis| > 0, height > 0 and 0 <= inner_radius < radius.
  Cylinder(const Vec<3>& base_center, const Vec<3>& axis, Real radius, Real height, Real inner_radius = 0);
  Real signed_distance(const Vec<3>& x) const override;
  Real layer_distance(const Vec<3>& x) const override;
  BoundingBox<3> bounding_box() const override { return box_; }
  std::string_view name() const override { return "cylinder"; }

 private:
  /// (d_r, d_a) of x.
  std::pair<Real, Real> meridian_distances(const Vec<3>& x) const;

  Vec<3> center_, axis_;
  Real radius_, height_, inner_;
  BoundingBox<3> box_;
};

}  // namespace ryushi::geometry
