// The AMG hierarchy built from the springs system or the spring network (solid_solve.hpp,
// spring_network.hpp): the 3D cantilever with traction rows, on which BoomerAMG on its own
// matrix makes no progress, converges with either to the direct solver's answer;
// [static_solid] amg_preconditioner is read and checked.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <string>
#include <vector>

#include "ryushi/case/simulation.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"
#include "unit/structure/run_case.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/linsolve/hypre_amg.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/solid_solve.hpp"
#include "ryushi/structure/spring_network.hpp"

namespace ryushi::structure {
namespace {

/// The benchmark cantilever (bench/bench_solid.cpp): a 4d x d (x d) lattice, spacing 1, three
/// clamp columns at x < 0 (u = 0), traction (0, -1, 0) on the tip face, E = 2e5, nu = 0.3.
template <int dim>
struct Cantilever {
  std::vector<Vec<dim>> x;
  neighbors::BondList<dim> bonds;
  SolidSystemInput<dim> in;
  SolidSystem sys;

  Cantilever(int d, Real re, SurfaceTreatment surface) {
    const int nx = 4 * d;
    for (int k = 0; k < (dim == 3 ? d : 1); ++k)
      for (int j = 0; j < d; ++j)
        for (int i = -3; i < nx; ++i) {
          Vec<dim> p;
          p[0] = i;
          p[1] = j;
          if constexpr (dim == 3) p[2] = k;
          x.push_back(p);
        }
    bonds = neighbors::BondList<dim>::from_positions(x, re);
    const auto c = elastic_constants<dim>(2e5, 0.3, false);
    in = homogeneous_solid_input<dim>(x, bonds, c.mu, c.lambda, re, kernels::lattice_constants<dim>(re, 1).n0);
    in.surface = surface;
    in.traction_normal.assign(x.size(), Vec<dim>::Zero());
    in.traction.assign(x.size(), Vec<dim>::Zero());
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i][0] < 0) in.fixed[i] = (1u << dim) - 1;
      if (x[i][0] > nx - 1.5) {
        if (surface == SurfaceTreatment::springs) {
          in.body_force[i][1] = -1.0;
        } else {
          in.traction_normal[i] = Vec<dim>::Unit(0);
          in.traction[i][1] = -1.0;
        }
      }
    }
    sys = assemble_solid_system<dim>(in);
  }
};

linsolve::SolverParams params_for(const std::string& type, int dim, Real tolerance = 1e-10) {
  linsolve::SolverParams p;
  p.type = type;
  p.tolerance = tolerance;
  p.system_name = "static solid 'cantilever'";
  p.amg_strong_threshold = dim == 3 ? 0.5 : 0.25;  // as bench_solid
  p.amg_nodal = dim == 2;                           // as static_solid_scheme.cpp
  return p;
}

class SpringsPreconditioner : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!linsolve::hypre_available()) GTEST_SKIP() << "built without hypre";
  }
};

template <int dim>
void expect_direct_answer(int d, Real re, AmgPreconditioner from = AmgPreconditioner::springs,
                          const std::string& solver = "gmres_amg") {
  const Cantilever<dim> beam(d, re, SurfaceTreatment::traction);
  const auto lu = solve_solid_system<dim>(beam.sys, params_for("sparse_lu", dim), true);
  const auto amg = solve_solid_system<dim>(beam.sys, params_for(solver, dim, 1e-11), true, &beam.in, from);
  EXPECT_TRUE(amg.report.converged) << amg.report.residual;
  EXPECT_GT(amg.preconditioner_nonzeros, 0);
  EXPECT_EQ(amg.unknowns, lu.unknowns);
  EXPECT_LE((amg.solution - lu.solution).norm(), 1e-8 * lu.solution.norm())
      << dim << "D d = " << d << ": " << amg.report.iterations << " iterations";
}

TEST_F(SpringsPreconditioner, Traction3dCantileverGivesTheDirectAnswer) {
  expect_direct_answer<3>(4, 2.1);  // 912 unknowns
  expect_direct_answer<3>(5, 2.5);
}

