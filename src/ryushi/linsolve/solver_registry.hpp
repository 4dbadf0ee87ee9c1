#pragma once
// Linear solvers chosen by name (style habit 6). The built-in backends are registered in one
// explicit function, register_builtin_solvers(); make_linear_solver() builds a registry with
// them and picks SolverParams::type. No global state: a registry is a plain value.
//
//   name            method                                        matrices
//   sparse_lu       Eigen SparseLU, COLAMD ordering (direct)      any regular
//   umfpack         SuiteSparse UMFPACK (direct; optional)        any regular
//   bicgstab_ilut   BiCGSTAB + incomplete LU (ILUT)               non-symmetric
//   gmres_ilut      restarted GMRES + incomplete LU (ILUT)        non-symmetric
//   cg_ic           conjugate gradient + incomplete Cholesky      symmetric positive definite
//   cg_jacobi       conjugate gradient + diagonal (Jacobi)        symmetric positive definite,
//                                                                 well conditioned
//   cg_auto         CG + Jacobi where its iteration bound is      symmetric positive definite
//                   small, else + AMG (IC without hypre)
//   gmres_amg       GMRES + hypre BoomerAMG (optional)            non-symmetric
//   bicgstab_amg    BiCGSTAB + hypre BoomerAMG (optional)         non-symmetric
//   cg_amg          CG + hypre BoomerAMG (optional)               symmetric positive definite
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

using SolverFactory = std::function<std::unique_ptr<LinearSolver>(const SolverParams&)>;

class SolverRegistry {
 public:
  /// Adds (or replaces) the backend `name`.
  void add(const std::string& name, SolverFactory factory);
  bool contains(const std::string& name) const;
  /// Names in alphabetical order.
  std::vector<std::string> names() const;
  /// The backend params.type; InputError listing the known names if there is none.
  std::unique_ptr<LinearSolver> make(const SolverParams& params) const;

 private:
  std::map<std::string, SolverFactory> factories_;
};

/// Registers sparse_lu, umfpack, bicgstab_ilut, gmres_ilut, cg_ic, cg_jacobi, cg_auto and the
/// hypre AMG backends.
/// (umfpack and the *_amg names are registered in every build; where UMFPACK or hypre was not
/// found, making them throws InputError saying so.)
void register_builtin_solvers(SolverRegistry& registry);

/// Names of the built-in backends.
std::vector<std::string> builtin_solver_names();

/// Whether the built-in backend `name` solves symmetric positive definite matrices only (the
/// conjugate-gradient ones, cg_*).
bool needs_symmetric_matrix(const std::string& name);

/// The built-in backend params.type, configured with params.
std::unique_ptr<LinearSolver> make_linear_solver(const SolverParams& params);

}  // namespace ryushi::linsolve
