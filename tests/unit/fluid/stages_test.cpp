// Collision, pressure gradient, prediction and time step against exact answers.
#include <gtest/gtest.h>

#include <cmath>

#include "unit/fluid/fluid_test_support.hpp"
#include "ryushi/fluid/collision.hpp"
#include "ryushi/fluid/explicit_step.hpp"
#include "ryushi/fluid/pressure_gradient.hpp"
#include "ryushi/fluid/time_step.hpp"

namespace ryushi::fluid {
namespace {

TEST(Collision, PairKeepsMomentumAndReversesWithRestitution) {
  auto ctx = test::lattice_context(1, 2, 0.01);
  auto& x = ctx.particles.get<field::Position>();
  auto& u = ctx.particles.get<field::Velocity>();
  x[1] = x[0] + Vec<2>(0.003, 0.004);  // r = 0.5 l0 ... closer than 0.6 l0
  u[0] = Vec<2>(1.0, 0.5);
  u[1] = Vec<2>(-0.2, 0.1);
  ctx.update_neighbors();
  auto params = test::water();
  params.collision_distance = 0.6;
  params.restitution = 0.2;
  const Vec<2> n = (x[1] - x[0]).normalized();
  const Real vn = (u[0] - u[1]).dot(n);
  const Vec<2> momentum = u[0] + u[1];
  const Vec<2> x0 = x[0];
  const Vec<2> u0 = u[0];
  EXPECT_EQ(collide<2>(ctx, params, 1e-3), 2);
  EXPECT_NEAR((u[0] - u[1]).dot(n), -0.2 * vn, 1e-14);
  EXPECT_NEAR((u[0] + u[1] - momentum).norm(), 0.0, 1e-14);
  EXPECT_NEAR((x[0] - x0 - 1e-3 * (u[0] - u0)).norm(), 0.0, 1e-16);
  // Separating pairs and pairs beyond the distance do not collide.
  EXPECT_EQ(collide<2>(ctx, params, 1e-3), 0);
  params.collision_distance = 0.4;
  u[0] = Vec<2>(1, 1);
  EXPECT_EQ(collide<2>(ctx, params, 1e-3), 0);
}

TEST(Collision, WallIsImmovable) {
  auto ctx = test::lattice_context(1, 1, 0.01, 1);
  auto& x = ctx.particles.get<field::Position>();
  auto& u = ctx.particles.get<field::Velocity>();
  // particle 0 is the wall at y = -0.005, particle 1 the fluid: bring it within 0.3 l0.
  x[1] = x[0] + Vec<2>(0, 0.003);
  u[1] = Vec<2>(0.4, -1.0);
  ctx.update_neighbors();
  auto params = test::water();
  params.restitution = 0.5;
  EXPECT_EQ(collide<2>(ctx, params, 1e-3), 1);
  EXPECT_NEAR(u[1].y(), 0.5, 1e-14);
  EXPECT_NEAR(u[1].x(), 0.4, 1e-14);
  EXPECT_EQ(u[0], Vec<2>::Zero());
}

TEST(PressureGradient, MinimumFormIsExactForALinearPressure) {
  auto ctx = test::lattice_context(12, 12, 0.01);
  const auto& x = ctx.particles.get<field::Position>();
  auto& p = ctx.particles.get<field::Pressure>();
  for (Index i = 0; i < ctx.particles.local_count(); ++i) p[i] = 100 + 2000 * x[i].x() - 5000 * x[i].y();
  const Index i = 6 * 12 + 6;
  const Vec<2> g = pressure_gradient_at<2>(ctx, i);
  EXPECT_NEAR(g.x(), 2000, 1e-9);
  EXPECT_NEAR(g.y(), -5000, 1e-9);
  // The correction: u' = -dt/rho grad P, x moves by dt u'.
  const Vec<2> x_before = x[i];
  correct<2>(ctx, test::water(), 1e-3);
  const auto& u = ctx.particles.get<field::Velocity>();
  EXPECT_NEAR(u[i].x(), -1e-3 / 1000 * 2000, 1e-12);
  EXPECT_NEAR(u[i].y(), 1e-3 / 1000 * 5000, 1e-12);
  EXPECT_NEAR((x[i] - x_before - 1e-3 * u[i]).norm(), 0, 1e-16);
}

TEST(Prediction, ViscosityOfAQuadraticShearAndGravity) {
  // u = (y^2, 0): nu lap u = (2 nu, 0) exactly at an interior particle.
  auto ctx = test::lattice_context(14, 14, 0.01);
  const auto& x = ctx.particles.get<field::Position>();
  auto& u = ctx.particles.get<field::Velocity>();
  for (Index i = 0; i < ctx.particles.local_count(); ++i) u[i] = Vec<2>(x[i].y() * x[i].y(), 0);
  auto params = test::water();
  params.viscosity = 0.01;
  params.gravity = Vec<2>(0, -9.81);
  const Index i = 7 * 14 + 7;
  const Vec<2> u0 = u[i], x0 = x[i];
  const Real dt = 1e-3;
  predict<2>(ctx, params, dt);
  EXPECT_NEAR(u[i].x(), u0.x() + dt * 2 * 0.01, 1e-14);
  EXPECT_NEAR(u[i].y(), -9.81 * dt, 1e-14);
  EXPECT_NEAR((x[i] - x0 - dt * u[i]).norm(), 0, 1e-16);
}

TEST(TimeStep, CourantViscousFixedAndEndTime) {
  auto ctx = test::lattice_context(4, 4, 0.01);
  auto params = test::water();
  params.gravity = Vec<2>(0, -9.81);
  auto& u = ctx.particles.get<field::Velocity>();
  u[3] = Vec<2>(3, 4);  // |u| = 5 m/s
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0), 0.2 * 0.01 / 5, 1e-15);
  u[3] = Vec<2>::Zero();  // at rest: the gravity limit G sqrt(l0 / g)
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0), params.gravity_number * std::sqrt(0.01 / 9.81), 1e-15);
  params.gravity_number = 0.04;  // its own number: the Courant number does not enter it
  params.courant = 0.9;
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0), 0.04 * std::sqrt(0.01 / 9.81), 1e-15);
  u[3] = Vec<2>(3, 4);  // moving: the smaller of the two
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0), 0.04 * std::sqrt(0.01 / 9.81), 1e-15);
  params.gravity_number = 0.9;
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0), 0.9 * 0.01 / 5, 1e-15);
  u[3] = Vec<2>::Zero();
  params.courant = params.gravity_number = 0.2;
  params.viscosity = 1.0;  // viscous limit 0.2 l0^2 / nu = 2e-5 s
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0), 2e-5, 1e-18);
  params.fixed_time_step = 1e-3;
  params.end_time = 1.0;
  EXPECT_EQ(time_step<2>(ctx.particles, params, 0.01, 0.5), 1e-3);
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 1.0 - 1.5e-3), 0.75e-3, 1e-15);  // no sliver
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 1.0 - 0.4e-3), 0.4e-3, 1e-15);
  // Time summed over fixed steps lands a round-off above end_time - 2 dt: the last two steps
  // stay dt (not a dt and two halves).
  params.end_time = 3.0;
  Real t = 0;
  int steps = 0;
  while (t < params.end_time - 1e-12) {
    const Real dt = time_step<2>(ctx.particles, params, 0.01, t);
    EXPECT_GT(dt, 0.999e-3) << "step " << steps + 1 << " at t = " << t;
    t += dt;
    ++steps;
  }
  EXPECT_EQ(steps, 3000);
  params.fixed_time_step = 0;
  params.viscosity = 0;
  params.gravity = Vec<2>::Zero();
  EXPECT_THROW(time_step<2>(ctx.particles, params, 0.01, 0), DomainError);
}

}  // namespace
}  // namespace ryushi::fluid
