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

/// The scheme named by spec.simulation.solvers (one for now); InputError listing the known
/// names otherwise.
template <int dim>
std::unique_ptr<scheme::TimeScheme<dim>> make_scheme(const io::CaseSpec& spec, const Registry& registry);

}  // namespace ryushi::cases
