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
//
// Load steps: where a material is elastic-plastic or a boundary has a load history
// (load_history.hpp), the scheme is transient: the simulated time is the load parameter, each
// time step one equilibrium at the loads of its end (the step: simulation.time_step, or
// end_time / [static_solid] increments). Each boundary's share of the right-hand side is kept
// apart and scaled by its history (load_rhs, solid_system.hpp); the matrix, and its
// factorisation, are those of the first build. Elastic-plastic bodies: inelastic_solid.hpp.
#include <memory>
#include <set>

#include "ryushi/geometry/crack.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/io/enum_names.hpp"
#include "ryushi/linsolve/linear_solver.hpp"
#include "ryushi/linsolve/umfpack.hpp"
#include "ryushi/scheme/scheme_info.hpp"
#include "ryushi/neighbors/bond_list.hpp"
#include "ryushi/scheme/time_scheme.hpp"
#include "ryushi/structure/inelastic_solid.hpp"
#include "ryushi/structure/load_history.hpp"
#include "ryushi/structure/particle_gradient.hpp"
#include "ryushi/structure/solid_boundary.hpp"
#include "ryushi/structure/solid_solve.hpp"
#include "ryushi/structure/solid_materials.hpp"
#include "ryushi/structure/solid_system.hpp"
#include "ryushi/structure/symmetry_planes.hpp"

namespace ryushi::structure {

/// [static_solid]: the rows and the linear solve of solver "static_solid" (every key, unit and
/// default in docs/case-format.md; the defaults are written here only).
struct StaticSolidSettings {
  /// keys linear_solver (type), tolerance, max_iterations
  linsolve::SolverParams solver = {.type = linsolve::default_direct_solver(), .tolerance = 1e-10, .max_iterations = 10000};
  RotationDivergenceForm gradient = RotationDivergenceForm::quadratic;  ///< rows (10)
  SurfaceTreatment surface = SurfaceTreatment::traction;                ///< near-surface rows
  int surface_fit_order = 2;        ///< surface = traction: the near-surface fits, 2 (quadratic) or 3 (cubic)
  bool eliminate = false;           ///< solve the displacement-only system (R, D eliminated)
  AmgPreconditioner amg_preconditioner = AmgPreconditioner::automatic;
  PlasticitySettings plasticity;    ///< keys plasticity, plastic_tolerance, ... (inelastic_solid.hpp)
  int increments = 10;              ///< load steps over end_time when simulation.time_step is not given
  Real damage_increment = 0.02;     ///< creep: the largest damage increment of a step (the automatic step)
  bool large_deformation = false;   ///< springs: updated Lagrangian, the particles move by each step's increment
  io::SourceRef source;             ///< the section, for errors
};

const io::EnumNames<RotationDivergenceForm>& gradient_form_names();
const io::EnumNames<SurfaceTreatment>& surface_treatment_names();
const io::EnumNames<AmgPreconditioner>& amg_preconditioner_names();

/// Reads [static_solid] (InputError naming the file, line and key for a wrong value).
StaticSolidSettings read_static_solid_settings(io::TableReader& t);

template <int dim>
class StaticSolidScheme final : public scheme::TimeScheme<dim> {
 public:
  explicit StaticSolidScheme(const io::CaseSpec& spec);
  /// The input checks: a solid body, the boundaries' regions, every body held against rigid
  /// motion (rigid_modes.hpp), a linear solver for a non-symmetric matrix; the fields it writes.
  void prepare(scheme::Context<dim>& ctx) override;
  /// Stages 1-4 and the first solve (5-6).
  void initialize(scheme::Context<dim>& ctx) override;
  /// The solve count and the statistics of the last solve.
  scheme::SchemeState checkpoint_state() const override;
  /// Stages 1-4 again, at the reference configuration in the particles' order now; the fields
  /// of the last solve are the checkpoint's.
  void resume(scheme::Context<dim>& ctx, const scheme::SchemeState& state) override;
  bool transient() const override { return incremental_; }
  /// The load step, end_time / increments (+infinity when not incremental); with creep damage
  /// at most the step in which the fastest-damaging particle's damage grows by damage_increment.
  Real stable_time_step(const scheme::Context<dim>&) const override;
  bool step_may_vanish() const override { return damaging_; }
  std::string progress_note() const override { return note_; }
  std::optional<scheme::RunEvent> event() const override { return event_; }
  /// In a run with a transient scheme: a new solve under the loads now (the boundaries' and
  /// field::ExternalForce), then the exchange point structure_solved.
  void step(scheme::Context<dim>& ctx, Real dt, scheme::Exchange<dim>& exchange) override;
  std::map<std::string, double> statistics() const override { return stats_; }

