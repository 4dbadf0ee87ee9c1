// Surface treatment "traction" of the static solid system (solid_system.hpp): row kinds on a
// block, zero residual of every row for quadratic fields with their exact tractions and body
// force (surfaces, edges and corners included), the patch test with traction faces, and the
// second-order convergence of the cantilever (the seed's "springs" converges at first order).
#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <array>

#include "cantilever_fixture.hpp"
#include "lattice_box.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {
namespace {

template <int dim>
using Mat = Eigen::Matrix<Real, dim, dim>;

/// u_a = A_ab x_b + 1/2 H_abc x_b x_c + 1/6 T_abcd x_b x_c x_d (H symmetric in b, c; T in b, c,
/// d) and what the rows need of it.
template <int dim>
struct PolynomialField {
  Mat<dim> A;
  std::array<Mat<dim>, dim> H;                     // H[a](b, c)
  std::array<std::array<Mat<dim>, dim>, dim> T{};  // T[a][b](c, d); zero: a quadratic field
  /// d_b d_c u_a at x: H_abc + T_abcd x_d
  Mat<dim> second(int a, const Vec<dim>& x) const {
    Mat<dim> s = H[a];
    for (int b = 0; b < dim; ++b) s.row(b) += (T[a][b] * x).transpose();
    return s;
  }
  Vec<dim> u(const Vec<dim>& x) const {
    Vec<dim> v = A * x;
    for (int a = 0; a < dim; ++a) {
      v[a] += 0.5 * x.dot(H[a] * x);
      for (int b = 0; b < dim; ++b) v[a] += x[b] * x.dot(T[a][b] * x) / 6;
    }
    return v;
  }
  Mat<dim> gradient(const Vec<dim>& x) const {
    Mat<dim> g = A;
    for (int a = 0; a < dim; ++a) {
      g.row(a) += (H[a] * x).transpose();
      for (int b = 0; b < dim; ++b) g(a, b) += 0.5 * x.dot(T[a][b] * x);
    }
    return g;
  }
  Mat<dim> stress(const Vec<dim>& x, const ElasticConstants& c) const {
    const Mat<dim> g = gradient(x), e = (g + g.transpose()) / 2;
    return c.lambda * e.trace() * Mat<dim>::Identity() + 2 * c.mu * e;
  }
  /// f = -(mu lap u + (lambda + mu) grad div u) at x, so that div sigma + f = 0.
  Vec<dim> body_force(const Vec<dim>& x, const ElasticConstants& c) const {
    Vec<dim> lap, grad_div = Vec<dim>::Zero();
    for (int a = 0; a < dim; ++a) {
      lap[a] = second(a, x).trace();
      for (int b = 0; b < dim; ++b) grad_div[a] += second(b, x)(b, a);
    }
    return -(c.mu * lap + (c.lambda + c.mu) * grad_div);
  }
};

/// A linear (scale 0), quadratic or, with cubic, cubic field of small generic coefficients.
template <int dim>
PolynomialField<dim> make_field(Real scale, bool cubic = false) {
  PolynomialField<dim> q;
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b) {
      q.A(a, b) = 1e-3 * (1 + a + 2 * b) * (a == b ? 1 : -0.6);
      for (int c = 0; c < dim; ++c) {
        q.H[a](b, c) = q.H[a](c, b) = scale * 1e-4 * (1 + a - b * c + 0.5 * (b + c));
        for (int d = 0; d < dim; ++d)  // symmetric in b, c, d: a function of the sorted indices
          q.T[a][b](c, d) = cubic ? 1e-5 * (1 + 0.7 * a - 0.3 * (b + c + d) + 0.2 * b * c * d) : 0;
      }
    }
  return q;
}

/// n^dim lattice (l0 = 1) in the system, surface treatment traction.
template <int dim>
struct Block {
  std::vector<Vec<dim>> x;
  neighbors::BondList<dim> bonds;
  SolidSystemInput<dim> in;
  ElasticConstants c;
  int n = 0;
  Real re = 0;
  /// distance in layers to the nearest face
  int depth(std::size_t i) const {
    int d = n;
    for (int a = 0; a < dim; ++a) d = std::min({d, static_cast<int>(x[i][a]), n - 1 - static_cast<int>(x[i][a])});
    return d;
  }
  /// sum of the outward normals of the faces the particle lies on
  Vec<dim> face_normals(std::size_t i) const {
    Vec<dim> nn = Vec<dim>::Zero();
    for (int a = 0; a < dim; ++a) {
      if (x[i][a] == 0) nn[a] -= 1;
      if (x[i][a] == n - 1) nn[a] += 1;
    }
    return nn;
  }
};

