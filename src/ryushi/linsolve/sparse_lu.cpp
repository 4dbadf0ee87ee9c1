#include "ryushi/linsolve/sparse_lu.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ryushi/linsolve/direct_solver.hpp"

namespace ryushi::linsolve {
namespace {

using ColMatrix = Eigen::SparseMatrix<Real, Eigen::ColMajor, int>;

/// SparseLU that also gives min |u_ii| / max |u_ii| of its factor U (the diagonal blocks of U
/// are stored in the supernodes of L, as SparseLU::absDeterminant reads them).
class SparseLuWithPivots : public Eigen::SparseLU<ColMatrix, Eigen::COLAMDOrdering<int>> {
 public:
  Real pivot_ratio() const {
    Real lo = std::numeric_limits<Real>::infinity(), hi = 0;
    for (Eigen::Index j = 0; j < this->cols(); ++j)
      for (SCMatrix::InnerIterator it(m_Lstore, j); it; ++it)
        if (it.index() == j) {
          lo = std::min(lo, std::abs(it.value()));
          hi = std::max(hi, std::abs(it.value()));
          break;
        }
    return hi > 0 ? lo / hi : 0;
  }
};

}  // namespace

std::unique_ptr<LinearSolver> make_sparse_lu(const SolverParams& params) {
  return std::make_unique<DirectSolver<SparseLuWithPivots>>("sparse_lu", params);
}

}  // namespace ryushi::linsolve
