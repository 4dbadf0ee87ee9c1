#include "ryushi/structure/solid_system.hpp"

#include <fmt/format.h>

#include <cmath>

#include <algorithm>
#include <limits>

#include "ryushi/core/error.hpp"
#include "ryushi/core/fields.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/kernels/pair_radius.hpp"
#include "ryushi/linsolve/row_assembly.hpp"
#include "ryushi/operators/local_fit.hpp"
#include "ryushi/structure/bond_neighbourhood.hpp"
#include "ryushi/structure/symmetry_planes.hpp"

namespace ryushi::structure {

std::vector<Index> number_unknowns(const std::vector<bool>& in_system) {
  std::vector<Index> unknown(in_system.size(), -1);
  Index k = 0;
  for (std::size_t i = 0; i < in_system.size(); ++i)
    if (in_system[i]) unknown[i] = k++;
  return unknown;
}

namespace {

/// The factors the rows of a particle are scaled by, so every row of the system is of order
/// one: a momentum row (a force per volume) by re^2/(2 mu), a traction row (a traction) by
/// re/(2 mu). Also what external_load_rhs multiplies a load by.
Real momentum_row_scale(Real re, Real mu) { return re * re / (2 * mu); }
Real traction_row_scale(Real re, Real mu) { return re / (2 * mu); }

constexpr Real full_neighbourhood_tolerance = 1e-8;  ///< |m_i| re / n_i below: a lattice interior
constexpr Real surface_cone_cosine = 0.5;            ///< no bond within 60 degrees of n: surface
constexpr Real shell_factor = 1.5;                   ///< nearest shell: bonds < 1.5 x the shortest

/// Everything the rows of one particle need from its neighbourhood (bonds in bond-list order).
template <int dim>
struct LocalRows {
  Real density = 0;                  ///< n_i
  Real re = 0;                       ///< re_i
  SolidRow row = SolidRow::pair;
  Vec<dim> normal = Vec<dim>::Zero();  ///< outward, for row == traction
  std::vector<Vec<dim>> q;           ///< gradient weights of the R and D rows (10)
  operators::LocalFitWeights<dim> fit;  ///< quadratic or cubic fit, for rows fit and traction
  /// The particles of fit and q when the cubic fit needed the extended neighbourhood
  /// (bond_neighbourhood.hpp); empty: the particle's bonds, in bond-list order.
  std::vector<Index> fit_partners;
  /// Images of partners across the symmetry planes (symmetry_planes.hpp), after the bonds in
  /// q and fit.
  std::vector<MirrorPartner<dim>> mirrors;
  bool degenerate = false;           ///< a needed fit is singular
  bool uniform_moduli = true;        ///< every partner has the particle's mu and lambda
  /// Gradient weights of a traction row at a bonded interface: from the partners of the
  /// particle's own body only (empty: lr.fit.gradient).
  std::vector<Vec<dim>> traction_q;
};

/// Outward normal estimate of a particle with a truncated neighbourhood: minus the sum of the
/// unit bond vectors of its nearest shell (bonds shorter than 1.5 times its shortest bond). The
/// shell sees only the particle's own face: one layer away from an edge, or where the spacing is
/// graded along the face, the weighted first moment m of the whole neighbourhood tilts, the
/// shell's unit vectors do not. Falls back to -m if the shell is balanced.
template <int dim>
Vec<dim> surface_normal(const std::vector<Vec<dim>>& dxs, const std::vector<Real>& ws, const Vec<dim>& m) {
  Real shortest = std::numeric_limits<Real>::max();
  for (std::size_t k = 0; k < dxs.size(); ++k)
    if (ws[k] > 0) shortest = std::min(shortest, dxs[k].norm());
  Vec<dim> sum = Vec<dim>::Zero();
  for (std::size_t k = 0; k < dxs.size(); ++k)
    if (ws[k] > 0 && dxs[k].norm() < shell_factor * shortest) sum += dxs[k].normalized();
  if (sum.norm() > 1e-8) return -sum.normalized();
  return -m.normalized();
}

/// The fit of a truncated particle: the cubic one over its extended neighbourhood where it is
/// asked for and regular, else the quadratic one over its bonds. False if that is singular too.
/// (The particle's own bonds do not determine a cubic at a face for re <= 3 l0, and where they
/// just do, as at re = 3.1 l0 with one bond on the fourth lattice line, or near a curved hole,
/// the fit is ill-conditioned: the plate with a hole gave SCF errors of 100 % and more.)
template <int dim, class RadiusOf, class Usable>
bool truncated_fit(const SolidSystemInput<dim>& in, Index i, const std::vector<Vec<dim>>& dxs,
                   const std::vector<Real>& ws, Real re_i, RadiusOf&& radius_of, Usable&& usable, LocalRows<dim>& lr) {
  const std::span<const Vec<dim>> dx(dxs);
  const std::span<const Real> w(ws);
  if (in.surface_fit_order >= 3) {
    std::vector<Vec<dim>> ext_dx;
    std::vector<Real> ext_w;
    const Real radius = extended_neighbourhood<dim>(i, in.x, *in.bonds, radius_of, usable, lr.fit_partners, ext_dx, ext_w);
    if (operators::polynomial_fit_weights<dim>(std::span<const Vec<dim>>(ext_dx), std::span<const Real>(ext_w), radius,
                                               3, lr.fit))
      return true;
    lr.fit_partners.clear();
  }
  return operators::quadratic_fit_weights<dim>(dx, w, re_i, lr.fit);
}

/// `ws_own`: the weights of the partners of the particle's own body (others zero); empty when
/// every partner is of its body. A traction row's gradient then comes from those partners only.
template <int dim, class RadiusOf, class Usable>
LocalRows<dim> local_rows(const SolidSystemInput<dim>& in, Index i, const std::vector<Vec<dim>>& dxs,
                          const std::vector<Real>& ws, const std::vector<Real>& ws_own, Real re_i,
                          RadiusOf&& radius_of, Usable&& usable) {
  LocalRows<dim> lr;
  lr.re = re_i;
  for (const Real w : ws) lr.density += w;
  if (!(lr.density > 0)) return lr;
  const std::span<const Vec<dim>> dx(dxs);
  const std::span<const Real> w(ws);
  const auto ii = static_cast<std::size_t>(i);
  if (in.surface == SurfaceTreatment::traction) {
    namespace place = ryushi::field::boundary_place;
    const Vec<dim> m = operators::first_moment<dim>(dx, w);
    const bool on_traction = !in.traction_normal.empty() && in.traction_normal[ii].squaredNorm() > 0;
    const std::uint8_t where = in.boundary_place.empty() ? place::unknown : in.boundary_place[ii];
    const bool on_shape_edge = where == place::edge || where == place::corner;
    if (on_traction || where != place::unknown || m.norm() * re_i / lr.density > full_neighbourhood_tolerance) {
      if (on_traction)
        lr.normal = in.traction_normal[ii].normalized();
      else if (on_shape_edge)
        lr.normal = in.boundary_normal[ii].normalized();
      else if (where == place::unknown)
        lr.normal = surface_normal<dim>(dxs, ws, m);
      bool outward_bond = where == place::inside;
      for (std::size_t k = 0; k < dxs.size() && !on_traction && where == place::unknown; ++k)
        outward_bond = outward_bond || (ws[k] > 0 && dxs[k].dot(lr.normal) > surface_cone_cosine * dxs[k].norm());
      lr.row = on_traction || on_shape_edge || !outward_bond ? SolidRow::traction : SolidRow::fit;
      lr.degenerate = !truncated_fit<dim>(in, i, dxs, ws, re_i, radius_of, usable, lr);
      lr.q = lr.fit.gradient;
      operators::LocalFitWeights<dim> own;
      if (!ws_own.empty() && lr.fit_partners.empty() &&
          operators::quadratic_fit_weights<dim>(dx, std::span<const Real>(ws_own), re_i, own)) {
        lr.traction_q = std::move(own.gradient);
      }
      return lr;
    }
  }
  operators::LocalFitWeights<dim> g;
  switch (in.form) {
    case RotationDivergenceForm::mps:
      lr.q.resize(dxs.size());
      for (std::size_t k = 0; k < dxs.size(); ++k)
        lr.q[k] = Real(dim) / lr.density * ws[k] / dxs[k].squaredNorm() * dxs[k];
      break;
    case RotationDivergenceForm::corrected:
      lr.degenerate = !operators::linear_fit_weights<dim>(dx, w, g);
      lr.q = std::move(g.gradient);
      break;
    case RotationDivergenceForm::cubic:
      if (operators::polynomial_fit_weights<dim>(dx, w, re_i, 3, g)) {
        lr.q = std::move(g.gradient);
        break;
      }
      [[fallthrough]];
    case RotationDivergenceForm::quadratic:
      // Falls back to the corrected gradient where the quadratic fit is singular.
      if (!operators::quadratic_fit_weights<dim>(dx, w, re_i, g))
        lr.degenerate = !operators::linear_fit_weights<dim>(dx, w, g);
      lr.q = std::move(g.gradient);
      break;
  }
  return lr;
}

/// The shear modulus of a bond between particles of moduli a and b: the harmonic mean, that of
/// two half-springs in series (the bond's flux through an interface midway is then exact).
Real bond_modulus(Real a, Real b) { return a == b ? a : 2 * a * b / (a + b); }

/// (curl-type) cross product coefficients: (a x b)_c = a_p b_q - a_q b_p, p = c+1, q = c+2.
constexpr int next(int c, int k) { return (c + k) % 3; }

}  // namespace

template <int dim>
SolidSystem assemble_solid_system(const SolidSystemInput<dim>& in) {
  using B = SolidBlock<dim>;
  const auto& bonds = *in.bonds;
  const auto& broken = bonds.template get<neighbors::bond_field::Broken>();
  auto radius_of = [&](Index i) { return in.radius_of(i); };
  auto usable = [&](Index j, Index b) {
    return !broken[static_cast<std::size_t>(b)] && in.unknown[static_cast<std::size_t>(j)] >= 0;
  };
  SolidSystem sys;
  for (std::size_t i = 0; i < in.unknown.size(); ++i)
    if (in.unknown[i] >= 0) sys.particle_of.push_back(static_cast<Index>(i));
  const auto blocks = static_cast<Index>(sys.particle_of.size());
  const Eigen::Index n = static_cast<Eigen::Index>(blocks) * B::size;
  sys.rhs = DenseVector::Zero(n);

  // Neighbourhood quantities, checked before assembly (no throw inside a parallel loop).
  std::vector<LocalRows<dim>> local(static_cast<std::size_t>(blocks));
  parallel_for(blocks, [&](Index k) {
    const Index i = sys.particle_of[static_cast<std::size_t>(k)];
    std::vector<Vec<dim>> dxs;
    std::vector<Real> ws;
    bond_neighbourhood<dim>(i, in.x, bonds, radius_of, usable, dxs, ws);
    std::vector<MirrorPartner<dim>> mirrors;
    mirror_partners<dim>(i, in.x, bonds, in.symmetry, radius_of, usable, mirrors);
    for (const auto& m : mirrors) {
      dxs.push_back(m.dx);
      ws.push_back(m.w);
    }
    // Partners of another body (a bonded interface): their weights left out of ws_own.
    const auto ii = static_cast<std::size_t>(i);
    std::vector<Real> ws_own;
    bool uniform_moduli = true;
    std::size_t entry = 0;
    bonds.for_each_bond(i, [&](Index j, Index b) {
      const auto jj = static_cast<std::size_t>(j), e = entry++;
      if (!usable(j, b)) return;
      if (in.mu[jj] != in.mu[ii] || in.lambda[jj] != in.lambda[ii]) uniform_moduli = false;
      if (!in.body.empty() && in.body[jj] != in.body[ii]) {
        if (ws_own.empty()) ws_own = ws;
        ws_own[e] = 0;
      }
    });
    for (std::size_t e = 0; e < mirrors.size() && !ws_own.empty(); ++e)
      if (in.body[static_cast<std::size_t>(mirrors[e].source)] != in.body[ii]) ws_own[entry + e] = 0;
    auto& lr = local[static_cast<std::size_t>(k)];
    lr = local_rows<dim>(in, i, dxs, ws, ws_own, radius_of(i), radius_of, usable);
    lr.mirrors = std::move(mirrors);
    lr.uniform_moduli = uniform_moduli;
  });
  for (Index k = 0; k < blocks; ++k) {
    const Index i = sys.particle_of[static_cast<std::size_t>(k)];
    const auto& lr = local[static_cast<std::size_t>(k)];
    const auto& xi = in.x[static_cast<std::size_t>(i)];
    const std::string at = fmt::format("({}, {}{})", xi[0], xi[1], dim == 3 ? fmt::format(", {}", xi[dim - 1]) : std::string());
    if (in.list_degenerate && (!(lr.density > 0) || lr.degenerate)) {
      sys.degenerate.push_back(i);
      continue;
    }
    if (!(lr.density > 0))
      throw DomainError(fmt::format("solid particle {} at {} has no bond within re = {} m: it is "
                                    "not connected to its body", i, at, lr.re));
    if (lr.degenerate)
      throw DomainError(fmt::format("solid particle {} at {}: its bonds do not span {} dimensions (or "
                                    "the quadratic basis), so the gradient of (10) is undefined there",
                                    i, at, dim));
  }
  if (!sys.degenerate.empty()) return sys;
  sys.normal.assign(static_cast<std::size_t>(blocks), {0, 0, 0});
  for (Index k = 0; k < blocks; ++k) {
    const auto& lr = local[static_cast<std::size_t>(k)];
    if (lr.row == SolidRow::traction)
      for (int a = 0; a < dim; ++a) sys.normal[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)] = lr.normal[a];
  }
  sys.row_kind.resize(static_cast<std::size_t>(blocks));
  sys.load_scale.resize(static_cast<std::size_t>(blocks));
  sys.prescribed.resize(static_cast<std::size_t>(blocks));
  for (Index k = 0; k < blocks; ++k) {
    const auto& lr = local[static_cast<std::size_t>(k)];
    const auto ii = static_cast<std::size_t>(sys.particle_of[static_cast<std::size_t>(k)]);
    sys.row_kind[static_cast<std::size_t>(k)] = lr.row;
    sys.load_scale[static_cast<std::size_t>(k)] = lr.row == SolidRow::traction ? traction_row_scale(lr.re, in.mu[ii])
                                                                               : momentum_row_scale(lr.re, in.mu[ii]);
    sys.prescribed[static_cast<std::size_t>(k)] = in.fixed.empty() ? 0 : in.fixed[ii];
  }