template <int dim>
Block<dim> make_block(int n, Real re) {
  Block<dim> b;
  b.n = n;
  b.re = re;
  b.c = elastic_constants<dim>(2.0, 0.3, true);
  b.x = test::lattice_box<dim>(0, n - 1);
  b.bonds = neighbors::BondList<dim>::from_positions(b.x, re);
  b.in = homogeneous_solid_input<dim>(b.x, b.bonds, b.c.mu, b.c.lambda, re, kernels::lattice_constants<dim>(re, 1.0).n0);
  b.in.surface = SurfaceTreatment::traction;
  return b;
}

/// Every face a traction boundary with the exact traction of `q` (corners: n = N/|N|, t = T/|N|).
template <int dim>
void set_exact_tractions(Block<dim>& b, const PolynomialField<dim>& q) {
  b.in.traction_normal.assign(b.x.size(), Vec<dim>::Zero());
  b.in.traction.assign(b.x.size(), Vec<dim>::Zero());
  b.in.body_force.resize(b.x.size());
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    b.in.body_force[i] = q.body_force(b.x[i], b.c);
    const Vec<dim> nn = b.face_normals(i);
    if (nn.squaredNorm() == 0) continue;
    b.in.traction_normal[i] = nn.normalized();
    b.in.traction[i] = q.stress(b.x[i], b.c) * nn.normalized();
  }
}

template <int dim>
DenseVector exact_vector(const Block<dim>& b, const SolidSystem& sys, const PolynomialField<dim>& q) {
  std::vector<Vec<dim>> u;
  std::vector<typename field::Rotation::type<dim>> rot;
  std::vector<Real> div;
  for (const auto& p : b.x) {
    const Mat<dim> g = q.gradient(p);
    u.push_back(q.u(p));
    if constexpr (dim == 2) rot.push_back(g(1, 0) - g(0, 1));
    else rot.push_back(Vec<3>(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1)));
    div.push_back(g.trace());
  }
  return pack_unknowns<dim, typename field::Rotation::type<dim>>(sys.particle_of, u, rot, div);
}

template <int dim>
void expect_quadratic_rows_exact(int n, Real re) {
  auto b = make_block<dim>(n, re);
  const auto q = make_field<dim>(1.0);
  set_exact_tractions<dim>(b, q);
  const auto sys = assemble_solid_system<dim>(b.in);
  const DenseVector v = exact_vector<dim>(b, sys, q);
  const DenseVector res = sys.matrix * v - sys.rhs;
  const Real scale = v.template lpNorm<Eigen::Infinity>();
  using B = SolidBlock<dim>;
  for (std::size_t i = 0; i < b.x.size(); ++i)
    for (int r = 0; r < B::size; ++r)
      ASSERT_NEAR(res[static_cast<Eigen::Index>(i) * B::size + r], 0.0, 1e-11 * scale)
          << "particle " << i << " depth " << b.depth(i) << " row " << r << " re " << re;
  // The seed's treatment leaves surface residuals for the same field: the test can fail.
  b.in.surface = SurfaceTreatment::springs;
  const auto springs = assemble_solid_system<dim>(b.in);
  EXPECT_GT((springs.matrix * exact_vector<dim>(b, springs, q) - springs.rhs).template lpNorm<Eigen::Infinity>(),
            1e-6 * scale);
}

TEST(SurfaceRows, QuadraticFieldEveryRowExact2D) {
  for (Real re : {2.1, 3.0, 4.0}) expect_quadratic_rows_exact<2>(12, re);
}
TEST(SurfaceRows, QuadraticFieldEveryRowExact3D) {
  for (Real re : {2.1, 3.1}) expect_quadratic_rows_exact<3>(8, re);
}

