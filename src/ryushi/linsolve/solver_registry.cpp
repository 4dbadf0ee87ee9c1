#include "ryushi/linsolve/solver_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "ryushi/core/error.hpp"
#include "ryushi/linsolve/bicgstab_ilut.hpp"
#include "ryushi/linsolve/cg_auto.hpp"
#include "ryushi/linsolve/cg_ic.hpp"
#include "ryushi/linsolve/cg_jacobi.hpp"
#include "ryushi/linsolve/gmres_ilut.hpp"
#include "ryushi/linsolve/hypre_amg.hpp"
#include "ryushi/linsolve/sparse_lu.hpp"
#include "ryushi/linsolve/umfpack.hpp"

namespace ryushi::linsolve {

void SolverRegistry::add(const std::string& name, SolverFactory factory) {
  factories_[name] = std::move(factory);
}

bool SolverRegistry::contains(const std::string& name) const { return factories_.count(name) > 0; }

std::vector<std::string> SolverRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, factory] : factories_) out.push_back(name);
  return out;
}

std::unique_ptr<LinearSolver> SolverRegistry::make(const SolverParams& params) const {
  const auto it = factories_.find(params.type);
  if (it == factories_.end())
    throw InputError(fmt::format("{}: unknown linear solver '{}' (known: {})", params.system_name,
                                 params.type, fmt::join(names(), ", ")));
  return it->second(params);
}

void register_builtin_solvers(SolverRegistry& r) {
  r.add("sparse_lu", make_sparse_lu);
  r.add("umfpack", make_umfpack);
  r.add("bicgstab_ilut", make_bicgstab_ilut);
  r.add("gmres_ilut", make_gmres_ilut);
  r.add("cg_ic", make_cg_ic);
  r.add("cg_jacobi", make_cg_jacobi);
  r.add("cg_auto", make_cg_auto);
  r.add("gmres_amg", make_gmres_amg);
  r.add("bicgstab_amg", make_bicgstab_amg);
  r.add("cg_amg", make_cg_amg);
}

std::vector<std::string> builtin_solver_names() {
  SolverRegistry r;
  register_builtin_solvers(r);
  return r.names();
}

bool needs_symmetric_matrix(const std::string& name) { return name.rfind("cg_", 0) == 0; }

std::unique_ptr<LinearSolver> make_linear_solver(const SolverParams& params) {
  SolverRegistry r;
  register_builtin_solvers(r);
  return r.make(params);
}

}  // namespace ryushi::linsolve
