#pragma once
// An initial crack of a solid body (io::CrackSpec): 2D the segment a-b, 3D a planar convex
// polygon. A bond between two particles is cut when the segment joining them crosses it
// (touching counts: a particle on the crack line makes no bond through it).
#include <vector>

#include "ryushi/core/types.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::geometry {

template <int dim>
class Crack {
 public:
  explicit Crack(const io::CrackSpec& spec);
  /// Whether the segment p-q crosses the crack.
  bool cuts(const Vec<dim>& p, const Vec<dim>& q) const;
  /// 2D: the crack's end points (its tips); 3D: its corners.
  const std::vector<Vec<dim>>& points() const { return points_; }

 private:
  std::vector<Vec<dim>> points_;
};

}  // namespace ryushi::geometry
