#pragma once
// Solver "static_solid": thick elastic solids solved statically as one sparse linear system
// in u, R, D per particle (method.md section 3; solid_system.hpp). No time march: initialize()
//   1. bonds of the reference configuration within re = mps.re_laplacian l0 between solid
//      particles of the same body (neighbors::BondList),
//   2. loads and constraints from [boundary.*] of type "displacement" / "traction" and gravity
//      (solid_boundary.hpp); a solid body with no prescribed displacement is an InputError,
//   3. assembly of (6), (10), (11) and one linear solve ([static_solid] linear_solver;
//      a singular system is a SolverError that names the body and says how to hold it; an AMG
//      solver with traction rows in 3D builds its hierarchy from the springs system of the same
//      bodies, [static_solid] amg_preconditioner, solid_solve.hpp),
//   4. recovery of strain, stress, von Mises stress and deformed positions (solid_recovery.hpp).
// statistics(): unknowns, non_zeros, assembly_seconds, solve_seconds, iterations, residual,
// preconditioner_seconds and preconditioner_non_zeros (the springs system; 0 without it).
#include "ryushi/io/case_spec.hpp"
#include "ryushi/scheme/time_scheme.hpp"

namespace ryushi::structure {

template <int dim>
class StaticSolidScheme final : public scheme::TimeScheme<dim> {
 public:
  explicit StaticSolidScheme(const io::CaseSpec& spec) : spec_(spec) {}
  void initialize(scheme::Context<dim>& ctx) override;
  bool transient() const override { return false; }
  Real step(scheme::Context<dim>&) override { return 0; }
  std::map<std::string, double> statistics() const override { return stats_; }

 private:
  io::CaseSpec spec_;
  std::map<std::string, double> stats_;
};

}  // namespace ryushi::structure
