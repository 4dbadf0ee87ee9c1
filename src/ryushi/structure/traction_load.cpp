#include "ryushi/structure/traction_load.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"

namespace ryushi::structure {

namespace {

// 5-point Gauss-Legendre on [-1, 1].
constexpr std::array<Real, 5> gauss_node = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                            0.5384693101056831, 0.9061798459386640};
constexpr std::array<Real, 5> gauss_weight = {0.2369268850561891, 0.4786286704993665,
                                              0.5688888888888889, 0.4786286704993665,
                                              0.2369268850561891};

/// dim - 1 unit tangents of the face with normal n (3D: the first along the coordinate axis
/// most perpendicular to n, so an axis-aligned face gets axis-aligned tangents).
template <int dim>
std::array<Vec<dim>, dim - 1> tangents(const Vec<dim>& n) {
  if constexpr (dim == 2) {
    return {Vec<2>(-n.y(), n.x())};
  } else {
    Eigen::Index k = 0;
    n.cwiseAbs().minCoeff(&k);
    Vec<3> e = Vec<3>::Unit(k);
    const Vec<3> t1 = (e - e.dot(n) * n).normalized();
    return {t1, n.cross(t1)};
  }
}

}  // namespace

template <int dim>
std::vector<Vec<dim>> traction_forces(std::span<const Vec<dim>> x, std::span<const Index> face,
                                      const Vec<dim>& normal, Real l0, const TractionField<dim>& t,
                                      Real margin) {
  if (!(normal.norm() > 0)) throw InputError("traction: the face normal must not be zero");
  const Vec<dim> n = normal.normalized();
  const auto tau = tangents<dim>(n);
  constexpr int m = dim - 1;
  std::array<Real, m> lo, hi;
  lo.fill(std::numeric_limits<Real>::max());
  hi.fill(std::numeric_limits<Real>::lowest());
  for (const Index i : face)
    for (int c = 0; c < m; ++c) {
      const Real s = x[static_cast<std::size_t>(i)].dot(tau[c]);
      lo[c] = std::min(lo[c], s);
      hi[c] = std::max(hi[c], s);
    }
  for (int c = 0; c < m; ++c) {
    lo[c] -= margin;
    hi[c] += margin;
  }
  std::vector<Vec<dim>> force(face.size(), Vec<dim>::Zero());
  parallel_for(static_cast<Index>(face.size()), [&](Index k) {
    const Vec<dim>& xi = x[static_cast<std::size_t>(face[static_cast<std::size_t>(k)])];
    std::array<Real, m> a, b;  // clipped interval, relative to s_i
    for (int c = 0; c < m; ++c) {
      const Real s = xi.dot(tau[c]);
      a[c] = std::max(s - l0 / 2, lo[c]) - s;
      b[c] = std::min(s + l0 / 2, hi[c]) - s;
    }
    Vec<dim> f = Vec<dim>::Zero();
    if constexpr (dim == 2) {
      const Real h = (b[0] - a[0]) / 2, mid = (a[0] + b[0]) / 2;
      for (int q = 0; q < 5; ++q) f += gauss_weight[q] * h * t(xi + (mid + h * gauss_node[q]) * tau[0]);
    } else {
      const Real h0 = (b[0] - a[0]) / 2, m0 = (a[0] + b[0]) / 2;
      const Real h1 = (b[1] - a[1]) / 2, m1 = (a[1] + b[1]) / 2;
      for (int q = 0; q < 5; ++q)
        for (int p = 0; p < 5; ++p)
          f += gauss_weight[q] * gauss_weight[p] * h0 * h1 *
               t(xi + (m0 + h0 * gauss_node[q]) * tau[0] + (m1 + h1 * gauss_node[p]) * tau[1]);
    }
    force[static_cast<std::size_t>(k)] = f;
  });
  return force;
}

template std::vector<Vec<2>> traction_forces<2>(std::span<const Vec<2>>, std::span<const Index>,
                                                const Vec<2>&, Real, const TractionField<2>&, Real);
template std::vector<Vec<3>> traction_forces<3>(std::span<const Vec<3>>, std::span<const Index>,
                                                const Vec<3>&, Real, const TractionField<3>&, Real);

}  // namespace ryushi::structure
