#include "ryushi/structure/solid_solve.hpp"

#include <chrono>
#include <memory>
#include <utility>

#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/structure/solid_elimination.hpp"

namespace ryushi::structure {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The springs system of `in` (same unknowns and prescribed rows), eliminated if asked; only
/// its matrix is kept (the un-eliminated system and the recovery are freed on return).
template <int dim>
SparseMatrix springs_matrix(const SolidSystemInput<dim>& in, bool eliminate, SolidSolveResult& result) {
  SolidSystemInput<dim> springs = in;
  springs.surface = SurfaceTreatment::springs;
  springs.traction_normal.clear();
  springs.traction.clear();
  auto t0 = std::chrono::steady_clock::now();
  SolidSystem sys = assemble_solid_system<dim>(springs);
  result.preconditioner_assembly_seconds = seconds_since(t0);
  if (!eliminate) return std::move(sys.matrix);
  t0 = std::chrono::steady_clock::now();
  SparseMatrix K = eliminate_rotation_divergence<dim>(sys).matrix;
  result.preconditioner_elimination_seconds = seconds_since(t0);
  return K;
}

/// set_operator(A), or set_operator(A, P) when P is not empty.
void set_operator(linsolve::LinearSolver& solver, const SparseMatrix& A, const SparseMatrix& P) {
  if (P.rows() == 0) solver.set_operator(A);
  else solver.set_operator(A, P);
}

}  // namespace

bool use_springs_preconditioner(int dim, Real re_over_l0, SurfaceTreatment surface, AmgPreconditioner choice,
                                const linsolve::SolverParams& params) {
  if (surface != SurfaceTreatment::traction || choice == AmgPreconditioner::operator_matrix) return false;
  if (choice == AmgPreconditioner::automatic && (dim != 3 || re_over_l0 >= 3)) return false;
  return linsolve::make_linear_solver(params)->accepts_preconditioner_matrix();
}

template <int dim>
SolidSolveResult solve_solid_system(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
                                    const SolidSystemInput<dim>* springs_from) {
  SolidSolveResult result;
  linsolve::SolverParams p = params;
  p.block_size = eliminate ? dim : SolidBlock<dim>::size;
  auto solver = linsolve::make_linear_solver(p);
  if (springs_from && !solver->accepts_preconditioner_matrix())
    linsolve::refuse_preconditioner_matrix(p.system_name, solver->name());
  // The springs matrix first: its un-eliminated system is freed before sys is eliminated.
  const SparseMatrix P = springs_from ? springs_matrix<dim>(*springs_from, eliminate, result) : SparseMatrix();
  result.preconditioner_nonzeros = P.nonZeros();
  if (!eliminate) {
    set_operator(*solver, sys.matrix, P);
    result.report = solver->solve(sys.rhs, result.solution);
    linsolve::require_converged(result.report, p.system_name);
    result.unknowns = sys.matrix.rows();
    result.nonzeros = sys.matrix.nonZeros();
    return result;
  }
  auto t0 = std::chrono::steady_clock::now();
  const EliminatedSolidSystem e = eliminate_rotation_divergence<dim>(sys);
  result.elimination_seconds = seconds_since(t0);
  set_operator(*solver, e.matrix, P);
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

template SolidSolveResult solve_solid_system<2>(const SolidSystem&, const linsolve::SolverParams&, bool,
                                                const SolidSystemInput<2>*);
template SolidSolveResult solve_solid_system<3>(const SolidSystem&, const linsolve::SolverParams&, bool,
                                                const SolidSystemInput<3>*);

}  // namespace ryushi::structure
