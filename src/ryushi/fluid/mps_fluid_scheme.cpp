#include "ryushi/fluid/mps_fluid_scheme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/core/timer.hpp"
#include "ryushi/fluid/collision.hpp"
#include "ryushi/fluid/dynamic_stabilization.hpp"
#include "ryushi/fluid/explicit_step.hpp"
#include "ryushi/fluid/free_surface.hpp"
#include "ryushi/fluid/outside_domain.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"
#include "ryushi/fluid/pressure_gradient.hpp"
#include "ryushi/fluid/pressure_poisson.hpp"
#include "ryushi/fluid/shifting.hpp"
#include "ryushi/fluid/time_step.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/neighbors/spatial_order.hpp"
#include "ryushi/operators/number_density.hpp"

namespace ryushi::fluid {
namespace {

template <int dim>
void update_number_density(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params) {
  auto& n = ctx.particles.template get<field::NumberDensity>();
  operators::number_density<dim>(ctx.positions(), ctx.neighbors, ctx.number_density.re, std::span<Real>(n.data(), n.size()));
  const auto& lattice = ctx.number_density.lattice;
  mark_free_surface<dim>(ctx.particles, FreeSurfaceParams{lattice.n0, params.beta, params.surface_neighbor_beta, lattice.neighbours},
                         ctx.neighbors, ctx.number_density.re);
}

/// Puts the local particles in the Morton cell order of the neighbour search's grid (every
/// field moves with them); nothing happens when they are in that order already.
template <int dim>
void restore_spatial_order(scheme::Context<dim>& ctx) {
  if (ctx.particles.halo_count() != 0) return;
  const auto order = neighbors::spatial_order<dim>(ctx.positions(), ctx.search.grid());
  bool identity = true;
  for (std::size_t k = 0; k < order.size() && identity; ++k) identity = order[k] == static_cast<Index>(k);
  if (!identity) ctx.reorder(order);
}

/// NumericalError naming the first fluid particle with a non-finite position, velocity or pressure.
template <int dim>
void check_fluid_finite(const scheme::Context<dim>& ctx, const std::string& when) {
  const auto& s = ctx.particles;
  const auto& kind = s.template get<field::ParticleKind>();
  const auto& x = s.template get<field::Position>();
  const auto& u = s.template get<field::Velocity>();
  const auto& p = s.template get<field::Pressure>();
  const Index n = s.local_count();
  const Index bad = parallel_max(n, Index{-1}, [&](Index i) -> Index {
    const auto k = static_cast<std::size_t>(i);
    const bool ok = kind[k] != Kind::fluid || (x[k].allFinite() && u[k].allFinite() && std::isfinite(p[k]));
    return ok ? Index{-1} : n - i;  // the largest value marks the first bad particle
  });
  if (bad < 0) return;
  const auto k = static_cast<std::size_t>(n - bad);
  std::string where;
  for (int a = 0; a < dim; ++a) where += fmt::format("{}{:.6g}", a ? ", " : "", x[k][a]);
  throw NumericalError(fmt::format(
      "solver 'mps_fluid': {}: particle {} (id {}) at ({}) has a non-finite "
      "velocity, position or pressure (pressure {}); try a smaller time step or Courant number",
      when, n - bad, s.template get<field::Id>()[k], where, p[k]));
}

}  // namespace

template <int dim>
MpsFluidScheme<dim>::MpsFluidScheme(const io::CaseSpec& spec)
    : MpsFluidScheme(fluid_params<dim>(spec), wall_motions<dim>(spec)) {}

template <int dim>
MpsFluidScheme<dim>::MpsFluidScheme(MpsFluidParams<dim> params, std::vector<WallMotion<dim>> motions)
    : params_(std::move(params)),
      source_(make_pressure_source<dim>(params_.pressure_source)),
      solver_(linsolve::make_linear_solver(params_.solver)),
      motions_(std::move(motions)) {}

template <int dim>
void MpsFluidScheme<dim>::prepare(scheme::Context<dim>& ctx) {
  auto& store = ctx.particles;
  store.template add<field::Velocity>();
  store.template add<field::Pressure>();
  store.template add<field::NumberDensity>();
  store.template add<field::FreeSurface>();
  store.template add<field::PressureCarrier>();
  attach_wall_motions<dim>(store, motions_, ctx.time);
  if (params_.remove_fluid_outside_domain) let_fluid_leave_domain<dim>(ctx);
}

template <int dim>
void MpsFluidScheme<dim>::initialize(scheme::Context<dim>& ctx) {
  const auto& kind = ctx.particles.template get<field::ParticleKind>();
  fluid_initial_ = static_cast<Index>(std::count(kind.begin(), kind.begin() + ctx.particles.local_count(), Kind::fluid));
  refresh_neighbors(ctx);
  update_number_density<dim>(ctx, params_);
  // Settled start: full steps before t = 0, walls fixed, the fluid's velocities zeroed after each.
  for (int s = 0; s < params_.settle_steps; ++s) {
    const Real dt = time_step<dim>(ctx.particles, params_, ctx.l0, ctx.time);
    const std::string when = fmt::format("settle step {} (before t = 0)", settle_steps_done_ + 1);
    pressure_phase(ctx, dt, when, true);
    correction_phase(ctx, dt, when, true);
    ++settle_steps_done_;
  }
}

template <int dim>
scheme::SchemeState MpsFluidScheme<dim>::checkpoint_state() const {
  return {{"counters",
           {static_cast<double>(steps_), static_cast<double>(settle_steps_done_), iterations_sum_,
            static_cast<double>(iterations_max_), static_cast<double>(jacobi_steps_), residual_max_, unknowns_max_,
            collisions_, fluid_removed_, static_cast<double>(fluid_initial_), stabilized_pairs_, dt_min_, dt_max_}},
          {"seconds",
           {seconds_neighbors_, seconds_explicit_, seconds_density_, seconds_assembly_, seconds_setup_, seconds_solve_,
            seconds_correction_}}};
}

template <int dim>
void MpsFluidScheme<dim>::resume(scheme::Context<dim>&, const scheme::SchemeState& state) {
  const auto& c = scheme::state_entry(state, "counters", 13);
  steps_ = static_cast<long>(c[0]);
  settle_steps_done_ = static_cast<long>(c[1]);
  iterations_sum_ = c[2];
  iterations_max_ = static_cast<int>(c[3]);
  jacobi_steps_ = static_cast<long>(c[4]);
  residual_max_ = c[5];
  unknowns_max_ = c[6];
  collisions_ = c[7];
  fluid_removed_ = c[8];
  fluid_initial_ = static_cast<Index>(c[9]);
  stabilized_pairs_ = c[10];
  dt_min_ = c[11];
  dt_max_ = c[12];
  const auto& t = scheme::state_entry(state, "seconds", 7);
  seconds_neighbors_ = t[0];
  seconds_explicit_ = t[1];
  seconds_density_ = t[2];
  seconds_assembly_ = t[3];
  seconds_setup_ = t[4];
  seconds_solve_ = t[5];
  seconds_correction_ = t[6];
  solver_ = linsolve::make_linear_solver(params_.solver);
  system_ = PressureSystem{};
  source_b_.clear();
  last_solve_ = linsolve::SolveReport{};
}

template <int dim>
void MpsFluidScheme<dim>::refresh_neighbors(scheme::Context<dim>& ctx) const {
  ctx.update_neighbors();
  mark_pressure_carriers<dim>(ctx, params_.solid_wall_reach * ctx.l0);
}

template <int dim>
Real MpsFluidScheme<dim>::stable_time_step(const scheme::Context<dim>& ctx) const {
  return fluid::stable_time_step<dim>(ctx.particles, params_, ctx.l0, max_wall_speed<dim>(motions_));
}

template <int dim>
Real MpsFluidScheme<dim>::speed_scale(const scheme::Context<dim>& ctx) const {
  const Real g = params_.gravity.norm();
  Real height = 0;
  if (g > 0) {
    const Vec<dim> down = params_.gravity / g;
    const auto& kind = ctx.particles.template get<field::ParticleKind>();
    const auto x = ctx.positions();
    Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (kind[k] == Kind::fluid) {
        lo = std::min(lo, x[k].dot(down));
        hi = std::max(hi, x[k].dot(down));
      }
    if (hi > lo) height = hi - lo;
  }
  return std::max(std::sqrt(2 * g * height), max_wall_speed<dim>(motions_));
}

template <int dim>
std::pair<Real, std::string> MpsFluidScheme<dim>::expected_stable_time_step(const scheme::Context<dim>& ctx) const {
  const Real speed = speed_scale(ctx);
  const auto [dt, by] = time_step_limit<dim>(params_, ctx.l0, speed);
  switch (by) {
    case StepLimit::courant:
      return {dt, fmt::format("mps_fluid: Courant number {:g} at {:.3g} m/s, the free-fall speed over the water's "
                              "height and the walls' speed", params_.courant, speed)};
    case StepLimit::gravity: return {dt, fmt::format("mps_fluid: gravity number {:g}", params_.gravity_number)};
    case StepLimit::diffusion:
      return {dt, fmt::format("mps_fluid: diffusion number {:g} of the viscosity", params_.diffusion_number)};
    case StepLimit::none: break;
  }
  return {dt, ""};
}

template <int dim>
void MpsFluidScheme<dim>::step(scheme::Context<dim>& ctx, Real dt, scheme::Exchange<dim>& exchange) {
  const std::string when = fmt::format("step {} (t = {:.6g} s)", ctx.step + 1, ctx.time + dt);
  pressure_phase(ctx, dt, when, false);
  exchange.reached(scheme::ExchangePoint::pressure_solved, ctx, dt);
  correction_phase(ctx, dt, when, false);
}

template <int dim>
void MpsFluidScheme<dim>::pressure_phase(scheme::Context<dim>& ctx, Real dt, const std::string& when, bool settling) {
  {
    ScopedTimer timer(seconds_neighbors_);
    if (!settling) move_walls<dim>(ctx.particles, motions_, ctx.time + dt);
    // (simulation.outside_domain = "remove_fluid": what left the domain last step goes here, at
    // the start of the step, where no particle index is held.)
    fluid_removed_ += static_cast<double>(remove_fluid_outside_domain<dim>(ctx));
    if (fluid_removed_ > params_.max_fluid_removed * static_cast<double>(fluid_initial_))
      throw NumericalError(fmt::format(
          "{}: {} of the {} fluid particles have left the domain and been removed, more than "
          "simulation.max_fluid_removed = {:g} of them: the flow has most likely blown up (try a smaller "
          "time_step; raise max_fluid_removed if the splash is real)",
          when, fluid_removed_, fluid_initial_, params_.max_fluid_removed));
    if (params_.reorder_interval > 0 && ctx.step % params_.reorder_interval == 0) restore_spatial_order<dim>(ctx);
    refresh_neighbors(ctx);
  }
  {
    ScopedTimer timer(seconds_explicit_);
    predict<dim>(ctx, params_, dt);
    collisions_ += static_cast<double>(collide<dim>(ctx, params_, dt));
  }
  {
    ScopedTimer timer(seconds_neighbors_);
    refresh_neighbors(ctx);
  }
  {
    ScopedTimer timer(seconds_density_);
    update_number_density<dim>(ctx, params_);
  }
  {
    ScopedTimer timer(seconds_assembly_);
    source_b_.resize(static_cast<std::size_t>(ctx.particles.local_count()));
    source_->compute(ctx, params_, dt, source_b_);
    assemble_pressure_system<dim>(ctx, params_, dt, source_b_, system_);
  }
  const Stopwatch solve;
  last_solve_ = solve_pressure<dim>(ctx, params_, system_, *solver_, when);
  const double solve_total = solve.seconds();
  seconds_setup_ += std::min(last_solve_.setup_seconds, solve_total);
  seconds_solve_ += std::max(0.0, solve_total - last_solve_.setup_seconds);
}

template <int dim>
void MpsFluidScheme<dim>::correction_phase(scheme::Context<dim>& ctx, Real dt, const std::string& when, bool settling) {
  {
    ScopedTimer timer(seconds_correction_);
    correct<dim>(ctx, params_, dt);
    const Index stabilized = stabilize_pairs<dim>(ctx, params_, dt);
    if (!settling) stabilized_pairs_ += static_cast<double>(stabilized);
    if (params_.shifting > 0) shift_particles<dim>(ctx, params_);
    check_fluid_finite<dim>(ctx, when);
    if (settling) {
      auto& u = ctx.particles.template get<field::Velocity>();
      const auto& kind = ctx.particles.template get<field::ParticleKind>();
      parallel_for(ctx.particles.local_count(), [&](Index i) {
        const auto k = static_cast<std::size_t>(i);
        if (kind[k] == Kind::fluid) u[k].setZero();
      });
    }
  }
  if (settling) return;
  ++steps_;
  iterations_sum_ += last_solve_.iterations;
  iterations_max_ = std::max(iterations_max_, last_solve_.iterations);
  if (last_solve_.solver.ends_with("cg_jacobi")) ++jacobi_steps_;
  residual_max_ = std::max<double>(residual_max_, last_solve_.residual);
  unknowns_max_ = std::max<double>(unknowns_max_, static_cast<double>(system_.particle_of.size()));
  dt_min_ = steps_ == 1 ? dt : std::min<double>(dt_min_, dt);
  dt_max_ = std::max<double>(dt_max_, dt);
}

template <int dim>
std::map<std::string, double> MpsFluidScheme<dim>::statistics() const {
  return {{"pressure_iterations_mean", steps_ > 0 ? iterations_sum_ / static_cast<double>(steps_) : 0.0},
          {"pressure_iterations_max", iterations_max_},
          {"pressure_jacobi_steps", static_cast<double>(jacobi_steps_)},
          {"fluid_particles_removed", fluid_removed_},
          {"pressure_residual_max", residual_max_},
          {"pressure_unknowns_max", unknowns_max_},
          {"collisions", collisions_},
          {"stabilized_pairs", stabilized_pairs_},
          {"settle_steps", static_cast<double>(settle_steps_done_)},
          {"time_step_min", dt_min_},
          {"time_step_max", dt_max_},
          {"seconds_neighbor_search", seconds_neighbors_},
          {"seconds_explicit", seconds_explicit_},
          {"seconds_number_density", seconds_density_},
          {"seconds_assembly", seconds_assembly_},
          {"seconds_solver_setup", seconds_setup_},
          {"seconds_pressure_solve", seconds_solve_},
          {"seconds_correction", seconds_correction_}};
}

scheme::SchemeInfo mps_fluid_scheme_info() {
  return scheme::scheme_info<MpsFluidScheme>(
      {"mps_fluid", "mps_fluid", [](io::TableReader& t, const io::CaseSpec&) -> std::any { return read_mps_fluid_settings(t); },
       {motion_boundary_schema()}},
      "incompressible free-surface flow: the semi-implicit MPS step");
}

template class MpsFluidScheme<2>;
template class MpsFluidScheme<3>;

}  // namespace ryushi::fluid