 private:
  /// NumericalError naming the particle whose load (the system's right-hand side plus `extra`)
  /// is not finite.
  void require_finite_loads(const scheme::Context<dim>& ctx, const DenseVector& extra) const;
  /// The solid bodies in the store (InputError if none).
  std::set<int> solid_bodies(const scheme::Context<dim>& ctx) const;
  /// Stages 1-4 at the reference configuration (field::ReferencePosition where present).
  void build(scheme::Context<dim>& ctx);
  void build_at_reference(scheme::Context<dim>& ctx);
  /// 5. the solve at the loads of time `t` with the external forces; 6. u, R, D and the
  /// recovered fields. Elastic-plastic bodies: from the state in the fields (at ctx.time) to t.
  void solve(scheme::Context<dim>& ctx, Real t);
  /// The right-hand side beyond the assembled one (system_.rhs: every load at full value) at t:
  /// sum over histories (f(t) - 1) rhs_h.
  DenseVector history_loads(Real t) const;
  /// The load step from the fields' state (time t0) to t1, halved where it does not converge;
  /// false (event_ set) when even the smallest part fails. Writes the fields of each part.
  /// `extra`: the external forces' right-hand side (empty: none); the histories' are added.
  bool advance_plastic(scheme::Context<dim>& ctx, const DenseVector& extra, Real t0, Real t1, int depth);
  /// What both methods of a load step take from the particles now.
  struct StepSetup {
    std::vector<const ElasticConstants*> material;  ///< per particle
    std::vector<bool> solid;
    std::vector<const J2Material*> plastic;         ///< per particle (null: elastic)
    std::vector<Real> radius;
    std::unique_ptr<ParticleGradient<dim>> gradient;
    SolidLoads<dim> loads;                          ///< every boundary at full value
    std::vector<std::pair<LoadHistory, SolidLoads<dim>>> by_history;
    linsolve::SolverParams params;
  };
  StepSetup step_setup(scheme::Context<dim>& ctx) const;
  /// The same by the seed's springs (inelastic_solid.hpp): the increment from t0 to t1 solved
  /// with each particle's moduli of the step, repeated until the yield set settles.
  bool advance_springs(scheme::Context<dim>& ctx, Real t0, Real t1, int depth);
  /// Large deformation: the solid particles move by the step's increment du (the bonds kept);
  /// NumericalError naming a particle whose neighbourhood the step inverts or collapses.
  void move_particles(scheme::Context<dim>& ctx, const ParticleGradient<dim>& gradient, const std::vector<bool>& solid,
                      std::span<const Vec<dim>> du);
  /// The particles `ruptured` (indices) at time t: marked (field::Ruptured), the system built
  /// again without them; the event "rupture" when the rest cannot carry the load (fracture.hpp).
  void break_bonds(scheme::Context<dim>& ctx, const std::vector<std::size_t>& ruptured, Real t);
  /// The right-hand side of each load history (the boundaries that share it, gravity with the
  /// constant one), checked to add up to system_.rhs.
  void split_loads_by_history(scheme::Context<dim>& ctx, const std::vector<const ElasticConstants*>& material);
  /// The bonds of the solid particles `solid` (solid_bonds), none across an initial crack;
  /// InputError naming a crack that cuts none on the first build.
  neighbors::BondList<dim> crack_free_bonds(const scheme::Context<dim>& ctx, const std::vector<bool>& solid,
                                            std::span<const Real> radius);
  /// The positions the bonds and system were built at: field::ReferencePosition where
  /// something moves the solid's particles (a two-way coupling keeps it), else the positions.
  std::span<const Vec<dim>> reference_positions(const scheme::Context<dim>& ctx) const;
  /// A solver of sys, assembled from in, its AMG hierarchy from hierarchy_from_ (solid_solve.hpp).
  std::unique_ptr<SolidSolver<dim>> make_solver(const SolidSystem& sys, const SolidSystemInput<dim>& in,
                                                const linsolve::SolverParams& params) const;

  io::CaseSpec spec_;
  StaticSolidSettings settings_;
  /// n0 of the solid bodies' packing at re_laplacian (a fluid beside them may have another).
  Real n0_ = 0;
  SolidMaterials materials_;
  Real re_ = 0;                       ///< bond radius, m
  neighbors::BondList<dim> bonds_;    ///< follows the particles (Context::on_reorder)
  std::vector<SymmetryPlane> symmetry_;
  SolidSystem system_;                ///< assembled once; its particle_of follows the particles
  std::unique_ptr<SolidSolver<dim>> solver_;  ///< set up once (factorisation, hierarchy)
  AmgPreconditioner hierarchy_from_ = AmgPreconditioner::operator_matrix;  ///< resolved in build()
  bool follows_reorder_ = false;      ///< its Context::on_reorder listener is registered
  long solves_ = 0;
  double solve_seconds_ = 0;
  std::map<std::string, double> stats_;
  // Load steps.
  std::vector<std::optional<J2Material>> plastic_;   ///< per body
  std::map<std::string, LoadHistory> history_;       ///< per displacement / traction boundary
  bool incremental_ = false;
  bool damaging_ = false;  ///< a creep material with damage
  /// Every inelastic material is rate-independent plasticity: a load step may have no equilibrium
  /// (past the limit load), so one that stalls is cut; a rate form always has one.
  bool rate_independent_ = true;
  std::vector<std::pair<LoadHistory, DenseVector>> history_rhs_;  ///< derived in build()
  long plastic_iterations_ = 0, halvings_ = 0, secant_switches_ = 0, ruptured_ = 0, krylov_iterations_ = 0,
       newton_fallbacks_ = 0, newton_stalls_ = 0, secant_factorisations_ = 0;
  bool loaded_ = false;  ///< springs: the fields hold a loaded state (after the first solve)
  std::string note_;
  std::optional<scheme::RunEvent> event_;
  // Initial cracks (geometry::Crack), each with its index, name, body and source.
  std::vector<std::pair<std::size_t, geometry::Crack<dim>>> cracks_;
  std::vector<std::string> crack_names_;
  std::vector<int> crack_body_;
  std::vector<io::SourceRef> crack_source_;
  bool cracks_checked_ = false;
};

/// Solver "static_solid": its name, [static_solid] section, boundary types and factories.
scheme::SchemeInfo static_solid_scheme_info();

}  // namespace ryushi::structure
