#pragma once
// The pieces of solver "static_solid" that its files share (static_solid_scheme.cpp: the
// build and the elastic solve; static_solid_steps.cpp: the load steps; static_solid_springs.cpp:
// the springs' steps and large deformation). Not for other code.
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
                                   std::vector<Real> radius, const StaticSolidSettings& settings, Real n0);

/// The linear solver's settings for the system of `bodies` (named in its messages).
template <int dim>
linsolve::SolverParams solver_params(const io::CaseSpec& spec, const StaticSolidSettings& settings,
                                     const std::set<int>& bodies);

/// The right-hand side of `loads` in the layout of `sys` (surface = springs: tractions as forces).
template <int dim>
DenseVector rhs_of(const SolidSystem& sys, const SolidLoads<dim>& loads, SurfaceTreatment surface);

/// A load step's solution has diverged where a particle's von Mises stress exceeds its Young's
/// modulus (an elastic strain above 1): NumericalError naming the first such particle.
template <int dim>
void require_bounded_stress(const io::CaseSpec& spec, const ParticleStore<dim>& store, const StressField<dim>& stress,
                            const std::vector<const ElasticConstants*>& material, Real t);

/// Writes u, R, D of the system vector v into the fields (add: onto what they hold).
template <int dim>
void write_solution(ParticleStore<dim>& store, const SolidSystem& sys, const DenseVector& v, bool add);

}  // namespace ryushi::structure::detail
