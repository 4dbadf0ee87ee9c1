#pragma once
// Annulus (2D): the ring inner_radius <= |x - c| <= outer_radius, or the sector of it between
// the polar angles start and start + sweep (radians; sweep = 2 pi: the whole ring).
//
//   whole ring: signed_distance = | |x - c| - (R_o + R_i)/2 | - (R_o - R_i)/2
//   sector:     |signed_distance| = the distance to the nearest of its two arcs and two radial
//               edges, negative inside.
#include <numbers>

#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

class Annulus final : public Shape<2> {
 public:
  /// Throws InputError unless 0 <= inner_radius < outer_radius and 0 < sweep <= 2 pi.
  Annulus(const Vec<2>& center, Real inner_radius, Real outer_radius, Real start_angle = 0,
          Real sweep = 2 * std::numbers::pi);
  Real signed_distance(const Vec<2>& x) const override;
  BoundingBox<2> bounding_box() const override {
    return {(center_.array() - outer_).matrix(), (center_.array() + outer_).matrix()};
  }
  std::string_view name() const override { return "annulus"; }
  bool sector() const { return sweep_ < 2 * std::numbers::pi; }
  const Vec<2>& center() const { return center_; }
  Real inner_radius() const { return inner_; }
  Real outer_radius() const { return outer_; }
  Real start_angle() const { return start_; }
  Real sweep() const { return sweep_; }

 private:
  Vec<2> center_;
  Real inner_, outer_, start_, sweep_;
};

}  // namespace ryushi::geometry
