#include "ryushi/structure/solid_system.hpp"

#include <fmt/format.h>

#include <Eigen/LU>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/kernels/weight.hpp"

namespace ryushi::structure {

std::vector<Index> number_unknowns(const std::vector<bool>& in_system) {
  std::vector<Index> unknown(in_system.size(), -1);
  Index k = 0;
  for (std::size_t i = 0; i < in_system.size(); ++i)
    if (in_system[i]) unknown[i] = k++;
  return unknown;
}

namespace {

/// q_j for the bonds dx_j with weights w_j (w = 0: unusable bond, q = 0). False if the
/// moment matrix of the form is singular (bonds that do not span the space).
template <int dim>
bool gradient_weights(RotationDivergenceForm form, const std::vector<Vec<dim>>& dxs,
                      const std::vector<Real>& ws, Real re, Real ni, std::vector<Vec<dim>>& q) {
  using Mat = Eigen::Matrix<Real, dim, dim>;
  q.assign(dxs.size(), Vec<dim>::Zero());
  if (form == RotationDivergenceForm::mps) {
    for (std::size_t k = 0; k < dxs.size(); ++k) q[k] = Real(dim) / ni * ws[k] / dxs[k].squaredNorm() * dxs[k];
    return true;
  }
  if (form == RotationDivergenceForm::corrected) {
    Mat m = Mat::Zero();
    for (std::size_t k = 0; k < dxs.size(); ++k) m += ws[k] / dxs[k].squaredNorm() * dxs[k] * dxs[k].transpose();
    Eigen::FullPivLU<Mat> lu(m);
    if (lu.rank() < dim) return false;
    const Mat inv = lu.inverse();
    for (std::size_t k = 0; k < dxs.size(); ++k) q[k] = inv * (ws[k] / dxs[k].squaredNorm() * dxs[k]);
    return true;
  }
  // quadratic: weighted least squares on the basis (dx, dx_a dx_b / re); the gradient is the
  // linear part of the fit.
  constexpr int nb = dim + dim * (dim + 1) / 2;
  using Basis = Eigen::Matrix<Real, nb, 1>;
  auto basis = [&](const Vec<dim>& dx) {
    Basis p;
    int c = 0;
    for (int a = 0; a < dim; ++a) p[c++] = dx[a];
    for (int a = 0; a < dim; ++a)
      for (int b = a; b < dim; ++b) p[c++] = dx[a] * dx[b] / re;
    return p;
  };
  Eigen::Matrix<Real, nb, nb> m = Eigen::Matrix<Real, nb, nb>::Zero();
  for (std::size_t k = 0; k < dxs.size(); ++k) {
    const Basis p = basis(dxs[k]);
    m += ws[k] / dxs[k].squaredNorm() * p * p.transpose();
  }
  Eigen::FullPivLU<Eigen::Matrix<Real, nb, nb>> lu(m);
  if (lu.rank() < nb)
    return gradient_weights<dim>(RotationDivergenceForm::corrected, dxs, ws, re, ni, q);
  const Eigen::Matrix<Real, nb, nb> inv = lu.inverse();
  for (std::size_t k = 0; k < dxs.size(); ++k)
    q[k] = (inv * (ws[k] / dxs[k].squaredNorm() * basis(dxs[k]))).template head<dim>();
  return true;
}

}  // namespace

template <int dim>
SolidSystem assemble_solid_system(const SolidSystemInput<dim>& in) {
  using B = SolidBlock<dim>;
  using Triplet = Eigen::Triplet<Real>;
  const auto& bonds = *in.bonds;
  const auto& broken = bonds.template get<neighbors::bond_field::Broken>();
  auto usable = [&](Index j, Index b) {
    return !broken[static_cast<std::size_t>(b)] && in.unknown[static_cast<std::size_t>(j)] >= 0;
  };
  SolidSystem sys;
  for (std::size_t i = 0; i < in.unknown.size(); ++i)
    if (in.unknown[i] >= 0) sys.particle_of.push_back(static_cast<Index>(i));
  const auto blocks = static_cast<Index>(sys.particle_of.size());
  const Eigen::Index n = static_cast<Eigen::Index>(blocks) * B::size;
  sys.rhs = DenseVector::Zero(n);
  std::vector<std::vector<Triplet>> rows(static_cast<std::size_t>(blocks));

  // n_i over the particle's own bonds; checked before assembly (no throw inside a parallel loop).
  // and the weights q_ij of the gradient in (10), grad u_i = sum_j (u_j - u_i) q_ij^T.
  std::vector<Real> density(static_cast<std::size_t>(blocks), 0.0);
  std::vector<std::vector<Vec<dim>>> weights(static_cast<std::size_t>(blocks));
  std::vector<std::uint8_t> degenerate(static_cast<std::size_t>(blocks), 0);
  parallel_for(blocks, [&](Index k) {
    const Index i = sys.particle_of[static_cast<std::size_t>(k)];
    Real ni = 0;
    std::vector<Vec<dim>> dxs;
    std::vector<Real> ws;
    bonds.for_each_bond(i, [&](Index j, Index b) {
      const Vec<dim> dx = in.x[static_cast<std::size_t>(j)] - in.x[static_cast<std::size_t>(i)];
      const Real w = usable(j, b) ? kernels::weight(dx.norm(), in.re) : 0;
      ni += w;
      dxs.push_back(dx);
      ws.push_back(w);
    });
    density[static_cast<std::size_t>(k)] = ni;
    if (ni > 0) degenerate[static_cast<std::size_t>(k)] = !gradient_weights<dim>(in.form, dxs, ws, in.re, ni, weights[static_cast<std::size_t>(k)]);
  });
  for (Index k = 0; k < blocks; ++k)
    if (degenerate[static_cast<std::size_t>(k)] && density[static_cast<std::size_t>(k)] > 0) {
      const Index i = sys.particle_of[static_cast<std::size_t>(k)];
      throw DomainError(fmt::format("solid particle {}: its bonds do not span {} dimensions, so the "
                                    "corrected gradient of (10) is undefined", i, dim));
    }
  for (Index k = 0; k < blocks; ++k)
    if (!(density[static_cast<std::size_t>(k)] > 0)) {
      const Index i = sys.particle_of[static_cast<std::size_t>(k)];
      const auto& xi = in.x[static_cast<std::size_t>(i)];
      throw DomainError(fmt::format("solid particle {} at ({}, {}{}) has no bond within re = {} m: it is "
                                    "not connected to its body", i, xi[0], xi[1],
                                    dim == 3 ? fmt::format(", {}", xi[dim - 1]) : std::string(), in.re));
    }

  parallel_for(blocks, [&](Index k) {
    const Index i = sys.particle_of[static_cast<std::size_t>(k)];
    const auto ii = static_cast<std::size_t>(i);
    auto& out = rows[static_cast<std::size_t>(k)];
    const Eigen::Index row0 = static_cast<Eigen::Index>(k) * B::size;
    auto col = [&](Index j, int c) {
      return static_cast<Eigen::Index>(in.unknown[static_cast<std::size_t>(j)]) * B::size + c;
    };
    const auto& q_of = weights[static_cast<std::size_t>(k)];
    std::size_t entry = 0;
    const Real mu = in.mu[ii], lambda = in.lambda[ii];
    const Real scale = in.re * in.re / (2 * mu);  // momentum rows
    const std::uint8_t fixed = in.fixed.empty() ? 0 : in.fixed[ii];
    const Real cm = 2 * Real(dim) / in.n0 * scale;

    // R and D rows: identity on R_i, D_i.
    for (int c = 0; c < B::rotation_components; ++c)
      out.emplace_back(row0 + B::rotation(c), col(i, B::rotation(c)), 1.0);
    out.emplace_back(row0 + B::divergence, col(i, B::divergence), 1.0);
    for (int a = 0; a < dim; ++a)
      if (fixed & (1u << a)) out.emplace_back(row0 + B::u(a), col(i, B::u(a)), 1.0);

    bonds.for_each_bond(i, [&](Index j, Index b) {
      const Vec<dim> q = q_of[entry++];
      if (!usable(j, b)) return;
      const Vec<dim> dx = in.x[static_cast<std::size_t>(j)] - in.x[ii];
      const Real r = dx.norm(), w = kernels::weight(r, in.re);
      if (w == 0) return;
      const Vec<dim> t = dx / r;
      // (10): grad u_i = sum_j (u_j - u_i) q_j^T, q_j = C_i w (x_j - x_i)/r^2 (= d/n_i w t/r for
      // form mps); D_i = sum (u_j - u_i).q, R_i = sum (u_j - u_i).(-q_y, q_x) (2D) or
      // sum q x (u_j - u_i) (3D).
      if constexpr (dim == 2) {
        const Vec<2> s(-q.y(), q.x());
        for (int a = 0; a < 2; ++a) {
          out.emplace_back(row0 + B::rotation(0), col(j, B::u(a)), -s[a]);
          out.emplace_back(row0 + B::rotation(0), col(i, B::u(a)), s[a]);
        }
      } else {
        // (t x v)_c = eps_cab t_a v_b.
        for (int c = 0; c < 3; ++c) {
          const int a = (c + 1) % 3, bb = (c + 2) % 3;  // (t x v)_c = t_a v_bb - t_bb v_a
          out.emplace_back(row0 + B::rotation(c), col(j, B::u(bb)), -q[a]);
          out.emplace_back(row0 + B::rotation(c), col(i, B::u(bb)), q[a]);
          out.emplace_back(row0 + B::rotation(c), col(j, B::u(a)), q[bb]);
          out.emplace_back(row0 + B::rotation(c), col(i, B::u(a)), -q[bb]);
        }
      }
      for (int a = 0; a < dim; ++a) {
        out.emplace_back(row0 + B::divergence, col(j, B::u(a)), -q[a]);
        out.emplace_back(row0 + B::divergence, col(i, B::u(a)), q[a]);
      }
      // (11), component a.
      const Real h = cm * w;
      for (int a = 0; a < dim; ++a) {
        if (fixed & (1u << a)) continue;
        const Eigen::Index ra = row0 + B::u(a);
        out.emplace_back(ra, col(j, B::u(a)), h * 2 * mu / (r * r));
        out.emplace_back(ra, col(i, B::u(a)), -h * 2 * mu / (r * r));
        const Real hd = h * lambda / (2 * r) * t[a];
        out.emplace_back(ra, col(j, B::divergence), hd);
        out.emplace_back(ra, col(i, B::divergence), hd);
        if constexpr (dim == 2) {
          const Real s_a = a == 0 ? -t.y() : t.x();
          const Real hr = -h * mu / (2 * r) * s_a;
          out.emplace_back(ra, col(j, B::rotation(0)), hr);
          out.emplace_back(ra, col(i, B::rotation(0)), hr);
        } else {
          // (t x R)_a = t_p R_q - t_q R_p, p = a+1, q = a+2.
          const int p = (a + 1) % 3, q = (a + 2) % 3;
          const Real hr = h * mu / (2 * r);
          out.emplace_back(ra, col(j, B::rotation(q)), hr * t[p]);
          out.emplace_back(ra, col(i, B::rotation(q)), hr * t[p]);
          out.emplace_back(ra, col(j, B::rotation(p)), -hr * t[q]);
          out.emplace_back(ra, col(i, B::rotation(p)), -hr * t[q]);
        }
      }
    });
    for (int a = 0; a < dim; ++a) {
      const Eigen::Index ra = row0 + B::u(a);
      if (fixed & (1u << a)) sys.rhs[ra] = in.fixed_value[ii][a];
      else if (!in.body_force.empty()) sys.rhs[ra] = -scale * in.body_force[ii][a];
    }
  });

  std::size_t total = 0;
  for (const auto& r : rows) total += r.size();
  std::vector<Triplet> all;
  all.reserve(total);
  for (const auto& r : rows) all.insert(all.end(), r.begin(), r.end());
  sys.matrix.resize(n, n);
  sys.matrix.setFromTriplets(all.begin(), all.end());
  sys.matrix.makeCompressed();
  return sys;
}

template SolidSystem assemble_solid_system<2>(const SolidSystemInput<2>&);
template SolidSystem assemble_solid_system<3>(const SolidSystemInput<3>&);

}  // namespace ryushi::structure
