#include "ryushi/geometry/conforming_arrangement.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "ryushi/core/error.hpp"
#include "ryushi/geometry/lattice.hpp"
#include "ryushi/geometry/polygon.hpp"
#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {
namespace {

namespace place = field::boundary_place;

/// Intervals of at most l0 that cut a length L.
long intervals(Real length, Real l0) { return std::max<long>(1, static_cast<long>(std::ceil(length / l0 - 1e-9))); }

Real cross(const Vec<2>& a, const Vec<2>& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Outward unit normal of the edge a -> b of a polygon of orientation `turn` (+1: counter-clockwise).
Vec<2> edge_normal(const Vec<2>& a, const Vec<2>& b, Real turn) {
  const Vec<2> d = (b - a).normalized();
  return turn * Vec<2>(d.y(), -d.x());
}

Real signed_area(const std::vector<Vec<2>>& v) {
  Real area = 0;
  for (std::size_t i = 0; i < v.size(); ++i) area += cross(v[i], v[(i + 1) % v.size()]);
  return area / 2;
}

bool convex(const std::vector<Vec<2>>& v) {
  const std::size_t n = v.size();
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Real c = cross(v[(i + 1) % n] - v[i], v[(i + 2) % n] - v[(i + 1) % n]);
    const int s = (c > 0) - (c < 0);
    if (s == 0) return false;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

/// The place and normal of a point where the edges with normals na, nb meet: a corner, or an
/// edge point where the two edges continue each other.
void corner(const Vec<2>& na, const Vec<2>& nb, Vec<2>& normal, std::uint8_t& where) {
  if ((na - nb).norm() < 1e-9) {
    normal = na;
    where = place::edge;
  } else {
    normal = na + nb;
    where = place::corner;
  }
}

/// Mapped grid of the convex quadrilateral v0 v1 v2 v3.
void mapped_quadrilateral(const std::vector<Vec<2>>& v, Kind kind, Real l0, ParticleBatch<2>& out) {
  const Real turn = signed_area(v) > 0 ? 1 : -1;
  std::array<Vec<2>, 4> n;
  for (std::size_t e = 0; e < 4; ++e) n[e] = edge_normal(v[e], v[(e + 1) % 4], turn);
  const long ns = intervals(std::max((v[1] - v[0]).norm(), (v[2] - v[3]).norm()), l0);
  const long nt = intervals(std::max((v[3] - v[0]).norm(), (v[2] - v[1]).norm()), l0);
  const Real ds = 1.0 / static_cast<Real>(ns), dt = 1.0 / static_cast<Real>(nt);
  for (long j = 0; j <= nt; ++j)
    for (long i = 0; i <= ns; ++i) {
      const Real s = static_cast<Real>(i) * ds, t = static_cast<Real>(j) * dt;
      const Vec<2> x = (1 - s) * (1 - t) * v[0] + s * (1 - t) * v[1] + s * t * v[2] + (1 - s) * t * v[3];
      const Vec<2> xs = (1 - t) * (v[1] - v[0]) + t * (v[2] - v[3]);
      const Vec<2> xt = (1 - s) * (v[3] - v[0]) + s * (v[2] - v[1]);
      const Real spacing = std::sqrt(std::abs(cross(xs, xt)) * ds * dt);
      // Edges: 0 (t = 0), 1 (s = 1), 2 (t = 1), 3 (s = 0).
      const bool on[4] = {j == 0, i == ns, j == nt, i == 0};
      Vec<2> normal = Vec<2>::Zero();
      int count = 0;
      for (int e = 0; e < 4; ++e)
        if (on[e]) normal += n[static_cast<std::size_t>(e)], ++count;
      const std::uint8_t where = count == 0 ? place::inside : count == 1 ? place::edge : place::corner;
      out.push_back(x, kind, spacing, normal, where);
    }
}

/// Rows on the edges of any simple polygon, the lattice inside.
void edge_rows(const std::vector<Vec<2>>& v, Kind kind, Real l0, const Vec<2>& offset, ParticleBatch<2>& out) {
  const std::size_t m = v.size();
  const Real turn = signed_area(v) > 0 ? 1 : -1;
  for (std::size_t e = 0; e < m; ++e) {
    const Vec<2>& a = v[e];
    const Vec<2>& b = v[(e + 1) % m];
    const Vec<2> n = edge_normal(a, b, turn), before = edge_normal(v[(e + m - 1) % m], a, turn);
    const long k = intervals((b - a).norm(), l0);
    for (long i = 0; i < k; ++i) {
      Vec<2> normal = n;
      std::uint8_t where = place::edge;
      if (i == 0) corner(before, n, normal, where);
      out.push_back(a + (static_cast<Real>(i) / static_cast<Real>(k)) * (b - a), kind, l0, normal, where);
    }
  }
  const Polygon polygon(v);
  const BoundingBox<2> box = polygon.bounding_box();
  for_each_lattice_point<2>(box.min, box.max, l0, offset, [&](const Vec<2>& x) {
    if (polygon.signed_distance(x) < -0.5 * l0) out.push_back(x, kind, l0, Vec<2>::Zero(), place::inside);
  });
}

/// Polar grid of the annulus (or its sector) a <= r <= b; a = 0: a disc with a centre particle.
void polar(const Vec<2>& c, Real a, Real b, Real start, Real sweep, Kind kind, Real l0, ParticleBatch<2>& out) {
  const bool sector = sweep < 2 * std::numbers::pi;
  const long nr = intervals(b - a, l0);
  const Real dr = (b - a) / static_cast<Real>(nr);
  const Vec<2> start_normal(std::sin(start), -std::cos(start));
  const Vec<2> end_normal(-std::sin(start + sweep), std::cos(start + sweep));
  for (long k = 0; k <= nr; ++k) {
    const Real r = a + static_cast<Real>(k) * dr;
    if (r == 0) {  // the centre of a disc
      out.push_back(c, kind, dr, Vec<2>::Zero(), place::inside);
      continue;
    }
    const bool inner = k == 0 && a > 0, outer = k == nr;
    const long m = sector ? intervals(sweep * r, l0) : std::max<long>(3, intervals(2 * std::numbers::pi * r, l0));
    const Real dphi = sweep / static_cast<Real>(m);
    const Real spacing = std::sqrt(dr * r * dphi);
    for (long j = 0; j < m + (sector ? 1 : 0); ++j) {
      const Real phi = start + static_cast<Real>(j) * dphi;
      const Vec<2> radial(std::cos(phi), std::sin(phi));
      Vec<2> normal = Vec<2>::Zero();
      int count = 0;
      if (inner) normal -= radial, ++count;
      if (outer) normal += radial, ++count;
      if (sector && j == 0) normal += start_normal, ++count;
      if (sector && j == m) normal += end_normal, ++count;
      const std::uint8_t where = count == 0 ? place::inside : count == 1 ? place::edge : place::corner;
      out.push_back(c + r * radial, kind, spacing, normal, where);
    }
  }
}

std::vector<Vec<2>> points(const std::vector<io::Point>& p) {
  std::vector<Vec<2>> v;
  for (std::size_t i = 0; i < p.size(); ++i) v.push_back(to_vec<2>(p[i], fmt::format("vertex {}", i)));
  return v;
}

}  // namespace

ParticleBatch<2> conforming_particles(const io::ShapeSpec& shape, Kind kind, Real l0, const Vec<2>& lattice_offset,
                                      std::size_t limit) {
  ParticleBatch<2> out;
  out.limit = limit;
  if (const auto* b = std::get_if<io::BoxShape>(&shape)) {
    const Vec<2> lo = to_vec<2>(b->min, "min"), hi = to_vec<2>(b->max, "max");
    mapped_quadrilateral({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, kind, l0, out);
  } else if (const auto* p = std::get_if<io::PolygonShape>(&shape)) {
    const std::vector<Vec<2>> v = points(p->vertices);
    if (v.size() == 4 && convex(v))
      mapped_quadrilateral(v, kind, l0, out);
    else
      edge_rows(v, kind, l0, lattice_offset, out);
  } else if (const auto* c = std::get_if<io::BallShape>(&shape)) {
    polar(to_vec<2>(c->center, "center"), 0, c->radius, 0, 2 * std::numbers::pi, kind, l0, out);
  } else if (const auto* a = std::get_if<io::AnnulusShape>(&shape)) {
    polar(to_vec<2>(a->center, "center"), a->inner_radius, a->outer_radius, a->start_angle, a->sweep, kind, l0, out);
  } else {
    throw InputError("arrangement 'conforming' exists for rectangle, polygon, circle and annulus shapes");
  }
  return out;
}

}  // namespace ryushi::geometry
