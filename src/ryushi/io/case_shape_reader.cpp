#include "ryushi/io/case_shape_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ryushi/core/kind.hpp"

namespace ryushi::io {

namespace {

constexpr Real pi = 3.14159265358979323846;

Real norm(const Point& p) {
  Real s = 0;
  for (Real v : p) s += v * v;
  return std::sqrt(s);
}

Real distance(const Point& a, const Point& b) {
  Real s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

std::string format_point(const Point& p) { return fmt::format("[{}]", fmt::join(p, ", ")); }

Real cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/// Whether the closed segments ab and cd share a point.
bool segments_touch(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Real d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](const Point& p, const Point& q, const Point& r, Real c) {  // r on segment pq
    return c == 0 && std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) &&
           std::min(p[1], q[1]) <= r[1] && r[1] <= std::max(p[1], q[1]);
  };
  return on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4);
}

void check_dimension(TableReader& t, const std::string& type, int needed, int dimension) {
  t.check(needed == dimension, "type",
          fmt::format("shape '{}' is {}D only, but simulation.dimension = {}{}", type, needed,
                      dimension,
                      type == "rectangle" ? " (use 'box')"
                      : type == "box"     ? " (use 'rectangle')"
                      : type == "circle"  ? " (use 'sphere')"
                      : type == "sphere"  ? " (use 'circle')"
                                          : ""));
}

void check_min_max(TableReader& t, const Point& min, const Point& max) {
  for (std::size_t i = 0; i < min.size(); ++i)
    t.check(min[i] < max[i], "max",
            fmt::format("max {} must exceed min {} in every component", format_point(max),
                        format_point(min)));
}

PolygonShape read_polygon(TableReader& t) {
  PolygonShape s{t.required_vectors("vertices", dims::length, 2)};
  const auto& v = s.vertices;
  const std::size_t n = v.size();
  t.check(n >= 3, "vertices", fmt::format("a polygon needs at least 3 vertices, got {}", n));
  Real area = 0;
  for (std::size_t i = 0; i < n; ++i) area += cross({0, 0}, v[i], v[(i + 1) % n]);
  t.check(area != 0, "vertices", "the polygon has zero area");
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) {
        t.check(distance(v[i], v[j]) > 0, "vertices",
                fmt::format("vertices {} and {} coincide", i, j));
        continue;
      }
      t.check(!segments_touch(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]), "vertices",
              fmt::format("edges {} and {} cross: the polygon is not simple", i, j));
    }
  return s;
}

}  // namespace

std::vector<ShapeEdge> shape_edges(const ShapeSpec& shape, int dimension) {
  std::vector<ShapeEdge> out;
  if (dimension != 2) return out;
  const auto straight = [&](std::string name, const Point& a, const Point& b, Point normal) {
    out.push_back({EdgeSpec{std::move(name), std::move(normal), 0, {}}, LineShape{a, b}});
  };
  const auto arc = [&](std::string name, const Point& c, Real r, Real start, Real sweep, int radial) {
    out.push_back({EdgeSpec{std::move(name), {}, radial, c}, ArcShape{c, r, start, sweep}});
  };
  if (const auto* b = std::get_if<BoxShape>(&shape)) {
    const Real x0 = b->min[0], y0 = b->min[1], x1 = b->max[0], y1 = b->max[1];
    straight("xmin", {x0, y0}, {x0, y1}, {-1, 0});
    straight("xmax", {x1, y0}, {x1, y1}, {1, 0});
    straight("ymin", {x0, y0}, {x1, y0}, {0, -1});
    straight("ymax", {x0, y1}, {x1, y1}, {0, 1});
  } else if (const auto* p = std::get_if<PolygonShape>(&shape)) {
    const auto& v = p->vertices;
    const std::size_t n = v.size();
    Real area = 0;
    for (std::size_t i = 0; i < n; ++i) area += cross({0, 0}, v[i], v[(i + 1) % n]);
    const Real turn = area > 0 ? 1 : -1;  // counter-clockwise: the outward normal is (dy, -dx)
    for (std::size_t i = 0; i < n; ++i) {
      const Point& a = v[i];
      const Point& b = v[(i + 1) % n];
      const Real len = distance(a, b);
      straight(std::to_string(i), a, b, {turn * (b[1] - a[1]) / len, -turn * (b[0] - a[0]) / len});
    }
  } else if (const auto* c = std::get_if<BallShape>(&shape)) {
    arc("boundary", c->center, c->radius, 0, 2 * pi, 1);
  } else if (const auto* a = std::get_if<AnnulusShape>(&shape)) {
    arc("inner", a->center, a->inner_radius, a->start_angle, a->sweep, -1);
    arc("outer", a->center, a->outer_radius, a->start_angle, a->sweep, 1);
    if (a->sector()) {
      const auto radial_edge = [&](std::string name, Real angle, Real side) {
        const Real cs = std::cos(angle), sn = std::sin(angle);
        const Point& o = a->center;
        straight(std::move(name), {o[0] + a->inner_radius * cs, o[1] + a->inner_radius * sn},
                 {o[0] + a->outer_radius * cs, o[1] + a->outer_radius * sn}, {side * sn, -side * cs});
      };
      radial_edge("start", a->start_angle, 1);
      radial_edge("end", a->start_angle + a->sweep, -1);
    }
  }
  return out;
}

