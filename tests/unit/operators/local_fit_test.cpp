// Least-squares fit weights (operators/local_fit.hpp): exact derivatives of quadratic (and, with
// the cubic fit, cubic) fields at truncated neighbourhoods (a face, an edge, a corner of a lattice block), equality with the MPS
// gradient on a full lattice neighbourhood, the first moment, singular neighbourhoods.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/kernels/weight.hpp"
#include "ryushi/operators/local_fit.hpp"

namespace ryushi::operators {
namespace {

/// Bonds of the lattice point at the origin within re, keeping lattice points with
/// keep(offset) (l0 = 1).
template <int dim, class Keep>
void lattice_bonds(Real re, Keep keep, std::vector<Vec<dim>>& dx, std::vector<Real>& w) {
  const int k = static_cast<int>(std::ceil(re));
  for (int a = -k; a <= k; ++a)
    for (int b = -k; b <= k; ++b)
      for (int c = (dim == 3 ? -k : 0); c <= (dim == 3 ? k : 0); ++c) {
        Vec<dim> d;
        d[0] = a;
        d[1] = b;
        if constexpr (dim == 3) d[2] = c;
        const Real r = d.norm();
        if (r == 0 || r >= re || !keep(d)) continue;
        dx.push_back(d);
        w.push_back(kernels::weight(r, re));
      }
}

/// truncation 0: full; 1: half space x >= 0 (a face); 2: x, y >= 0 (an edge or 2D corner);
/// 3: all >= 0 (a 3D corner).
template <int dim>
void truncated_lattice_bonds(Real re, int truncation, std::vector<Vec<dim>>& dx, std::vector<Real>& w) {
  lattice_bonds<dim>(re, [&](const Vec<dim>& d) {
    for (int a = 0; a < std::min(truncation, dim); ++a)
      if (d[a] < 0) return false;
    return true;
  }, dx, w);
}

/// phi = g0.x + 1/2 x^T H x (phi(0) = 0): gradient g0, Laplacian tr H at the origin.
template <int dim>
void expect_quadratic_exact(Real re, int truncation) {
  std::vector<Vec<dim>> dx;
  std::vector<Real> w;
  truncated_lattice_bonds<dim>(re, truncation, dx, w);
  Vec<dim> g0;
  Eigen::Matrix<Real, dim, dim> H;
  for (int a = 0; a < dim; ++a) {
    g0[a] = 0.3 - 0.7 * a;
    for (int b = 0; b < dim; ++b) H(a, b) = 0.2 + 0.1 * (a + b) + (a == b ? 0.5 * a : 0.0);
  }
  LocalFitWeights<dim> fit;
  ASSERT_TRUE(quadratic_fit_weights<dim>(dx, w, re, fit)) << "re " << re << " truncation " << truncation;
  Vec<dim> g = Vec<dim>::Zero();
  Real lap = 0;
  for (std::size_t k = 0; k < dx.size(); ++k) {
    const Real phi = g0.dot(dx[k]) + 0.5 * dx[k].dot(H * dx[k]);
    g += phi * fit.gradient[k];
    lap += phi * fit.laplacian[k];
  }
  EXPECT_LT((g - g0).norm(), 1e-12) << "re " << re << " truncation " << truncation;
  EXPECT_NEAR(lap, H.trace(), 1e-11) << "re " << re << " truncation " << truncation;
  // The linear fit is not exact for the quadratic part at a truncated neighbourhood.
  if (truncation > 0) {
    ASSERT_TRUE(linear_fit_weights<dim>(dx, w, fit));
    Vec<dim> gl = Vec<dim>::Zero();
    for (std::size_t k = 0; k < dx.size(); ++k) gl += (g0.dot(dx[k]) + 0.5 * dx[k].dot(H * dx[k])) * fit.gradient[k];
    EXPECT_GT((gl - g0).norm(), 1e-3);
  }
}

TEST(LocalFit, QuadraticFitExactAtTruncatedNeighbourhoods2D) {
  for (Real re : {2.1, 3.0, 4.0})
    for (int t : {0, 1, 2}) expect_quadratic_exact<2>(re, t);
}

TEST(LocalFit, QuadraticFitExactAtTruncatedNeighbourhoods3D) {
  for (Real re : {2.1, 3.1})
    for (int t : {0, 1, 2, 3}) expect_quadratic_exact<3>(re, t);
}

/// phi = a cubic with phi(0) = 0: the cubic fit gives its gradient and Laplacian exactly at the
/// face, edge and corner neighbourhoods that determine a cubic (re = 4.0 l0 in 2D, 3.1 in 3D),
/// the quadratic fit does not; at re = 3.0 l0 a face's bonds lie on three lattice lines and the
/// cubic fit is reported singular.
template <int dim>
void expect_cubic_exact(Real re, int truncation) {
  std::vector<Vec<dim>> dx;
  std::vector<Real> w;
  truncated_lattice_bonds<dim>(re, truncation, dx, w);
  Vec<dim> g0;
  for (int a = 0; a < dim; ++a) g0[a] = 0.3 - 0.7 * a;
  auto phi = [&](const Vec<dim>& x) {
    Real p = g0.dot(x) + 0.2 * x[0] * x[1] + 0.15 * x[1] * x[1];
    p += 0.05 * x[0] * x[0] * x[0] - 0.04 * x[0] * x[1] * x[1] + 0.03 * x[1] * x[1] * x[1];
    if constexpr (dim == 3) p += 0.1 * x[2] * x[2] + 0.02 * x[0] * x[1] * x[2] - 0.05 * x[2] * x[2] * x[2];
    return p;
  };
  const Real lap0 = 0.3 + (dim == 3 ? 0.2 : 0.0);  // the cubic terms vanish at the origin
  for (const int order : {3, 2}) {
    LocalFitWeights<dim> fit;
    ASSERT_TRUE(polynomial_fit_weights<dim>(dx, w, re, order, fit)) << "re " << re << " truncation " << truncation;
    Vec<dim> g = Vec<dim>::Zero();
    Real lap = 0;
    for (std::size_t k = 0; k < dx.size(); ++k) {
      g += phi(dx[k]) * fit.gradient[k];
      lap += phi(dx[k]) * fit.laplacian[k];
    }
    if (order == 3) {
      EXPECT_LT((g - g0).norm(), 1e-11) << "re " << re << " truncation " << truncation;
      EXPECT_NEAR(lap, lap0, 1e-10) << "re " << re << " truncation " << truncation;
    } else if (truncation > 0) {
      EXPECT_GT((g - g0).norm() + std::abs(lap - lap0), 1e-3) << "re " << re << " truncation " << truncation;
    }
  }
}

TEST(LocalFit, CubicFitExactAtTruncatedNeighbourhoods) {
  for (int t : {0, 1, 2}) expect_cubic_exact<2>(4.0, t);
  for (int t : {0, 1, 2, 3}) expect_cubic_exact<3>(3.1, t);
  std::vector<Vec<2>> dx;
  std::vector<Real> w;
  lattice_bonds<2>(3.0, [](const Vec<2>& d) { return d[1] >= 0; }, dx, w);
  LocalFitWeights<2> fit;
  EXPECT_EQ(dx.size(), 14u);
  EXPECT_FALSE(polynomial_fit_weights<2>(dx, w, 3.0, 3, fit));
  EXPECT_TRUE(polynomial_fit_weights<2>(dx, w, 3.0, 2, fit));
  EXPECT_EQ(polynomial_fit_terms(2, 3), 9);
  EXPECT_EQ(polynomial_fit_terms(3, 3), 19);
}

/// On a full lattice neighbourhood both fits give the MPS gradient weights d/n0 w dx/r^2, and
/// the first moment vanishes; at a face it points into the body.
template <int dim>
void expect_mps_on_lattice(Real re) {
  std::vector<Vec<dim>> dx;
  std::vector<Real> w;
  lattice_bonds<dim>(re, [](const Vec<dim>&) { return true; }, dx, w);
  const Real n0 = kernels::lattice_constants<dim>(re, 1.0).n0;
  LocalFitWeights<dim> q, l;
  ASSERT_TRUE(quadratic_fit_weights<dim>(dx, w, re, q));
  ASSERT_TRUE(linear_fit_weights<dim>(dx, w, l));
  for (std::size_t k = 0; k < dx.size(); ++k) {
    const Vec<dim> mps = Real(dim) / n0 * w[k] / dx[k].squaredNorm() * dx[k];
    EXPECT_LT((q.gradient[k] - mps).norm(), 1e-13);
    EXPECT_LT((l.gradient[k] - mps).norm(), 1e-13);
  }
  EXPECT_LT(first_moment<dim>(dx, w).norm(), 1e-13);
  std::vector<Vec<dim>> hx;
  std::vector<Real> hw;
  lattice_bonds<dim>(re, [](const Vec<dim>& d) { return d[0] >= 0; }, hx, hw);
  const Vec<dim> m = first_moment<dim>(hx, hw);
  EXPECT_GT(m[0], 0.1);
  EXPECT_LT(m.template tail<dim - 1>().norm(), 1e-13);
}

TEST(LocalFit, EqualsMpsGradientOnTheLattice) {
  for (Real re : {2.1, 3.0, 4.0}) expect_mps_on_lattice<2>(re);
  expect_mps_on_lattice<3>(2.1);
}

TEST(LocalFit, SingularNeighbourhoodsAreReported) {
  // Collinear bonds: neither fit exists in 2D.
  std::vector<Vec<2>> dx = {Vec<2>(1, 0), Vec<2>(2, 0), Vec<2>(-1, 0)};
  std::vector<Real> w = {1.0, 0.5, 1.0};
  LocalFitWeights<2> fit;
  EXPECT_FALSE(linear_fit_weights<2>(dx, w, fit));
  EXPECT_FALSE(quadratic_fit_weights<2>(dx, w, 3.0, fit));
  // Three bonds span 2D (linear fit) but not the 5 quadratic coefficients.
  dx = {Vec<2>(1, 0), Vec<2>(0, 1), Vec<2>(1, 1)};
  EXPECT_TRUE(linear_fit_weights<2>(dx, w, fit));
  EXPECT_FALSE(quadratic_fit_weights<2>(dx, w, 3.0, fit));
  // Zero-weight bonds do not count.
  dx = {Vec<2>(1, 0), Vec<2>(0, 1)};
  w = {1.0, 0.0};
  EXPECT_FALSE(linear_fit_weights<2>(dx, w, fit));
}

}  // namespace
}  // namespace ryushi::operators
