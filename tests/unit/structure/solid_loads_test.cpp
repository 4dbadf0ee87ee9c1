// Lame constants, traction forces (resultants equal the exact integral) and exact solutions.
#include <gtest/gtest.h>

#include <cmath>

#include "ryushi/case/particle_setup.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/solid_boundary.hpp"
#include "ryushi/structure/exact_solutions.hpp"
#include "ryushi/structure/traction_load.hpp"

namespace ryushi::structure {
namespace {

TEST(ElasticConstants, PlaneStressAndPlaneStrainLambda) {
  const Real e = 3e7, nu = 0.3;
  const auto ps = elastic_constants<2>(e, nu, false);
  const auto pe = elastic_constants<2>(e, nu, true);
  const auto d3 = elastic_constants<3>(e, nu, true);
  EXPECT_DOUBLE_EQ(ps.mu, e / 2.6);
  EXPECT_DOUBLE_EQ(ps.lambda, nu * e / (1.3 * 0.7));
  EXPECT_DOUBLE_EQ(pe.lambda, nu * e / (1.3 * 0.4));
  EXPECT_DOUBLE_EQ(d3.lambda, pe.lambda);
  EXPECT_FALSE(d3.plane_strain);
  // Plane stress lambda is the plane-strain one with the 3D relation eliminated s_zz = 0:
  // lambda* = 2 mu lambda / (lambda + 2 mu).
  EXPECT_NEAR(ps.lambda, 2 * pe.mu * pe.lambda / (pe.lambda + 2 * pe.mu), 1e-9 * ps.lambda);
}

TEST(TractionLoad, TimoshenkoShearResultantIsExact) {
  // 9 particles on x = L, y in [-6, 6]: the parabolic shear sums to P, the end gets half.
  const TimoshenkoBeam beam{1000, 24, 12, 3e7, 0.3, false};
  std::vector<Vec<2>> x;
  std::vector<Index> face;
  for (int k = 0; k < 9; ++k) {
    x.emplace_back(24.0, -6.0 + 1.5 * k);
    face.push_back(k);
  }
  const auto f = traction_forces<2>(x, face, Vec<2>(2, 0), 1.5, [&](const Vec<2>& p) {
    const auto s = beam.stress(p);
    return Vec<2>(s[0], s[2]);
  });
  Vec<2> total = Vec<2>::Zero();
  for (const auto& fi : f) total += fi;
  EXPECT_NEAR(total.y(), 1000.0, 1e-10);
  EXPECT_NEAR(total.x(), 0.0, 1e-10);
  // The end particle gets half a segment: int_{-6}^{-5.25} P/(2I)(36 - y^2) dy, I = 144.
  const Real end = 1000.0 / 288 * ((36 * -5.25 - std::pow(-5.25, 3) / 3) - (36 * -6.0 + 72.0));
  EXPECT_NEAR(f[0].y(), end, 1e-10);
  EXPECT_NEAR(f[8].y(), end, 1e-10);
  // A ninth-degree traction t_x = y^9 + y^2 is still integrated exactly: int = 2 * 6^3 / 3.
  const auto g = traction_forces<2>(x, face, Vec<2>(1, 0), 1.5, [](const Vec<2>& p) {
    return Vec<2>(std::pow(p.y(), 9) + p.y() * p.y(), 0);
  });
  Real sum = 0;
  for (const auto& gi : g) sum += gi.x();
  EXPECT_NEAR(sum, 2 * 216.0 / 3, 1e-9);
}

TEST(TractionLoad, UniformTractionOn3DFace) {
  // A 4 x 3 face of particles (spacing 0.5) on z = 1, normal +z: area 1.5 x 1.
  std::vector<Vec<3>> x;
  std::vector<Index> face;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      x.emplace_back(0.5 * i, 0.5 * j, 1.0);
      face.push_back(static_cast<Index>(x.size() - 1));
    }
  const auto f = traction_forces<3>(x, face, Vec<3>(0, 0, 1), 0.5,
                                    [](const Vec<3>&) { return Vec<3>(0, 0, 2.0); });
  Real sum = 0;
  for (const auto& fi : f) sum += fi.z();
  EXPECT_NEAR(sum, 2.0 * 1.5 * 1.0, 1e-12);
  EXPECT_NEAR(f[0].z(), 2.0 * 0.25 * 0.25, 1e-12);  // a corner: a quarter of l0^2
}

TEST(ExactSolutions, TimoshenkoTipAndKirschHole) {
  const TimoshenkoBeam beam{1000, 48, 12, 3e7, 0.3, false};
  EXPECT_NEAR(beam.tip_deflection(), 8.9e-3, 1e-12);  // references.md 1.2
  TimoshenkoBeam strain = beam;
  strain.plane_strain = true;
  EXPECT_NEAR(strain.tip_deflection(), 8.138e-3, 1e-6);
  const KirschPlate plate{1, 1, 1e3, 0.3, false};
  EXPECT_NEAR(plate.displacement(Vec<2>(1, 0)).x(), 3e-3, 1e-12);   // references.md 2.3
  EXPECT_NEAR(plate.displacement(Vec<2>(0, 1)).y(), -1e-3, 1e-12);
  EXPECT_NEAR(plate.displacement(Vec<2>(5, 0)).x(), 5.5248e-3, 1e-7);
  EXPECT_NEAR(plate.stress(Vec<2>(0, 1))[0], 3.0, 1e-12);
}

}  // namespace
}  // namespace ryushi::structure

