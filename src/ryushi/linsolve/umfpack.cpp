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
/// min |u_ii| / max |u_ii| of its (row-scaled) factor U.
class UmfPackWithPivots : public Eigen::UmfPackLU<Eigen::SparseMatrix<Real, Eigen::ColMajor, int>> {
 public:
  void compute(const Eigen::SparseMatrix<Real, Eigen::ColMajor, int>& A) {
    UmfPackLU::compute(A);
    rcond_ = m_umfpackInfo[UMFPACK_RCOND];
  }
  Real pivot_ratio() const { return rcond_; }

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
