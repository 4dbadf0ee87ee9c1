#include "ryushi/linsolve/cg_ic.hpp"

#include <fmt/format.h>

#include <Eigen/IterativeLinearSolvers>

#include "ryushi/core/error.hpp"
#include "ryushi/linsolve/iterative_solver.hpp"

namespace ryushi::linsolve {

std::unique_ptr<LinearSolver> make_cg_ic(const SolverParams& params) {
  using Krylov =
      Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                               Eigen::IncompleteCholesky<Real, Eigen::Lower, Eigen::NaturalOrdering<int>>>;
  const auto check_symmetric = [](const SparseMatrix& A, const SolverParams& p) {
    const Real scale = A.coeffs().abs().maxCoeff();
    const Real asym = max_asymmetry(A);
    if (asym > 1e-12 * scale)
      throw SolverError(
          fmt::format("{}: cg_ic needs a symmetric matrix, but max |a_ij - a_ji| = {} (max |a_ij| = {}); "
                      "use bicgstab_ilut or gmres_ilut",
                      p.system_name, format_sci(asym), format_sci(scale)));
  };
  return std::make_unique<IterativeSolver<Krylov>>("cg_ic", params, IterativeSolver<Krylov>::Configure{},
                                                   check_symmetric);
}

}  // namespace ryushi::linsolve