namespace ryushi::structure {
namespace {

/// A quarter ring a <= r <= b under internal pressure p: the hole particles get the radial
/// normal n = -(x - c)/|x - c| (out of the body, into the hole) and t = -p n; a particle on the
/// hole and on the flat face y = 0 with a traction too gets the combined normal.
std::string ring_case(const std::string& boundaries) {
  return R"(
[simulation]
dimension = 2
solver = "static_solid"
particle_spacing = 0.1
domain_min = [-2.0, -2.0]
domain_max = [2.0, 2.0]
[materials.steel]
model = "elastic"
density = 7800.0
young = 2.0e11
poisson = 0.3
[bodies.ring]
kind = "solid"
material = "steel"
lattice_offset = [0.0, 0.0]
shape = { type = "annulus", center = [0.0, 0.0], inner_radius = 0.5, outer_radius = 1.0 }
)" + boundaries;
}

struct RingLoads {
  cases::ParticleSetup<2> setup;
  SolidLoads<2> loads;
};

RingLoads ring_loads(const std::string& boundaries) {
  const auto spec = cases::parse_case(ring_case(boundaries), "ring.toml", {});
  RingLoads r{cases::build_particles<2>(spec), {}};
  const auto c = elastic_constants<2>(2e11, 0.3, false);
  const Index n = r.setup.particles.local_count();
  std::vector<const ElasticConstants*> material(static_cast<std::size_t>(n), &c);
  std::vector<Real> density(static_cast<std::size_t>(n), 7800.0);
  r.loads = build_solid_loads<2>(spec, r.setup.particles, material, density, 0.1);
  return r;
}

TEST(SolidLoads, RadialNormalAndPressureOnAHole) {
  const auto [setup, loads] = ring_loads(R"(
[boundary.bore]
type = "traction"
normal_from = "radial_inward"
center = [0.0, 0.0]
pressure = 1.0e6
region = { shape = { type = "circle", center = [0.0, 0.0], radius = 0.56 } }
)");
  const auto& x = setup.particles.get<ryushi::field::Position>();
  int on_bore = 0;
  for (std::size_t i = 0; i < loads.traction.size(); ++i) {
    if (x[i].norm() >= 0.56) {
      EXPECT_EQ(loads.traction_normal[i].squaredNorm(), 0.0);
      continue;
    }
    ++on_bore;
    const Vec<2> n = -x[i] / x[i].norm();
    EXPECT_LT((loads.traction_normal[i] - n).norm(), 1e-14);
    EXPECT_LT((loads.traction[i] - (-1.0e6) * n).norm(), 1e-6);
    EXPECT_LT((loads.traction_force[i] - loads.traction[i] * 0.1 / (0.1 * 0.1)).norm(), 1e-3);
  }
  EXPECT_GT(on_bore, 10);
}

TEST(SolidLoads, CornerOfTwoTractionFacesGetsTheCombinedNormal) {
  // Traction-free hole and a flat traction face on y < 0.05 (the lattice row y = 0).
  const auto [setup, loads] = ring_loads(R"(
[boundary.bore]
type = "traction"
normal_from = "radial_inward"
center = [0.0, 0.0]
region = { shape = { type = "circle", center = [0.0, 0.0], radius = 0.56 } }
[boundary.face]
type = "traction"
normal = [0.0, -1.0]
value = [0.0, -2.0e6]
region = { shape = { type = "rectangle", min = [0.45, -0.05], max = [1.1, 0.05] } }
)");
  const auto& x = setup.particles.get<ryushi::field::Position>();
  bool found = false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i].x() - 0.5) < 1e-12 && std::abs(x[i].y()) < 1e-12) {
      found = true;  // n1 = (-1, 0) (hole), n2 = (0, -1): N = (-1, -1), t = (0 + (0, -2e6))/sqrt(2)
      EXPECT_LT((loads.traction_normal[i] - Vec<2>(-1, -1) / std::sqrt(2.0)).norm(), 1e-14);
      EXPECT_LT((loads.traction[i] - Vec<2>(0, -2e6) / std::sqrt(2.0)).norm(), 1e-6);
    }
  EXPECT_TRUE(found);
}

TEST(SolidLoads, TractionNeedsExactlyOneNormal) {
  for (const char* keys : {"value = [1.0, 0.0]\n", "normal = [1.0, 0.0]\nnormal_from = \"radial_inward\"\ncenter = [0.0, 0.0]\n"}) {
    try {
      ring_loads(std::string("[boundary.bore]\ntype = \"traction\"\n") + keys +
                 "region = { shape = { type = \"circle\", center = [0.0, 0.0], radius = 0.56 } }\n");
      FAIL() << "expected InputError for " << keys;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("exactly one of 'normal'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ryushi::structure
