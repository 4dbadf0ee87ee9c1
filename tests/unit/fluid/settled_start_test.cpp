// [mps_fluid] settle_steps: the settled start of water at rest (mps_fluid_scheme.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "ryushi/case/particle_run.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/case/registry.hpp"
#include "unit/fluid/water_tank_case.hpp"

namespace ryushi::fluid {
namespace {

/// 10 x 10 particles of water (l0 = 0.01 m, H = 0.1 m) on the square lattice in a tank of 2 wall
/// + 2 dummy layers, fixed dt = 1 ms, gravity on.
std::string tank(const std::string& end_time, const std::string& mps_fluid) {
  ryushi::test::WaterTank t;
  t.lattice = "square";
  t.end_time = end_time;
  t.time_step = "0.001";
  t.tables = "[mps_fluid]\n" + mps_fluid + "\n";
  return ryushi::test::water_tank_case(t);
}

struct Tank {
  std::unique_ptr<cases::Simulation> sim;
  io::RunSummary summary;
  Real max_speed = 0;       ///< largest fluid speed at the end
  Real bottom = 0;          ///< mean pressure of the bottom fluid row (central 60 %) at the end
  Real wall_shift = 0;      ///< largest displacement of a wall or dummy particle from its start
  Real time = 0;
};

Tank run(const std::string& text, const std::string& name) {
  Tank t;
  auto run = ryushi::test::run_case_text(text, "settle_" + name);
  t.sim = std::move(run.sim);
  t.summary = run.summary;
  const auto& ctx = dynamic_cast<const cases::ParticleRun<2>&>(*t.sim).context();
  const auto& s = ctx.particles;
  const auto& kind = s.get<field::ParticleKind>();
  const auto& x = s.get<field::Position>();
  const auto& u = s.get<field::Velocity>();
  const auto& p = s.get<field::Pressure>();
  int count = 0;
  for (Index i = 0; i < s.local_count(); ++i) {
    if (kind[i] != Kind::fluid) {
      // Walls and dummies were generated on the lattice at (k + 0.5) l0.
      for (int a = 0; a < 2; ++a) {
        const Real cell = x[i][a] / 0.01 - 0.5;
        t.wall_shift = std::max(t.wall_shift, 0.01 * std::abs(cell - std::round(cell)));
      }
      continue;
    }
    t.max_speed = std::max(t.max_speed, u[i].norm());
    if (x[i].y() < 0.01 && x[i].x() > 0.02 && x[i].x() < 0.08) {
      t.bottom += p[i];
      ++count;
    }
  }
  t.bottom /= std::max(count, 1);
  t.time = ctx.time;
  return t;
}

TEST(SettledStart, RemovesTheFreeFallTransientOfALatticeStart) {
  // From the lattice the water free-falls g dt = 0.0098 m/s per step until the number density
  // at the floor builds the pressure: after 5 steps it moves at ~1 % of sqrt(g H) (0.0099 m/s).
  // Settled for 1000 steps first (velocities zeroed after each; the mixed source takes up 5 % of
  // the density error a step: after 300 the 5 steps reach 1.9 mm/s), the same 5 steps start from the
  // packing and pressure that hold the water up: the speed stays an order of magnitude lower,
  // the bottom row already carries rho g (H - y) (between rho g (H - l0) and rho g H), the walls
  // did not move, and neither time nor the step count advanced during the settling.
  const Tank lattice = run(tank("0.005", ""), "lattice");
  const Tank settled = run(tank("0.005", "settle_steps = 1000"), "settled");
  std::printf("after 5 steps: max speed %.3g m/s from the lattice, %.3g m/s settled; bottom pressure %.1f / %.1f Pa\n",
              lattice.max_speed, settled.max_speed, lattice.bottom, settled.bottom);
  EXPECT_GT(lattice.max_speed, 0.005);
  EXPECT_LT(settled.max_speed, 0.1 * lattice.max_speed);
  EXPECT_LT(settled.max_speed, 0.001);
  EXPECT_GT(settled.bottom, 1000 * 9.81 * 0.09);
  EXPECT_LT(settled.bottom, 1000 * 9.81 * 0.1);
  EXPECT_LT(settled.wall_shift, 1e-12);
  EXPECT_EQ(settled.summary.steps, 5);
  EXPECT_NEAR(settled.time, 0.005, 1e-12);
  EXPECT_EQ(settled.summary.statistics.at("settle_steps"), 1000);
  EXPECT_EQ(lattice.summary.statistics.at("settle_steps"), 0);
}

TEST(SettledStart, NegativeCountIsAnInputErrorNamingTheKey) {
  try {
    run(tank("0.005", "settle_steps = -1"), "negative");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("settle_steps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ryushi::fluid
