#pragma once
// Annulus (2D): the ring inner_radius <= |x - c| <= outer_radius.
//
//   signed_distance = | |x - c| - (R_o + R_i)/2 | - (R_o - R_i)/2
#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

class Annulus final : public Shape<2> {
 public:
  /// Throws InputError unless 0 <= inner_radius < outer_radius.
  Annulus(const Vec<2>& center, Real inner_radius, Real outer_radius);
  Real signed_distance(const Vec<2>& x) const override;
  BoundingBox<2> bounding_box() const override {
    return {(center_.array() - outer_).matrix(), (center_.array() + outer_).matrix()};
  }
  std::string_view name() const override { return "annulus"; }

 private:
  Vec<2> center_;
  Real inner_, outer_;
};

}  // namespace ryushi::geometry
