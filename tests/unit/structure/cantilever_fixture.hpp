#pragma once
// The seed's cantilever on the node lattice (17 x 9 particles for L = 16 l0, D = 8 l0) with
// `clamp_columns` extra columns at x = -l0, -2 l0, ... carrying the exact Timoshenko
// displacement, parabolic shear traction at x = L; solved with Eigen's SparseLU.
#include <Eigen/SparseLU>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/exact_solutions.hpp"
#include "ryushi/structure/solid_system.hpp"
#include "ryushi/structure/traction_load.hpp"

namespace ryushi::structure::test {

struct CantileverResult {
  Real tip = 0, tip_exact = 0;
  Real l2_error = 0;  ///< relative, over the beam particles (x >= 0)
  Index beam_particles = 0, clamp_particles = 0;
};

struct CantileverOptions {
  Real re_over_l0 = 3.0;
  int clamp_columns = 4;
  bool prescribe_face = false;  ///< also prescribe the exact displacement at x = 0
  Real length = 24, depth = 12;
  int nx = 17;
  RotationDivergenceForm form = RotationDivergenceForm::quadratic;
  SurfaceTreatment surface = SurfaceTreatment::springs;
  int surface_fit_order = 2;      ///< traction: SolidSystemInput::surface_fit_order
  Real surface_margin = 0;      ///< springs: exact solution of a beam deeper by 2 margin l0
};

/// Beam [0, length] x [-depth/2, depth/2] on a square lattice of nx columns (l0 = length/(nx-1)).
inline CantileverResult solve_cantilever(const CantileverOptions& o = {}) {
  const Real re_over_l0 = o.re_over_l0, length = o.length, depth = o.depth, surface_margin = o.surface_margin;
  const int clamp_columns = o.clamp_columns, nx = o.nx;
  const bool prescribe_face = o.prescribe_face;
  const Real l0 = length / (nx - 1);
  const int ny = static_cast<int>(std::lround(depth / l0)) + 1;
  const TimoshenkoBeam beam{1000, length, depth + 2 * surface_margin * l0, 3e7, 0.3, false};
  std::vector<Vec<2>> x;
  for (int ix = -clamp_columns; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) x.emplace_back(ix * l0, -depth / 2 + iy * l0);
  const Index n = static_cast<Index>(x.size());
  const Real re = re_over_l0 * l0;
  auto bonds = neighbors::BondList<2>::from_positions(x, re);
  const auto c = elastic_constants<2>(3e7, 0.3, false);
  auto in = homogeneous_solid_input<2>(x, bonds, c.mu, c.lambda, re, kernels::lattice_constants<2>(re_over_l0, l0).n0);
  in.form = o.form;
  in.surface = o.surface;
  in.surface_fit_order = o.surface_fit_order;
  CantileverResult res;
  std::vector<Index> tip_face;
  for (Index i = 0; i < n; ++i) {
    const Real xi = x[static_cast<std::size_t>(i)].x();
    if (xi < -1e-9 * l0 || (prescribe_face && xi < 1e-9 * l0)) {
      in.fixed[static_cast<std::size_t>(i)] = 3;
      in.fixed_value[static_cast<std::size_t>(i)] = beam.displacement(x[static_cast<std::size_t>(i)]);
    }
    if (xi < -1e-9 * l0) ++res.clamp_particles; else ++res.beam_particles;
    if (std::abs(xi - length) < 1e-9 * l0) tip_face.push_back(i);
  }
  auto tip_traction = [&](const Vec<2>& p) {
    const auto s = beam.stress(p);
    return Vec<2>(s[0], s[2]);  // sigma . (1, 0)
  };
  if (o.surface == SurfaceTreatment::traction) {
    in.traction_normal.assign(static_cast<std::size_t>(n), Vec<2>::Zero());
    in.traction.assign(static_cast<std::size_t>(n), Vec<2>::Zero());
    for (const Index i : tip_face) {
      in.traction_normal[static_cast<std::size_t>(i)] = Vec<2>(1, 0);
      in.traction[static_cast<std::size_t>(i)] = tip_traction(x[static_cast<std::size_t>(i)]);
    }
  } else {
    const auto forces = traction_forces<2>(x, tip_face, Vec<2>(1, 0), l0, tip_traction, surface_margin * l0);
    for (std::size_t k = 0; k < tip_face.size(); ++k)
      in.body_force[static_cast<std::size_t>(tip_face[k])] = forces[k] / (l0 * l0);
  }
  const auto sys = assemble_solid_system<2>(in);
  Eigen::SparseLU<Eigen::SparseMatrix<Real>> lu;
  lu.compute(Eigen::SparseMatrix<Real>(sys.matrix));
  const DenseVector v = lu.solve(sys.rhs);
  Real e2 = 0, u2 = 0;
  for (Index i = 0; i < n; ++i) {
    const auto& xi = x[static_cast<std::size_t>(i)];
    const Vec<2> u(v[4 * i], v[4 * i + 1]);
    if (xi.x() >= -1e-9 * l0) {
      e2 += (u - beam.displacement(xi)).squaredNorm();
      u2 += beam.displacement(xi).squaredNorm();
    }
    if (std::abs(xi.x() - length) < 1e-9 * l0 && std::abs(xi.y()) < 1e-9 * l0) res.tip = u.y();
  }
  res.tip_exact = beam.tip_deflection();
  res.l2_error = std::sqrt(e2 / u2);
  return res;
}

}  // namespace ryushi::structure::test
