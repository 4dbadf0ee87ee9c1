// The memory budget (case/memory_estimate.hpp): the largest count is the last that fits, the
// limit comes from simulation.max_memory or the machine, and a direct solver's fill grows.
#include "ryushi/case/memory_estimate.hpp"

#include <gtest/gtest.h>

#include "ryushi/case/registry.hpp"

namespace ryushi::cases {
namespace {

io::CaseSpec solid_case(const std::string& solver, const std::string& extra = "") {
  return parse_case(R"(
[simulation]
dimension = 2
solver = "static_solid"
particle_spacing = 0.1
domain_min = [-1.0, -1.0]
domain_max = [2.0, 2.0]
)" + extra + R"(
[static_solid]
linear_solver = ")" + solver + R"("
[materials.steel]
model = "elastic"
density = 7800.0
young = 2.0e11
poisson = 0.3
[bodies.block]
kind = "solid"
material = "steel"
shape = { type = "rectangle", min = [0.0, 0.0], max = [1.0, 0.6] }
)", "memory.toml");
}

TEST(MemoryEstimate, TheLargestCountIsTheLastThatFits) {
  const MemoryBudget b = memory_budget(solid_case("sparse_lu", "max_memory = 2.5\n"));
  EXPECT_EQ(b.limit_bytes, 2.5e9);
  EXPECT_EQ(b.limit_source, "simulation.max_memory = 2.5 GB");
  const double n = b.max_particles();
  EXPECT_GT(n, 1000);
  EXPECT_LE(b.bytes(n), b.limit_bytes);
  EXPECT_GT(b.bytes(n + 1), b.limit_bytes);
}

TEST(MemoryEstimate, ADirectSolverCostsMoreAParticleTheMoreParticlesThereAre) {
  const MemoryBudget direct = memory_budget(solid_case("sparse_lu"));
  const MemoryBudget iterative = memory_budget(solid_case("bicgstab_ilut"));
  EXPECT_GT(direct.bytes(64000) / 64000, 2 * direct.bytes(16000) / 16000);
  EXPECT_DOUBLE_EQ(iterative.bytes(64000) / 64000, iterative.bytes(16000) / 16000);
  // The 2D fit's reference point: 147 kB a particle at 16k particles (re = 4 l0, sparse_lu).
  EXPECT_NEAR(direct.bytes(16000) / 16000 / 1e3, 147, 0.15 * 147);
}

TEST(MemoryEstimate, WithoutMaxMemoryTheLimitIsTheMachines) {
  const MemoryBudget b = memory_budget(solid_case("bicgstab_ilut"));
  EXPECT_EQ(b.limit_bytes, machine_memory_bytes());
  EXPECT_GT(b.limit_bytes, 1e8);
  EXPECT_NE(b.limit_source.find("the machine's memory"), std::string::npos);
}

}  // namespace
}  // namespace ryushi::cases
