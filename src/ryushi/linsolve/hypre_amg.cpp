#include "ryushi/core/timer.hpp"
#include "ryushi/linsolve/hypre_amg.hpp"

#include <fmt/format.h>

#include "ryushi/core/error.hpp"

#ifdef RYUSHI_HAVE_HYPRE
#include <algorithm>
#include <cmath>
#include <vector>

#include "ryushi/core/parallel.hpp"
#include "ryushi/linsolve/hypre_parcsr.hpp"
#endif

namespace ryushi::linsolve {

#ifdef RYUSHI_HAVE_HYPRE

namespace {

/// MPI (if the program did not start it) and hypre, initialised once, finalised at exit.
class HypreRuntime {
 public:
  static void ensure() { static HypreRuntime runtime; }
  /// False once MPI is finalised (objects destroyed after that are left to the OS).
  static bool alive() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    return !finalized;
  }

 private:
  HypreRuntime() {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      MPI_Init(nullptr, nullptr);
      owns_mpi_ = true;
    }
    HYPRE_Init();
  }
  ~HypreRuntime() {
    if (!alive()) return;
    HYPRE_Finalize();
#ifndef __SANITIZE_ADDRESS__
    if (owns_mpi_) MPI_Finalize();
#endif
    // (Under AddressSanitizer MPI is left running: MPI_Finalize frees its one-off allocations
    // in plug-ins it unloads, which LeakSanitizer then reports as leaks it cannot suppress.)
  }
  bool owns_mpi_ = false;
};

/// The hypre Krylov family of one method (the ParCSR functions share their signatures).
struct KrylovFunctions {
  HYPRE_Int (*create)(MPI_Comm, HYPRE_Solver*);
  HYPRE_Int (*destroy)(HYPRE_Solver);
  HYPRE_Int (*set_tol)(HYPRE_Solver, HYPRE_Real);
  HYPRE_Int (*set_max_iter)(HYPRE_Solver, HYPRE_Int);
  HYPRE_Int (*set_precond)(HYPRE_Solver, HYPRE_PtrToParSolverFcn, HYPRE_PtrToParSolverFcn, HYPRE_Solver);
  HYPRE_Int (*setup)(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector);
  HYPRE_Int (*solve)(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector);
  HYPRE_Int (*iterations)(HYPRE_Solver, HYPRE_Int*);
};

const KrylovFunctions gmres{HYPRE_ParCSRGMRESCreate,     HYPRE_ParCSRGMRESDestroy, HYPRE_ParCSRGMRESSetTol,
                            HYPRE_ParCSRGMRESSetMaxIter, HYPRE_ParCSRGMRESSetPrecond, HYPRE_ParCSRGMRESSetup,
                            HYPRE_ParCSRGMRESSolve,      HYPRE_ParCSRGMRESGetNumIterations};
const KrylovFunctions bicgstab{HYPRE_ParCSRBiCGSTABCreate,     HYPRE_ParCSRBiCGSTABDestroy,
                               HYPRE_ParCSRBiCGSTABSetTol,     HYPRE_ParCSRBiCGSTABSetMaxIter,
                               HYPRE_ParCSRBiCGSTABSetPrecond, HYPRE_ParCSRBiCGSTABSetup,
                               HYPRE_ParCSRBiCGSTABSolve,      HYPRE_ParCSRBiCGSTABGetNumIterations};
const KrylovFunctions pcg{HYPRE_ParCSRPCGCreate,     HYPRE_ParCSRPCGDestroy, HYPRE_ParCSRPCGSetTol,
                          HYPRE_ParCSRPCGSetMaxIter, HYPRE_ParCSRPCGSetPrecond, HYPRE_ParCSRPCGSetup,
                          HYPRE_ParCSRPCGSolve,      HYPRE_ParCSRPCGGetNumIterations};

