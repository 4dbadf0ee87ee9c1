#include "ryushi/geometry/shape.hpp"

#include <fmt/format.h>

#include "ryushi/core/error.hpp"
#include "ryushi/geometry/annulus.hpp"
#include "ryushi/geometry/arc.hpp"
#include "ryushi/geometry/ball.hpp"
#include "ryushi/geometry/box.hpp"
#include "ryushi/geometry/cylinder.hpp"
#include "ryushi/geometry/half_space.hpp"
#include "ryushi/geometry/line_segment.hpp"
#include "ryushi/geometry/polygon.hpp"

namespace ryushi::geometry {

template <int dim>
Vec<dim> to_vec(const io::Point& p, std::string_view what) {
  if (static_cast<int>(p.size()) != dim)
    throw InputError(
        fmt::format("{} has {} components, expected {} in a {}D case", what, p.size(), dim, dim));
  Vec<dim> v;
  for (int a = 0; a < dim; ++a) v[a] = p[static_cast<std::size_t>(a)];
  return v;
}

std::string_view shape_name(const io::ShapeSpec& spec, int dim) {
  struct Visitor {
    int dim;
    std::string_view operator()(const io::BoxShape&) const { return dim == 2 ? "rectangle" : "box"; }
    std::string_view operator()(const io::PolygonShape&) const { return "polygon"; }
    std::string_view operator()(const io::BallShape&) const { return dim == 2 ? "circle" : "sphere"; }
    std::string_view operator()(const io::AnnulusShape&) const { return "annulus"; }
    std::string_view operator()(const io::CylinderShape&) const { return "cylinder"; }
    std::string_view operator()(const io::HalfSpaceShape&) const { return "half_space"; }
    std::string_view operator()(const io::LineShape&) const { return "line"; }
    std::string_view operator()(const io::ArcShape&) const { return "arc"; }
  };
  return std::visit(Visitor{dim}, spec);
}

namespace {

template <int dim>
struct ShapeBuilder {
  using Ptr = std::unique_ptr<Shape<dim>>;
  [[noreturn]] static void wrong_dimension(std::string_view name, int exists_in) {
    throw InputError(fmt::format("shape '{}' exists only in {}D, not in a {}D case", name, exists_in, dim));
  }
  Ptr operator()(const io::BoxShape& s) const {
    return std::make_unique<Box<dim>>(to_vec<dim>(s.min, "min"), to_vec<dim>(s.max, "max"));
  }
  Ptr operator()(const io::PolygonShape& s) const {
    if constexpr (dim == 2) {
      std::vector<Vec<2>> v;
      for (std::size_t i = 0; i < s.vertices.size(); ++i)
        v.push_back(to_vec<2>(s.vertices[i], fmt::format("vertex {}", i)));
      return std::make_unique<Polygon>(std::move(v));
    } else {
      wrong_dimension("polygon", 2);
    }
  }
  Ptr operator()(const io::BallShape& s) const {
    return std::make_unique<Ball<dim>>(to_vec<dim>(s.center, "center"), s.radius);
  }
  Ptr operator()(const io::AnnulusShape& s) const {
    if constexpr (dim == 2) {
      return std::make_unique<Annulus>(to_vec<2>(s.center, "center"), s.inner_radius, s.outer_radius, s.start_angle,
                                       s.sweep);
    } else {
      wrong_dimension("annulus", 2);
    }
  }
  Ptr operator()(const io::CylinderShape& s) const {
    if constexpr (dim == 3) {
      return std::make_unique<Cylinder>(to_vec<3>(s.center, "center"), to_vec<3>(s.axis, "axis"), s.radius,
                                        s.height, s.inner_radius);
    } else {
      wrong_dimension("cylinder", 3);
    }
  }
  Ptr operator()(const io::HalfSpaceShape& s) const {
    return std::make_unique<HalfSpace<dim>>(to_vec<dim>(s.point, "point"), to_vec<dim>(s.normal, "normal"));
  }
  Ptr operator()(const io::ArcShape& s) const {
    if constexpr (dim == 2) {
      return std::make_unique<Arc>(to_vec<2>(s.center, "center"), s.radius, s.start_angle, s.sweep);
    } else {
      wrong_dimension("arc", 2);
    }
  }
  Ptr operator()(const io::LineShape& s) const {
    return std::make_unique<LineSegment<dim>>(to_vec<dim>(s.start, "start"), to_vec<dim>(s.end, "end"));
  }
};

}  // namespace

template <int dim>
std::unique_ptr<Shape<dim>> make_shape(const io::ShapeSpec& spec, const io::SourceRef& source) {
  try {
    return std::visit(ShapeBuilder<dim>{}, spec);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", source.where(), e.what()));
  }
}

template std::unique_ptr<Shape<2>> make_shape<2>(const io::ShapeSpec&, const io::SourceRef&);
template std::unique_ptr<Shape<3>> make_shape<3>(const io::ShapeSpec&, const io::SourceRef&);
template Vec<2> to_vec<2>(const io::Point&, std::string_view);
template Vec<3> to_vec<3>(const io::Point&, std::string_view);

}  // namespace ryushi::geometry
