#pragma once
// An incomplete LU factorisation (Eigen's ILUT: dual-threshold, SolverParams::ilut_drop_tolerance
// and ilut_fill_factor) held as a preconditioner block of a Krylov method of our own
// (matrix_free_gmres.hpp), where the matrix is only part of the operator: e.g. the traction
// rows of the static solid (solid_solve.hpp).
#include <memory>
#include <string>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

class IncompleteLU {
 public:
  /// Factorises S (square). SolverError naming `system` if the factorisation fails.
  IncompleteLU(const SparseMatrix& S, const SolverParams& params, const std::string& system);
  ~IncompleteLU();
  IncompleteLU(const IncompleteLU&) = delete;
  IncompleteLU& operator=(const IncompleteLU&) = delete;
  /// The approximate solution of S z = r.
  Vector solve(const Vector& r) const;
  double setup_seconds() const { return setup_seconds_; }

 private:
  struct Factors;
  std::unique_ptr<Factors> f_;
  double setup_seconds_ = 0;
};

}  // namespace ryushi::linsolve