  // Each particle writes only its own rows (and rhs entries), straight into CSR
  // (linsolve/row_assembly.hpp): deterministic for any thread count.
  sys.matrix = linsolve::assemble_row_blocks(blocks, B::size, n, [&](Index k, linsolve::RowBlockSink& sink) {
    const Index i = sys.particle_of[static_cast<std::size_t>(k)];
    const auto ii = static_cast<std::size_t>(i);
    const auto& lr = local[static_cast<std::size_t>(k)];
    const Eigen::Index row0 = static_cast<Eigen::Index>(k) * B::size;
    auto emit = [&](Eigen::Index row, Eigen::Index column, Real value) {
      sink.add(static_cast<int>(row - row0), static_cast<int>(column), value);
    };
    auto col = [&](Index j, int c) {
      return static_cast<Eigen::Index>(in.unknown[static_cast<std::size_t>(j)]) * B::size + c;
    };
    const Real mu = in.mu[ii], lambda = in.lambda[ii];
    // Momentum rows as -(div sigma) = f (positive diagonal, like the traction rows: what the AMG
    // backends need), scaled by re^2/(2 mu).
    const Real scale = -momentum_row_scale(lr.re, mu);
    const Real tscale = traction_row_scale(lr.re, mu);  // traction rows
    const std::uint8_t fixed = in.fixed.empty() ? 0 : in.fixed[ii];
    const Real cm = 2 * Real(dim) / in.n0 * scale;
    auto free = [&](int a) { return !(fixed & (1u << a)); };

    // R and D rows: identity on R_i, D_i.
    for (int c = 0; c < B::rotation_components; ++c)
      emit(row0 + B::rotation(c), col(i, B::rotation(c)), 1.0);
    emit(row0 + B::divergence, col(i, B::divergence), 1.0);
    for (int a = 0; a < dim; ++a)
      if (!free(a)) emit(row0 + B::u(a), col(i, B::u(a)), 1.0);
    if (lr.row == SolidRow::traction) {
      // lambda D_i n_a - mu (R_i x n)_a (3D) or - mu R_i n_perp,a (2D); the grad u part per bond.
      for (int a = 0; a < dim; ++a) {
        if (!free(a)) continue;
        const Eigen::Index ra = row0 + B::u(a);
        emit(ra, col(i, B::divergence), tscale * lambda * lr.normal[a]);
        if constexpr (dim == 2) {
          const Real n_perp = a == 0 ? -lr.normal.y() : lr.normal.x();
          emit(ra, col(i, B::rotation(0)), -tscale * mu * n_perp);
        } else {
          // (R x n)_a = R_p n_q - R_q n_p.
          const int p = next(a, 1), q = next(a, 2);
          emit(ra, col(i, B::rotation(p)), -tscale * mu * lr.normal[q]);
          emit(ra, col(i, B::rotation(q)), tscale * mu * lr.normal[p]);
        }
      }
    }

    // The terms of partner j (fit, bond or mirror entry e) at dx from i; w: the pair weight (for
    // row (11)); flips: the image's reflections (symmetry_planes.hpp), 0 for a real partner.
    auto partner_terms = [&](Index j, std::size_t e, const Vec<dim>& dx, Real w, std::uint8_t flips) {
      // The moduli of j, and the bond's shear modulus (springs in series).
      const Real mu_ij = bond_modulus(mu, in.mu[static_cast<std::size_t>(j)]);
      const Real lambda_ij = bond_modulus(lambda, in.lambda[static_cast<std::size_t>(j)]);
      // Column `c` of partner j, with the image's sign.
      auto emit_j = [&](Eigen::Index row, int c, Real value) {
        const Real sign = c < dim ? displacement_sign(flips, c)
                          : c < B::divergence ? rotation_sign<dim>(flips, c - dim) : Real{1};
        emit(row, col(j, c), sign * value);
      };
      const Vec<dim> q = lr.q[e];
      const Real r = dx.norm();
      // (10): grad u_i = sum_j (u_j - u_i) q_j^T; D_i = sum (u_j - u_i).q, R_i = sum
      // (u_j - u_i).(-q_y, q_x) (2D) or sum q x (u_j - u_i) (3D).
      if constexpr (dim == 2) {
        const Vec<2> s(-q.y(), q.x());
        for (int a = 0; a < 2; ++a) {
          emit_j(row0 + B::rotation(0), B::u(a), -s[a]);
          emit(row0 + B::rotation(0), col(i, B::u(a)), s[a]);
        }
      } else {
        for (int c = 0; c < 3; ++c) {
          const int a = next(c, 1), bb = next(c, 2);  // (q x v)_c = q_a v_bb - q_bb v_a
          emit_j(row0 + B::rotation(c), B::u(bb), -q[a]);
          emit(row0 + B::rotation(c), col(i, B::u(bb)), q[a]);
          emit_j(row0 + B::rotation(c), B::u(a), q[bb]);
          emit(row0 + B::rotation(c), col(i, B::u(a)), -q[bb]);
        }
      }
      for (int a = 0; a < dim; ++a) {
        emit_j(row0 + B::divergence, B::u(a), -q[a]);
        emit(row0 + B::divergence, col(i, B::u(a)), q[a]);
      }

      if (lr.row == SolidRow::traction) {
        // 2 mu sum_j (u_j - u_i)(g_j . n), component a.
        const Real h = tscale * 2 * mu * (lr.traction_q.empty() ? lr.q[e] : lr.traction_q[e]).dot(lr.normal);
        for (int a = 0; a < dim; ++a) {
          if (!free(a)) continue;
          emit_j(row0 + B::u(a), B::u(a), h);
          emit(row0 + B::u(a), col(i, B::u(a)), -h);
        }
        return;
      }
      if (lr.row == SolidRow::fit && !lr.uniform_moduli) {
        // Moduli that differ across the neighbourhood: (11) with the bond's moduli, the fit's
        // Laplacian weight l_e in place of 2d/n0 w / r^2 (exact for linear u as (11) is on the
        // lattice, and for a uniform strain of layers of one nu side by side).
        const Real le = scale * lr.fit.laplacian[e];
        for (int a = 0; a < dim; ++a) {
          if (!free(a)) continue;
          const Eigen::Index ra = row0 + B::u(a);
          emit_j(ra, B::u(a), le * 2 * mu_ij);
          emit(ra, col(i, B::u(a)), -le * 2 * mu_ij);
          emit_j(ra, B::divergence, le * lambda_ij * dx[a] / 2);
          emit(ra, col(i, B::divergence), le * lambda_ij * dx[a] / 2);
          if constexpr (dim == 2) {
            const Real sr = a == 0 ? -dx.y() : dx.x();
            emit_j(ra, B::rotation(0), -le * mu_ij * sr / 2);
            emit(ra, col(i, B::rotation(0)), -le * mu_ij * sr / 2);
          } else {
            const int p = next(a, 1), qq = next(a, 2);
            const Real hr = le * mu_ij / 2;
            emit_j(ra, B::rotation(qq), hr * dx[p]);
            emit(ra, col(i, B::rotation(qq)), hr * dx[p]);
            emit_j(ra, B::rotation(p), -hr * dx[qq]);
            emit(ra, col(i, B::rotation(p)), -hr * dx[qq]);
          }
        }
        return;
      }
      if (lr.row == SolidRow::fit) {
        // 2 mu lap u + mu curl R + lambda grad D, all from the quadratic fit.
        // 2 mu lap u + mu curl R + lambda grad D, all from the quadratic fit (one material).
        const Real l = scale * 2 * mu * lr.fit.laplacian[e];
        const Vec<dim> g = scale * lr.fit.gradient[e];
        for (int a = 0; a < dim; ++a) {
          if (!free(a)) continue;
          const Eigen::Index ra = row0 + B::u(a);
          emit_j(ra, B::u(a), l);
          emit(ra, col(i, B::u(a)), -l);
          emit_j(ra, B::divergence, lambda * g[a]);
          emit(ra, col(i, B::divergence), -lambda * g[a]);
          if constexpr (dim == 2) {
            // curl of the scalar R: (R_y, -R_x).
            const Real c = a == 0 ? g.y() : -g.x();
            emit_j(ra, B::rotation(0), mu * c);
            emit(ra, col(i, B::rotation(0)), -mu * c);
          } else {
            // (curl R)_a = d_p R_q - d_q R_p.
            const int p = next(a, 1), qq = next(a, 2);
            emit_j(ra, B::rotation(qq), mu * g[p]);
            emit(ra, col(i, B::rotation(qq)), -mu * g[p]);
            emit_j(ra, B::rotation(p), -mu * g[qq]);
            emit(ra, col(i, B::rotation(p)), mu * g[qq]);
          }
        }
        return;
      }
      // (11), component a.
      const Vec<dim> t = dx / r;
      const Real h = cm * w;
      // (11) with the bond's moduli mu_ij, lambda_ij in every term (the seed's springs, each
      // with its own constants; antisymmetric in i, j for any moduli).
      for (int a = 0; a < dim; ++a) {
        if (!free(a)) continue;
        const Eigen::Index ra = row0 + B::u(a);
        emit_j(ra, B::u(a), h * 2 * mu_ij / (r * r));
        emit(ra, col(i, B::u(a)), -h * 2 * mu_ij / (r * r));
        const Real hd = h * lambda_ij / (2 * r) * t[a];
        emit_j(ra, B::divergence, hd);
        emit(ra, col(i, B::divergence), hd);
        if constexpr (dim == 2) {
          const Real s_a = a == 0 ? -t.y() : t.x();
          const Real hr = -h * mu_ij / (2 * r) * s_a;
          emit_j(ra, B::rotation(0), hr);
          emit(ra, col(i, B::rotation(0)), hr);
        } else {
          // (t x R)_a = t_p R_q - t_q R_p.
          const int p = next(a, 1), qq = next(a, 2);
          const Real hr = h * mu_ij / (2 * r);
          emit_j(ra, B::rotation(qq), hr * t[p]);
          emit(ra, col(i, B::rotation(qq)), hr * t[p]);
          emit_j(ra, B::rotation(p), -hr * t[qq]);
          emit(ra, col(i, B::rotation(p)), -hr * t[qq]);
        }
      }
    };
    auto dx_of = [&](Index j) { return Vec<dim>(in.x[static_cast<std::size_t>(j)] - in.x[ii]); };
    if (!lr.fit_partners.empty()) {
      for (std::size_t e = 0; e < lr.fit_partners.size(); ++e)
        partner_terms(lr.fit_partners[e], e, dx_of(lr.fit_partners[e]), 0, 0);
    } else {
      std::size_t entry = 0;
      bonds.for_each_bond(i, [&](Index j, Index b) {
        const std::size_t e = entry++;
        if (!usable(j, b)) return;
        const Real w = kernels::pair_weight(dx_of(j).norm(), lr.re, radius_of(j));
        if (w != 0) partner_terms(j, e, dx_of(j), w, 0);
      });
      for (const auto& m : lr.mirrors) partner_terms(m.source, entry++, m.dx, m.w, m.flips);
    }
    for (int a = 0; a < dim; ++a) {
      const Eigen::Index ra = row0 + B::u(a);
      if (!free(a)) sys.rhs[ra] = in.fixed_value[ii][a];
      else if (lr.row == SolidRow::traction) sys.rhs[ra] = in.traction.empty() ? 0 : tscale * in.traction[ii][a];
      else if (!in.body_force.empty()) sys.rhs[ra] = -scale * in.body_force[ii][a];
    }
  });
  return sys;
}

