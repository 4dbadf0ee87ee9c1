// Solver "mps_fluid" through a case file: rest stays rest, hydrostatic pressure after settling,
// clear errors.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <sstream>

#include "ryushi/case/particle_run.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/fluid/mps_fluid_scheme.hpp"
#include "ryushi/fluid/outside_domain.hpp"
#include "ryushi/case/registry.hpp"
#include "unit/fluid/fluid_test_support.hpp"
#include "unit/fluid/water_tank_case.hpp"

namespace ryushi::fluid {
namespace {

/// The tank on the square lattice: 10 x 10 water particles, the counts below.
std::string tank_case(const std::string& gravity, const std::string& end_time, const std::string& extra = "") {
  ryushi::test::WaterTank t;
  t.lattice = "square";
  t.gravity = gravity;
  t.end_time = end_time;
  t.tables = extra;
  return ryushi::test::water_tank_case(t);
}

using ryushi::test::FinishedRun;

FinishedRun run_case(const std::string& text, const std::string& name) { return ryushi::test::run_case_text(text, name); }

/// The tank at the fixed step dt = 1 ms to `end_time`, `extra` appended.
FinishedRun run_fixed_step(const std::string& gravity, const std::string& end_time, const std::string& extra,
                           const std::string& name) {
  std::string text = tank_case(gravity, end_time, extra);
  text.replace(text.find("end_time"), 8, "time_step = 0.001\nend_time");
  return run_case(text, name);
}

TEST(MpsFluidScheme, FluidAtRestWithoutGravityStaysAtRest) {
  // No gravity, no motion: the number-density source is zero up to round-off, so after 10
  // steps every particle is where it started and at rest (to round-off).
  const auto f = run_fixed_step("[0.0, 0.0]", "0.01", "", "rest");
  const auto& s = f.ctx().particles;
  const auto& u = s.get<field::Velocity>();
  const auto& p = s.get<field::Pressure>();
  EXPECT_EQ(f.summary.steps, 10);
  for (Index i = 0; i < s.local_count(); ++i) {
    EXPECT_LT(u[i].norm(), 1e-12) << "particle " << i;
    EXPECT_LT(std::abs(p[i]), 1e-6) << "particle " << i;
  }
}

TEST(MpsFluidScheme, NeighbourCountCriterionAddsTheSecondRowBelowTheSurface) {
  // The 10 x 10 tank without gravity, one step: by n < 0.97 n0 only the top row is free surface
  // (10 particles). The second row misses one neighbour, at 2 l0 above (N = 11 of N0 = 12; the
  // side walls fill the rest), so beta_N = 1 adds it and beta_N = 0.85 does not.
  auto surface_with = [](const std::string& mps) {
    const auto f = run_fixed_step("[0.0, 0.0]", "0.001", mps, "surface_count");
    const auto& s = f.ctx().particles;
    const auto& kind = s.get<field::ParticleKind>();
    const auto& surface = s.get<field::FreeSurface>();
    int marked = 0;
    for (Index i = 0; i < s.local_count(); ++i) marked += kind[i] == Kind::fluid && surface[i] != 0;
    return marked;
  };
  EXPECT_EQ(surface_with(""), 10);
  EXPECT_EQ(surface_with("[mps]\nsurface_neighbor_threshold = 0.85\n"), 10);
  EXPECT_EQ(surface_with("[mps]\nsurface_neighbor_threshold = 1\n"), 20);

  // The pressure solve takes them as Dirichlet rows: under gravity (10 steps of 1 ms) the second
  // row (y = 1.5 l0 below the top, 0.085 m) carries about rho g l0 ~ 100 Pa, and exactly 0 when
  // flagged.
  auto second_row_pressure = [](const std::string& mps) {
    const auto f = run_fixed_step("[0.0, -9.81]", "0.01", mps, "surface_pressure");
    const auto& s = f.ctx().particles;
    const auto& kind = s.get<field::ParticleKind>();
    const auto& x = s.get<field::Position>();
    const auto& p = s.get<field::Pressure>();
    Real smallest = 1e30, largest = 0;
    for (Index i = 0; i < s.local_count(); ++i)
      if (kind[i] == Kind::fluid && std::abs(x[i].y() - 0.085) < 0.003) {
        smallest = std::min(smallest, p[i]);
        largest = std::max(largest, p[i]);
      }
    return std::pair{smallest, largest};
  };
  const auto [low, high] = second_row_pressure("");
  EXPECT_GT(low, 20.0);
  EXPECT_LT(high, 300.0);
  const auto [low_n, high_n] = second_row_pressure("[mps]\nsurface_neighbor_threshold = 1\n");
  EXPECT_EQ(low_n, 0.0);
  EXPECT_EQ(high_n, 0.0);
}

TEST(MpsFluidScheme, HydrostaticBottomPressureAfterFirstTenthSecond) {
  // 10 x 10 particles, H = 0.1 m, fixed dt = 1 ms, 0.1 s. The bottom row (y = l0/2) must carry
  // rho g (H - y) with the free surface between the top row (P = 0 there, y = H - l0/2) and
  // H: rho g (H - l0) < P < rho g H. (Longer runs grow spurious motion; see the fluid notes.)
  const auto f = run_fixed_step("[0.0, -9.81]", "0.1", "", "hydrostatic");
  const auto& s = f.ctx().particles;
  const auto& kind = s.get<field::ParticleKind>();
  const auto& x = s.get<field::Position>();
  const auto& u = s.get<field::Velocity>();
  const auto& p = s.get<field::Pressure>();
  Real bottom = 0, max_speed = 0;
  int count = 0;
  for (Index i = 0; i < s.local_count(); ++i) {
    if (kind[i] != Kind::fluid) continue;
    max_speed = std::max(max_speed, u[i].norm());
    if (x[i].y() < 0.01 && x[i].x() > 0.02 && x[i].x() < 0.08) {
      bottom += p[i];
      ++count;
    }
  }
  bottom /= count;
  std::printf("bottom row pressure %.2f Pa (rho g H = 981), max speed %.3g m/s, %g steps\n", bottom, max_speed,
              static_cast<double>(f.summary.steps));
  EXPECT_GT(count, 4);
  EXPECT_LT(max_speed, 0.02);
  EXPECT_GT(bottom, 1000 * 9.81 * 0.09);
  EXPECT_LT(bottom, 1000 * 9.81 * 0.1);
  EXPECT_GT(f.summary.statistics.at("pressure_iterations_mean"), 0);
}

TEST(MpsFluidScheme, DefaultSolverTakesJacobiWhereTheCompressibilityTermDominates) {
  // cg_auto (the default linear_solver): PolyMPS's alpha = 1e-6 Pa^-1 at dt = 0.05 s/m x l0
  // (0.5 ms here) puts alpha rho/dt^2 at ~20 % of the diagonal, so every step's bound is ~35
  // Jacobi-CG iterations and every step takes Jacobi-CG; the incompressible equation (alpha =
  // 0) none. 20 steps each, every solve converged.
  for (const bool compressible : {true, false}) {
    std::string text = tank_case("[0.0, -9.81]", "0.01",
                                 compressible ? "[mps_fluid]\ncompressibility = \"1e-6 Pa^-1\"\n" : "");
    text.replace(text.find("end_time"), 8, "time_step = 0.0005\nend_time");
    const auto f = run_case(text, compressible ? "alpha" : "incompressible");
    EXPECT_EQ(f.summary.steps, 20);
    EXPECT_EQ(f.summary.statistics.at("pressure_jacobi_steps"), compressible ? 20 : 0);
    EXPECT_LE(f.summary.statistics.at("pressure_residual_max"), 1e-9);
  }
}

TEST(MpsFluidScheme, SplashLeavingTheDomainStopsTheRunOrIsRemoved) {
  // A 2 x 2 drop thrown at 3 m/s toward the domain's right side (x = 0.3 m, 0.08 m away):
  // with the default outside_domain = "error" the run stops naming a particle that left the
  // domain; with "remove_fluid" the four drop particles are deleted as they cross and the
  // water in the tank runs on, all 100 of its particles kept.
  const std::string drop =
      "[bodies.drop]\nkind = \"fluid\"\nmaterial = \"water\"\nlattice = \"square\"\ninitial_velocity = [3.0, 0.0]\n"
      "shape = { type = \"rectangle\", min = [0.2, 0.25], max = [0.22, 0.27] }\n";
  std::string text = tank_case("[0.0, -9.81]", "0.05", drop);
  text.replace(text.find("end_time"), 8, "time_step = 0.0005\nend_time");
  try {
    run_case(text, "splash_error");
    FAIL() << "expected DomainError";
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("left the domain [-0.1, 0.3]x[-0.1, 0.3]"), std::string::npos) << e.what();
  }
  text.replace(text.find("domain_min"), 10, "outside_domain = \"remove_fluid\"\ndomain_min");
  const auto f = run_case(text, "splash_removed");
  EXPECT_EQ(f.summary.steps, 100);
  EXPECT_EQ(f.summary.statistics.at("fluid_particles_removed"), 4);
  const auto& s = f.ctx().particles;
  const auto& kind = s.get<field::ParticleKind>();
  const auto& x = s.get<field::Position>();
  int fluid = 0;
  for (Index i = 0; i < s.local_count(); ++i) {
    if (kind[i] != Kind::fluid) continue;
    ++fluid;
    EXPECT_LT(x[i].x(), 0.11) << "particle " << i;  // only the tank's water is left
  }
  EXPECT_EQ(fluid, 100);
  // The four are 3.8 % of the 104 fluid particles: within the default max_fluid_removed (5 %),
  // but a limit of 2 % (2.08 particles) stops the run when the second pair leaves, naming the key.
  text.replace(text.find("domain_min"), 10, "max_fluid_removed = 0.02\ndomain_min");
  try {
    run_case(text, "splash_limit");
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("4 of the 104 fluid particles have left the domain"), std::string::npos) << what;
    EXPECT_NE(what.find("simulation.max_fluid_removed = 0.02"), std::string::npos) << what;
  }
}

