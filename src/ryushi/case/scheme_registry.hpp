#pragma once
// The built-in solvers (one line each in register_builtin_schemes), and the factory that builds
// the scheme a case names.
#include <memory>
#include <vector>

#include "ryushi/io/case_spec.hpp"
#include "ryushi/scheme/scheme_info.hpp"

namespace ryushi::cases {

struct Registry;

/// Every built-in solver, in the order the docs list them.
std::vector<scheme::SchemeInfo> register_builtin_schemes();

/// Every built-in coupling of several solvers.
std::vector<scheme::CouplingInfo> register_builtin_couplings();

/// The schemes of a run, in the order they step, and the couplings between them.
template <int dim>
struct SchemeSet {
  std::vector<std::unique_ptr<scheme::TimeScheme<dim>>> schemes;
  std::vector<std::string> names;  ///< of schemes, the solver names
  std::vector<std::unique_ptr<scheme::Coupling<dim>>> couplings;
};

/// The schemes named by spec.simulation.solvers and the coupling spec.coupling; InputError
/// listing the known names for an unknown one.
template <int dim>
SchemeSet<dim> make_schemes(const io::CaseSpec& spec, const Registry& registry);

}  // namespace ryushi::cases
