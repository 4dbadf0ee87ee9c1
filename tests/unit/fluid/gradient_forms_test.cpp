// The "corrected", "symmetric", "symmetric_corrected" and "symmetric_relative" pressure gradients and the particle
// shifting against exact answers.
#include <cmath>

#include <gtest/gtest.h>

#include "unit/fluid/fluid_test_support.hpp"
#include "unit/fluid/water_tank_case.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/fluid/fluid_params.hpp"
#include "ryushi/fluid/free_surface.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"
#include "ryushi/fluid/pressure_gradient.hpp"
#include "ryushi/fluid/shifting.hpp"
#include "ryushi/operators/number_density.hpp"

namespace ryushi::fluid {
namespace {

void linear_pressure(scheme::Context<2>& ctx) {
  const auto& x = ctx.particles.get<field::Position>();
  auto& p = ctx.particles.get<field::Pressure>();
  for (Index i = 0; i < ctx.particles.local_count(); ++i) p[i] = 1000 + 2000 * x[i].x() - 5000 * x[i].y();
}

TEST(PressureGradient, CorrectedFormIsExactForALinearPressureAtTheSurface) {
  // The top-row particle has neighbours below only: the minimum form is off, the corrected
  // one exact.
  auto ctx = test::lattice_context(12, 12, 0.01);
  linear_pressure(ctx);
  const Index top = 11 * 12 + 6;
  const Vec<2> g = corrected_pressure_gradient_at<2>(ctx, top);
  EXPECT_NEAR(g.x(), 2000, 1e-8);
  EXPECT_NEAR(g.y(), -5000, 1e-8);
  EXPECT_GT((pressure_gradient_at<2>(ctx, top) - Vec<2>(2000, -5000)).norm(), 100);
}

TEST(PressureGradient, SymmetricFormIsExactForALinearPressureInsideTheLattice) {
  auto ctx = test::lattice_context(12, 12, 0.01);
  linear_pressure(ctx);
  const Vec<2> g = symmetric_pressure_gradient_at<2>(ctx, 6 * 12 + 6);
  EXPECT_NEAR(g.x(), 2000, 1e-8);
  EXPECT_NEAR(g.y(), -5000, 1e-8);
}

TEST(PressureGradient, SymmetricFormSeesNoForceFromAUniformPressureNextToTheWall) {
  // Bottom fluid row: the wall row l0 below has its own pressure, the dummy row 2 l0 below
  // (within re = 2.1 l0) takes P_i. A uniform pressure then pushes nowhere; were the dummies
  // left out, the missing half-moment would push the row down by 2 P d/n0 sum f.
  auto ctx = test::lattice_context(12, 8, 0.01, 1, 2);
  auto& p = ctx.particles.get<field::Pressure>();
  const auto& kind = ctx.particles.get<field::ParticleKind>();
  for (Index k = 0; k < ctx.particles.local_count(); ++k) p[k] = carries_pressure(ctx.particles, k) ? 500 : 0;
  const Index bottom = 3 * 12 + 6;  // rows: 2 dummy, 1 wall, then fluid
  ASSERT_EQ(kind[bottom], Kind::fluid);
  EXPECT_LT(symmetric_pressure_gradient_at<2>(ctx, bottom).norm(), 1e-9);
  // the same particle on a free surface (top row, nothing above): pushed down by its own P
  const Index top = 10 * 12 + 6;
  EXPECT_LT(symmetric_pressure_gradient_at<2>(ctx, top).y(), -1000);
}

TEST(PressureGradient, SymmetricFormConservesMomentumBetweenFluidParticles) {
  // Displaced lattice, arbitrary pressures: the pair forces cancel, sum_i <grad P>_i = 0.
  auto ctx = test::lattice_context(9, 7, 0.01);
  auto& x = ctx.particles.get<field::Position>();
  auto& p = ctx.particles.get<field::Pressure>();
  Real scale = 0;
  for (Index k = 0; k < ctx.particles.local_count(); ++k) {
    x[k] += 0.002 * Vec<2>(std::sin(7.0 * k), std::cos(3.0 * k));
    p[k] = 300 + 200 * std::sin(1.3 * k);
  }
  ctx.update_neighbors();
  Vec<2> total = Vec<2>::Zero();
  for (Index k = 0; k < ctx.particles.local_count(); ++k) {
    const Vec<2> g = symmetric_pressure_gradient_at<2>(ctx, k);
    total += g;
    scale += g.norm();
  }
  EXPECT_GT(scale, 1e4);
  EXPECT_LT(total.norm(), 1e-12 * scale);
  // the minimum form does not conserve it
  Vec<2> total_minimum = Vec<2>::Zero();
  for (Index k = 0; k < ctx.particles.local_count(); ++k) total_minimum += pressure_gradient_at<2>(ctx, k);
  EXPECT_GT(total_minimum.norm(), 1e-3 * scale);
}

TEST(PressureGradient, SymmetricCorrectedFormIsExactForALinearPressureOnAShearedLattice) {
  // Simple shear x += gamma y: every interior moment matrix becomes M = n0/d (I + c eps), so the
  // uncorrected symmetric sum is d/n0 M grad P, off by O(gamma |grad P|); the mean-moment
  // correction removes it exactly (all M_j of the neighbourhood alike).
  auto ctx = test::lattice_context(20, 20, 0.01);
  auto& x = ctx.particles.get<field::Position>();
  for (Index k = 0; k < ctx.particles.local_count(); ++k) x[k].x() += 0.05 * x[k].y();
  ctx.update_neighbors();
  linear_pressure(ctx);
  const Vec<2> exact(2000, -5000);
  const Index centre = 10 * 20 + 10;
  const Vec<2> corrected = symmetric_corrected_pressure_gradient_at<2>(ctx, centre, mean_moment_matrices<2>(ctx)[centre]);
  EXPECT_LT((corrected - exact).norm(), 1e-9 * exact.norm());
  const Vec<2> symmetric = symmetric_pressure_gradient_at<2>(ctx, centre);
  const Real scale = 2 / ctx.gradient.lattice.n0;
  EXPECT_LT((symmetric - scale * moment_matrix_at<2>(ctx, centre) * exact).norm(), 1e-9 * exact.norm());
  EXPECT_GT((symmetric - exact).norm(), 0.005 * exact.norm());
}

TEST(PressureGradient, SymmetricCorrectedFormEqualsTheSymmetricOneOnTheLattice) {
  // Interior of the undisturbed lattice: Mbar = M = n0/d I, any pressure field.
  auto ctx = test::lattice_context(20, 20, 0.01);
  auto& p = ctx.particles.get<field::Pressure>();
  for (Index k = 0; k < ctx.particles.local_count(); ++k) p[k] = 300 + 200 * std::sin(1.3 * k);
  const auto mean = mean_moment_matrices<2>(ctx);
  for (const Index i : {8 * 20 + 8, 10 * 20 + 11, 11 * 20 + 9}) {
    const Vec<2> symmetric = symmetric_pressure_gradient_at<2>(ctx, i);
    EXPECT_LT((symmetric_corrected_pressure_gradient_at<2>(ctx, i, mean[i]) - symmetric).norm(), 1e-10 * symmetric.norm()) << i;
  }
}

void uniform_pressure(scheme::Context<2>& ctx, Real value) {
  auto& p = ctx.particles.get<field::Pressure>();
  for (Index k = 0; k < ctx.particles.local_count(); ++k) p[k] = value;
}

TEST(PressureGradient, SymmetricRelativeFormDropsTheSmoothPushAndKeepsTheLocalOne) {
  // Under a uniform pressure only the 2 P_i term acts: symmetric_corrected pushes by
  // d/n0 2 P F_i, symmetric_relative by d/n0 2 P (F_i - Fbar_i).
  const Index centre = 10 * 20 + 10;
  auto push = [&](scheme::Context<2>& ctx, bool relative) {
    const auto mean_moment = mean_moment_matrices<2>(ctx)[centre];
    const Vec<2> mean_zeroth = relative ? mean_zeroth_moments<2>(ctx)[centre] : Vec<2>::Zero();
    return symmetric_corrected_pressure_gradient_at<2>(ctx, centre, mean_moment, mean_zeroth);
  };
  // 1. A smooth, non-affine compression x += c (x - x_c)^2 (strain 0 at the centre, up to 0.1
  //    at the edges): F varies smoothly, so F_i is its own mean to first order.
  {
    auto ctx = test::lattice_context(20, 20, 0.01);
    auto& x = ctx.particles.get<field::Position>();
    const Real xc = x[centre].x();
    for (Index k = 0; k < ctx.particles.local_count(); ++k) x[k].x() += 0.5 * (x[k].x() - xc) * (x[k].x() - xc);
    ctx.update_neighbors();
    uniform_pressure(ctx, 500);
    const Vec<2> smooth = push(ctx, false);
    EXPECT_GT(smooth.norm(), 1.0);  // Pa/m: the symmetric forms push here
    EXPECT_LT(push(ctx, true).norm(), 0.05 * smooth.norm());
    EXPECT_NEAR(zeroth_moment_at<2>(ctx, centre).x() * 2 * 500 * 2 / ctx.gradient.lattice.n0, smooth.x(), 1e-9 * smooth.norm());
  }
  // 2. The centre particle displaced alone by 0.1 l0: its neighbours' F_j change by minus its
  //    own change in sum (f_ji = -f_ij), so Fbar_i stays and the push toward the middle of the
  //    neighbours is kept.
  {
    auto ctx = test::lattice_context(20, 20, 0.01);
    ctx.particles.get<field::Position>()[centre] += Vec<2>(0.001, 0.0004);
    ctx.update_neighbors();
    uniform_pressure(ctx, 500);
    const Vec<2> local = push(ctx, false);
    EXPECT_GT(local.norm(), 100.0);
    EXPECT_GT(local.x(), 0);  // the acceleration -grad P / rho points back toward the lattice site
    EXPECT_LT((push(ctx, true) - local).norm(), 0.05 * local.norm());
  }
}

TEST(PressureGradient, CaseKeyChoosesTheFormAndRejectsOthersByName) {
  ryushi::test::WaterTank t;
  t.tables = "[mps_fluid]\npressure_gradient = \"symmetric\"\n";
  EXPECT_EQ(fluid_params<2>(cases::parse_case(ryushi::test::water_tank_case(t), "sym.toml", {})).pressure_gradient, PressureGradientForm::symmetric);
  t.tables = "[mps_fluid]\npressure_gradient = \"symmetric_corrected\"\n";
  EXPECT_EQ(fluid_params<2>(cases::parse_case(ryushi::test::water_tank_case(t), "symc.toml", {})).pressure_gradient, PressureGradientForm::symmetric_corrected);
  t.tables = "[mps_fluid]\npressure_gradient = \"symmetric_relative\"\n";
  EXPECT_EQ(fluid_params<2>(cases::parse_case(ryushi::test::water_tank_case(t), "symr.toml", {})).pressure_gradient, PressureGradientForm::symmetric_relative);
  t.tables.clear();
  EXPECT_EQ(fluid_params<2>(cases::parse_case(ryushi::test::water_tank_case(t), "default.toml", {})).pressure_gradient, PressureGradientForm::symmetric_corrected);
  t.tables = "[mps_fluid]\npressure_gradient = \"corrected\"\n";  // diagnostics only: not a case value
  try {
    cases::parse_case(ryushi::test::water_tank_case(t), "bad.toml", {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.toml"), std::string::npos) << what;
    EXPECT_NE(what.find("pressure_gradient"), std::string::npos) << what;
  }
}

TEST(Shifting, LatticeStaysSurfaceShiftsAlongAndDisplacedParticleReturns) {
  auto ctx = test::lattice_context(12, 12, 0.01);
  auto& x = ctx.particles.get<field::Position>();
  auto& nd = ctx.particles.get<field::NumberDensity>();
  auto params = test::water();
  params.shifting = 0.01;
  auto mark = [&] {
    ctx.update_neighbors();
    operators::number_density<2>(ctx.positions(), ctx.neighbors, ctx.number_density.re, std::span<Real>(nd.data(), nd.size()));
    mark_free_surface<2>(ctx.particles, FreeSurfaceParams{ctx.number_density.lattice.n0, 0.97}, ctx.neighbors,
                         ctx.number_density.re);
  };
  // An interior particle of the lattice has grad C = 0: it does not move.
  const Index i = 6 * 12 + 6;
  EXPECT_LT(concentration_gradient_at<2>(ctx, i).norm(), 1e-9);
  // Displace it by 0.1 l0 to the right: grad C points right (closer to the right neighbour),
  // the shift pulls it back by -a l0^2 grad C, less than the displacement.
  x[i].x() += 0.001;
  // Top-row corner particle: only the component along the surface survives.
  const Index corner = 11 * 12 + 0;
  mark();
  const Vec<2> expected = -0.01 * 1e-4 * concentration_gradient_at<2>(ctx, i);
  const Vec<2> g_corner = concentration_gradient_at<2>(ctx, corner);
  const auto x_before = x;
  EXPECT_GT(shift_particles<2>(ctx, params), 0);
  EXPECT_NEAR((x[i] - x_before[i] - expected).norm(), 0, 1e-15);
  EXPECT_LT(x[i].x() - x_before[i].x(), 0);
  EXPECT_GT(x[i].x() - x_before[i].x(), -0.001);
  EXPECT_NEAR((x[corner] - x_before[corner]).dot(g_corner), 0, 1e-15);
  // A deep interior particle far from i stays where it was (to round-off).
  const Index far = 3 * 12 + 3;
  EXPECT_LT((x[far] - x_before[far]).norm(), 1e-15);
}

}  // namespace
}  // namespace ryushi::fluid