TEST_F(SpringsPreconditioner, Traction2dCantileverGivesTheDirectAnswer) { expect_direct_answer<2>(12, 2.1); }

TEST_F(SpringsPreconditioner, NetworkGivesTheDirectAnswer) {
  expect_direct_answer<3>(4, 2.1, AmgPreconditioner::network);
  expect_direct_answer<3>(5, 2.5, AmgPreconditioner::network);
  expect_direct_answer<2>(12, 2.1, AmgPreconditioner::network);
  // gmres_amg applies K from the rows (a GMRES of ours); bicgstab_amg is hypre's, on K formed.
  expect_direct_answer<3>(4, 2.1, AmgPreconditioner::network, "bicgstab_amg");
}

TEST(SpringNetwork, IsSymmetricWithUnitPrescribedRowsAndTranslationsInTheKernelOfFreeRows) {
  const Cantilever<3> beam(3, 2.1, SurfaceTreatment::traction);
  const SparseMatrix P = spring_network_matrix<3>(beam.in, beam.sys, 0.25);
  ASSERT_EQ(P.rows(), static_cast<Eigen::Index>(beam.sys.particle_of.size()) * 3);
  const SparseMatrix Pt = P.transpose();
  EXPECT_LE((P - Pt).norm(), 1e-14 * P.norm());
  // A rigid translation: zero force on every free row whose partners are all free; a unit
  // row on every prescribed component; positive definite blocks on the diagonal.
  linsolve::Vector shift(P.rows());
  for (Eigen::Index r = 0; r < P.rows(); ++r) shift[r] = r % 3 == 1 ? 1.0 : 0.0;
  const linsolve::Vector f = P * shift;
  int free_rows = 0;
  for (std::size_t k = 0; k < beam.sys.particle_of.size(); ++k) {
    const auto i = static_cast<std::size_t>(beam.sys.particle_of[k]);
    const auto row = static_cast<Eigen::Index>(k) * 3 + 1;
    if (beam.sys.prescribed[k]) {
      EXPECT_EQ(P.coeff(row, row), 1.0);
      EXPECT_EQ(P.row(row).nonZeros(), 1);
      continue;
    }
    EXPECT_GT(P.coeff(row, row), 0);
    if (beam.x[i][0] >= 3) {  // beyond re of the clamp
      EXPECT_NEAR(f[row], 0.0, 1e-12 * P.coeff(row, row)) << "particle " << i;
      ++free_rows;
    }
  }
  EXPECT_GT(free_rows, 0);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig{Eigen::MatrixXd(P)};
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0);  // the clamp holds the body: definite
}

TEST_F(SpringsPreconditioner, NetworkNeedsTheEliminatedSystem) {
  const Cantilever<3> beam(3, 2.1, SurfaceTreatment::traction);
  try {
    solve_solid_system<3>(beam.sys, params_for("gmres_amg", 3), false, &beam.in, AmgPreconditioner::network);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("static solid 'cantilever'"), std::string::npos) << e.what();
  }
}

TEST_F(SpringsPreconditioner, OperatorHierarchyMakesNoProgressIn3d) {
  // Why the springs system is needed (bench/solid_3d_amg.md): on the traction K itself the
  // V-cycle diverges; 1000 iterations leave the residual near 1 (the springs hierarchy: 650).
  const Cantilever<3> beam(4, 2.1, SurfaceTreatment::traction);
  auto p = params_for("gmres_amg", 3, 1e-8);
  p.max_iterations = 1000;
  try {
    solve_solid_system<3>(beam.sys, p, true);
    FAIL() << "converged on the operator's hierarchy";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
  }
  const auto springs = solve_solid_system<3>(beam.sys, p, true, &beam.in);
  EXPECT_TRUE(springs.report.converged);
  EXPECT_LT(springs.report.iterations, 1000);
}