/// Cubic fields: with cubic near-surface fits (the default) and the cubic form of (10) at the
/// interior, every row is exact, surfaces, edges and corners included; with the seed's interior
/// form the interior R and D rows carry the (uniform) third-order error of the MPS gradient, and
/// with quadratic fits the near-surface rows are not exact either (the test can fail).
template <int dim>
void expect_cubic_rows_exact(int n, Real re) {
  auto b = make_block<dim>(n, re);
  const auto q = make_field<dim>(1.0, true);
  set_exact_tractions<dim>(b, q);
  using B = SolidBlock<dim>;
  auto residual = [&] {
    const auto sys = assemble_solid_system<dim>(b.in);
    const DenseVector v = exact_vector<dim>(b, sys, q);
    return std::pair{DenseVector(sys.matrix * v - sys.rhs), v.template lpNorm<Eigen::Infinity>()};
  };
  b.in.form = RotationDivergenceForm::cubic;
  b.in.surface_fit_order = 3;
  const auto [res, scale] = residual();
  for (std::size_t i = 0; i < b.x.size(); ++i)
    for (int r = 0; r < B::size; ++r)
      ASSERT_NEAR(res[static_cast<Eigen::Index>(i) * B::size + r], 0.0, 1e-10 * scale)
          << "particle " << i << " depth " << b.depth(i) << " row " << r << " re " << re;
  b.in.form = RotationDivergenceForm::quadratic;
  const auto [seed_interior, s1] = residual();
  Real near_surface = 0, interior_rd = 0;
  const int truncated = static_cast<int>(std::ceil(re)) - 1;  // layers 0 .. truncated - 1 miss bonds
  for (std::size_t i = 0; i < b.x.size(); ++i)
    for (int r = 0; r < B::size; ++r) {
      const Real e = std::abs(seed_interior[static_cast<Eigen::Index>(i) * B::size + r]);
      if (b.depth(i) < truncated) near_surface = std::max(near_surface, e);
      else if (r >= dim) interior_rd = std::max(interior_rd, e);
    }
  EXPECT_LT(near_surface, 1e-10 * s1) << "re " << re;
  EXPECT_GT(interior_rd, 1e-6 * s1) << "re " << re;
  b.in.surface_fit_order = 2;
  EXPECT_GT(residual().first.template lpNorm<Eigen::Infinity>(), 1e-6 * s1) << "re " << re;
}

TEST(SurfaceRows, CubicFieldEveryRowExact2D) {
  for (Real re : {2.1, 3.0, 4.0}) expect_cubic_rows_exact<2>(14, re);
}
TEST(SurfaceRows, CubicFieldEveryRowExact3D) {
  for (Real re : {2.1, 3.1}) expect_cubic_rows_exact<3>(9, re);
}

/// A smooth non-polynomial field on the unit square, u = eps (sin(a x + p) cos(b y),
/// cos(a x) sin(b y + q)), with its body force, prescribed on x = 0 and its exact traction on
/// the other faces: the relative L2 displacement error falls at second order with both the
/// quadratic and the cubic near-surface fits (ratio 17 -> 33 particles a side: 4.2 / 4.1
/// quadratic, 3.6 / 3.6 cubic at re = 2.1 / 3.0 l0; 33 -> 65: 4.1 / 4.0 and 3.8 / 3.8).
/// Returns the error at n x n particles.
Real smooth_field_error(int n, Real re_over_l0, int fit_order) {
  const Real l0 = 1.0 / (n - 1), a = 2.3, b = 1.7, p = 0.3, q = 0.2, eps = 1e-3;
  std::vector<Vec<2>> x;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) x.emplace_back(i * l0, j * l0);
  const auto bonds = neighbors::BondList<2>::from_positions(x, re_over_l0 * l0);
  const auto c = elastic_constants<2>(2.0, 0.3, false);
  auto in = homogeneous_solid_input<2>(x, bonds, c.mu, c.lambda, re_over_l0 * l0,
                                       kernels::lattice_constants<2>(re_over_l0, l0).n0);
  in.surface = SurfaceTreatment::traction;
  in.surface_fit_order = fit_order;
  auto u = [&](const Vec<2>& y) {
    return Vec<2>(eps * std::sin(a * y.x() + p) * std::cos(b * y.y()), eps * std::cos(a * y.x()) * std::sin(b * y.y() + q));
  };
  in.traction_normal.assign(x.size(), Vec<2>::Zero());
  in.traction.assign(x.size(), Vec<2>::Zero());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Real X = x[i].x(), Y = x[i].y();
    Mat<2> g;
    g << eps * a * std::cos(a * X + p) * std::cos(b * Y), -eps * b * std::sin(a * X + p) * std::sin(b * Y),
        -eps * a * std::sin(a * X) * std::sin(b * Y + q), eps * b * std::cos(a * X) * std::cos(b * Y + q);
    const Vec<2> grad_div(-eps * a * a * std::sin(a * X + p) * std::cos(b * Y) - eps * a * b * std::sin(a * X) * std::cos(b * Y + q),
                          -eps * a * b * std::cos(a * X + p) * std::sin(b * Y) - eps * b * b * std::cos(a * X) * std::sin(b * Y + q));
    in.body_force[i] = -(c.mu * (-(a * a + b * b) * u(x[i])) + (c.lambda + c.mu) * grad_div);
    if (X < 1e-12) {
      in.fixed[i] = 3;
      in.fixed_value[i] = u(x[i]);
      continue;
    }
    const Vec<2> nn((X > 1 - 1e-12) ? 1 : 0, Y < 1e-12 ? -1 : Y > 1 - 1e-12 ? 1 : 0);
    if (nn.squaredNorm() == 0) continue;
    const Mat<2> e = (g + g.transpose()) / 2;
    in.traction_normal[i] = nn.normalized();
    in.traction[i] = (c.lambda * e.trace() * Mat<2>::Identity() + 2 * c.mu * e) * nn.normalized();
  }
  const auto sys = assemble_solid_system<2>(in);
  Eigen::SparseLU<Eigen::SparseMatrix<Real>> lu(Eigen::SparseMatrix<Real>(sys.matrix));
  EXPECT_EQ(lu.info(), Eigen::Success);
  const DenseVector v = lu.solve(sys.rhs);
  Real e2 = 0, u2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    e2 += (Vec<2>(v[4 * k], v[4 * k + 1]) - u(x[i])).squaredNorm();
    u2 += u(x[i]).squaredNorm();
  }
  return std::sqrt(e2 / u2);
}

