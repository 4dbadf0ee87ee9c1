#include "ryushi/structure/solid_solve.hpp"

#include <chrono>

#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/structure/solid_elimination.hpp"

namespace ryushi::structure {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

template <int dim>
SolidSolveResult solve_solid_system(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate) {
  SolidSolveResult result;
  linsolve::SolverParams p = params;
  if (!eliminate) {
    p.block_size = SolidBlock<dim>::size;
    auto solver = linsolve::make_linear_solver(p);
    solver->set_operator(sys.matrix);
    result.report = solver->solve(sys.rhs, result.solution);
    linsolve::require_converged(result.report, p.system_name);
    result.unknowns = sys.matrix.rows();
    result.nonzeros = sys.matrix.nonZeros();
    return result;
  }
  p.block_size = dim;
  auto t0 = std::chrono::steady_clock::now();
  const EliminatedSolidSystem e = eliminate_rotation_divergence<dim>(sys);
  result.elimination_seconds = seconds_since(t0);
  auto solver = linsolve::make_linear_solver(p);
  solver->set_operator(e.matrix);
  DenseVector u;
  result.report = solver->solve(e.rhs, u);
  linsolve::require_converged(result.report, p.system_name);
  t0 = std::chrono::steady_clock::now();
  result.solution = recover_full_solution<dim>(e, u);
  result.elimination_seconds += seconds_since(t0);
  result.unknowns = e.matrix.rows();
  result.nonzeros = e.matrix.nonZeros();
  return result;
}

template SolidSolveResult solve_solid_system<2>(const SolidSystem&, const linsolve::SolverParams&, bool);
template SolidSolveResult solve_solid_system<3>(const SolidSystem&, const linsolve::SolverParams&, bool);

}  // namespace ryushi::structure
