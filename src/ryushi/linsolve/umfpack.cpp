#include "ryushi/linsolve/umfpack.hpp"

#include <fmt/format.h>

#include "ryushi/core/error.hpp"

#ifdef RYUSHI_HAVE_UMFPACK
#include <Eigen/UmfPackSupport>

#include "ryushi/linsolve/direct_solver.hpp"
#endif

namespace ryushi::linsolve {

#ifdef RYUSHI_HAVE_UMFPACK

namespace {

/// UmfPackLU that also gives UMFPACK's Info[UMFPACK_RCOND] of the last factorisation:
/// min |u_ii| / max |u_ii| of its (row-scaled) factor U. UMFPACK's own iterative refinement is
/// off (Control[UMFPACK_IRSTEP] = 0): DirectSolver refines against the caller's matrix, and
/// UMFPACK's residual passes took more than half of the thick cylinder's load steps, which are
/// back-substitutions with one factorisation (15k particles, 5 increments: 22.6 s with them,
/// 9.7 s without; bench/README.md). 64-bit indices (umfpack_dl): with int ones UMFPACK ran out
/// of memory (status -1) on the 2D cylinder of 6.1e4 particles (1.2e5 unknowns).
using LongColMatrix = Eigen::SparseMatrix<Real, Eigen::ColMajor, SuiteSparse_long>;
class UmfPackWithPivots : public Eigen::UmfPackLU<LongColMatrix> {
 public:
  UmfPackWithPivots() { umfpackControl()(UMFPACK_IRSTEP) = 0; }
  void compute(const LongColMatrix& A) {
    UmfPackLU::compute(A);
    rcond_ = m_umfpackInfo[UMFPACK_RCOND];
  }
  Real pivot_ratio() const { return rcond_; }
  bool out_of_memory() const {
    return umfpackFactorizeReturncode() == UMFPACK_ERROR_out_of_memory ||
           m_umfpackInfo[UMFPACK_STATUS] == UMFPACK_ERROR_out_of_memory;
  }

 private:
  Real rcond_ = 0;
};

}  // namespace

bool umfpack_available() { return true; }

std::unique_ptr<LinearSolver> make_umfpack(const SolverParams& params) {
  return std::make_unique<DirectSolver<UmfPackWithPivots>>("umfpack", params);
}

#else

bool umfpack_available() { return false; }

std::unique_ptr<LinearSolver> make_umfpack(const SolverParams& params) {
  throw InputError(
      fmt::format("{}: linear solver 'umfpack' is not available in this build (install libsuitesparse-dev "
                  "and re-run cmake), use 'sparse_lu' instead",
                  params.system_name));
}

#endif

}  // namespace ryushi::linsolve