std::string shape_type(const ShapeSpec& shape, int dimension) {
  return std::visit(
      [&](const auto& s) -> std::string {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) return dimension == 2 ? "rectangle" : "box";
        if constexpr (std::is_same_v<S, PolygonShape>) return "polygon";
        if constexpr (std::is_same_v<S, BallShape>) return dimension == 2 ? "circle" : "sphere";
        if constexpr (std::is_same_v<S, AnnulusShape>) return "annulus";
        if constexpr (std::is_same_v<S, CylinderShape>) return "cylinder";
        if constexpr (std::is_same_v<S, HalfSpaceShape>) return "half_space";
        if constexpr (std::is_same_v<S, LineShape>) return "line";
        if constexpr (std::is_same_v<S, ArcShape>) return "arc";
      },
      shape);
}

ShapeSpec read_shape(TableReader& t, int dimension) {
  const std::string type = t.required_choice(
      "type", {"rectangle", "box", "polygon", "circle", "sphere", "annulus", "cylinder",
               "half_space", "line"});
  const int d = dimension;
  ShapeSpec shape;
  if (type == "rectangle" || type == "box") {
    check_dimension(t, type, type == "rectangle" ? 2 : 3, d);
    BoxShape s{t.required_vector("min", dims::length, d), t.required_vector("max", dims::length, d)};
    check_min_max(t, s.min, s.max);
    shape = s;
  } else if (type == "polygon") {
    check_dimension(t, type, 2, d);
    shape = read_polygon(t);
  } else if (type == "circle" || type == "sphere") {
    check_dimension(t, type, type == "circle" ? 2 : 3, d);
    BallShape s{t.required_vector("center", dims::length, d),
                t.required_quantity("radius", dims::length)};
    t.check(s.radius > 0, "radius", fmt::format("must be > 0 (got {})", s.radius));
    shape = s;
  } else if (type == "annulus") {
    check_dimension(t, type, 2, d);
    AnnulusShape s{t.required_vector("center", dims::length, d),
                   t.required_quantity("inner_radius", dims::length),
                   t.required_quantity("outer_radius", dims::length)};
    t.check(s.inner_radius > 0, "inner_radius",
            fmt::format("must be > 0 (got {}; use a circle for a full disc)", s.inner_radius));
    t.check(s.outer_radius > s.inner_radius, "outer_radius",
            fmt::format("must exceed inner_radius {} (got {})", s.inner_radius, s.outer_radius));
    if (t.has("angles")) {
      const Point a = t.required_vector("angles", dims::none, 2);
      t.check(std::isfinite(a[0]) && std::isfinite(a[1]) && a[0] < a[1] && a[1] - a[0] <= 360, "angles",
              fmt::format("[start, end] in degrees with start < end <= start + 360 (got [{}, {}])", a[0], a[1]));
      s.start_angle = a[0] * pi / 180;
      s.sweep = (a[1] - a[0]) * pi / 180;
    }
    shape = s;
  } else if (type == "cylinder") {
    check_dimension(t, type, 3, d);
    CylinderShape s;
    s.center = t.required_vector("center", dims::length, d);
    s.axis = t.required_vector("axis", dims::none, d);
    s.radius = t.required_quantity("radius", dims::length);
    s.height = t.required_quantity("height", dims::length);
    s.inner_radius = t.optional_quantity("inner_radius", dims::length, 0.0);
    t.check(norm(s.axis) > 0, "axis", "must not be the zero vector");
    t.check(s.radius > 0, "radius", fmt::format("must be > 0 (got {})", s.radius));
    t.check(s.height > 0, "height", fmt::format("must be > 0 (got {})", s.height));
    t.check(s.inner_radius >= 0 && s.inner_radius < s.radius, "inner_radius",
            fmt::format("must be in [0, radius = {}) (got {})", s.radius, s.inner_radius));
    shape = s;
  } else if (type == "half_space") {
    HalfSpaceShape s{t.required_vector("point", dims::length, d),
                     t.required_vector("normal", dims::none, d)};
    t.check(norm(s.normal) > 0, "normal", "must not be the zero vector");
    shape = s;
  } else {  // line
    LineShape s{t.required_vector("start", dims::length, d),
                t.required_vector("end", dims::length, d)};
    t.check(distance(s.start, s.end) > 0, "end", "must differ from start");
    shape = s;
  }
  t.finish();
  return shape;
}

