#include "ryushi/geometry/region.hpp"

#include <random>

#include "unit/geometry/test_support.hpp"

namespace ryushi::geometry {
namespace {

using test::input_error;

const std::map<std::string, int> ids{{"water", 0}, {"tank", 1}, {"plate", 2}};

template <int dim>
ParticleStore<dim> random_store(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<Real> u(-1.0, 2.0);
  ParticleStore<dim> s;
  for (int i = 0; i < n; ++i) {
    Vec<dim> x;
    for (int a = 0; a < dim; ++a) x[a] = u(gen);
    s.add_particle(x, static_cast<Kind>(gen() % kind_count), static_cast<int>(gen() % 3));
  }
  return s;
}

// select() against a direct test of every particle with `inside`, written independently of
// the shape classes.
template <int dim, class Inside>
void expect_selects(const io::RegionSpec& spec, Inside&& inside, unsigned seed) {
  const auto s = random_store<dim>(4000, seed);
  const Region<dim> region(spec, ids);
  std::vector<Index> expected;
  for (Index i = 0; i < s.local_count(); ++i) {
    const Kind k = s.template get<field::ParticleKind>()[i];
    const int b = s.template get<field::Body>()[i];
    const bool kind_ok =
        spec.kinds.empty() || std::find(spec.kinds.begin(), spec.kinds.end(), k) != spec.kinds.end();
    bool body_ok = spec.bodies.empty();
    for (const auto& name : spec.bodies) body_ok = body_ok || ids.at(name) == b;
    if (kind_ok && body_ok && inside(s.template get<field::Position>()[i])) expected.push_back(i);
  }
  EXPECT_GT(expected.size(), 20u);
  EXPECT_EQ(region.select(s), expected);
}

TEST(Region, BoxWithBodyAndKindFilters) {
  io::RegionSpec spec{io::BoxShape{{0, 0}, {1, 0.5}}, {"water", "plate"}, {Kind::fluid, Kind::thin_wall}, {}, {}};
  expect_selects<2>(
      spec, [](const Vec<2>& x) { return x.x() >= 0 && x.x() <= 1 && x.y() >= 0 && x.y() <= 0.5; }, 1);
  spec.kinds.clear();
  expect_selects<2>(
      spec, [](const Vec<2>& x) { return x.x() >= 0 && x.x() <= 1 && x.y() >= 0 && x.y() <= 0.5; }, 2);
}

TEST(Region, PolygonCircleHalfSpaceAndNoShape) {
  const io::RegionSpec l_shape{
      io::PolygonShape{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}, {}, {}, {}, {}};
  expect_selects<2>(
      l_shape,
      [](const Vec<2>& x) {
        return x.x() >= 0 && x.y() >= 0 && ((x.x() <= 2 && x.y() <= 1) || (x.x() <= 1 && x.y() <= 2));
      },
      3);
  const io::RegionSpec circle{io::BallShape{{0.5, 0.5}, 0.7}, {}, {Kind::wall}, {}, {}};
  expect_selects<2>(
      circle, [](const Vec<2>& x) { return (x - Vec<2>(0.5, 0.5)).squaredNorm() <= 0.49; }, 4);
  const io::RegionSpec ring{io::AnnulusShape{{0.5, 0.5}, 0.4, 0.9}, {}, {}, {}, {}};
  expect_selects<2>(
      ring,
      [](const Vec<2>& x) {
        const Real r2 = (x - Vec<2>(0.5, 0.5)).squaredNorm();
        return r2 >= 0.16 && r2 <= 0.81;
      },
      5);
  const io::RegionSpec above{io::HalfSpaceShape{{0, 0.3, 0}, {0, 2, 0}}, {"tank"}, {}, {}, {}};
  expect_selects<3>(
      above, [](const Vec<3>& x) { return x.y() >= 0.3; }, 6);
  const io::RegionSpec everything{std::nullopt, {}, {Kind::dummy}, {}, {}};
  expect_selects<3>(
      everything, [](const Vec<3>&) { return true; }, 7);
  const io::RegionSpec sphere{io::BallShape{{0.5, 0.5, 0.5}, 0.8}, {}, {}, {}, {}};
  expect_selects<3>(
      sphere, [](const Vec<3>& x) { return (x - Vec<3>::Constant(0.5)).squaredNorm() <= 0.64; }, 8);
  const io::RegionSpec pipe{io::CylinderShape{{0, 0, -0.5}, {0, 0, 3}, 1.0, 2.0, 0.5}, {}, {}, {}, {}};
  expect_selects<3>(
      pipe,
      [](const Vec<3>& x) {
        const Real r2 = x.x() * x.x() + x.y() * x.y();
        return x.z() >= -0.5 && x.z() <= 1.5 && r2 >= 0.25 && r2 <= 1.0;
      },
      9);
}

TEST(Region, ContainsChecksEveryFilter) {
  const io::RegionSpec spec{io::BoxShape{{0, 0}, {1, 1}}, {"tank"}, {Kind::wall}, {}, {}};
  const Region<2> r(spec, ids);
  EXPECT_TRUE(r.contains({0.5, 0.5}, Kind::wall, 1));
  EXPECT_FALSE(r.contains({0.5, 1.5}, Kind::wall, 1));
  EXPECT_FALSE(r.contains({0.5, 0.5}, Kind::dummy, 1));
  EXPECT_FALSE(r.contains({0.5, 0.5}, Kind::wall, 0));
  // A boundary point up to the tolerance; a line region selects its row.
  EXPECT_FALSE(r.contains({1.0 + 1e-12, 0.5}, Kind::wall, 1));
  EXPECT_TRUE(Region<2>(spec, ids, 1e-10).contains({1.0 + 1e-12, 0.5}, Kind::wall, 1));
  const Region<2> line(io::RegionSpec{io::LineShape{{0, 0}, {1, 0}}, {}, {}, {}, {}}, ids, 1e-10);
  EXPECT_TRUE(line.contains({0.3, 0.0}, Kind::thin_wall, 2));
  EXPECT_FALSE(line.contains({0.3, 0.01}, Kind::thin_wall, 2));
}

TEST(Region, UnknownBodyAndWrongDimensionNameTheRegion) {
  const io::SourceRef src{"case.toml", 40, "boundaries.inlet.region"};
  const auto m = input_error([&] { Region<2>(io::RegionSpec{std::nullopt, {"watr"}, {}, src, {}}, ids); });
  EXPECT_EQ(m.rfind("case.toml:40: key 'boundaries.inlet.region': region names body 'watr'", 0), 0u) << m;
  EXPECT_NE(m.find("plate, tank, water"), std::string::npos) << m;
  const auto d = input_error([&] {
    Region<3>(io::RegionSpec{io::AnnulusShape{{0, 0, 0}, 1, 2}, {}, {}, src, {}}, ids);
  });
  EXPECT_EQ(d.rfind("case.toml:40: key 'boundaries.inlet.region': ", 0), 0u) << d;
}

TEST(Region, BodyIdsFromTheCase) {
  io::CaseSpec c;
  c.bodies.resize(2);
  c.bodies[0].name = "water";
  c.bodies[1].name = "tank";
  const auto m = body_ids(c);
  EXPECT_EQ(m.at("water"), 0);
  EXPECT_EQ(m.at("tank"), 1);
  EXPECT_EQ(m.size(), 2u);
}

}  // namespace
}  // namespace ryushi::geometry
