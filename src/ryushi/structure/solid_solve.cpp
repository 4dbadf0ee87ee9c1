#include "ryushi/structure/solid_solve.hpp"

#include <fmt/format.h>

#include <string>
#include <utility>

#include "ryushi/core/error.hpp"
#include "ryushi/core/timer.hpp"
#include "ryushi/linsolve/hypre_amg.hpp"
#include "ryushi/linsolve/matrix_free_gmres.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/structure/spring_network.hpp"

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

/// alpha / mu of the network (spring_network.hpp): 0.1, 0.25 and 0.5 take 187, 183 and 187
/// GMRES iterations on the 3D cantilever of 11,564 particles (7.4, 7.4 and 10.3 s).
constexpr Real network_shear_share = 0.25;

[[noreturn]] void network_needs_elimination(const std::string& system) {
  throw SolverError(fmt::format("{}: the spring-network preconditioner is built for the eliminated "
                                "(displacement-only) system; this one keeps R and D", system));
}

}  // namespace

AmgPreconditioner resolve_amg_preconditioner(int dim, Real re_over_l0, SurfaceTreatment surface,
                                             AmgPreconditioner choice, const linsolve::SolverParams& params,
                                             bool eliminate) {
  using P = AmgPreconditioner;
  if (surface != SurfaceTreatment::traction || choice == P::operator_matrix) return P::operator_matrix;
  P wanted = choice;
  if (choice == P::automatic) {
    if (dim != 3) return P::operator_matrix;
    wanted = eliminate ? P::network : re_over_l0 < 3 ? P::springs : P::operator_matrix;
    if (wanted == P::operator_matrix) return wanted;
  }
  // Only now the backend (a build without hypre has no AMG backend to ask).
  if (!linsolve::make_linear_solver(params)->accepts_preconditioner_matrix()) return P::operator_matrix;
  if (wanted == P::network && !eliminate) network_needs_elimination(params.system_name);
  return wanted;
}

template <int dim>
SolidSolver<dim>::SolidSolver(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
                              const SolidSystemInput<dim>* preconditioner_from,
                              AmgPreconditioner preconditioner)
    : sys_(sys), params_(params), eliminate_(eliminate) {
  if (preconditioner == AmgPreconditioner::operator_matrix) preconditioner_from = nullptr;
  params_.block_size = eliminate ? dim : SolidBlock<dim>::size;
  solver_ = linsolve::make_linear_solver(params_);
  if (preconditioner_from && !solver_->accepts_preconditioner_matrix())
    linsolve::refuse_preconditioner_matrix(params_.system_name, solver_->name());
  if (preconditioner_from && preconditioner == AmgPreconditioner::network) {
    if (!eliminate) network_needs_elimination(params_.system_name);
    SparseMatrix network;
    {
      ScopedTimer timer(setup_.preconditioner_assembly_seconds);
      network = spring_network_matrix<dim>(*preconditioner_from, sys, network_shear_share);
    }
    setup_.preconditioner_nonzeros = network.nonZeros();
    factored_ = params_.type == "gmres_amg";
    {
      ScopedTimer timer(setup_.elimination_seconds);
      eliminated_ = eliminate_rotation_divergence<dim>(sys, !factored_);
    }
    setup_.unknowns = eliminated_.rhs.size();
    if (factored_) {
      // K applied from A and G (never formed), GMRES of our own around hypre's V-cycle; the
      // network is freed once hypre has its copy.
      v_cycle_ = std::make_unique<linsolve::AmgVCycle>(network, params_);
      setup_.nonzeros = sys.matrix.nonZeros() + eliminated_.recovery.nonZeros();
      for (std::size_t k = 0; k < sys.row_kind.size(); ++k)
        if (sys.row_kind[k] == SolidRow::traction) surface_.push_back(static_cast<Index>(k));
      if (!surface_.empty()) {
        SparseMatrix S;
        {
          ScopedTimer timer(setup_.preconditioner_assembly_seconds);
          S = eliminated_block<dim>(sys, eliminated_, surface_);
        }
        surface_lu_ = std::make_unique<linsolve::IncompleteLU>(S, params_, params_.system_name);
      }
      return;
    }
    solver_->set_operator(eliminated_.matrix, network);
    setup_.nonzeros = eliminated_.matrix.nonZeros();
    preconditioner_ = std::move(network);
    return;
  }
  if (preconditioner_from) {
    // The springs matrix first: its un-eliminated system is freed before sys is eliminated.
    preconditioner_ = springs_matrix<dim>(*preconditioner_from, eliminate, setup_);
  }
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
  if (factored_) {
    result.report = linsolve::preconditioned_gmres(
        [&](const DenseVector& u) { return apply(u); }, [&](const DenseVector& r) { return precondition(r); }, b,
        last_, params_, "gmres_amg (network V-cycle and traction-row ILUT, K applied from the u-R-D rows)");
    result.report.setup_seconds = v_cycle_->setup_seconds() + (surface_lu_ ? surface_lu_->setup_seconds() : 0);
  } else {
    result.report = solver_->solve(b, last_);
  }
  linsolve::require_converged(result.report, params_.system_name);
  ScopedTimer timer(result.elimination_seconds);
  result.solution = recover_full_solution<dim>(eliminated_, last_);
  return result;
}

template <int dim>
DenseVector SolidSolver<dim>::apply(const DenseVector& u) const {
  return apply_eliminated<dim>(sys_, eliminated_, u);
}

template <int dim>
DenseVector SolidSolver<dim>::precondition(const DenseVector& r) const {
  DenseVector z;
  v_cycle_->apply(r, z);
  if (!surface_lu_) return z;
  // Additive: the V-cycle everywhere plus the traction rows' block solve on their residual.
  DenseVector on_surface(static_cast<Eigen::Index>(surface_.size()) * dim);
  for (std::size_t q = 0; q < surface_.size(); ++q)
    on_surface.template segment<dim>(static_cast<Eigen::Index>(q) * dim) =
        r.template segment<dim>(static_cast<Eigen::Index>(surface_[q]) * dim);
  const DenseVector dz = surface_lu_->solve(on_surface);
  for (std::size_t q = 0; q < surface_.size(); ++q)
    z.template segment<dim>(static_cast<Eigen::Index>(surface_[q]) * dim) +=
        dz.template segment<dim>(static_cast<Eigen::Index>(q) * dim);
  return z;
}

template <int dim>
SolidSolveResult solve_solid_system(const SolidSystem& sys, const linsolve::SolverParams& params, bool eliminate,
                                    const SolidSystemInput<dim>* preconditioner_from,
                                    AmgPreconditioner preconditioner) {
  SolidSolver<dim> solver(sys, params, eliminate, preconditioner_from, preconditioner);
  return solver.solve();
}

template class SolidSolver<2>;
template class SolidSolver<3>;
template SolidSolveResult solve_solid_system<2>(const SolidSystem&, const linsolve::SolverParams&, bool,
                                                const SolidSystemInput<2>*, AmgPreconditioner);
template SolidSolveResult solve_solid_system<3>(const SolidSystem&, const linsolve::SolverParams&, bool,
                                                const SolidSystemInput<3>*, AmgPreconditioner);

}  // namespace ryushi::structure