TEST(SurfaceRows, SmoothFieldConvergesAtSecondOrder) {
  for (int order : {2, 3})
    for (Real re : {2.1, 3.0}) {
      const Real ratio = smooth_field_error(17, re, order) / smooth_field_error(33, re, order);
      EXPECT_GT(ratio, 3.5) << "fit order " << order << " re " << re;
      EXPECT_LT(ratio, 4.5) << "fit order " << order << " re " << re;
    }
}

/// The Timoshenko cantilever is a cubic field: with cubic near-surface fits and the cubic form
/// of (10) every row is exact for it, so the solve reproduces it to round-off (the seed's 17 x 9
/// beam and a coarser one); with cubic fits and the seed's interior form the error is small but
/// not zero (+0.26 % at re = 3.0 l0, 17 x 9).
TEST(SurfaceRows, CubicRowsReproduceTheCantilever) {
  for (Real re : {2.1, 3.0})
    for (int nx : {9, 17}) {
      const auto r = test::solve_cantilever({.re_over_l0 = re, .nx = nx, .form = RotationDivergenceForm::cubic,
                                             .surface = SurfaceTreatment::traction, .surface_fit_order = 3});
      EXPECT_LT(r.l2_error, 1e-9) << "re " << re << " nx " << nx;
    }
  const auto seed_form = test::solve_cantilever({.surface = SurfaceTreatment::traction, .surface_fit_order = 3});
  EXPECT_GT(seed_form.l2_error, 1e-4);
  EXPECT_LT(std::abs(seed_form.tip - seed_form.tip_exact) / seed_form.tip_exact, 0.01);
}

/// Without traction boundaries: the outer layer is detected as surface (traction rows, t = 0),
/// the truncated layers below it get least-squares rows, the rest the pair rows (11).
template <int dim>
void expect_row_kinds(int n, Real re) {
  auto b = make_block<dim>(n, re);
  const auto sys = assemble_solid_system<dim>(b.in);
  const int truncated = static_cast<int>(std::ceil(re)) - 2;  // layers 1 .. truncated miss bonds (r < re)
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    const int d = b.depth(i);
    const SolidRow expected = d == 0 ? SolidRow::traction : d <= truncated ? SolidRow::fit : SolidRow::pair;
    EXPECT_EQ(static_cast<int>(sys.row_kind[i]), static_cast<int>(expected)) << "particle " << i << " depth " << d;
  }
}

TEST(SurfaceRows, RowKindsByDepth) {
  expect_row_kinds<2>(12, 2.1);
  expect_row_kinds<2>(12, 3.0);
  expect_row_kinds<3>(8, 2.1);
}

/// Patch test with traction faces: u prescribed on the face x = 0, the exact traction of the
/// linear field on every other face (a block under combined tension and shear); the solve
/// reproduces the linear field to round-off at every particle (2D and 3D).
template <int dim>
void traction_patch_test(int n, Real re) {
  auto b = make_block<dim>(n, re);
  const auto q = make_field<dim>(0.0);  // linear
  set_exact_tractions<dim>(b, q);
  for (std::size_t i = 0; i < b.x.size(); ++i)
    if (b.x[i][0] == 0) {
      b.in.fixed[i] = (1u << dim) - 1;
      b.in.fixed_value[i] = q.u(b.x[i]);
    }
  const auto sys = assemble_solid_system<dim>(b.in);
  Eigen::SparseLU<Eigen::SparseMatrix<Real>> lu(Eigen::SparseMatrix<Real>(sys.matrix));
  ASSERT_EQ(lu.info(), Eigen::Success);
  const DenseVector v = lu.solve(sys.rhs);
  const DenseVector exact = exact_vector<dim>(b, sys, q);
  EXPECT_LT((v - exact).template lpNorm<Eigen::Infinity>(), 1e-10 * exact.template lpNorm<Eigen::Infinity>());
}

