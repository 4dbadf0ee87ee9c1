#pragma once
// The pieces of solver "static_solid" that its two files share (static_solid_scheme.cpp: the
// build and the elastic solve; static_solid_steps.cpp: the load steps). Not for other code.
#include <set>
#include <vector>

#include "ryushi/scheme/context.hpp"
#include "ryushi/structure/solid_boundary.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::structure::detail {

/// The likely reasons of a failed solid solve, in the solid's terms, by the error's cause.
SolverError with_reasons(const SolverError& e, const StaticSolidSettings& settings);

/// The input of the assembly: the particles' moduli (`material`), the loads, the rows chosen by
/// the settings. The input references ctx's positions and `bonds`.
template <int dim>
SolidSystemInput<dim> system_input(const scheme::Context<dim>& ctx, const neighbors::BondList<dim>& bonds,
                                   const std::vector<bool>& in_system,
                                   const std::vector<const ElasticConstants*>& material, const SolidLoads<dim>& loads,
                                   std::vector<Real> radius, const StaticSolidSettings& settings);

/// The linear solver's settings for the system of `bodies` (named in its messages).
template <int dim>
linsolve::SolverParams solver_params(const io::CaseSpec& spec, const StaticSolidSettings& settings,
                                     const std::set<int>& bodies);

}  // namespace ryushi::structure::detail
