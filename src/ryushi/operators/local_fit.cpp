#include "ryushi/operators/local_fit.hpp"

#include <Eigen/Dense>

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

namespace {

constexpr int fit_terms(int dim, int order) {
  return dim + dim * (dim + 1) / 2 + (order >= 3 ? dim * (dim + 1) * (dim + 2) / 6 : 0);
}

/// Monomials dx^alpha / length^(|alpha| - 1) of degree 1 .. order, degree by degree (within a
/// degree in lexicographic order of the non-decreasing index tuples a <= b <= c).
template <int dim, int order>
Eigen::Matrix<Real, fit_terms(dim, order), 1> fit_basis(const Vec<dim>& d, Real length) {
  Eigen::Matrix<Real, fit_terms(dim, order), 1> p;
  int c = 0;
  for (int a = 0; a < dim; ++a) p[c++] = d[a];
  for (int a = 0; a < dim; ++a)
    for (int b = a; b < dim; ++b) p[c++] = d[a] * d[b] / length;
  if constexpr (order >= 3)
    for (int a = 0; a < dim; ++a)
      for (int b = a; b < dim; ++b)
        for (int e = b; e < dim; ++e) p[c++] = d[a] * d[b] * d[e] / (length * length);
  return p;
}

/// The fit with fixed-size (stack) matrices: 5 x 5 ... 19 x 19.
template <int dim, int order>
bool fit_weights(std::span<const Vec<dim>> dx, std::span<const Real> w, Real length, LocalFitWeights<dim>& out) {
  constexpr int nb = fit_terms(dim, order);
  using Moment = Eigen::Matrix<Real, nb, nb>;
  // The coefficient c of dx_a^2 / length is H_aa length / 2.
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
      const auto p = fit_basis<dim, order>(dx[k], length);
      m.noalias() += w[k] / dx[k].squaredNorm() * p * p.transpose();
    }
  Eigen::FullPivLU<Moment> lu(m);
  if (lu.rank() < nb) return false;
  const Moment inv = lu.inverse();
  for (std::size_t k = 0; k < dx.size(); ++k) {
    if (!(w[k] > 0)) continue;
    const Eigen::Matrix<Real, nb, 1> c = inv * (w[k] / dx[k].squaredNorm() * fit_basis<dim, order>(dx[k], length));
    out.gradient[k] = c.template head<dim>();
    Real lap = 0;
    for (int a = 0; a < dim; ++a) lap += 2 * c[square[a]] / length;
    out.laplacian[k] = lap;
  }
  return true;
}

}  // namespace

int polynomial_fit_terms(int dim, int order) { return fit_terms(dim, order); }

template <int dim>
bool polynomial_fit_weights(std::span<const Vec<dim>> dx, std::span<const Real> w, Real length, int order,
                            LocalFitWeights<dim>& out) {
  return order >= 3 ? fit_weights<dim, 3>(dx, w, length, out) : fit_weights<dim, 2>(dx, w, length, out);
}

template <int dim>
bool quadratic_fit_weights(std::span<const Vec<dim>> dx, std::span<const Real> w, Real length,
                           LocalFitWeights<dim>& out) {
  return polynomial_fit_weights<dim>(dx, w, length, 2, out);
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
template bool polynomial_fit_weights<2>(std::span<const Vec<2>>, std::span<const Real>, Real, int,
                                           LocalFitWeights<2>&);
template bool polynomial_fit_weights<3>(std::span<const Vec<3>>, std::span<const Real>, Real, int,
                                           LocalFitWeights<3>&);
template bool quadratic_fit_weights<2>(std::span<const Vec<2>>, std::span<const Real>, Real, LocalFitWeights<2>&);
template bool quadratic_fit_weights<3>(std::span<const Vec<3>>, std::span<const Real>, Real, LocalFitWeights<3>&);
template Vec<2> first_moment<2>(std::span<const Vec<2>>, std::span<const Real>);
template Vec<3> first_moment<3>(std::span<const Vec<3>>, std::span<const Real>);

}  // namespace ryushi::operators