template <int dim>
DenseVector load_rhs(const SolidSystem& sys, std::span<const Vec<dim>> fixed_value, std::span<const Vec<dim>> traction,
                     std::span<const Vec<dim>> body_force) {
  using B = SolidBlock<dim>;
  DenseVector rhs = DenseVector::Zero(static_cast<Eigen::Index>(sys.particle_of.size()) * B::size);
  for (std::size_t k = 0; k < sys.particle_of.size(); ++k) {
    const auto i = static_cast<std::size_t>(sys.particle_of[k]);
    const Eigen::Index o = static_cast<Eigen::Index>(k) * B::size;
    for (int a = 0; a < dim; ++a) {
      if (sys.prescribed[k] & (1u << a))
        rhs[o + B::u(a)] = fixed_value.empty() ? 0 : fixed_value[i][a];
      else if (sys.row_kind[k] == SolidRow::traction)
        rhs[o + B::u(a)] = traction.empty() ? 0 : sys.load_scale[k] * traction[i][a];
      else
        rhs[o + B::u(a)] = body_force.empty() ? 0 : sys.load_scale[k] * body_force[i][a];
    }
  }
  return rhs;
}

template <int dim>
DenseVector external_load_rhs(const SolidSystem& sys, std::span<const Vec<dim>> force, std::span<const Real> spacing,
                              Real l0, Vec<dim>* applied, Vec<dim>* on_supports) {
  using B = SolidBlock<dim>;
  DenseVector extra = DenseVector::Zero(static_cast<Eigen::Index>(sys.particle_of.size()) * B::size);
  Vec<dim> total = Vec<dim>::Zero(), held = Vec<dim>::Zero();
  for (std::size_t k = 0; k < sys.particle_of.size(); ++k) {
    const auto i = static_cast<std::size_t>(sys.particle_of[k]);
    const Vec<dim>& f = force[i];
    if (f.isZero(0)) continue;
    const Real h = spacing.empty() ? l0 : spacing[i];
    // A traction row takes the force over the particle's face, a momentum row over its volume.
    const Real measure = std::pow(h, sys.row_kind[k] == SolidRow::traction ? dim - 1 : dim);
    const Eigen::Index o = static_cast<Eigen::Index>(k) * B::size;
    for (int a = 0; a < dim; ++a) {
      if (sys.prescribed[k] & (1u << a)) {
        held[a] += f[a];
        continue;
      }
      extra[o + B::u(a)] = sys.load_scale[k] * f[a] / measure;
      total[a] += f[a];
    }
  }
  if (applied) *applied = total;
  if (on_supports) *on_supports = held;
  return extra;
}