TEST_F(SpringsPreconditioner, UnEliminatedSystemAlsoTakesIt) {
  const Cantilever<3> beam(4, 2.1, SurfaceTreatment::traction);
  const auto lu = solve_solid_system<3>(beam.sys, params_for("sparse_lu", 3), false);
  // (7 unknowns per particle: the hierarchy is the springs u-R-D system's, not eliminated.)
  const auto amg = solve_solid_system<3>(beam.sys, params_for("gmres_amg", 3, 1e-11), false, &beam.in);
  EXPECT_EQ(amg.unknowns, beam.sys.matrix.rows());
  EXPECT_GT(amg.preconditioner_nonzeros, 0);
  EXPECT_LE((amg.solution - lu.solution).norm(), 1e-8 * lu.solution.norm()) << amg.report.iterations;
}

TEST(SpringsPreconditionerChoice, AutomaticIsTheNetworkIn3dWithTractionRowsBelow3l0AndAnAmgSolver) {
  const auto t = SurfaceTreatment::traction, s = SurfaceTreatment::springs;
  const auto a = AmgPreconditioner::automatic, sp = AmgPreconditioner::springs, op = AmgPreconditioner::operator_matrix,
             net = AmgPreconditioner::network;
  const auto amg = params_for("gmres_amg", 3), lu = params_for("sparse_lu", 3);
  auto from = [](int dim, Real re, SurfaceTreatment surface, AmgPreconditioner choice,
                 const linsolve::SolverParams& p, bool eliminate = true) {
    return resolve_amg_preconditioner(dim, re, surface, choice, p, eliminate);
  };
  if (linsolve::hypre_available()) {
    EXPECT_EQ(from(3, 2.1, t, a, amg), net);
    EXPECT_EQ(from(3, 2.1, t, a, amg, false), sp);  // the u-R-D system: its springs system
    EXPECT_EQ(from(2, 2.1, t, sp, amg), sp);
    EXPECT_EQ(from(2, 2.1, t, net, amg), net);
    EXPECT_EQ(from(3, 2.1, t, sp, params_for("bicgstab_amg", 3)), sp);
    EXPECT_EQ(from(3, 3.0, t, sp, amg), sp);
    EXPECT_THROW(from(3, 2.1, t, net, amg, false), SolverError);
    EXPECT_EQ(from(3, 3.0, t, a, amg), net);  // cheaper than the operator's, which converges
  }
  EXPECT_EQ(from(2, 2.1, t, a, amg), op);
  EXPECT_EQ(from(3, 3.0, t, a, amg, false), op);  // the operator's V-cycle converges
  EXPECT_EQ(from(3, 2.1, t, op, amg), op);
  EXPECT_EQ(from(3, 2.1, s, a, amg), op);   // already the springs system
  EXPECT_EQ(from(3, 2.1, s, sp, amg), op);
  EXPECT_EQ(from(3, 2.1, t, a, lu), op);    // no preconditioner to build
  EXPECT_EQ(from(3, 2.1, t, sp, lu), op);
  EXPECT_EQ(from(3, 2.1, t, net, lu), op);
}

TEST(SpringsPreconditionerChoice, SolverWithoutItIsAnErrorNamingTheSystem) {
  const Cantilever<3> beam(3, 2.1, SurfaceTreatment::traction);
  try {
    solve_solid_system<3>(beam.sys, params_for("bicgstab_ilut", 3), true, &beam.in);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("static solid 'cantilever'"), std::string::npos) << e.what();
  }
}

// --- the case key ---

std::string block_case(const std::string& static_solid) {
  return R"(
[simulation]
dimension = 3
solver = "static_solid"
particle_spacing = 0.1
domain_min = [-1.0, -1.0, -1.0]
domain_max = [2.0, 2.0, 2.0]
[mps]
re_laplacian = 2.1
[output]
picture = false
[static_solid]
)" + static_solid + R"(
[materials.steel]
model = "elastic"
density = 7800.0
young = 2.0e11
poisson = 0.3
[bodies.block]
kind = "solid"
material = "steel"
lattice_offset = [0.0, 0.0, 0.0]
shape = { type = "box", min = [0.0, 0.0, 0.0], max = [0.7, 0.3, 0.3] }
[boundary.left]
type = "displacement"
region = { shape = { type = "box", min = [-0.05, -0.05, -0.05], max = [0.05, 0.35, 0.35] } }
[boundary.load]
type = "traction"
normal = [1.0, 0.0, 0.0]
value = [0.0, -1.0e6, 0.0]
region = { shape = { type = "box", min = [0.65, -0.05, -0.05], max = [0.75, 0.35, 0.35] } }
)";
}

