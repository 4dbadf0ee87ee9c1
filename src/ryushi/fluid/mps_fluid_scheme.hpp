#pragma once
// Solver "mps_fluid": the semi-implicit MPS step for incompressible flow with a free surface
// (Koshizuka & Oka 1996; method.md section 1, references.md 11). One step of length dt (the
// run's: the Courant and viscous limits of stable_time_step(), or fixed; time_step.hpp):
//   1. moving walls placed at t + dt, fluid outside the domain removed (outside_domain.hpp);
//   2. every MpsFluidParams::reorder_interval steps the particles are put back in the spatial
//      order of the neighbour search (Context::reorder); neighbours at x^k; viscosity +
//      gravity explicit, prediction u*, x* (explicit_step.hpp);
//   3. collision model (collision.hpp);
//   4. neighbours at x*, number density n*_i (8), free surface n*_i < beta n0 (or by neighbour count);
//   5. pressure source (pressure_source.hpp: "number_density" or "mixed") and the pressure
//      Poisson equation over fluid + wall particles, solved by the linear-solver interface
//      (pressure_poisson.hpp; cg_auto by default: Jacobi-CG or BoomerAMG-CG per step);
//      then the exchange point pressure_solved (scheme/exchange.hpp): a coupling reads the
//      pressure on a solid's surface here (steps 1-5 are pressure_phase(), 6-7 correction_phase());
//   6. pressure gradient ([mps_fluid] pressure_gradient, symmetric_corrected by default),
//      velocity and position correction (pressure_gradient.hpp); the dynamic stabilization
//      where MpsFluidParams::dynamic_stabilization > 0 (dynamic_stabilization.hpp; off by
//      default); then particle shifting where MpsFluidParams::shifting > 0 (shifting.hpp; off);
//   7. check: a NaN/infinity is a NumericalError naming the step, the particle and its id.
// Moving walls ([boundary.*] type "motion", wall_motion.hpp): in step 1 the wall and dummy
// particles of each motion are put at x0 + d(t + dt) e with velocity d'(t + dt) e, and the
// largest wall speed enters the Courant limit. Other walls stay fixed.
// Settled start (MpsFluidParams::settle_steps = N > 0, [mps_fluid] settle_steps): initialize()
// runs N full steps 1-7 (gravity included) before t = 0, the walls fixed, the fluid velocities
// set to zero after each, ctx.time and ctx.step not advanced, not counted in statistics()
// (except "settle_steps"). The water starts from the packing it settles into under its own
// weight (with its pressure), without the free-fall transient of the first steps from the
// lattice (validation/hydrostatic/README.md).
// statistics(): pressure_iterations_mean/max, pressure_jacobi_steps (steps cg_auto solved with
// Jacobi-CG), pressure_residual_max, pressure_unknowns_max, fluid_particles_removed (outside the
// domain, simulation.outside_domain = "remove_fluid"),
// collisions, stabilized_pairs, settle_steps, time_step_min/max, and the seconds (summed over
// steps) of each part: neighbour search, explicit part (prediction + collisions), number density + free surface, assembly
// (source + matrix), solver setup (preconditioner), pressure solve (Krylov iterations), and
// correction (gradient, velocity/position update, shifting, finiteness check).
#include <memory>

#include "ryushi/scheme/scheme_info.hpp"
#include "ryushi/scheme/time_scheme.hpp"
#include "ryushi/fluid/fluid_params.hpp"
#include "ryushi/fluid/pressure_poisson.hpp"
#include "ryushi/fluid/pressure_source.hpp"
#include "ryushi/fluid/wall_motion.hpp"
#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::fluid {

template <int dim>
class MpsFluidScheme final : public scheme::TimeScheme<dim> {
 public:
  /// InputError for a case the fluid cannot run (no fluid body, not a fluid material, a bad
  /// wall motion, ...).
  explicit MpsFluidScheme(const io::CaseSpec& spec);
  /// From settings gathered and adjusted by the caller (benchmarks, tests), with the wall
  /// motions (wall_motions(spec)) if any.
  explicit MpsFluidScheme(MpsFluidParams<dim> params, std::vector<WallMotion<dim>> motions = {});
  /// The fields it writes, the wall motions' particles (a motion's region that selects none is
  /// an InputError), the domain rule.
  void prepare(scheme::Context<dim>& ctx) override;
  void initialize(scheme::Context<dim>& ctx) override;
  /// The counters and running statistics.
  scheme::SchemeState checkpoint_state() const override;
  /// The counters back; a new linear solver and pressure system (no preconditioner kept).
  void resume(scheme::Context<dim>& ctx, const scheme::SchemeState& state) override;
  bool transient() const override { return true; }
  Real stable_time_step(const scheme::Context<dim>& ctx) const override;
  /// max(sqrt(2 |g| H), the walls' speed), H the extent of the fluid particles along gravity.
  Real speed_scale(const scheme::Context<dim>& ctx) const override;
  /// The Courant limit at speed_scale and the viscous limit (time_step.hpp).
  std::pair<Real, std::string> expected_stable_time_step(const scheme::Context<dim>& ctx) const override;
  void step(scheme::Context<dim>& ctx, Real dt, scheme::Exchange<dim>& exchange) override;
  std::map<std::string, double> statistics() const override;

  /// Steps 1-5 (up to the pressure solve) and 6-7 (correction and checks) of a step of length
  /// dt; `when` names the step in errors; `settling`: walls fixed, fluid velocities zeroed
  /// after, no statistics.
  void pressure_phase(scheme::Context<dim>& ctx, Real dt, const std::string& when, bool settling);
  void correction_phase(scheme::Context<dim>& ctx, Real dt, const std::string& when, bool settling);

  /// The report of the last pressure solve.
  const linsolve::SolveReport& last_solve() const { return last_solve_; }

 private:
  /// The neighbour lists at the current positions, and who carries a pressure there.
  void refresh_neighbors(scheme::Context<dim>& ctx) const;

  MpsFluidParams<dim> params_;
  std::unique_ptr<PressureSource<dim>> source_;
  std::unique_ptr<linsolve::LinearSolver> solver_;
  linsolve::SolveReport last_solve_;
  PressureSystem system_;          ///< kept between steps (the solver references its matrix)
  std::vector<Real> source_b_;     ///< per local particle: the pressure source
  std::vector<WallMotion<dim>> motions_;  ///< moving walls
  // Running statistics.
  long steps_ = 0;
  long settle_steps_done_ = 0;
  double iterations_sum_ = 0;
  int iterations_max_ = 0;
  long jacobi_steps_ = 0;          ///< steps whose pressure solve was Jacobi-CG (cg_auto's choice)
  double residual_max_ = 0;
  double unknowns_max_ = 0;
  double collisions_ = 0;
  double fluid_removed_ = 0;       ///< fluid particles deleted outside the domain (outside_domain)
  Index fluid_initial_ = 0;        ///< fluid particles at the start (max_fluid_removed)
  double stabilized_pairs_ = 0;
  double dt_min_ = 0, dt_max_ = 0;
  double seconds_neighbors_ = 0, seconds_explicit_ = 0, seconds_density_ = 0, seconds_assembly_ = 0;
  double seconds_setup_ = 0, seconds_solve_ = 0, seconds_correction_ = 0;
};

/// Solver "mps_fluid": its name, [mps_fluid] section, boundary types and factories.
scheme::SchemeInfo mps_fluid_scheme_info();

}  // namespace ryushi::fluid
