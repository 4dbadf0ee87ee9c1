#include "ryushi/geometry/crack.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace ryushi::geometry {

namespace {

Real cross2(const Vec<2>& a, const Vec<2>& b) { return a[0] * b[1] - a[1] * b[0]; }

/// Segments p-q and a-b intersect (closed segments; collinear overlaps count).
bool segments_cross(const Vec<2>& p, const Vec<2>& q, const Vec<2>& a, const Vec<2>& b) {
  const Vec<2> r = q - p, s = b - a;
  const Real scale = r.norm() * s.norm();
  const Real denom = cross2(r, s);
  if (std::abs(denom) <= 1e-14 * scale) {  // parallel: cut only when collinear and overlapping
    if (std::abs(cross2(a - p, r)) > 1e-12 * scale) return false;
    const Real rr = r.squaredNorm();
    const Real t0 = (a - p).dot(r) / rr, t1 = (b - p).dot(r) / rr;
    return std::max(t0, t1) >= 0 && std::min(t0, t1) <= 1;
  }
  const Real t = cross2(a - p, s) / denom, u = cross2(a - p, r) / denom;
  const Real eps = 1e-12;
  return t >= -eps && t <= 1 + eps && u >= -eps && u <= 1 + eps;
}

/// Segment p-q and triangle a, b, c (Moller-Trumbore; the closed triangle).
bool segment_triangle(const Vec<3>& p, const Vec<3>& q, const Vec<3>& a, const Vec<3>& b, const Vec<3>& c) {
  const Vec<3> d = q - p, e1 = b - a, e2 = c - a;
  const Vec<3> h = d.cross(e2);
  const Real det = e1.dot(h);
  if (std::abs(det) <= 1e-14 * d.norm() * e1.norm() * e2.norm()) return false;  // parallel to the plane
  const Vec<3> s = p - a;
  const Real u = s.dot(h) / det;
  const Vec<3> qv = s.cross(e1);
  const Real v = d.dot(qv) / det, t = e2.dot(qv) / det;
  const Real eps = 1e-12;
  return u >= -eps && v >= -eps && u + v <= 1 + eps && t >= -eps && t <= 1 + eps;
}

}  // namespace

template <int dim>
Crack<dim>::Crack(const io::CrackSpec& spec) {
  for (const auto& p : spec.points) {
    Vec<dim> v;
    for (int a = 0; a < dim; ++a) v[a] = p[static_cast<std::size_t>(a)];
    points_.push_back(v);
  }
}

template <int dim>
bool Crack<dim>::cuts(const Vec<dim>& p, const Vec<dim>& q) const {
  if constexpr (dim == 2) {
    return segments_cross(p, q, points_[0], points_[1]);
  } else {
    for (std::size_t k = 1; k + 1 < points_.size(); ++k)
      if (segment_triangle(p, q, points_[0], points_[k], points_[k + 1])) return true;
    return false;
  }
}

template class Crack<2>;
template class Crack<3>;

}  // namespace ryushi::geometry
