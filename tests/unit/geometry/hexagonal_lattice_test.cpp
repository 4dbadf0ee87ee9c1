// Bodies on the hexagonal packing (body key `lattice = "hexagonal"`): triangular in 2D, fcc in
// 3D, checked against the lattices written out independently here, and the walls around the
// water continuing the same lattice (every fluid particle away from the free surface has the
// number density n0 of the packing).
#include <numbers>
#include <set>

#include "ryushi/geometry/body_generator.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/kernels/weight.hpp"
#include "unit/geometry/test_support.hpp"

namespace ryushi::geometry {
namespace {

using kernels::Packing;
using test::body;
using test::input_error;

io::BodySpec hexagonal(io::BodySpec b) {
  b.lattice = Packing::hexagonal;
  return b;
}

template <int dim>
Real closest_pair(const ParticleStore<dim>& s) {
  const auto& x = s.template get<field::Position>();
  Real d = 1e300;
  for (Index i = 0; i < s.local_count(); ++i)
    for (Index j = i + 1; j < s.local_count(); ++j) d = std::min(d, (x[i] - x[j]).norm());
  return d;
}

TEST(HexagonalLattice, RectangleRowsOfTheTriangularLattice) {
  // a = l0 sqrt(2/sqrt 3), rows h = a sqrt(3)/2 apart at h (j + 1/2); row j even at
  // a (i + 1/4), odd at a (i + 3/4) (layer offsets 0.5 of a/2 and h): in [0, 0.1]^2 at
  // l0 = 0.01, 11 rows (10.5 h = 0.0977), 10 per even row (9.25 a = 0.0994), 9 per odd row.
  const Real l0 = 0.01, a = l0 * std::sqrt(2 / std::sqrt(3.0)), h = a * std::sqrt(3.0) / 2;
  ParticleStore<2> s;
  const auto r = generate_body<2>(hexagonal(body("water", Kind::fluid, io::BoxShape{{0, 0}, {0.1, 0.1}})), 0, l0, s);
  EXPECT_EQ(r.total(), 6 * 10 + 5 * 9);
  std::set<std::array<long, 2>> expected, got;
  for (long j = 0; j < 11; ++j)
    for (long i = 0; i < (j % 2 == 0 ? 10 : 9); ++i) expected.insert({i, j});
  const auto& x = s.get<field::Position>();
  for (Index p = 0; p < s.local_count(); ++p) {
    const long j = std::lround(x[p].y() / h - 0.5);
    const Real shift = j % 2 == 0 ? 0.25 : 0.75;
    const long i = std::lround(x[p].x() / a - shift);
    EXPECT_NEAR(x[p].y(), h * (j + 0.5), 1e-12);
    EXPECT_NEAR(x[p].x(), a * (i + shift), 1e-12);
    got.insert({i, j});
    EXPECT_EQ(s.get<field::Spacing>()[p], l0);  // the volume l0^2 per particle stays
  }
  EXPECT_EQ(got, expected);
  EXPECT_NEAR(closest_pair(s), a, 1e-12);
}

TEST(HexagonalLattice, AreaAndVolumePerParticleIsL0ToTheDim) {
  // Circle R = 0.5 at l0 = 0.01: pi R^2 / l0^2 = 7854 particles up to a boundary layer of
  // about the perimeter / a (292); a square-lattice count at spacing a would be 6802.
  ParticleStore<2> disc;
  const auto n2 = generate_body<2>(hexagonal(body("drop", Kind::fluid, io::BallShape{{0, 0}, 0.5})), 0, 0.01, disc);
  EXPECT_NEAR(static_cast<Real>(n2.total()), std::numbers::pi * 0.25 / 1e-4, 100);
  // Cube of edge 1 at l0 = 0.05: 8000 per unit volume, boundary layer ~ 6 faces x 400 / 2.
  ParticleStore<3> cube;
  const auto n3 = generate_body<3>(hexagonal(body("block", Kind::fluid, io::BoxShape{{0, 0, 0}, {1, 1, 1}})), 0, 0.05, cube);
  EXPECT_NEAR(static_cast<Real>(n3.total()), 8000, 800);
}

TEST(HexagonalLattice, BoxIsFaceCentredCubic) {
  // fcc of cube edge c = 4^(1/3) l0: points (c/2)(k + 1/2) with k_x + k_y + k_z even; the
  // 12 nearest neighbours at c / sqrt 2.
  const Real l0 = 0.1, c = std::cbrt(4.0) * l0;
  ParticleStore<3> s;
  generate_body<3>(hexagonal(body("block", Kind::solid, io::BoxShape{{0, 0, 0}, {0.5, 0.5, 0.5}})), 0, l0, s);
  long expected = 0;
  for (long i = 0; i < 10; ++i)
    for (long j = 0; j < 10; ++j)
      for (long k = 0; k < 10; ++k)
        if ((i + j + k) % 2 == 0 && (c / 2) * (std::max({i, j, k}) + 0.5) <= 0.5 + 1e-12) ++expected;
  EXPECT_EQ(s.local_count(), expected);
  EXPECT_NEAR(closest_pair(s), c / std::sqrt(2.0), 1e-12);
  const auto& x = s.get<field::Position>();
  for (Index p = 0; p < s.local_count(); ++p) {
    long sum = 0;
    for (int a = 0; a < 3; ++a) {
      const Real k = x[p][a] / (c / 2) - 0.5;
      EXPECT_NEAR(k, std::round(k), 1e-9);
      sum += std::lround(k);
    }
    EXPECT_EQ(sum % 2, 0);
  }
}

/// n_i by brute force over every particle at re_over_l0 * l0.
template <int dim>
Real number_density(const ParticleStore<dim>& s, Index i, Real re) {
  const auto& x = s.template get<field::Position>();
  Real n = 0;
  for (Index j = 0; j < s.local_count(); ++j)
    if (j != i) n += kernels::weight((x[i] - x[j]).norm(), re);
  return n;
}

TEST(HexagonalLattice, TankWallsContinueTheWaterLatticeIn2D) {
  // Water [0, 0.1]^2 in an open-top tank (2 wall + 2 dummy layers, placement outside), both
  // hexagonal: no two particles closer than a, and every fluid particle farther than re from the
  // free surface has n_i = n0 of the packing, at the wall and in the corners too.
  const Real l0 = 0.01;
  ParticleStore<2> s;
  const auto water = generate_body<2>(hexagonal(body("water", Kind::fluid, io::BoxShape{{0, 0}, {0.1, 0.1}})), 0, l0, s);
  auto tank = hexagonal(body("tank", Kind::wall, io::BoxShape{{0, 0}, {0.1, 0.3}}));
  tank.placement = io::Placement::outside;
  tank.wall_layers = tank.dummy_layers = 2;
  tank.open_sides = {"ymax"};
  generate_body<2>(tank, 1, l0, s);
  EXPECT_NEAR(closest_pair(s), l0 * std::sqrt(2 / std::sqrt(3.0)), 1e-12);
  const auto& x = s.get<field::Position>();
  for (const Real re_over_l0 : {2.1, 4.0}) {
    const Real n0 = kernels::lattice_constants<2>(re_over_l0, l0, Packing::hexagonal).n0;
    int checked = 0;
    for (Index i = water.first; i < water.first + water.total(); ++i) {
      if (x[i].y() > 0.1 - re_over_l0 * l0) continue;
      EXPECT_NEAR(number_density(s, i, re_over_l0 * l0), n0, 1e-9 * n0) << "re/l0 " << re_over_l0 << " at " << x[i].transpose();
      ++checked;
    }
    EXPECT_GT(checked, 20);
  }
}

TEST(HexagonalLattice, ClosedTankWallsContinueTheWaterLatticeIn3D) {
  const Real l0 = 0.1;
  ParticleStore<3> s;
  const auto water = generate_body<3>(hexagonal(body("water", Kind::fluid, io::BoxShape{{0, 0, 0}, {0.3, 0.3, 0.3}})), 0, l0, s);
  auto tank = hexagonal(body("tank", Kind::wall, io::BoxShape{{0, 0, 0}, {0.3, 0.3, 0.3}}));
  tank.placement = io::Placement::outside;
  tank.wall_layers = tank.dummy_layers = 2;
  generate_body<3>(tank, 1, l0, s);
  EXPECT_NEAR(closest_pair(s), std::cbrt(4.0) * l0 / std::sqrt(2.0), 1e-12);
  for (const Real re_over_l0 : {2.1, 4.0}) {
    const Real n0 = kernels::lattice_constants<3>(re_over_l0, l0, Packing::hexagonal).n0;
    for (Index i = water.first; i < water.first + water.total(); ++i)
      EXPECT_NEAR(number_density(s, i, re_over_l0 * l0), n0, 1e-9 * n0) << "re/l0 " << re_over_l0;
  }
}

TEST(HexagonalLattice, SquareWallUnderHexagonalWaterMismatchesN0) {
  // The reason the walls follow the water's packing: a square tank under hexagonal water gives
  // the bottom fluid row a number density different from n0 (by 0.48 % of n0 at re = 2.1 l0
  // here; the number-density source turns that into rho/dt^2 times it).
  const Real l0 = 0.01;
  ParticleStore<2> s;
  const auto water = generate_body<2>(hexagonal(body("water", Kind::fluid, io::BoxShape{{0, 0}, {0.1, 0.1}})), 0, l0, s);
  auto tank = body("tank", Kind::wall, io::BoxShape{{0, 0}, {0.1, 0.3}});
  tank.placement = io::Placement::outside;
  tank.wall_layers = tank.dummy_layers = 2;
  tank.open_sides = {"ymax"};
  generate_body<2>(tank, 1, l0, s);
  const Real n0 = kernels::lattice_constants<2>(2.1, l0, Packing::hexagonal).n0;
  const Index bottom_middle = water.first + 4;  // row 0, x = 4.25 a
  EXPECT_GT(std::abs(number_density(s, bottom_middle, 2.1 * l0) - n0), 0.003 * n0);
}

}  // namespace
}  // namespace ryushi::geometry
