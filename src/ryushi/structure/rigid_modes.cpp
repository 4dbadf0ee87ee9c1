#include "ryushi/structure/rigid_modes.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ryushi::structure {
namespace {

std::string format_vector(const Eigen::Vector3d& v, int dim) {
  std::string out = "(";
  for (int a = 0; a < dim; ++a) out += fmt::format("{}{:.4g}", a ? ", " : "", std::abs(v[a]) < 1e-12 ? 0.0 : v[a]);
  return out + ")";
}

/// "x", "y", "z" for a unit vector along an axis, else its components.
std::string direction_name(Eigen::Vector3d d, int dim) {
  for (int a = 0; a < dim; ++a)
    if (std::abs(std::abs(d[a]) - 1) < 1e-6) return std::string(1, "xyz"[a]);
  const int largest = static_cast<int>(std::distance(d.data(), std::max_element(d.data(), d.data() + dim,
      [](double p, double q) { return std::abs(p) < std::abs(q); })));
  if (d[largest] < 0) d = -d;
  return format_vector(d, dim);
}

}  // namespace

template <int dim>
std::vector<std::string> free_rigid_motions(std::span<const Vec<dim>> x, std::span<const std::uint8_t> fixed,
                                            std::span<const Index> particles) {
  constexpr int rotations = dim == 2 ? 1 : 3;
  constexpr int modes = dim + rotations;
  if (particles.empty()) return {};
  Vec<dim> c = Vec<dim>::Zero();
  for (const Index i : particles) c += x[static_cast<std::size_t>(i)];
  c /= static_cast<Real>(particles.size());
  Real size = 0;
  for (const Index i : particles) size = std::max(size, (x[static_cast<std::size_t>(i)] - c).norm());
  if (!(size > 0)) size = 1;

  // Unknowns (t, w size): row of u_a(x_i) = t_a + (w x r)_a, r = (x_i - c) / size.
  using Mode = Eigen::Matrix<Real, modes, 1>;
  Eigen::Matrix<Real, modes, modes> normal = Eigen::Matrix<Real, modes, modes>::Zero();
  for (const Index i : particles) {
    const auto k = static_cast<std::size_t>(i);
    if (!fixed[k]) continue;
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    r.head<dim>() = (x[k] - c) / size;
    for (int a = 0; a < dim; ++a) {
      if (!((fixed[k] >> a) & 1u)) continue;
      Mode row = Mode::Zero();
      row[a] = 1;
      // (w x r)_a = sum_b w_b (e_b x r)_a
      for (int b = 0; b < rotations; ++b) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[dim == 2 ? 2 : b] = 1;
        row[dim + b] = e.cross(r)[a];
      }
      normal += row * row.transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<Real, modes, modes>> eig(normal);
  const Real stiffest = std::max<Real>(eig.eigenvalues().maxCoeff(), 0);
  const Real soft = stiffest > 0 ? 1e-10 * stiffest : 1.0;
  // The free motions as a basis: first the translations along an axis, then what else the
  // null space holds (Gram-Schmidt against those found).
  std::vector<Mode> basis;
  std::size_t null_dimension = 0;
  for (int m = 0; m < modes; ++m) null_dimension += eig.eigenvalues()[m] <= soft;
  auto add = [&](Mode v) {
    for (const Mode& b : basis) v -= b.dot(v) * b;
    if (basis.size() >= null_dimension || v.norm() < 1e-3) return false;
    basis.push_back(v.normalized());
    return true;
  };
  std::vector<std::string> free;
  for (int a = 0; a < dim; ++a)
    if (normal(a, a) <= soft && add(Mode::Unit(a))) free.push_back(std::string("translate along ") + "xyz"[a]);
  for (int m = 0; m < modes; ++m) {
    if (eig.eigenvalues()[m] > soft) continue;
    Mode v = eig.eigenvectors().col(m);
    if (!add(v)) continue;
    v = basis.back();
    Eigen::Vector3d t = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    t.head<dim>() = v.template head<dim>();
    if constexpr (dim == 2) w[2] = v[2];
    else w = v.template tail<3>();
    if (w.norm() < 1e-6) {
      free.push_back("translate along " + direction_name(t.normalized(), dim));
      continue;
    }
    // The axis: the points p with t + w x (p - c) parallel to w, i.e. p - c = w x t / |w|^2
    // (in units of size).
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    p.head<dim>() = c;
    p += size * w.cross(t) / w.squaredNorm();
    if constexpr (dim == 2) free.push_back("rotate about the point " + format_vector(p, 2));
    else free.push_back("rotate about the axis along " + direction_name(w.normalized(), 3) + " through " + format_vector(p, 3));
  }
  return free;
}

template std::vector<std::string> free_rigid_motions<2>(std::span<const Vec<2>>, std::span<const std::uint8_t>,
                                                        std::span<const Index>);
template std::vector<std::string> free_rigid_motions<3>(std::span<const Vec<3>>, std::span<const std::uint8_t>,
                                                        std::span<const Index>);

}  // namespace ryushi::structure