RegionSpec read_region(TableReader& t, int dimension, const std::vector<BodySpec>& bodies) {
  std::vector<std::string> body_names;
  for (const auto& b : bodies) body_names.push_back(b.name);
  RegionSpec r;
  r.source = t.ref();
  if (t.has("edge")) {
    t.check(!t.has("shape"), "shape", "give either shape or edge, not both");
    r.bodies = t.optional<std::vector<std::string>>("bodies", {});
    t.check(r.bodies.size() == 1, "edge", "an edge belongs to one body: give bodies = [\"NAME\"]");
    const auto body = std::find_if(bodies.begin(), bodies.end(), [&](const BodySpec& b) { return b.name == r.bodies[0]; });
    t.check(body != bodies.end(), "bodies", fmt::format("no body '{}' (bodies: {})", r.bodies[0], join(body_names)));
    t.check(body->shape.has_value(), "edge", fmt::format("body '{}' has no shape (a csv_file) and so no named edges", body->name));
    const std::string name = t.required<std::string>("edge");
    const auto edges = shape_edges(*body->shape, dimension);
    const auto e = std::find_if(edges.begin(), edges.end(), [&](const ShapeEdge& x) { return x.spec.name == name; });
    if (e == edges.end()) {
      std::vector<std::string> names;
      for (const auto& x : edges) names.push_back(x.spec.name);
      t.fail("edge", fmt::format("shape '{}' has no edge '{}' (edges: {})", shape_type(*body->shape, dimension), name,
                                 names.empty() ? "none" : join(names)));
    }
    r.shape = e->piece;
    r.edge = e->spec;
  }
  if (auto s = r.edge ? std::nullopt : t.optional_table("shape")) {
    r.shape = read_shape(*s, dimension);
    s->check(!std::holds_alternative<LineShape>(*r.shape), "type",
             "a line encloses no particles and cannot be a region");
  }
  if (!r.edge) r.bodies = t.optional<std::vector<std::string>>("bodies", {});
  for (const auto& b : r.bodies)
    if (std::find(body_names.begin(), body_names.end(), b) == body_names.end()) {
      const std::string near = closest_match(b, body_names);
      t.fail("bodies", fmt::format("no body '{}' (bodies: {}){}", b, join(body_names),
                                   near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
    }
  for (const auto& k : t.optional<std::vector<std::string>>("kinds", {})) {
    const auto kind = kind_from_string(k);
    t.check(kind.has_value(), "kinds",
            fmt::format("'{}' is not a kind (expected fluid, wall, dummy, solid, thin_wall)", k));
    r.kinds.push_back(*kind);
  }
  t.check(r.shape || !r.bodies.empty() || !r.kinds.empty(), "shape",
          "a region needs at least one of shape, bodies, kinds");
  t.finish();
  return r;
}

}  // namespace ryushi::io
