#include "ryushi/structure/spring_network.hpp"

#include <cmath>

#include "ryushi/kernels/pair_radius.hpp"
#include "ryushi/linsolve/row_assembly.hpp"

namespace ryushi::structure {

namespace {

Real harmonic(Real a, Real b) { return a == b ? a : 2 * a * b / (a + b); }

}  // namespace

template <int dim>
SparseMatrix spring_network_matrix(const SolidSystemInput<dim>& in, const SolidSystem& sys, Real shear_share) {
  using Block = Eigen::Matrix<Real, dim, dim>;
  const auto& bonds = *in.bonds;
  const auto& broken = bonds.template get<neighbors::bond_field::Broken>();
  const auto blocks = static_cast<Index>(sys.particle_of.size());
  const Eigen::Index n = static_cast<Eigen::Index>(blocks) * dim;
  const Real c0 = 2 * Real(dim) / in.n0;
  return linsolve::assemble_row_blocks(blocks, dim, n, [&](Index k, linsolve::RowBlockSink& sink) {
    const Index i = sys.particle_of[static_cast<std::size_t>(k)];
    const auto ii = static_cast<std::size_t>(i);
    const std::uint8_t fixed_i = sys.prescribed[static_cast<std::size_t>(k)];
    for (int a = 0; a < dim; ++a)
      if (fixed_i & (1u << a)) sink.add(a, static_cast<int>(k * dim + a), 1.0);
    Block diag = Block::Zero();
    bonds.for_each_bond(i, [&](Index j, Index b) {
      const auto jj = static_cast<std::size_t>(j);
      const Index kj = in.unknown[jj];
      if (broken[static_cast<std::size_t>(b)] || kj < 0) return;
      const Vec<dim> dx = in.x[jj] - in.x[ii];
      const Real r = dx.norm();
      const Real w = kernels::pair_weight(r, in.radius_of(i), in.radius_of(j));
      if (!(w > 0)) return;
      const Vec<dim> t = dx / r;
      const Real mu = harmonic(in.mu[ii], in.mu[jj]), lambda = harmonic(in.lambda[ii], in.lambda[jj]);
      const Block spring = c0 * w / (r * r) *
                              (shear_share * mu * Block::Identity() + Real(dim + 2) / 2 * (lambda + mu) * t * t.transpose());
      diag += spring / (2 * in.mu[ii]) * in.radius_of(i) * in.radius_of(i);
      const Real s = in.radius_of(i) * in.radius_of(j) / (2 * std::sqrt(in.mu[ii] * in.mu[jj]));
      const std::uint8_t fixed_j = sys.prescribed[static_cast<std::size_t>(kj)];
      for (int a = 0; a < dim; ++a) {
        if (fixed_i & (1u << a)) continue;
        for (int c = 0; c < dim; ++c)
          if (!(fixed_j & (1u << c))) sink.add(a, static_cast<int>(kj * dim + c), -s * spring(a, c));
      }
    });
    for (int a = 0; a < dim; ++a) {
      if (fixed_i & (1u << a)) continue;
      for (int c = 0; c < dim; ++c)
        if (!(fixed_i & (1u << c))) sink.add(a, static_cast<int>(k * dim + c), diag(a, c));
    }
  });
}

template SparseMatrix spring_network_matrix<2>(const SolidSystemInput<2>&, const SolidSystem&, Real);
template SparseMatrix spring_network_matrix<3>(const SolidSystemInput<3>&, const SolidSystem&, Real);

}  // namespace ryushi::structure
