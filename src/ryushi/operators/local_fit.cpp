#include "ryushi/operators/local_fit.hpp"

#include <Eigen/LU>

namespace ryushi::operators {

template <int dim>
bool linear_fit_weights(std::span<const Vec<dim>> dx, std::span<const Real> w, LocalFitWeights<dim>& out) {
  using Mat = Eigen::Matrix<Real, dim, dim>;
  out.gradient.assign(dx.size(), Vec<dim>::Zero());
  out.laplacian.clear();
  Mat m = Mat::Zero();
  for (std::size_t k = 0; k < dx.size(); ++k)
    if (w[k] > 0) m += w[k] / dx[k].squaredNorm() * dx[k] * dx[k].transpose();
  Eigen::FullPivLU<Mat> lu(m);
  if (lu.rank() < dim) return false;
  const Mat inv = lu.inverse();
  for (std::size_t k = 0; k < dx.size(); ++k)
    if (w[k] > 0) out.gradient[k] = inv * (w[k] / dx[k].squaredNorm() * dx[k]);
  return true;
}

template <int dim>
bool quadratic_fit_weights(std::span<const Vec<dim>> dx, std::span<const Real> w, Real length,
                           LocalFitWeights<dim>& out) {
  // Basis (dx_a, dx_a dx_b / length for a <= b); coefficient c of dx_a^2/length is H_aa length/2.
  constexpr int nb = dim + dim * (dim + 1) / 2;
  using Basis = Eigen::Matrix<Real, nb, 1>;
  using Moment = Eigen::Matrix<Real, nb, nb>;
  auto basis = [&](const Vec<dim>& d) {
    Basis p;
    int c = 0;
    for (int a = 0; a < dim; ++a) p[c++] = d[a];
    for (int a = 0; a < dim; ++a)
      for (int b = a; b < dim; ++b) p[c++] = d[a] * d[b] / length;
    return p;
  };
  // Positions of the squared terms dx_a^2 in the basis.
  int square[dim];
  for (int a = 0, c = dim; a < dim; ++a) {
    square[a] = c;
    c += dim - a;
  }
  out.gradient.assign(dx.size(), Vec<dim>::Zero());
  out.laplacian.assign(dx.size(), 0.0);
  Moment m = Moment::Zero();
  for (std::size_t k = 0; k < dx.size(); ++k)
    if (w[k] > 0) {
      const Basis p = basis(dx[k]);
      m += w[k] / dx[k].squaredNorm() * p * p.transpose();
    }
  Eigen::FullPivLU<Moment> lu(m);
  if (lu.rank() < nb) return false;
  const Moment inv = lu.inverse();
  for (std::size_t k = 0; k < dx.size(); ++k) {
    if (!(w[k] > 0)) continue;
    const Basis c = inv * (w[k] / dx[k].squaredNorm() * basis(dx[k]));
    out.gradient[k] = c.template head<dim>();
    Real lap = 0;
    for (int a = 0; a < dim; ++a) lap += 2 * c[square[a]] / length;
    out.laplacian[k] = lap;
  }
  return true;
}

template <int dim>
Vec<dim> first_moment(std::span<const Vec<dim>> dx, std::span<const Real> w) {
  Vec<dim> m = Vec<dim>::Zero();
  for (std::size_t k = 0; k < dx.size(); ++k)
    if (w[k] > 0) m += w[k] / dx[k].squaredNorm() * dx[k];
  return m;
}

template bool linear_fit_weights<2>(std::span<const Vec<2>>, std::span<const Real>, LocalFitWeights<2>&);
template bool linear_fit_weights<3>(std::span<const Vec<3>>, std::span<const Real>, LocalFitWeights<3>&);
template bool quadratic_fit_weights<2>(std::span<const Vec<2>>, std::span<const Real>, Real, LocalFitWeights<2>&);
template bool quadratic_fit_weights<3>(std::span<const Vec<3>>, std::span<const Real>, Real, LocalFitWeights<3>&);
template Vec<2> first_moment<2>(std::span<const Vec<2>>, std::span<const Real>);
template Vec<3> first_moment<3>(std::span<const Vec<3>>, std::span<const Real>);

}  // namespace ryushi::operators
