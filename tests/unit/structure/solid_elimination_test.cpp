// Elimination of R and D (solid_elimination.hpp): K, its right-hand side, its product and a
// block of it without K (apply_eliminated, eliminated_block) against the dense Schur complement, the eliminated solve against the full u-R-D solve (2D and 3D), the
// back-substituted R and D against their own rows, and the rejection of rows not of the form
// R_i - sum_j c_ij . u_j = g.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/solid_elimination.hpp"
#include "ryushi/structure/solid_solve.hpp"

namespace ryushi::structure {
namespace {

/// A beam of nx x ny (x nz) particles (l0 = 1, re = 2.1) whose first two columns carry a
/// prescribed non-zero displacement, under gravity and a tip load; `form` for rows (10).
template <int dim>
SolidSystem beam_system(int nx, int ny, int nz, RotationDivergenceForm form) {
  std::vector<Vec<dim>> x;
  for (int k = 0; k < (dim == 3 ? nz : 1); ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        Vec<dim> p;
        p[0] = i;
        p[1] = j;
        if constexpr (dim == 3) p[2] = k;
        x.push_back(p);
      }
  const auto n = x.size();
  const Real re = 2.1;
  const auto bonds = neighbors::BondList<dim>::from_positions(x, re);
  const auto c = elastic_constants<dim>(2e5, 0.3, false);
  auto in = homogeneous_solid_input<dim>(x, bonds, c.mu, c.lambda, re, kernels::lattice_constants<dim>(re, 1).n0);
  in.form = form;
  for (std::size_t i = 0; i < n; ++i) {
    in.body_force[i][1] = -9.81 * 1000;
    if (x[i][0] < 1.5) {
      in.fixed[i] = (1u << dim) - 1;
      in.fixed_value[i] = 1e-3 * x[i];  // a non-zero prescribed field
    }
    if (x[i][0] > nx - 1.5) in.body_force[i][dim - 1] -= 5e4;
  }
  return assemble_solid_system<dim>(in);
}

template <int dim>
void expect_schur_complement(const SolidSystem& sys) {
  using B = SolidBlock<dim>;
  const Eigen::MatrixXd A(sys.matrix);
  const Eigen::Index blocks = A.rows() / B::size;
  std::vector<Eigen::Index> u, rd;
  for (Eigen::Index i = 0; i < A.rows(); ++i) (i % B::size < dim ? u : rd).push_back(i);
  const Eigen::MatrixXd Auu = A(u, u), Aur = A(u, rd), Aru = A(rd, u), Arr = A(rd, rd);
  const Eigen::VectorXd bu = sys.rhs(u), br = sys.rhs(rd);
  const Eigen::MatrixXd K_ref = Auu - Aur * Arr.lu().solve(Aru);
  const Eigen::VectorXd b_ref = bu - Aur * Arr.lu().solve(br);
  const auto e = eliminate_rotation_divergence<dim>(sys);
  ASSERT_EQ(e.matrix.rows(), blocks * dim);
  const Eigen::MatrixXd K(e.matrix);
  EXPECT_LE((K - K_ref).cwiseAbs().maxCoeff(), 1e-13 * K_ref.cwiseAbs().maxCoeff());
  EXPECT_LE((e.rhs - b_ref).cwiseAbs().maxCoeff(), 1e-13 * b_ref.cwiseAbs().maxCoeff());
  // K applied without K (apply_eliminated, from A and G alone) is K's product.
  const auto rows_only = eliminate_rotation_divergence<dim>(sys, /*form_matrix=*/false);
  EXPECT_EQ(rows_only.matrix.nonZeros(), 0);
  EXPECT_EQ(rows_only.rhs, e.rhs);
  const DenseVector v = DenseVector::Random(blocks * dim);
  const DenseVector Kv = K_ref * v;
  EXPECT_LE((apply_eliminated<dim>(sys, rows_only, v) - Kv).cwiseAbs().maxCoeff(), 1e-13 * Kv.cwiseAbs().maxCoeff());
  // K's block on a subset of the particles (every third, and the last), from A and G alone.
  std::vector<Index> some;
  for (Index k = 0; k < static_cast<Index>(blocks); k += 3) some.push_back(k);
  if (some.back() != blocks - 1) some.push_back(static_cast<Index>(blocks - 1));
  std::vector<Eigen::Index> rows;
  for (const Index k : some)
    for (int a = 0; a < dim; ++a) rows.push_back(static_cast<Eigen::Index>(k) * dim + a);
  const Eigen::MatrixXd S_ref = K_ref(rows, rows);
  const Eigen::MatrixXd S(eliminated_block<dim>(sys, rows_only, some));
  ASSERT_EQ(S.rows(), S_ref.rows());
  EXPECT_LE((S - S_ref).cwiseAbs().maxCoeff(), 1e-13 * S_ref.cwiseAbs().maxCoeff());
  // The stored pattern is the structural one of A_uu + A_uRD A_RDu from the stored entries of A
  // (A_RDRD is the identity; explicit zeros and exact cancellations are kept).
  Eigen::MatrixXd stored = Eigen::MatrixXd::Zero(A.rows(), A.cols());
  for (Eigen::Index i = 0; i < sys.matrix.outerSize(); ++i)
    for (SparseMatrix::InnerIterator it(sys.matrix, i); it; ++it) stored(it.row(), it.col()) = 1;
  const Eigen::MatrixXd pattern = stored(u, u) + stored(u, rd) * stored(rd, u);
  ASSERT_TRUE(Arr.isIdentity(0.0));
  EXPECT_EQ(e.matrix.nonZeros(), (pattern.array() != 0).count());
}

TEST(SolidElimination, MatrixIsTheSchurComplement2d) {
  expect_schur_complement<2>(beam_system<2>(7, 4, 1, RotationDivergenceForm::quadratic));
  expect_schur_complement<2>(beam_system<2>(6, 5, 1, RotationDivergenceForm::mps));
}

TEST(SolidElimination, MatrixIsTheSchurComplement3d) {
  expect_schur_complement<3>(beam_system<3>(5, 3, 3, RotationDivergenceForm::quadratic));
}

template <int dim>
void expect_same_solution(const SolidSystem& sys) {
  linsolve::SolverParams p;
  p.type = "sparse_lu";
  p.system_name = "static solid 'beam'";
  const auto full = solve_solid_system<dim>(sys, p, false);
  const auto reduced = solve_solid_system<dim>(sys, p, true);
  ASSERT_EQ(reduced.solution.size(), full.solution.size());
  EXPECT_EQ(reduced.unknowns * SolidBlock<dim>::size, full.unknowns * dim);
  EXPECT_LE((reduced.solution - full.solution).norm(), 1e-10 * full.solution.norm());
  // The R and D of the back-substitution satisfy their own rows of the full system exactly.
  const DenseVector r = sys.rhs - sys.matrix * reduced.solution;
  Real worst = 0;
  for (Eigen::Index i = 0; i < r.size(); ++i)
    if (i % SolidBlock<dim>::size >= dim) worst = std::max(worst, std::abs(r[i]));
  EXPECT_LE(worst, 1e-12 * reduced.solution.cwiseAbs().maxCoeff());
  EXPECT_LE(r.norm(), 1e-10 * sys.rhs.norm());
}

TEST(SolidElimination, EliminatedSolveEqualsFullSolve2d) {
  expect_same_solution<2>(beam_system<2>(40, 9, 1, RotationDivergenceForm::quadratic));
}

TEST(SolidElimination, EliminatedSolveEqualsFullSolve3d) {
  expect_same_solution<3>(beam_system<3>(12, 4, 4, RotationDivergenceForm::quadratic));
}

TEST(SolidElimination, SameResultForAnyThreadCount) {
  const auto sys = beam_system<2>(20, 6, 1, RotationDivergenceForm::quadratic);
  const int threads = num_threads();
  set_num_threads(1);
  const auto one = eliminate_rotation_divergence<2>(sys);
  set_num_threads(3);
  const auto three = eliminate_rotation_divergence<2>(sys);
  set_num_threads(threads);
  ASSERT_EQ(one.matrix.nonZeros(), three.matrix.nonZeros());
  EXPECT_EQ(Eigen::MatrixXd(one.matrix), Eigen::MatrixXd(three.matrix));
  EXPECT_EQ(one.rhs, three.rhs);
}

TEST(SolidElimination, RejectsRowsNotOfTheForm) {
  using B = SolidBlock<2>;
  const auto sys = beam_system<2>(6, 4, 1, RotationDivergenceForm::quadratic);
  // An R row that also couples to a neighbour's D.
  SolidSystem coupled = sys;
  coupled.matrix.coeffRef(5 * B::size + B::rotation(0), 6 * B::size + B::divergence) = 0.5;
  try {
    (void)eliminate_rotation_divergence<2>(coupled);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rotation row 22 (solid particle 5)"), std::string::npos) << e.what();
  }
  // A D row whose own diagonal is zero.
  SolidSystem singular = sys;
  singular.matrix.coeffRef(3 * B::size + B::divergence, 3 * B::size + B::divergence) = 0;
  EXPECT_THROW((void)eliminate_rotation_divergence<2>(singular), Error);
  // A system without whole blocks.
  SolidSystem truncated = sys;
  truncated.matrix.conservativeResize(sys.matrix.rows() - 1, sys.matrix.cols() - 1);
  truncated.rhs.conservativeResize(sys.rhs.size() - 1);
  EXPECT_THROW((void)eliminate_rotation_divergence<2>(truncated), Error);
}

}  // namespace
}  // namespace ryushi::structure