template <int dim>
SolidSystemInput<dim> homogeneous_solid_input(std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds,
                                              Real mu, Real lambda, Real re, Real n0) {
  const std::size_t n = x.size();
  SolidSystemInput<dim> in;
  in.x = x;
  in.bonds = &bonds;
  in.unknown = number_unknowns(std::vector<bool>(n, true));
  in.mu.assign(n, mu);
  in.lambda.assign(n, lambda);
  in.body_force.assign(n, Vec<dim>::Zero());
  in.fixed.assign(n, 0);
  in.fixed_value.assign(n, Vec<dim>::Zero());
  in.re = re;
  in.n0 = n0;
  return in;
}

template SolidSystemInput<2> homogeneous_solid_input<2>(std::span<const Vec<2>>, const neighbors::BondList<2>&, Real,
                                                        Real, Real, Real);
template SolidSystemInput<3> homogeneous_solid_input<3>(std::span<const Vec<3>>, const neighbors::BondList<3>&, Real,
                                                        Real, Real, Real);
template SolidSystem assemble_solid_system<2>(const SolidSystemInput<2>&);
template DenseVector load_rhs<2>(const SolidSystem&, std::span<const Vec<2>>, std::span<const Vec<2>>,
                                 std::span<const Vec<2>>);
template DenseVector load_rhs<3>(const SolidSystem&, std::span<const Vec<3>>, std::span<const Vec<3>>,
                                 std::span<const Vec<3>>);
template DenseVector external_load_rhs<2>(const SolidSystem&, std::span<const Vec<2>>, std::span<const Real>, Real,
                                          Vec<2>*, Vec<2>*);
template DenseVector external_load_rhs<3>(const SolidSystem&, std::span<const Vec<3>>, std::span<const Real>, Real,
                                          Vec<3>*, Vec<3>*);
template SolidSystem assemble_solid_system<3>(const SolidSystemInput<3>&);

}  // namespace ryushi::structure