using test::run_case;

TEST(SpringsPreconditionerKey, IsReadWithAutoAsDefault) {
  auto choice = [](const std::string& text) {
    return cases::parse_case(text, "a.toml", {}).settings<StaticSolidSettings>("static_solid").amg_preconditioner;
  };
  EXPECT_EQ(choice(block_case("")), AmgPreconditioner::automatic);
  for (const std::string v : {"auto", "springs", "network", "operator"})
    EXPECT_EQ(io::name_of(amg_preconditioner_names(), choice(block_case("amg_preconditioner = \"" + v + "\""))), v);
}

TEST(SpringsPreconditionerKey, BadValueNamesFileAndKey) {
  for (const std::string bad : {"amg_preconditioner = \"jacobi\"", "amg_preconditioner = 1"}) {
    try {
      cases::parse_case(block_case(bad), "bad_pc.toml", {});
      FAIL() << bad << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad_pc.toml"), std::string::npos) << what;
      EXPECT_NE(what.find("amg_preconditioner"), std::string::npos) << what;
    }
  }
}

TEST(SpringsPreconditionerKey, SpringsOrNetworkWithADirectSolverIsAnInputError) {
  for (const std::string v : {"springs", "network"}) {
    try {
      run_case(block_case("linear_solver = \"sparse_lu\"\namg_preconditioner = \"" + v + "\""), v + "_lu");
      FAIL() << v << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(v + "_lu.toml"), std::string::npos) << what;
      EXPECT_NE(what.find("static_solid.amg_preconditioner"), std::string::npos) << what;
    }
  }
}

TEST(SpringsPreconditionerKey, NetworkWithoutEliminationIsAnInputError) {
  try {
    run_case(block_case("linear_solver = \"gmres_amg\"\neliminate = false\namg_preconditioner = \"network\""),
             "network_full");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("network_full.toml"), std::string::npos) << what;
    EXPECT_NE(what.find("eliminate"), std::string::npos) << what;
  }
}

TEST_F(SpringsPreconditioner, Case3dWithGmresAmgUsesTheNetworkHierarchyByDefault) {
  const std::string solver = "linear_solver = \"gmres_amg\"\neliminate = true\ntolerance = 1e-10\n";
  const auto automatic = run_case(block_case(solver), "pc_auto");
  EXPECT_LT(automatic.statistics.at("residual"), 1e-10);
  EXPECT_GT(automatic.statistics.at("preconditioner_non_zeros"), 0);
  // The network's: a fifth or less of the springs system's non-zeros (as many as the operator's).
  const auto springs = run_case(block_case(solver + "amg_preconditioner = \"springs\""), "pc_springs");
  EXPECT_LT(springs.statistics.at("residual"), 1e-10);
  EXPECT_LT(automatic.statistics.at("preconditioner_non_zeros"), 0.3 * springs.statistics.at("preconditioner_non_zeros"));
  const auto lu = run_case(block_case("linear_solver = \"sparse_lu\"\neliminate = true"), "pc_lu");
  EXPECT_EQ(lu.statistics.at("preconditioner_non_zeros"), 0);
  // The key is followed: "operator" builds no other matrix.
  const auto own = run_case(block_case(solver + "amg_preconditioner = \"operator\"\nmax_iterations = 2000"), "pc_op");
  EXPECT_EQ(own.statistics.at("preconditioner_non_zeros"), 0);
}

}  // namespace
}  // namespace ryushi::structure
