// Properties of the whole-array passes: local particles only (halo read, never written),
// results independent of the thread count, size mismatches reported.
#include <gtest/gtest.h>

#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/operators/divergence.hpp"
#include "ryushi/operators/laplacian.hpp"
#include "ryushi/operators/number_density.hpp"
#include "ryushi/operators/rotation.hpp"
#include "test_lattice.hpp"

namespace ryushi::operators {
namespace {

TEST(Passes, LocalParticlesReadTheHaloAndLeaveItAlone) {
  const auto s = test::make_setup<2>(3.0, 0.37);
  const auto np = s.lat.x.size();
  const Index n_local = static_cast<Index>(np / 2);
  const auto local_nl = neighbors::brute_force_neighbors<2>(s.lat.x, n_local, s.re);
  std::vector<Real> phi(np);
  for (std::size_t i = 0; i < np; ++i)
    phi[i] = std::sin(s.lat.x[i][0]) * std::cos(2 * s.lat.x[i][1]);
  std::vector<Real> all(np), local(np, -7.0);
  laplacian<2>(s.lat.x, phi, s.nl, s.re, s.c.n0, s.c.lambda0, all);
  laplacian<2>(s.lat.x, phi, local_nl, s.re, s.c.n0, s.c.lambda0, local);
  for (Index i = 0; i < n_local; ++i) EXPECT_EQ(local[i], all[i]) << "particle " << i;
  for (std::size_t i = n_local; i < np; ++i) EXPECT_EQ(local[i], -7.0) << "halo particle " << i;
}

TEST(Passes, ResultsDoNotDependOnTheThreadCount) {
  const auto s = test::make_setup<3>(2.1, 1.0);
  const auto np = s.lat.x.size();
  std::vector<Vec<3>> u(np);
  for (std::size_t i = 0; i < np; ++i) u[i] = s.lat.x[i].array().sin().matrix();
  const int threads = num_threads();
  auto run = [&](int t) {
    set_num_threads(t);
    std::vector<Real> n(np);
    std::vector<Vec<3>> r(np);
    number_density<3>(s.lat.x, s.nl, s.re, n);
    rotation<3>(s.lat.x, u, s.nl, s.re, n, r);
    return r;
  };
  const auto one = run(1);
  const auto three = run(3);
  set_num_threads(threads);
  for (std::size_t i = 0; i < np; ++i) EXPECT_EQ(one[i], three[i]) << "particle " << i;
}

TEST(Passes, SizeMismatchesAreDomainErrors) {
  const auto s = test::make_setup<2>(2.1, 1.0);
  const auto np = s.lat.x.size();
  std::vector<Real> short_out(np - 1), n(np), out(np);
  std::vector<Vec<2>> u(np), short_u(np - 1);
  EXPECT_THROW(number_density<2>(s.lat.x, s.nl, s.re, short_out), DomainError);
  EXPECT_THROW(divergence<2>(s.lat.x, short_u, s.nl, s.re, s.c.n0, out), DomainError);
  EXPECT_THROW(pair_divergence<2>(s.lat.x, u, s.nl, s.re, short_out, out), DomainError);
  EXPECT_NO_THROW(pair_divergence<2>(s.lat.x, u, s.nl, s.re, n, out));
}

TEST(Passes, IsolatedParticleHasZeroPairModels) {
  // One particle with no neighbours: n = 0, and D, R of (10) are 0 rather than 0/0.
  const std::vector<Vec<2>> x{Vec<2>(0, 0), Vec<2>(5, 0)};
  const auto nl = neighbors::brute_force_neighbors<2>(x, 2, 2.1);
  const std::vector<Vec<2>> u{Vec<2>(1, 2), Vec<2>(-3, 4)};
  std::vector<Real> n(2), d(2), r(2);
  number_density<2>(x, nl, 2.1, n);
  pair_divergence<2>(x, u, nl, 2.1, n, d);
  rotation<2>(x, u, nl, 2.1, n, r);
  EXPECT_EQ(n[0], 0.0);
  EXPECT_EQ(d[0], 0.0);
  EXPECT_EQ(r[1], 0.0);
}

}  // namespace
}  // namespace ryushi::operators