/// One BoomerAMG V-cycle per application, configured from params (see hypre_amg.hpp).
HYPRE_Solver create_boomeramg(const SolverParams& params) {
  HYPRE_Solver amg = nullptr;
  HYPRE_BoomerAMGCreate(&amg);
  HYPRE_BoomerAMGSetPrintLevel(amg, 0);
  HYPRE_BoomerAMGSetMaxIter(amg, 1);  // one V-cycle per preconditioner application
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetCoarsenType(amg, params.amg_coarsening == AmgCoarsening::pmis ? 8 : 10);  // PMIS / HMIS
  HYPRE_BoomerAMGSetInterpType(amg, 6);  // extended+i
  HYPRE_BoomerAMGSetPMaxElmts(amg, params.amg_interpolation_max);
  HYPRE_BoomerAMGSetStrongThreshold(amg, params.amg_strong_threshold);
  if (params.amg_smoother == AmgSmoother::symmetric_gauss_seidel) {
    HYPRE_BoomerAMGSetRelaxType(amg, 6);  // hybrid symmetric Gauss-Seidel
  } else {  // forward sweep down, backward sweep up: the V-cycle stays symmetric
    HYPRE_BoomerAMGSetRelaxType(amg, 6);  // (coarsest level)
    HYPRE_BoomerAMGSetCycleRelaxType(amg, 3, 1);
    HYPRE_BoomerAMGSetCycleRelaxType(amg, 4, 2);
  }
  HYPRE_BoomerAMGSetAggNumLevels(amg, params.amg_aggressive_levels);
  if (params.block_size > 1) {
    HYPRE_BoomerAMGSetNumFunctions(amg, params.block_size);
    if (params.amg_nodal) HYPRE_BoomerAMGSetNodal(amg, 4);  // row-sum norm of the node block
  }
  return amg;
}

class HypreAmgSolver final : public LinearSolver {
 public:
  HypreAmgSolver(std::string name, const KrylovFunctions& krylov, SolverParams params, bool symmetric)
      : name_(std::move(name)), krylov_(krylov), params_(std::move(params)), symmetric_(symmetric) {
    check_params(params_);
  }
  ~HypreAmgSolver() override { release(); }
  std::string name() const override { return name_; }

  using LinearSolver::set_operator;
  using LinearSolver::update_operator;

  void set_operator(const SparseMatrix& A) override { build(A, A, false); }
  /// The V-cycle (hierarchy and smoother) from P's sparsified copy, the Krylov method on A.
  void set_operator(const SparseMatrix& A, const SparseMatrix& preconditioner_matrix) override {
    build(A, preconditioner_matrix, false);
  }
  bool accepts_preconditioner_matrix() const override { return true; }
  void update_operator(const SparseMatrix& A) override { build(A, A, true); }

  SolveReport solve(const Vector& b, Vector& x) override {
    const Stopwatch t0;
    SolveReport report = start_iterative_solve(a_, b, x, params_, name_, setup_seconds_);
    hypre_detail::copy_to(b, b_);
    int remaining = params_.max_iterations;
    Vector x_new(b.size());
    for (int pass = 0; pass < 5 && report.residual > params_.tolerance && remaining > 0; ++pass) {
      hypre_detail::copy_to(x, x_);
      krylov_.set_max_iter(krylov_solver_, remaining);
      // hypre measures |r| / |b| of its own residual; ask for a little more than needed so the
      // true residual usually passes on the first pass.
      krylov_.set_tol(krylov_solver_, params_.tolerance * (pass == 0 ? 0.5 : 0.1));
      krylov_.solve(krylov_solver_, krylov_matrix_, b_, x_);
      HYPRE_ClearAllErrors();  // not converging sets an error flag; judged below
      HYPRE_Int spent = 0;
      krylov_.iterations(krylov_solver_, &spent);
      report.iterations += spent;
      remaining -= spent;
      hypre_detail::copy_from(x_, x_new);
      if (!all_finite(x_new)) break;  // breakdown: keep the last finite x
      const Real previous = report.residual;
      const Real residual = relative_residual(*a_, b, x_new);
      if (!(residual < previous)) break;
      x.swap(x_new);
      report.residual = residual;
      if (spent == 0) break;
    }
    report.converged = report.residual <= params_.tolerance;
    report.solve_seconds = t0.seconds();
    if (first_iterations_ < 0) first_iterations_ = report.iterations;
    last_iterations_ = report.iterations;
    return report;
  }

