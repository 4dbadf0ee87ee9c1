// The assembled u-R-D system against exact fields: linear displacements (zero residual at
// interior particles, and at free-surface particles for rows where the discrete sums are
// exact), the patch test, plane stress vs plane strain lambda.
#include <gtest/gtest.h>

#include <Eigen/SparseLU>

#include "lattice_box.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {
namespace {

template <int dim>
struct Block {
  std::vector<Vec<dim>> x;
  neighbors::BondList<dim> bonds;
  SolidSystemInput<dim> in;
  std::vector<Index> interior;  // particles at least re from every face
};

/// n^dim lattice of spacing l0 = 1, all particles in the system, free everywhere.
template <int dim>
Block<dim> make_block(int n, Real re_over_l0, ElasticConstants c) {
  Block<dim> b;
  b.x = test::lattice_box<dim>(0, n - 1);
  for (std::size_t k = 0; k < b.x.size(); ++k) {
    bool inner = true;
    for (int a = 0; a < dim; ++a) inner = inner && b.x[k][a] >= re_over_l0 && b.x[k][a] <= n - 1 - re_over_l0;
    if (inner) b.interior.push_back(static_cast<Index>(k));
  }
  b.bonds = neighbors::BondList<dim>::from_positions(b.x, re_over_l0);
  b.in = homogeneous_solid_input<dim>(b.x, b.bonds, c.mu, c.lambda, re_over_l0,
                                     kernels::lattice_constants<dim>(re_over_l0, 1.0).n0);
  return b;
}

template <int dim>
using Mat = Eigen::Matrix<Real, dim, dim>;

/// Exact system vector of u = A x (+ c): R = curl u, D = tr A.
template <int dim>
DenseVector linear_field(const Block<dim>& b, const SolidSystem& sys, const Mat<dim>& A) {
  std::vector<Vec<dim>> u;
  std::vector<typename field::Rotation::type<dim>> rot;
  std::vector<Real> div;
  for (const auto& p : b.x) {
    u.push_back(A * p + Vec<dim>::Constant(0.1));
    if constexpr (dim == 2) rot.push_back(A(1, 0) - A(0, 1));
    else rot.push_back(Vec<3>(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1)));
    div.push_back(A.trace());
  }
  return pack_unknowns<dim, typename field::Rotation::type<dim>>(sys.particle_of, u, rot, div);
}

template <int dim>
void expect_linear_residual_zero(Real re) {
  const auto c = elastic_constants<dim>(2.0, 0.3, false);
  auto b = make_block<dim>(dim == 2 ? 12 : 9, re, c);
  const auto sys = assemble_solid_system<dim>(b.in);
  ASSERT_FALSE(b.interior.empty());
  Mat<dim> A;
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) A(i, j) = 0.01 * (1 + i + 2 * j) * (i == j ? 1 : -0.7);
  const DenseVector v = linear_field<dim>(b, sys, A);
  const DenseVector res = sys.matrix * v - sys.rhs;
  using B = SolidBlock<dim>;
  for (const Index i : b.interior)
    for (int r = 0; r < B::size; ++r)
      EXPECT_NEAR(res[i * B::size + r], 0.0, 1e-13) << "particle " << i << " row " << r;
  // A field with a non-zero residual somewhere: the test can fail.
  EXPECT_GT(res.cwiseAbs().maxCoeff(), 1e-4);
}

TEST(SolidSystem, LinearFieldZeroResidualInterior2D) {
  for (Real re : {2.1, 3.0, 4.0}) expect_linear_residual_zero<2>(re);
}
TEST(SolidSystem, LinearFieldZeroResidualInterior3D) {
  for (Real re : {2.1, 3.1}) expect_linear_residual_zero<3>(re);
}

/// u = (a x^2 + b xy, c y^2 + e xy): R = v_x - u_y, D = u_x + v_y are linear, and the MPS sums
/// are exact for quadratic u at an interior particle, so with the exact body force
/// f = -(mu lap u + (lambda + mu) grad div u) every interior row has zero residual.
TEST(SolidSystem, QuadraticFieldExactBodyForceInterior2D) {
  const Real a = 0.01, bb = -0.02, cc = 0.015, e = 0.007;
  for (Real re : {2.1, 3.0}) {
    const auto c = elastic_constants<2>(2.0, 0.3, true);
    auto b = make_block<2>(12, re, c);
    std::vector<Vec<2>> u;
    std::vector<Real> rot, div;
    b.in.body_force.clear();
    for (const auto& p : b.x) {
      const Real x = p.x(), y = p.y();
      u.emplace_back(a * x * x + bb * x * y, cc * y * y + e * x * y);
      rot.push_back(e * y - bb * x);
      div.push_back(2 * a * x + bb * y + 2 * cc * y + e * x);
      const Vec<2> lap(2 * a, 2 * cc), grad_div(2 * a + e, bb + 2 * cc);
      b.in.body_force.push_back(-(c.mu * lap + (c.lambda + c.mu) * grad_div));
    }
    const auto sys = assemble_solid_system<2>(b.in);
    const DenseVector v = pack_unknowns<2, Real>(sys.particle_of, u, rot, div);
    const DenseVector res = sys.matrix * v - sys.rhs;
    for (const Index i : b.interior)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(res[i * 4 + r], 0.0, 1e-13) << "particle " << i << " row " << r;
  }
}

