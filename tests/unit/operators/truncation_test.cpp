// Where the MPS operators are NOT exact, they must show it, by the amount the lattice sums
// predict: a cubic field's gradient and a quartic field's Laplacians at interior particles
// (O(l0^2) errors), and every operator at a free surface where half the neighbourhood is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ryushi/kernels/weight.hpp"
#include "ryushi/operators/gradient.hpp"
#include "ryushi/operators/laplacian.hpp"
#include "ryushi/operators/number_density.hpp"
#include "test_lattice.hpp"

namespace ryushi::operators {
namespace {

using test::RadiusSpacing;
constexpr Real rel = 1e-10;

class Truncation : public testing::TestWithParam<RadiusSpacing> {};

/// Brute-force lattice moments at particle i: sum dx0^4 w / r^2 and sum dx0^4 w.
template <int dim>
std::pair<Real, Real> fourth_moments(const test::LatticeSetup<dim>& s, Index i) {
  Real s4 = 0, t4 = 0;
  for (const Index j : s.nl.of(i)) {
    const Vec<dim> dx = s.lat.x[j] - s.lat.x[i];
    const Real w = kernels::weight(dx.norm(), s.re);
    s4 += std::pow(dx[0], 4) * w / dx.squaredNorm();
    t4 += std::pow(dx[0], 4) * w;
  }
  return {s4, t4};
}

template <int dim>
void check_interior_errors(RadiusSpacing p) {
  const auto s = test::make_setup<dim>(p.re_over_l0, p.l0);
  const auto np = s.lat.x.size();
  // Fields of the first coordinate about c (values stay O(1) on the lattice).
  const Real c = s.lat.x[np / 2][0];
  std::vector<Real> cubic(np), quartic(np), cubic_lap(np);
  for (std::size_t i = 0; i < np; ++i) {
    const Real y = s.lat.x[i][0] - c, z = s.lat.x[i][1];
    cubic[i] = y * y * y;
    quartic[i] = y * y * y * y;
    cubic_lap[i] = y * y * y + y * z * z;  // lap = 6y + 2y
  }
  std::vector<Vec<dim>> g(np);
  std::vector<Real> fluid(np), solid(np), fluid3(np), solid3(np);
  gradient<dim>(s.lat.x, cubic, s.nl, s.re, s.c.n0, g);
  laplacian<dim>(s.lat.x, quartic, s.nl, s.re, s.c.n0, s.c.lambda0, fluid);
  laplacian_solid<dim>(s.lat.x, quartic, s.nl, s.re, s.c.n0, solid);
  laplacian<dim>(s.lat.x, cubic_lap, s.nl, s.re, s.c.n0, s.c.lambda0, fluid3);
  laplacian_solid<dim>(s.lat.x, cubic_lap, s.nl, s.re, s.c.n0, solid3);
  const Real l02 = p.l0 * p.l0;
  for (const Index i : s.lat.interior) {
    const Real y = s.lat.x[i][0] - c;
    const auto [s4, t4] = fourth_moments(s, i);
    // Gradient of y^3: exact 3y^2 e0, error (d/n0) sum dx0^4 w/r^2 along e0.
    const Real grad_error = dim / s.c.n0 * s4;
    EXPECT_GT(grad_error, 0.5 * l02);
    EXPECT_NEAR(g[i][0] - 3 * y * y, grad_error, rel * grad_error) << "particle " << i;
    for (int a = 1; a < dim; ++a) EXPECT_NEAR(g[i][a], 0.0, rel * grad_error);
    // Laplacians of y^4: exact 12y^2; errors 2d/(lambda0 n0) sum dx0^4 w and 2d/n0 sum dx0^4 w/r^2.
    const Real fluid_error = 2 * dim / (s.c.lambda0 * s.c.n0) * t4;
    const Real solid_error = 2 * dim / s.c.n0 * s4;
    EXPECT_GT(fluid_error, 1.0 * l02);
    EXPECT_GT(solid_error, 1.0 * l02);
    EXPECT_NEAR(fluid[i] - 12 * y * y, fluid_error, rel * fluid_error) << "particle " << i;
    EXPECT_NEAR(solid[i] - 12 * y * y, solid_error, rel * solid_error) << "particle " << i;
    // Cubic fields are exact: the odd lattice moments vanish.
    EXPECT_NEAR(fluid3[i], 8 * y, rel * 10) << "particle " << i;
    EXPECT_NEAR(solid3[i], 8 * y, rel * 10) << "particle " << i;
  }
}
TEST_P(Truncation, CubicGradientAndQuarticLaplacianErrorsAreThePredictedOnes) {
  check_interior_errors<2>(GetParam());
  check_interior_errors<3>(GetParam());
}

/// A particle on the face x0 = min of the lattice, away from the other faces.
template <int dim>
Index surface_particle(const test::LatticeSetup<dim>& s) {
  for (Index i = 0; i < static_cast<Index>(s.lat.x.size()); ++i) {
    bool ok = s.lat.cell[i][0] == 0;
    for (int a = 1; a < dim; ++a) ok = ok && s.lat.cell[i][a] == s.n_side / 2;
    if (ok) return i;
  }
  return -1;
}

template <int dim>
void check_surface(RadiusSpacing p) {
  const auto s = test::make_setup<dim>(p.re_over_l0, p.l0);
  const auto np = s.lat.x.size();
  const Index i = surface_particle(s);
  ASSERT_GE(i, 0);
  // n at the surface: the half-space k0 > 0 and the plane k0 = 0 of the lattice offsets.
  Real in_plane = 0;
  for (const Index j : s.nl.of(i))
    if (s.lat.cell[j][0] == 0) in_plane += kernels::weight((s.lat.x[j] - s.lat.x[i]).norm(), s.re);
  std::vector<Real> n(np);
  number_density<dim>(s.lat.x, s.nl, s.re, n);
  EXPECT_LT(n[i], 0.75 * s.c.n0);
  EXPECT_NEAR(n[i], (s.c.n0 + in_plane) / 2, rel * s.c.n0);

  // phi = (x0 - x0_i)^2 has lap 2; with half the neighbours both Laplacians give exactly 1.
  // phi = g.x has gradient g; its normal component comes out halved.
  const Vec<dim> g = Vec<dim>::LinSpaced(0.7, -1.1);
  std::vector<Real> quad(np), linear(np);
  for (std::size_t j = 0; j < np; ++j) {
    const Real y = s.lat.x[j][0] - s.lat.x[i][0];
    quad[j] = y * y;
    linear[j] = g.dot(s.lat.x[j]);
  }
  std::vector<Real> fluid(np), solid(np);
  std::vector<Vec<dim>> grad(np), grad_min(np);
  laplacian<dim>(s.lat.x, quad, s.nl, s.re, s.c.n0, s.c.lambda0, fluid);
  laplacian_solid<dim>(s.lat.x, quad, s.nl, s.re, s.c.n0, solid);
  gradient<dim>(s.lat.x, linear, s.nl, s.re, s.c.n0, grad);
  gradient_min<dim>(s.lat.x, linear, s.nl, s.re, s.c.n0, grad_min);
  EXPECT_NEAR(fluid[i], 1.0, rel * 10);
  EXPECT_NEAR(solid[i], 1.0, rel * 10);
  EXPECT_NEAR(grad[i][0], g[0] / 2, rel * g.norm());
  // The minimum form adds (d/n0)(phi_i - P^_i) sum (x_j - x_i)/r^2 w: non-zero at a surface.
  const Real phi_min = neighbourhood_minimum(i, linear, s.nl.of(i));
  Vec<dim> first_moment = Vec<dim>::Zero();
  for (const Index j : s.nl.of(i)) {
    const Vec<dim> dx = s.lat.x[j] - s.lat.x[i];
    first_moment += kernels::weight(dx.norm(), s.re) / dx.squaredNorm() * dx;
  }
  const Vec<dim> shift = dim / s.c.n0 * (linear[i] - phi_min) * first_moment;
  EXPECT_GT(shift.norm(), 0.1 * g.norm());
  EXPECT_LE((grad_min[i] - grad[i] - shift).norm(), rel * g.norm());
}
TEST_P(Truncation, SurfaceParticlesSeeHalfANeighbourhood) {
  check_surface<2>(GetParam());
  check_surface<3>(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Lattice, Truncation, testing::ValuesIn(test::radius_spacings));

}  // namespace
}  // namespace ryushi::operators
