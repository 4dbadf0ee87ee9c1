#pragma once
// Arc (2D): the arc of the circle |x - c| = radius between the polar angles start and
// start + sweep (radians; sweep = 2 pi: the whole circle). Like a line it has no inside:
// signed_distance = dist(x, arc) >= 0, so a region with an arc holds the points within its
// tolerance of it (a body's curved `edge`, io::ArcShape).
#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {

/// Whether the polar angle of d (about the origin) lies in [start, start + sweep].
bool angle_in_range(const Vec<2>& d, Real start, Real sweep);

/// Distance from x to the arc of centre c, radius r, angles [start, start + sweep].
Real arc_distance(const Vec<2>& x, const Vec<2>& c, Real r, Real start, Real sweep);

class Arc final : public Shape<2> {
 public:
  /// Throws InputError unless radius > 0 and 0 < sweep <= 2 pi.
  Arc(const Vec<2>& center, Real radius, Real start_angle, Real sweep);
  Real signed_distance(const Vec<2>& x) const override {
    return arc_distance(x, center_, radius_, start_, sweep_);
  }
  BoundingBox<2> bounding_box() const override {
    return {(center_.array() - radius_).matrix(), (center_.array() + radius_).matrix()};
  }
  std::string_view name() const override { return "arc"; }

 private:
  Vec<2> center_;
  Real radius_, start_, sweep_;
};

}  // namespace ryushi::geometry