TEST(MpsFluidScheme, OnlyFluidWithFinitePositionIsRemovedOutsideTheDomain) {
  // Context with the excluding search (outside_domain = "remove_fluid"): a fluid particle
  // outside is left out of the lists and then deleted; a wall particle outside, or a fluid
  // one at NaN, is a DomainError naming it, as without the option.
  auto excluding = [] {
    auto ctx = test::lattice_context(4, 4, 0.01, 1, 1);
    let_fluid_leave_domain<2>(ctx);
    return ctx;
  };
  auto ctx = excluding();
  auto& x = ctx.particles.get<field::Position>();
  const auto& kind = ctx.particles.get<field::ParticleKind>();
  const Index n = ctx.particles.local_count();
  Index fluid = -1;
  for (Index i = 0; i < n && fluid < 0; ++i)
    if (kind[i] == Kind::fluid) fluid = i;
  x[fluid] = Vec<2>(5.0, 0.02);
  ctx.update_neighbors();
  EXPECT_TRUE(ctx.neighbors.of(fluid).empty());
  EXPECT_EQ(remove_fluid_outside_domain<2>(ctx), 1);
  EXPECT_EQ(ctx.particles.local_count(), n - 1);
  EXPECT_EQ(remove_fluid_outside_domain<2>(ctx), 0);

  auto wall_ctx = excluding();
  const auto& wkind = wall_ctx.particles.get<field::ParticleKind>();
  Index wall = 0;
  while (wkind[wall] != Kind::wall) ++wall;
  wall_ctx.particles.get<field::Position>()[wall] = Vec<2>(5.0, 0.02);
  try {
    wall_ctx.update_neighbors();
    FAIL() << "expected DomainError";
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find(fmt::format("particle {} (wall) at (5, 0.02) left the domain", wall)),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("removes fluid only"), std::string::npos) << e.what();
  }

  auto nan_ctx = excluding();
  nan_ctx.particles.get<field::Position>()[fluid] = Vec<2>(std::nan(""), 0.02);
  EXPECT_THROW(nan_ctx.update_neighbors(), DomainError);
  EXPECT_EQ(remove_fluid_outside_domain<2>(nan_ctx), 0);  // never removed: a NaN is an error
}