 private:
  /// set_operator (reuse = false) and update_operator (reuse allowed, see amg_setup_reuse); the
  /// hierarchy is built from P (P = A but for set_operator(A, P)).
  void build(const SparseMatrix& A, const SparseMatrix& P, bool may_reuse) {
    HypreRuntime::ensure();  // once per program (MPI_Init: about 0.5 s), not timed
    const Stopwatch t0;
    a_ = nullptr;
    check_operator(A, params_.system_name, name_);
    if (&P != &A) check_preconditioner_matrix(A, P, params_.system_name, name_);
    if (symmetric_) check_symmetric(A);
    if (symmetric_ && &P != &A) check_symmetric(P);  // CG needs a symmetric V-cycle too
    if (A.rows() % params_.block_size != 0)
      throw InputError(fmt::format("{}: {}: key 'block_size': {} unknowns are not whole blocks of {}",
                                   params_.system_name, name_, A.rows(), params_.block_size));
    const auto n = static_cast<Index>(A.rows());
    const bool reuse = may_reuse && hierarchy_still_good(n);
    release_krylov();
    if (!reuse) release();
    krylov_matrix_ = hypre_detail::make_parcsr_view(A);  // no copy: only multiplied with
    if (!reuse) {
      // The V-cycle's matrix (its own copy, diagonal first): P (= A unless given) with its
      // small couplings dropped into the diagonal, or P.
      amg_matrix_ = hypre_detail::make_parcsr(P, params_.amg_drop_tolerance);
      b_ = hypre_detail::make_par_vector(n);
      x_ = hypre_detail::make_par_vector(n);
      amg_ = create_boomeramg(params_);
      HYPRE_BoomerAMGSetup(amg_, amg_matrix_, b_, x_);
      operators_since_setup_ = 0;
      first_iterations_ = -1;
    }
    ++operators_since_setup_;
    krylov_.create(MPI_COMM_SELF, &krylov_solver_);
    krylov_.set_tol(krylov_solver_, params_.tolerance);
    krylov_.set_max_iter(krylov_solver_, params_.max_iterations);
    if (&krylov_ == &gmres) HYPRE_ParCSRGMRESSetKDim(krylov_solver_, params_.gmres_restart);
    if (&krylov_ == &pcg) HYPRE_ParCSRPCGSetTwoNorm(krylov_solver_, 1);
    // The hierarchy is set up above (or kept); the Krylov method iterates on A.
    krylov_.set_precond(krylov_solver_, v_cycle, setup_done, reinterpret_cast<HYPRE_Solver>(this));
    krylov_.setup(krylov_solver_, krylov_matrix_, b_, x_);
    if (const HYPRE_Int err = HYPRE_GetError(); err != 0) {
      HYPRE_ClearAllErrors();
      release();
      throw SolverError(fmt::format("{}: {}: hypre failed to build the AMG preconditioner ({} unknowns, hypre "
                                    "error {}); the matrix may be singular",
                                    params_.system_name, name_, n, err),
                        SolverError::Cause::singular);
    }
    a_ = &A;
    setup_seconds_ = t0.seconds();
  }

  /// Whether the hierarchy of an older matrix may precondition the next one: reuse is on, the
  /// size matches, it has served fewer than amg_setup_reuse operators, and the last solve took
  /// at most 1.5x (and at most 2 more than) the iterations of the first solve after the set-up.
  bool hierarchy_still_good(Index n) const {
    if (params_.amg_setup_reuse <= 1 || !amg_ || hypre_detail::parcsr_rows(amg_matrix_) != n) return false;
    if (operators_since_setup_ >= params_.amg_setup_reuse) return false;
    if (first_iterations_ >= 0 && last_iterations_ > std::max(1.5 * first_iterations_, first_iterations_ + 2.0))
      return false;
    return true;
  }

  void check_symmetric(const SparseMatrix& A) const {
    require_symmetric(A, params_.system_name, name_, "gmres_amg or bicgstab_amg");
  }

  // The preconditioner callbacks: the Krylov solver hands its own matrix (A), the V-cycle runs
  // on the hierarchy's (amg_matrix_: the sparsified copy of A or P, or an older matrix when reused);
  // `self` is this solver. The set-up is done in build().
  static HYPRE_Int setup_done(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector) { return 0; }
  static HYPRE_Int v_cycle(HYPRE_Solver self, HYPRE_ParCSRMatrix, HYPRE_ParVector b, HYPRE_ParVector x) {
    const auto* solver = reinterpret_cast<const HypreAmgSolver*>(self);
    return HYPRE_BoomerAMGSolve(solver->amg_, solver->amg_matrix_, b, x);
  }

  /// The Krylov solver and its view of A (kept: the hierarchy, its matrix, the vectors).
  void release_krylov() {
    if (!HypreRuntime::alive()) return;
    if (krylov_solver_) krylov_.destroy(krylov_solver_);
    if (krylov_matrix_) hypre_detail::destroy_parcsr_view(krylov_matrix_);
    krylov_solver_ = nullptr;
    krylov_matrix_ = nullptr;
  }

  void release() {
    a_ = nullptr;
    if (!HypreRuntime::alive()) return;
    release_krylov();
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    if (amg_matrix_) HYPRE_ParCSRMatrixDestroy(amg_matrix_);
    if (b_) HYPRE_ParVectorDestroy(b_);
    if (x_) HYPRE_ParVectorDestroy(x_);
    amg_ = nullptr;
    amg_matrix_ = nullptr;
    b_ = x_ = nullptr;
  }