/// Uniaxial plane-stress tension u = (e x, -nu e y): sigma_yy = sigma_xy = 0, so the top and
/// bottom faces are traction free. With the corrected and quadratic forms R and D are exact at
/// every particle, and the whole residual vanishes on those faces too (not on the left and
/// right faces, where sigma n != 0, nor with the seed's form, whose surface D is inexact).
TEST(SolidSystem, TractionFreeSurfaceResidualZeroForUniaxialTension) {
  const Real e = 1e-3, nu = 0.3, re = 3.0;
  const auto c = elastic_constants<2>(2.0, nu, false);
  Mat<2> A;
  A << e, 0, 0, -nu * e;
  for (auto form : {RotationDivergenceForm::corrected, RotationDivergenceForm::quadratic,
                    RotationDivergenceForm::mps}) {
    auto b = make_block<2>(12, re, c);
    b.in.form = form;
    const auto sys = assemble_solid_system<2>(b.in);
    const DenseVector res = sys.matrix * linear_field<2>(b, sys, A) - sys.rhs;
    Real surface_max = 0, rd_max = 0;
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      const auto& p = b.x[i];
      for (int r = 2; r < 4; ++r) rd_max = std::max(rd_max, std::abs(res[4 * i + r]));
      if ((p.y() == 0 || p.y() == 11) && p.x() >= re && p.x() <= 11 - re)
        for (int r = 0; r < 4; ++r) surface_max = std::max(surface_max, std::abs(res[4 * i + r]));
    }
    if (form == RotationDivergenceForm::mps) {
      EXPECT_GT(surface_max, 1e-5);
    } else {
      EXPECT_LT(rd_max, 1e-15);
      EXPECT_LT(surface_max, 1e-15);
    }
  }
}

/// Patch test: the exact linear field prescribed on the particles closer than re to the block's
/// faces (so every free particle has a full neighbourhood; the prescribed ones are surface
/// particles whose R and D rows must be exact); the solve reproduces it to round-off
/// (corrected and quadratic forms, 2D and 3D). The seed's form fails it.
template <int dim>
void patch_test(RotationDivergenceForm form, Real re) {
  const auto c = elastic_constants<dim>(2.0, 0.3, true);
  const int n = dim == 2 ? 12 : 8;
  auto b = make_block<dim>(n, re, c);
  b.in.form = form;
  Mat<dim> A;
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) A(i, j) = 1e-3 * (i == j ? 1.0 + i : 0.3 * (i - 2 * j));
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    bool outer = false;
    for (int a = 0; a < dim; ++a) outer = outer || b.x[i][a] < re || b.x[i][a] > n - 1 - re;
    if (outer) {
      b.in.fixed[i] = (1u << dim) - 1;
      b.in.fixed_value[i] = A * b.x[i] + Vec<dim>::Constant(0.1);
    }
  }
  const auto sys = assemble_solid_system<dim>(b.in);
  Eigen::SparseLU<Eigen::SparseMatrix<Real>> lu(Eigen::SparseMatrix<Real>(sys.matrix));
  ASSERT_EQ(lu.info(), Eigen::Success);
  const DenseVector v = lu.solve(sys.rhs);
  const DenseVector exact = linear_field<dim>(b, sys, A);
  const Real error = (v - exact).template lpNorm<Eigen::Infinity>();
  if (form == RotationDivergenceForm::mps) EXPECT_GT(error, 1e-6);
  else EXPECT_LT(error, 1e-14);
}

TEST(SolidSystem, PatchTestExactLinearSolution2D) {
  for (Real re : {2.1, 3.0}) {
    patch_test<2>(RotationDivergenceForm::corrected, re);
    patch_test<2>(RotationDivergenceForm::quadratic, re);
    patch_test<2>(RotationDivergenceForm::mps, re);
  }
}
TEST(SolidSystem, PatchTestExactLinearSolution3D) {
  patch_test<3>(RotationDivergenceForm::quadratic, 2.1);
}

}  // namespace
}  // namespace ryushi::structure
