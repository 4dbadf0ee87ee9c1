#include "ryushi/linsolve/matrix_free_gmres.hpp"

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <unsupported/Eigen/IterativeSolvers>

#include "ryushi/core/timer.hpp"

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

SolveReport preconditioned_gmres(const std::function<Vector(const Vector&)>& apply,
                                 const std::function<Vector(const Vector&)>& precondition, const Vector& b,
                                 Vector& x, const SolverParams& params, const std::string& name) {
  const Stopwatch t0;
  SolveReport report;
  report.solver = name;
  report.tolerance = params.tolerance;
  if (x.size() != b.size()) x = Vector::Zero(b.size());
  const Real b_norm = b.norm();
  if (b_norm == 0) {
    x.setZero();
    report.converged = true;
    return report;
  }
  const std::function<Vector(const Vector&)> preconditioned = [&](const Vector& v) { return apply(precondition(v)); };
  Vector r = b - apply(x);
  report.residual = r.norm() / b_norm;
  int remaining = params.max_iterations;
  for (int pass = 0; pass < 5 && report.residual > params.tolerance && remaining > 0; ++pass) {
    // GMRES measures |r0 - A M^-1 y| / |r0|: ask for a little more than needed, as hypre_amg.cpp.
    const Real wanted = params.tolerance * (pass == 0 ? 0.5 : 0.1) * b_norm / r.norm();
    Vector y = Vector::Zero(b.size());
    const auto g = matrix_free_gmres(preconditioned, r, y, wanted, remaining, params.gmres_restart);
    report.iterations += g.iterations;
    remaining -= g.iterations;
    const Vector x_new = x + precondition(y);
    if (!all_finite(x_new)) break;  // breakdown: keep the last finite x
    const Vector r_new = b - apply(x_new);
    const Real residual = r_new.norm() / b_norm;
    if (!(residual < report.residual)) break;
    x = x_new;
    r = r_new;
    report.residual = residual;
    if (g.iterations == 0) break;
  }
  report.converged = report.residual <= params.tolerance;
  report.solve_seconds = t0.seconds();
  return report;
}

}  // namespace ryushi::linsolve
