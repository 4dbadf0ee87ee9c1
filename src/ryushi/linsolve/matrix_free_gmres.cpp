#include "ryushi/linsolve/matrix_free_gmres.hpp"

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <unsupported/Eigen/IterativeSolvers>

// Eigen's matrix-free pattern: an operator type with the traits of a sparse matrix, whose
// product with a vector calls the action.
namespace ryushi::linsolve {
class ActionOperator;
}

namespace Eigen::internal {
template <>
struct traits<ryushi::linsolve::ActionOperator> : public Eigen::internal::traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace ryushi::linsolve {

class ActionOperator : public Eigen::EigenBase<ActionOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };
  ActionOperator(const std::function<Vector(const Vector&)>& apply, Eigen::Index n) : apply_(&apply), n_(n) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  template <typename Rhs>
  Eigen::Product<ActionOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<ActionOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }
  Vector apply(const Vector& v) const { return (*apply_)(v); }

 private:
  const std::function<Vector(const Vector&)>* apply_;
  Eigen::Index n_;
};

}  // namespace ryushi::linsolve

namespace Eigen::internal {
template <typename Rhs>
struct generic_product_impl<ryushi::linsolve::ActionOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<ryushi::linsolve::ActionOperator, Rhs,
                                generic_product_impl<ryushi::linsolve::ActionOperator, Rhs>> {
  using Scalar = typename Product<ryushi::linsolve::ActionOperator, Rhs>::Scalar;
  template <typename Dest>
  static void scaleAndAddTo(Dest& dst, const ryushi::linsolve::ActionOperator& lhs, const Rhs& rhs,
                            const Scalar& alpha) {
    dst.noalias() += alpha * lhs.apply(ryushi::linsolve::Vector(rhs));
  }
};
}  // namespace Eigen::internal

namespace ryushi::linsolve {

MatrixFreeResult matrix_free_gmres(const std::function<Vector(const Vector&)>& apply, const Vector& b,
                                   Vector& x, Real tolerance, int max_iterations, int restart) {
  const ActionOperator op(apply, b.size());
  Eigen::GMRES<ActionOperator, Eigen::IdentityPreconditioner> gmres;
  gmres.compute(op);
  gmres.setTolerance(tolerance);
  gmres.setMaxIterations(max_iterations);
  gmres.set_restart(restart);
  x = gmres.solve(b);
  MatrixFreeResult r;
  r.iterations = static_cast<int>(gmres.iterations());
  r.relative_residual = gmres.error();
  r.converged = gmres.info() == Eigen::Success;
  return r;
}

}  // namespace ryushi::linsolve
