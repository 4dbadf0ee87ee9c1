#pragma once
// The registered schemes (simulation.solver values) and the factory that builds the one a case
// names.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ryushi/io/case_spec.hpp"
#include "ryushi/scheme/time_scheme.hpp"

namespace ryushi::cases {

template <int dim>
using SchemeFactory = std::function<std::unique_ptr<scheme::TimeScheme<dim>>(const io::CaseSpec&)>;

/// Known solver names.
std::vector<std::string> scheme_names();

/// The scheme named by spec.simulation.solver; InputError listing the known names otherwise.
template <int dim>
std::unique_ptr<scheme::TimeScheme<dim>> make_scheme(const io::CaseSpec& spec);

}  // namespace ryushi::cases