TEST(SurfaceRows, TractionPatchTest2D) {
  for (Real re : {2.1, 3.0}) traction_patch_test<2>(10, re);
}
TEST(SurfaceRows, TractionPatchTest3D) { traction_patch_test<3>(6, 2.1); }

/// A block under uniaxial tension with only the loaded face declared: symmetry (one component
/// prescribed) on x = 0, y = 0 (and z = 0), traction sigma on x = L, the other faces free and
/// found by the solver. The normals it estimates must be the face normals also one layer away
/// from an edge (a normal from the weighted bond moment tilts there), so the solve reproduces
/// u = sigma/E (x, -nu y, -nu z) to round-off.
template <int dim>
void uniaxial_tension_free_faces(int n, Real re) {
  auto b = make_block<dim>(n, re);
  const Real sigma = 1e-3;
  const Real nu = b.c.poisson, young = b.c.young;
  b.in.traction_normal.assign(b.x.size(), Vec<dim>::Zero());
  b.in.traction.assign(b.x.size(), Vec<dim>::Zero());
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    for (int a = 0; a < dim; ++a)
      if (b.x[i][a] == 0) b.in.fixed[i] |= static_cast<std::uint8_t>(1u << a);
    if (b.x[i][0] == n - 1) {
      b.in.traction_normal[i] = Vec<dim>::Unit(0);
      b.in.traction[i] = sigma * Vec<dim>::Unit(0);
    }
  }
  const auto sys = assemble_solid_system<dim>(b.in);
  Eigen::SparseLU<Eigen::SparseMatrix<Real>> lu(Eigen::SparseMatrix<Real>(sys.matrix));
  ASSERT_EQ(lu.info(), Eigen::Success);
  const DenseVector v = lu.solve(sys.rhs);
  using B = SolidBlock<dim>;
  // Plane strain in 2D (make_block): eps_yy = -nu/(1 - nu) eps_xx, eps_xx = (1 - nu^2) sigma/E.
  const Real exx = dim == 2 ? (1 - nu * nu) * sigma / young : sigma / young;
  const Real eyy = dim == 2 ? -nu / (1 - nu) * exx : -nu * exx;
  Real error = 0;
  for (std::size_t i = 0; i < b.x.size(); ++i)
    for (int a = 0; a < dim; ++a) {
      const Real exact = (a == 0 ? exx : eyy) * b.x[i][a];
      error = std::max(error, std::abs(v[static_cast<Eigen::Index>(i) * B::size + a] - exact));
    }
  EXPECT_LT(error, 1e-10 * exx * (n - 1)) << "dim " << dim << " re " << re;
}

TEST(SurfaceRows, UniaxialTensionWithUndeclaredFreeFaces) {
  for (Real re : {2.1, 3.0}) uniaxial_tension_free_faces<2>(10, re);
  for (Real re : {2.1, 3.1}) uniaxial_tension_free_faces<3>(7, re);
}

/// The cantilever of the seed (L = 2D, re = 3.0 l0): with traction rows the tip error falls by
/// about 4 per halving of l0 (measured 17 -> 33 -> 65 columns: +3.61 %, +0.92 %, +0.23 %); the
/// seed's springs give a factor of about 2 (cantilever_test.cpp).
TEST(SurfaceRows, CantileverConvergesAtSecondOrder) {
  std::vector<Real> errors;
  for (int nx : {17, 33, 65}) {
    const auto r = test::solve_cantilever({.nx = nx, .surface = SurfaceTreatment::traction});
    errors.push_back(std::abs(r.tip - r.tip_exact) / r.tip_exact);
  }
  EXPECT_GT(errors[1] / errors[2], 3.0);
  EXPECT_LT(errors[1] / errors[2], 5.0);
  const auto springs = test::solve_cantilever({.nx = 17});
  EXPECT_LT(errors[0], std::abs(springs.tip - springs.tip_exact) / springs.tip_exact / 5);
}

}  // namespace
}  // namespace ryushi::structure