TEST(MpsFluidScheme, ErrorsNameTheProblem) {
  try {
    run_case(tank_case("[0.0, -9.81]", "0.05", "[mps_fluid]\nmax_iterations = 1\n"), "no_convergence");
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("pressure Poisson equation at step 1"), std::string::npos) << e.what();
  }
  std::string solid = tank_case("[0.0, -9.81]", "0.05");
  solid.replace(solid.find("kind = \"fluid\""), 14, "kind = \"wall\" ");
  EXPECT_THROW(run_case(solid, "no_fluid"), InputError);
}

TEST(MpsFluidScheme, SpatialReorderingMovesEveryFieldWithItsParticle) {
  // A 10 x 10 block on two wall rows, built row by row (not in the search's Morton order),
  // falling and spreading for 20 steps of 1 ms: once with the particles put back in spatial
  // order every step (the first step permutes them all), once never. Matched by id, every
  // position, velocity and pressure agrees to round-off (the sums run in another order); a
  // field left behind by the permutation would be off by O(l0), O(0.01 m/s), O(100 Pa).
  auto run = [](int reorder_interval) {
    auto ctx = test::lattice_context(10, 10, 0.01, 2, 2);
    auto params = test::water();
    params.gravity = Vec<2>(0, -9.81);
    params.fixed_time_step = 1e-3;
    params.end_time = 1;
    params.reorder_interval = reorder_interval;
    MpsFluidScheme<2> scheme(params);
    ryushi::scheme::start(scheme, ctx);
    for (int s = 0; s < 20; ++s) scheme::step_alone<2>(scheme, ctx, params.fixed_time_step, params.end_time);
    return ctx;
  };
  const auto plain = run(0);
  const auto reordered = run(1);
  const auto& id = reordered.particles.get<field::Id>();
  const Index n = plain.particles.local_count();
  ASSERT_EQ(reordered.particles.local_count(), n);
  std::vector<Index> at(static_cast<std::size_t>(n), -1);  // id -> index in `plain`
  for (Index i = 0; i < n; ++i) at[static_cast<std::size_t>(plain.particles.get<field::Id>()[i])] = i;
  Index moved = 0;
  for (Index i = 0; i < n; ++i) {
    const Index k = at[static_cast<std::size_t>(id[i])];
    moved += k != i ? 1 : 0;
    EXPECT_LT((reordered.particles.get<field::Position>()[i] - plain.particles.get<field::Position>()[k]).norm(), 1e-12)
        << "id " << id[i];
    EXPECT_LT((reordered.particles.get<field::Velocity>()[i] - plain.particles.get<field::Velocity>()[k]).norm(), 1e-9)
        << "id " << id[i];
    EXPECT_NEAR(reordered.particles.get<field::Pressure>()[i], plain.particles.get<field::Pressure>()[k], 1e-6)
        << "id " << id[i];
    EXPECT_EQ(reordered.particles.get<field::ParticleKind>()[i], plain.particles.get<field::ParticleKind>()[k]);
  }
  EXPECT_GT(moved, n / 2);  // the reordering did permute the particles
  // The fluid did move (the free sides of the block start to collapse).
  Real speed = 0;
  for (Index i = 0; i < n; ++i) speed = std::max(speed, plain.particles.get<field::Velocity>()[i].norm());
  EXPECT_GT(speed, 0.01);
}

}  // namespace
}  // namespace ryushi::fluid
