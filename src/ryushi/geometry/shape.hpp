#pragma once
// Shapes as signed-distance objects: the geometry of bodies (particle generation) and regions
// (boundary conditions, probes).
//
//   signed_distance(x) = -dist(x, boundary) inside, +dist(x, boundary) outside (Euclidean).
//   layer_distance(x)  = the distance used to count wall and dummy layers around (or inside) a
//                        shape. Boxes and cylinders use the max-norm in their own frame, so the
//                        layers around a corner are filled square; other shapes use
//                        signed_distance.
//
// A shape is made once from its spec by make_shape<dim>(spec, source); every spec is checked
// for its dimension (rectangle, polygon, circle, annulus are 2D; box, sphere, cylinder are 3D;
// half_space and line exist in both).
#include <limits>
#include <memory>
#include <string_view>

#include "ryushi/core/types.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::geometry {

/// Axis-aligned bounding box. Unbounded shapes (half_space) have infinite bounds.
template <int dim>
struct BoundingBox {
  Vec<dim> min = Vec<dim>::Constant(-std::numeric_limits<Real>::infinity());
  Vec<dim> max = Vec<dim>::Constant(std::numeric_limits<Real>::infinity());
  bool bounded() const { return min.allFinite() && max.allFinite(); }
};

template <int dim>
class Shape {
 public:
  static_assert(SpaceDimension<dim>);
  virtual ~Shape() = default;

  /// < 0 inside, 0 on the boundary, > 0 outside; |value| is the Euclidean distance to the
  /// boundary (exact for every built-in shape).
  virtual Real signed_distance(const Vec<dim>& x) const = 0;
  /// Distance used to count wall/dummy layers; same sign convention. Default: signed_distance.
  virtual Real layer_distance(const Vec<dim>& x) const { return signed_distance(x); }
  virtual BoundingBox<dim> bounding_box() const = 0;
  /// The case-file name of the shape ("rectangle", "box", "polygon", ...).
  virtual std::string_view name() const = 0;

  /// x is inside or within `tolerance` of the boundary.
  bool contains(const Vec<dim>& x, Real tolerance = 0) const { return signed_distance(x) <= tolerance; }
};

/// The shape a spec describes. Throws InputError starting with `source.where()` when the
/// shape does not exist in `dim` dimensions, a point has the wrong length, or a size is invalid.
template <int dim>
std::unique_ptr<Shape<dim>> make_shape(const io::ShapeSpec& spec, const io::SourceRef& source);

/// The case-file name of a spec's shape in `dim` dimensions ("rectangle" or "box", ...).
std::string_view shape_name(const io::ShapeSpec& spec, int dim);

/// Point of length dim from a spec point; throws InputError naming `what` if the length differs.
template <int dim>
Vec<dim> to_vec(const io::Point& p, std::string_view what);

extern template std::unique_ptr<Shape<2>> make_shape<2>(const io::ShapeSpec&, const io::SourceRef&);
extern template std::unique_ptr<Shape<3>> make_shape<3>(const io::ShapeSpec&, const io::SourceRef&);
extern template Vec<2> to_vec<2>(const io::Point&, std::string_view);
extern template Vec<3> to_vec<3>(const io::Point&, std::string_view);

}  // namespace ryushi::geometry
