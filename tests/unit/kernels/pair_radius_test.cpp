#include "ryushi/kernels/pair_radius.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ryushi/kernels/lattice_constants.hpp"

namespace ryushi::kernels {
namespace {

TEST(PairRadius, IsTheMeanOfTheParticleRadii) {
  static_assert(particle_radius(3.0, 0.5) == 1.5);
  static_assert(pair_radius(1.0, 2.0) == 1.5);
  EXPECT_DOUBLE_EQ(pair_radius(0.3, 0.3), 0.3);  // uniform spacing: the single re
  EXPECT_DOUBLE_EQ(pair_weight(1.0, 3.0, 3.0), weight(1.0, 3.0));
  EXPECT_DOUBLE_EQ(pair_weight(1.0, 2.0, 4.0), 2.0);  // w(1, 3) = 3 - 1
  EXPECT_TRUE(within_pair_radius(1.4, 1.0, 2.0));
  EXPECT_FALSE(within_pair_radius(1.5, 1.0, 2.0));  // strict, like weight()
  EXPECT_EQ(pair_weight(1.5, 1.0, 2.0), 0.0);
}

// n0 of a lattice of spacing l at re_i = (re/l0) l, summed by brute force with the pair
// weight, is the lattice constant at re/l0 for every l (w is scale-free).
template <int dim>
Real brute_force_n0(Real re_over_l0, Real l) {
  const Real re = particle_radius(re_over_l0, l);
  const int m = static_cast<int>(std::ceil(re_over_l0)) + 1;
  const int mz = dim == 3 ? m : 0;
  Real n = 0;
  for (int kz = -mz; kz <= mz; ++kz)
    for (int ky = -m; ky <= m; ++ky)
      for (int kx = -m; kx <= m; ++kx) {
        const Real r = l * std::sqrt(Real(kx * kx + ky * ky + kz * kz));
        n += pair_weight(r, re, re);
      }
  return n;
}

TEST(PairRadius, LatticeNumberDensityDoesNotDependOnTheSpacing) {
  for (const Real ratio : {2.1, 3.0, 4.0})
    for (const Real l : {1e-3, 0.37, 1.0, 25.0}) {
      EXPECT_NEAR(brute_force_n0<2>(ratio, l), lattice_constants<2>(ratio).n0, 1e-12 * lattice_constants<2>(ratio).n0)
          << "2D re/l0 = " << ratio << ", l = " << l;
      EXPECT_NEAR(brute_force_n0<3>(ratio, l), lattice_constants<3>(ratio).n0, 1e-12 * lattice_constants<3>(ratio).n0)
          << "3D re/l0 = " << ratio << ", l = " << l;
    }
}

// A graded 2D arrangement: rings of radius r_k = q^k around the origin, n_theta per ring,
// spacing l_k = r_k (q - 1). Every pair within its pair radius is within search_radius, the
// neighbour relation and the weights are symmetric, and some pairs of unequal spacing are
// neighbours of one particle only under the particle's own radius (so the pair radius matters).
TEST(PairRadius, GradedArrangementHasSymmetricNeighboursWithinTheSearchRadius) {
  const Real q = 1.15, ratio = 3.0;
  const int rings = 12, per_ring = 40;
  std::vector<Vec<2>> x;
  std::vector<Real> l;
  for (int k = 0; k < rings; ++k) {
    const Real r = std::pow(q, k);
    for (int j = 0; j < per_ring; ++j) {
      const Real t = 2 * M_PI * (j + 0.5 * (k % 2)) / per_ring;
      x.emplace_back(r * std::cos(t), r * std::sin(t));
      l.push_back(r * (q - 1));
    }
  }
  const Real cutoff = search_radius(ratio, l);
  EXPECT_DOUBLE_EQ(cutoff, ratio * std::pow(q, rings - 1) * (q - 1));
  int pairs = 0, one_sided = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (i == j) continue;
      const Real r = (x[j] - x[i]).norm();
      const Real rei = particle_radius(ratio, l[i]), rej = particle_radius(ratio, l[j]);
      const bool ij = within_pair_radius(r, rei, rej);
      ASSERT_EQ(ij, within_pair_radius(r, rej, rei)) << i << " " << j;
      ASSERT_EQ(pair_weight(r, rei, rej), pair_weight(r, rej, rei)) << i << " " << j;
      if (!ij) continue;
      ++pairs;
      EXPECT_LT(r, cutoff);
      EXPECT_GT(pair_weight(r, rei, rej), 0.0);
      if ((r < rei) != (r < rej)) ++one_sided;
    }
  EXPECT_GT(pairs, 0);
  EXPECT_GT(one_sided, 0);  // per-particle radii alone would give an unsymmetric relation here
  EXPECT_EQ(search_radius(ratio, std::vector<Real>{}), 0.0);
}

}  // namespace
}  // namespace ryushi::kernels
