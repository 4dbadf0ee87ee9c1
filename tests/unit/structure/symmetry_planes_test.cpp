// Symmetry planes of the static solid (symmetry_planes.hpp): a quarter (2D) or an eighth (3D)
// of a block with mirror images across its cut planes gives the whole block's solution, rows and
// recovered gradient to round-off, with either surface treatment; without the images it does
// not (the test can fail).
#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <cmath>

#include "lattice_box.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/solid_recovery.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {
namespace {

/// The block [-n, n]^dim (l0 = 1) or its part with every coordinate >= 0, under a mirror-symmetric
/// load: traction 1e-3 (E = 2) outward normal on the outer faces x_a = n, a body force
/// f_a = 1e-4 x_a (1 + x_b^2) (odd in x_a, even in the others), and u_a = 0 on the planes x_a = 0.
template <int dim>
struct SymmetricBlock {
  std::vector<Vec<dim>> x;
  neighbors::BondList<dim> bonds;
  SolidSystemInput<dim> in;
  DenseVector solution;
  std::vector<Vec<dim>> u;

  SymmetricBlock(int n, Real re, bool part, bool images, SurfaceTreatment surface) {
    x = test::lattice_box<dim>(part ? 0 : -n, n);
    bonds = neighbors::BondList<dim>::from_positions(x, re);
    const auto c = elastic_constants<dim>(2.0, 0.3, true);
    in = homogeneous_solid_input<dim>(x, bonds, c.mu, c.lambda, re, kernels::lattice_constants<dim>(re, 1.0).n0);
    in.surface = surface;
    in.traction_normal.assign(x.size(), Vec<dim>::Zero());
    in.traction.assign(x.size(), Vec<dim>::Zero());
    for (std::size_t p = 0; p < x.size(); ++p) {
      Vec<dim> normal = Vec<dim>::Zero();
      for (int a = 0; a < dim; ++a) {
        const int b = (a + 1) % dim;
        in.body_force[p][a] = 1e-4 * x[p][a] * (1 + x[p][b] * x[p][b] / (n * n));
        if (x[p][a] == 0) in.fixed[p] |= static_cast<std::uint8_t>(1u << a);
        if (std::abs(x[p][a]) == n) normal[a] = x[p][a] > 0 ? 1 : -1;
      }
      if (normal.squaredNorm() == 0) continue;
      // Corners: the combined normal and traction of their faces (solid_boundary.hpp).
      if (surface == SurfaceTreatment::traction) {
        in.traction_normal[p] = normal.normalized();
        in.traction[p] = 1e-3 * normal / normal.norm();
      } else {
        in.body_force[p] += 1e-3 * normal;  // the springs' face force per volume (l0 = 1)
      }
    }
    if (part && images)
      for (int a = 0; a < dim; ++a) in.symmetry.push_back({a, 0.0});
    const auto sys = assemble_solid_system<dim>(in);
    Eigen::SparseLU<Eigen::SparseMatrix<Real>> lu(Eigen::SparseMatrix<Real>(sys.matrix));
    EXPECT_EQ(lu.info(), Eigen::Success);
    solution = lu.solve(sys.rhs);
    for (std::size_t p = 0; p < x.size(); ++p) {
      Vec<dim> v;
      for (int a = 0; a < dim; ++a) v[a] = solution[static_cast<Eigen::Index>(p) * SolidBlock<dim>::size + a];
      u.push_back(v);
    }
  }
  /// Index of the particle at p.
  std::size_t at(const Vec<dim>& p) const {
    for (std::size_t k = 0; k < x.size(); ++k)
      if ((x[k] - p).norm() < 1e-12) return k;
    return x.size();
  }
};

/// Largest difference of u, R, D and of the recovered displacement gradient between the part
/// and the whole block over the part's particles, relative to the largest |u| and |G|.
template <int dim>
std::pair<Real, Real> part_against_whole(int n, Real re, bool images, SurfaceTreatment surface) {
  const SymmetricBlock<dim> whole(n, re, false, false, surface), part(n, re, true, images, surface);
  using B = SolidBlock<dim>;
  Real diff = 0, scale = 0, gdiff = 0, gscale = 0;
  for (std::size_t p = 0; p < part.x.size(); ++p) {
    const std::size_t w = whole.at(part.x[p]);
    EXPECT_LT(w, whole.x.size());
    for (int r = 0; r < B::size; ++r) {
      const Real a = part.solution[static_cast<Eigen::Index>(p) * B::size + r];
      const Real b = whole.solution[static_cast<Eigen::Index>(w) * B::size + r];
      diff = std::max(diff, std::abs(a - b));
      scale = std::max(scale, std::abs(b));
    }
    const auto gp = displacement_gradient<dim>(static_cast<Index>(p), part.x, part.u, part.bonds, re, {},
                                               images ? std::span<const SymmetryPlane>(part.in.symmetry)
                                                      : std::span<const SymmetryPlane>());
    const auto gw = displacement_gradient<dim>(static_cast<Index>(w), whole.x, whole.u, whole.bonds, re);
    gdiff = std::max(gdiff, (gp - gw).template lpNorm<Eigen::Infinity>());
    gscale = std::max(gscale, gw.template lpNorm<Eigen::Infinity>());
  }
  return {diff / scale, gdiff / gscale};
}

TEST(SymmetryPlanes, QuarterEqualsWholeBlock2D) {
  for (const auto surface : {SurfaceTreatment::traction, SurfaceTreatment::springs})
    for (Real re : {2.1, 3.0}) {
      const auto [u, g] = part_against_whole<2>(6, re, true, surface);
      EXPECT_LT(u, 1e-10) << "re " << re << " surface " << static_cast<int>(surface);
      EXPECT_LT(g, 1e-10) << "re " << re << " surface " << static_cast<int>(surface);
      // Without the images the cut faces are free surfaces with a prescribed normal component.
      EXPECT_GT(part_against_whole<2>(6, re, false, surface).first, 1e-3) << "re " << re;
    }
}

TEST(SymmetryPlanes, EighthEqualsWholeBlock3D) {
  const auto [u, g] = part_against_whole<3>(3, 2.1, true, SurfaceTreatment::traction);
  EXPECT_LT(u, 1e-10);
  EXPECT_LT(g, 1e-10);
  EXPECT_GT(part_against_whole<3>(3, 2.1, false, SurfaceTreatment::traction).first, 1e-3);
}

/// Against brute force: the images a particle sees are the points of the mirrored lattice
/// [-4, 4]^2 outside the quarter within re of it, each once, with the flips of its quadrant; a
/// particle on a plane is not its own image.
TEST(SymmetryPlanes, MirrorPartnersMatchTheMirroredLattice) {
  const auto x = test::lattice_box<2>(0, 4);
  const std::vector<SymmetryPlane> planes = {{0, 0.0}, {1, 0.0}};
  auto usable = [](Index, Index) { return true; };
  for (const Real re : {2.1, 3.0}) {
    const auto bonds = neighbors::BondList<2>::from_positions(x, re);
    auto radius = [&](Index) { return re; };
    std::vector<MirrorPartner<2>> m;
    for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
      mirror_partners<2>(i, x, bonds, planes, radius, usable, m);
      std::size_t expected = 0;
      for (int b = -4; b <= 4; ++b)
        for (int a = -4; a <= 4; ++a)
          if ((a < 0 || b < 0) && (Vec<2>(a, b) - x[static_cast<std::size_t>(i)]).norm() < re) ++expected;
      EXPECT_EQ(m.size(), expected) << "particle " << i << " re " << re;
      for (const auto& p : m) {
        const Vec<2> image = x[static_cast<std::size_t>(i)] + p.dx;
        const Vec<2>& source = x[static_cast<std::size_t>(p.source)];
        EXPECT_EQ(p.flips, (image.x() < 0 ? 1u : 0u) | (image.y() < 0 ? 2u : 0u));
        EXPECT_NEAR(std::abs(image.x()), source.x(), 1e-12);
        EXPECT_NEAR(std::abs(image.y()), source.y(), 1e-12);
      }
    }
  }
  EXPECT_EQ(displacement_sign(1, 0), -1.0);
  EXPECT_EQ(displacement_sign(1, 1), 1.0);
  EXPECT_EQ(rotation_sign<2>(1, 0), -1.0);
  EXPECT_EQ(rotation_sign<2>(3, 0), 1.0);
  EXPECT_EQ(rotation_sign<3>(1, 0), 1.0);  // R_x of a mirror across x = c keeps its sign
  EXPECT_EQ(rotation_sign<3>(1, 1), -1.0);
}

}  // namespace
}  // namespace ryushi::structure