  std::string name_;
  const KrylovFunctions& krylov_;
  SolverParams params_;
  bool symmetric_;
  const SparseMatrix* a_ = nullptr;
  double setup_seconds_ = 0;
  HYPRE_ParCSRMatrix krylov_matrix_ = nullptr;  ///< A (a view of its arrays), the Krylov iteration's
  HYPRE_ParCSRMatrix amg_matrix_ = nullptr;     ///< the hierarchy's matrix (a copy)
  HYPRE_ParVector b_ = nullptr, x_ = nullptr;
  HYPRE_Solver amg_ = nullptr, krylov_solver_ = nullptr;
  int operators_since_setup_ = 0;  ///< operators the current hierarchy has served
  int first_iterations_ = -1;      ///< iterations of the first solve after the set-up
  int last_iterations_ = 0;
};

}  // namespace

bool hypre_available() { return true; }

std::unique_ptr<LinearSolver> make_gmres_amg(const SolverParams& params) {
  return std::make_unique<HypreAmgSolver>("gmres_amg", gmres, params, false);
}
std::unique_ptr<LinearSolver> make_bicgstab_amg(const SolverParams& params) {
  return std::make_unique<HypreAmgSolver>("bicgstab_amg", bicgstab, params, false);
}
std::unique_ptr<LinearSolver> make_cg_amg(const SolverParams& params) {
  return std::make_unique<HypreAmgSolver>("cg_amg", pcg, params, true);
}

struct AmgVCycle::Hierarchy {
  HYPRE_ParCSRMatrix matrix = nullptr;
  HYPRE_ParVector b = nullptr, x = nullptr;
  HYPRE_Solver amg = nullptr;
  ~Hierarchy() {
    if (!HypreRuntime::alive()) return;
    if (amg) HYPRE_BoomerAMGDestroy(amg);
    if (matrix) HYPRE_ParCSRMatrixDestroy(matrix);
    if (b) HYPRE_ParVectorDestroy(b);
    if (x) HYPRE_ParVectorDestroy(x);
  }
};

AmgVCycle::AmgVCycle(const SparseMatrix& P, const SolverParams& params) : h_(std::make_unique<Hierarchy>()) {
  HypreRuntime::ensure();
  const Stopwatch t0;
  check_params(params);
  check_operator(P, params.system_name, "AMG V-cycle");
  if (P.rows() % params.block_size != 0)
    throw InputError(fmt::format("{}: AMG V-cycle: key 'block_size': {} unknowns are not whole blocks of {}",
                                 params.system_name, P.rows(), params.block_size));
  const auto n = static_cast<Index>(P.rows());
  h_->matrix = hypre_detail::make_parcsr(P, params.amg_drop_tolerance);
  h_->b = hypre_detail::make_par_vector(n);
  h_->x = hypre_detail::make_par_vector(n);
  h_->amg = create_boomeramg(params);
  HYPRE_BoomerAMGSetup(h_->amg, h_->matrix, h_->b, h_->x);
  if (const HYPRE_Int err = HYPRE_GetError(); err != 0) {
    HYPRE_ClearAllErrors();
    throw SolverError(fmt::format("{}: hypre failed to build the AMG V-cycle ({} unknowns, hypre error {}); the "
                                  "matrix may be singular", params.system_name, n, err),
                      SolverError::Cause::singular);
  }
  setup_seconds_ = t0.seconds();
}

AmgVCycle::~AmgVCycle() = default;

void AmgVCycle::apply(const Vector& r, Vector& z) const {
  hypre_detail::copy_to(r, h_->b);
  HYPRE_ParVectorSetConstantValues(h_->x, 0.0);
  HYPRE_BoomerAMGSolve(h_->amg, h_->matrix, h_->b, h_->x);
  HYPRE_ClearAllErrors();  // one cycle "does not converge" by design
  z.resize(r.size());
  hypre_detail::copy_from(h_->x, z);
}

#else

bool hypre_available() { return false; }

namespace {
[[noreturn]] void not_built(const SolverParams& params, const char* name) {
  throw InputError(fmt::format("{}: linear solver '{}' is not available: ryushi was not built with hypre "
                               "(install libhypre-dev and re-run cmake), use 'bicgstab_ilut' or 'umfpack' instead",
                               params.system_name, name));
}
}  // namespace

std::unique_ptr<LinearSolver> make_gmres_amg(const SolverParams& params) { not_built(params, "gmres_amg"); }
std::unique_ptr<LinearSolver> make_bicgstab_amg(const SolverParams& params) { not_built(params, "bicgstab_amg"); }
std::unique_ptr<LinearSolver> make_cg_amg(const SolverParams& params) { not_built(params, "cg_amg"); }

struct AmgVCycle::Hierarchy {};
AmgVCycle::AmgVCycle(const SparseMatrix&, const SolverParams& params) { not_built(params, "AMG V-cycle"); }
AmgVCycle::~AmgVCycle() = default;
void AmgVCycle::apply(const Vector&, Vector&) const {}

#endif

}  // namespace ryushi::linsolve
