#pragma once
// Shared by the linear-solver tests: the SolverParams of a backend by name (tolerance 1e-10
// unless given), a deterministic right-hand side, and the sparse LU answer to compare with.
#include <cmath>
#include <string>

#include "ryushi/linsolve/linear_solver.hpp"
#include "ryushi/linsolve/solver_registry.hpp"

namespace ryushi::linsolve::test {

inline SolverParams params_for(const std::string& type, Real tolerance = 1e-10) {
  SolverParams p;
  p.type = type;
  p.tolerance = tolerance;
  p.system_name = "test system";
  return p;
}

/// x_i = sin(seed + 12.9898 i): a fixed vector with every component different.
inline Vector pseudo_random(Eigen::Index n, Real seed = 1.0) {
  Vector x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = std::sin(seed + 12.9898 * static_cast<Real>(i));
  return x;
}

/// The sparse_lu solution of A x = b.
inline Vector lu_solution(const SparseMatrix& A, const Vector& b) {
  auto lu = make_linear_solver(params_for("sparse_lu"));
  lu->set_operator(A);
  Vector x;
  lu->solve(b, x);
  return x;
}

}  // namespace ryushi::linsolve::test
