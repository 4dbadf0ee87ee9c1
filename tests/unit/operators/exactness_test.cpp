// The MPS operators at interior lattice particles are exact (to round-off) for the fields they
// are built for: linear fields (gradient, divergence, rotation) and quadratic ones (Laplacians).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "ryushi/operators/divergence.hpp"
#include "ryushi/operators/gradient.hpp"
#include "ryushi/operators/laplacian.hpp"
#include "ryushi/operators/number_density.hpp"
#include "ryushi/operators/rotation.hpp"
#include "test_lattice.hpp"

namespace ryushi::operators {
namespace {

using test::RadiusSpacing;
constexpr Real rel = 1e-10;

template <int dim>
using Mat = Eigen::Matrix<Real, dim, dim>;

template <int dim>
Vec<dim> some_vector() {
  Vec<dim> g;
  if constexpr (dim == 2)
    g << 0.7, -1.3;
  else
    g << 0.7, -1.3, 0.45;
  return g;
}

template <int dim>
Mat<dim> some_matrix() {  // general: not symmetric, not traceless
  Mat<dim> a;
  if constexpr (dim == 2)
    a << 1.2, 0.5, -0.8, -0.3;
  else
    a << 1.2, 0.5, -0.4, -0.8, -0.3, 0.9, 0.2, 0.6, 0.75;
  return a;
}

/// phi = c + g.x + x^T B x / 2 with B = sym(A): grad = g + B x, lap = trace B.
template <int dim>
Real quadratic(const Vec<dim>& x, Real scale) {
  const Mat<dim> a = some_matrix<dim>();
  const Mat<dim> b = (a + a.transpose()) / 2;
  return scale * (0.4 + some_vector<dim>().dot(x) + 0.5 * x.dot(b * x));
}
template <int dim>
Real quadratic_laplacian(Real scale) {
  return scale * some_matrix<dim>().trace();
}

class Exactness : public testing::TestWithParam<RadiusSpacing> {};

template <int dim>
void check_number_density(RadiusSpacing p) {
  const auto s = test::make_setup<dim>(p.re_over_l0, p.l0);
  std::vector<Real> n(s.lat.x.size());
  number_density<dim>(s.lat.x, s.nl, s.re, n);
  for (const Index i : s.lat.interior) {
    EXPECT_NEAR(n[i], s.c.n0, rel * s.c.n0) << "particle " << i;
    // Count only pairs clearly inside re: with re = 3 l0 lattice points lie on the shell r = re,
    // where round-off decides the strict test (their weight is ~1e-16 either way).
    int inside = 0;
    for (const Index j : s.nl.of(i))
      inside += (s.lat.x[j] - s.lat.x[i]).norm() < s.re * (1 - 1e-12);
    EXPECT_EQ(inside, s.c.neighbours) << "particle " << i;
  }
}
TEST_P(Exactness, NumberDensityIsN0AtInteriorParticles) {
  check_number_density<2>(GetParam());
  check_number_density<3>(GetParam());
}

template <int dim>
void check_gradient(RadiusSpacing p) {
  const auto s = test::make_setup<dim>(p.re_over_l0, p.l0);
  const auto np = s.lat.x.size();
  std::vector<Real> linear(np), quad(np);
  for (std::size_t i = 0; i < np; ++i) {
    linear[i] = 0.4 + some_vector<dim>().dot(s.lat.x[i]);
    quad[i] = quadratic<dim>(s.lat.x[i], 1.0);
  }
  const Mat<dim> b = (some_matrix<dim>() + some_matrix<dim>().transpose()) / 2;
  std::vector<Vec<dim>> g(np), g_min(np), g_quad(np);
  gradient<dim>(s.lat.x, linear, s.nl, s.re, s.c.n0, g);
  gradient_min<dim>(s.lat.x, linear, s.nl, s.re, s.c.n0, g_min);
  gradient<dim>(s.lat.x, quad, s.nl, s.re, s.c.n0, g_quad);
  const Vec<dim> exact = some_vector<dim>();
  for (const Index i : s.lat.interior) {
    EXPECT_LE((g[i] - exact).norm(), rel * exact.norm()) << "particle " << i;
    EXPECT_LE((g_min[i] - exact).norm(), rel * exact.norm()) << "particle " << i;
    const Vec<dim> exact_quad = exact + b * s.lat.x[i];
    EXPECT_LE((g_quad[i] - exact_quad).norm(), rel * exact_quad.norm()) << "particle " << i;
  }
}
TEST_P(Exactness, GradientOfLinearAndQuadraticFields) {
  check_gradient<2>(GetParam());
  check_gradient<3>(GetParam());
}

template <int dim>
void check_laplacians(RadiusSpacing p) {
  const auto s = test::make_setup<dim>(p.re_over_l0, p.l0);
  const auto np = s.lat.x.size();
  std::vector<Real> phi(np);
  std::vector<Vec<dim>> u(np);
  Vec<dim> lap_u;  // component a: (a + 1) phi + a x_0^2 -> (a + 1) trace B + 2a
  for (int a = 0; a < dim; ++a) lap_u[a] = quadratic_laplacian<dim>(a + 1.0) + 2 * a;
  for (std::size_t i = 0; i < np; ++i) {
    phi[i] = quadratic<dim>(s.lat.x[i], 1.0);
    for (int a = 0; a < dim; ++a)
      u[i][a] = quadratic<dim>(s.lat.x[i], a + 1.0) + a * s.lat.x[i][0] * s.lat.x[i][0];
  }
  std::vector<Real> fluid(np), solid(np);
  std::vector<Vec<dim>> fluid_u(np), solid_u(np);
  laplacian<dim>(s.lat.x, phi, s.nl, s.re, s.c.n0, s.c.lambda0, fluid);
  laplacian<dim>(s.lat.x, u, s.nl, s.re, s.c.n0, s.c.lambda0, fluid_u);
  laplacian_solid<dim>(s.lat.x, phi, s.nl, s.re, s.c.n0, solid);
  laplacian_solid<dim>(s.lat.x, u, s.nl, s.re, s.c.n0, solid_u);
  const Real lap = quadratic_laplacian<dim>(1.0);
  // Round-off scale: the field values, not the (small) Laplacian, set the cancellation error.
  const Real scale = 10.0 * dim;
  for (const Index i : s.lat.interior) {
    EXPECT_NEAR(fluid[i], lap, rel * scale) << "particle " << i;
    EXPECT_NEAR(solid[i], lap, rel * scale) << "particle " << i;
    EXPECT_LE((fluid_u[i] - lap_u).norm(), rel * scale * lap_u.norm()) << "particle " << i;
    EXPECT_LE((solid_u[i] - lap_u).norm(), rel * scale * lap_u.norm()) << "particle " << i;
  }
}
TEST_P(Exactness, BothLaplaciansOfQuadraticFields) {
  check_laplacians<2>(GetParam());
  check_laplacians<3>(GetParam());
}

template <int dim>
void check_divergence_rotation(RadiusSpacing p) {
  const auto s = test::make_setup<dim>(p.re_over_l0, p.l0);
  const auto np = s.lat.x.size();
  const Mat<dim> a = some_matrix<dim>();
  const Vec<dim> b = some_vector<dim>();
  std::vector<Vec<dim>> u(np), rigid(np);
  // A rigid rotation: theta = 0.35 about z in 2D, omega = (0.2, -0.5, 0.35) in 3D.
  RotationValue<dim> spin;
  if constexpr (dim == 2)
    spin = 0.35;
  else
    spin = Vec<3>(0.2, -0.5, 0.35);
  for (std::size_t i = 0; i < np; ++i) {
    const Vec<dim>& x = s.lat.x[i];
    u[i] = a * x + b;
    if constexpr (dim == 2)
      rigid[i] = spin * Vec<2>(-x.y(), x.x()) + b;
    else
      rigid[i] = spin.cross(x) + b;
  }
  std::vector<Real> n(np), div(np), d_pair(np), d_rigid(np);
  std::vector<RotationValue<dim>> r(np), r_rigid(np);
  number_density<dim>(s.lat.x, s.nl, s.re, n);
  divergence<dim>(s.lat.x, u, s.nl, s.re, s.c.n0, div);
  pair_divergence<dim>(s.lat.x, u, s.nl, s.re, n, d_pair);
  pair_divergence<dim>(s.lat.x, rigid, s.nl, s.re, n, d_rigid);
  rotation<dim>(s.lat.x, u, s.nl, s.re, n, r);
  rotation<dim>(s.lat.x, rigid, s.nl, s.re, n, r_rigid);
  RotationValue<dim> curl;  // curl (A x)
  if constexpr (dim == 2)
    curl = a(1, 0) - a(0, 1);
  else
    curl = Vec<3>(a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
  const Real scale = a.norm();
  for (const Index i : s.lat.interior) {
    EXPECT_NEAR(div[i], a.trace(), rel * scale) << "particle " << i;
    EXPECT_NEAR(d_pair[i], a.trace(), rel * scale) << "particle " << i;
    EXPECT_NEAR(d_rigid[i], 0.0, rel * scale) << "particle " << i;
    if constexpr (dim == 2) {
      EXPECT_NEAR(r[i], curl, rel * scale) << "particle " << i;
      EXPECT_NEAR(r_rigid[i], 2 * spin, rel * scale) << "particle " << i;
    } else {
      EXPECT_LE((r[i] - curl).norm(), rel * scale) << "particle " << i;
      EXPECT_LE((r_rigid[i] - 2 * spin).norm(), rel * scale) << "particle " << i;
    }
  }
}
TEST_P(Exactness, DivergenceAndRotationOfLinearFields) {
  check_divergence_rotation<2>(GetParam());
  check_divergence_rotation<3>(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Lattice, Exactness, testing::ValuesIn(test::radius_spacings),
                         [](const testing::TestParamInfo<RadiusSpacing>& info) {
                           return "re" +
                                  std::to_string(static_cast<int>(info.param.re_over_l0 * 10)) +
                                  "_l0_" + std::to_string(static_cast<int>(info.param.l0 * 100));
                         });

}  // namespace
}  // namespace ryushi::operators
