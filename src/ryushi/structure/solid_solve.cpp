#include "ryushi/structure/solid_solve.hpp"

#include <utility>

#include "ryushi/core/timer.hpp"
#include "ryushi/linsolve/solver_registry.hpp"

namespace ryushi::structure {

namespace {

/// The springs system of `in` (same unknowns and prescribed rows), eliminated if asked; only
/// its matrix is kept (the un-eliminated system and the recovery are freed on return).
template <int dim>
SparseMatrix springs_matrix(const SolidSystemInput<dim>& in, bool eliminate, SolidSolveResult& result) {
  SolidSystemInput<dim> springs = in;
  springs.surface = SurfaceTreatment::springs;
  springs.traction_normal.clear();
  springs.traction.clear();
  SolidSystem sys;
  {
    ScopedTimer timer(result.preconditioner_assembly_seconds);
    sys = assemble_solid_system<dim>(springs);
  }
  if (!eliminate) return std::move(sys.matrix);
  ScopedTimer timer(result.preconditioner_elimination_seconds);
  return eliminate_rotation_divergence<dim>(sys).matrix;
}

}  // namespace

bool use_springs_preconditioner(int dim, Real re_over_l0, SurfaceTreatment surface, AmgPreconditioner choice,
                                const linsolve::SolverParams& params) {
  if (surface != SurfaceTreatment::traction || choice == AmgPreconditioner::operator_matrix) return false;
  if (choice == AmgPreconditioner::automatic && (dim != 3 || re_over_l0 >= 3)) return false;
  return linsolve::make_linear_solver(params)->accepts_preconditioner_matrix();
}

template <int dim>
SolidSolver<dim>::SolidSolver(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
                              const SolidSystemInput<dim>* springs_from)
    : sys_(sys), params_(params), eliminate_(eliminate) {
  params_.block_size = eliminate ? dim : SolidBlock<dim>::size;
  solver_ = linsolve::make_linear_solver(params_);
  if (springs_from && !solver_->accepts_preconditioner_matrix())
    linsolve::refuse_preconditioner_matrix(params_.system_name, solver_->name());
  // The springs matrix first: its un-eliminated system is freed before sys is eliminated.
  if (springs_from) preconditioner_ = springs_matrix<dim>(*springs_from, eliminate, setup_);
  setup_.preconditioner_nonzeros = preconditioner_.nonZeros();
  if (eliminate) {
    ScopedTimer timer(setup_.elimination_seconds);
    eliminated_ = eliminate_rotation_divergence<dim>(sys);
  }
  const SparseMatrix& A = eliminate ? eliminated_.matrix : sys.matrix;
  if (preconditioner_.rows() == 0) solver_->set_operator(A);
  else solver_->set_operator(A, preconditioner_);
  setup_.unknowns = A.rows();
  setup_.nonzeros = A.nonZeros();
}

template <int dim>
SolidSolveResult SolidSolver<dim>::solve(const DenseVector& extra) {
  using B = SolidBlock<dim>;
  SolidSolveResult result = setup_;
  if (!eliminate_) {
    const DenseVector b = extra.size() == 0 ? sys_.rhs : DenseVector(sys_.rhs + extra);
    result.report = solver_->solve(b, last_);
    linsolve::require_converged(result.report, params_.system_name);
    result.solution = last_;
    return result;
  }
  DenseVector b = eliminated_.rhs;
  if (extra.size() != 0)
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(sys_.particle_of.size()); ++k)
      for (int a = 0; a < dim; ++a) b[k * dim + a] += extra[k * B::size + B::u(a)];
  result.report = solver_->solve(b, last_);
  linsolve::require_converged(result.report, params_.system_name);
  ScopedTimer timer(result.elimination_seconds);
  result.solution = recover_full_solution<dim>(eliminated_, last_);
  return result;
}

template <int dim>
SolidSolveResult solve_solid_system(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
                                    const SolidSystemInput<dim>* springs_from) {
  SolidSolver<dim> solver(sys, params, eliminate, springs_from);
  return solver.solve();
}

template class SolidSolver<2>;
template class SolidSolver<3>;
template SolidSolveResult solve_solid_system<2>(const SolidSystem&, const linsolve::SolverParams&, bool,
                                                const SolidSystemInput<2>*);
template SolidSolveResult solve_solid_system<3>(const SolidSystem&, const linsolve::SolverParams&, bool,
                                                const SolidSystemInput<3>*);

}  // namespace ryushi::structure
