// Context: reorder() moves every field and tells its listeners; particles outside the domain
// are errors unless their kind may leave.
#include "ryushi/scheme/context.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ryushi::scheme {
namespace {

Context<2> row_of(int n, Real l0) {
  ParticleStore<2> s;
  for (int i = 0; i < n; ++i) s.add_particle(Vec<2>((i + 0.5) * l0, 0.5 * l0), i % 2 ? Kind::wall : Kind::fluid, 0);
  const Radius r{2.1 * l0, kernels::lattice_constants<2>(2.1, l0)};
  neighbors::DomainBox<2> box{Vec<2>(0, 0), Vec<2>(n * l0, 4 * l0)};
  return Context<2>(std::move(s), neighbors::NeighborSearch<2>(box, r.re), l0, r, r, r);
}

TEST(Context, ReorderMovesFieldsAndTellsListeners) {
  auto ctx = row_of(4, 0.1);
  std::vector<Index> seen;
  ctx.on_reorder([&](std::span<const Index> order) { seen.assign(order.begin(), order.end()); });
  const std::vector<Index> order = {2, 0, 3, 1};
  ctx.reorder(order);
  EXPECT_EQ(seen, order);
  const auto& id = ctx.particles.get<field::Id>();
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(id[k], order[k]);
  EXPECT_DOUBLE_EQ(ctx.particles.get<field::Position>()[0].x(), 0.25);

  const std::vector<Index> kept = {0, 2};  // drops the new particles 1 and 3
  ctx.reorder(kept);
  EXPECT_EQ(seen, kept);
  ASSERT_EQ(ctx.particles.local_count(), 2);
  EXPECT_EQ(id.size(), 2u);
  EXPECT_EQ(ctx.particles.get<field::Id>()[1], 3);
  EXPECT_THROW(ctx.reorder(std::vector<Index>{1, 0, 0}), Error);  // not a subset in order
}

TEST(Context, OnlyKindsLetLeaveMayLeaveTheDomain) {
  auto ctx = row_of(4, 0.1);
  auto& x = ctx.particles.get<field::Position>();
  x[0] = Vec<2>(5, 0.05);  // a fluid particle outside
  EXPECT_THROW(ctx.update_neighbors(), DomainError);
  ctx.let_leave_domain(Kind::fluid, "the rule");
  EXPECT_TRUE(ctx.may_leave(Kind::fluid));
  EXPECT_FALSE(ctx.may_leave(Kind::wall));
  ctx.update_neighbors();
  EXPECT_TRUE(ctx.neighbors.of(0).empty());
  x[1] = Vec<2>(5, 0.05);  // a wall particle outside: still an error, naming the rule
  try {
    ctx.update_neighbors();
    FAIL() << "expected DomainError";
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 1 (wall)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(the rule)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ryushi::scheme
