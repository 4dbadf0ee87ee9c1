#pragma once
// TimeScheme<dim>: what a solver does to the run's Context: set up once, then one step at a
// time. A scheme reads as a short list of stage calls. Schemes are registered with their case
// section in case/scheme_registry.cpp (scheme_info.hpp).
//
// The run (case/particle_run.cpp) decides each step's length (scheme/time_step.hpp: the fixed
// step, or the smallest stable_time_step of its transient schemes), then steps every scheme in
// the order of simulation.solver; a scheme hands data to the others only through the exchange
// points it reaches (exchange.hpp). A run whose schemes are all static (transient() false) has
// no steps: they solve in initialize().
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "ryushi/scheme/checkpoint_state.hpp"
#include "ryushi/scheme/context.hpp"
#include "ryushi/scheme/exchange.hpp"
#include "ryushi/scheme/time_step.hpp"

namespace ryushi::scheme {

/// What ends a run before end_time without an error: `name` becomes the summary's status
/// ("no_equilibrium", "rupture"), `message` is printed, `time` is the simulated time the state
/// of the particles belongs to (<= the step's end).
struct RunEvent {
  std::string name;
  std::string message;
  Real time = 0;
};

template <int dim>
class TimeScheme {
 public:
  virtual ~TimeScheme() = default;
  /// Every check of the input that needs the built particles (regions resolved, names looked
  /// up, the linear solver fit for the system, the bodies held), and the fields the scheme
  /// writes added to the store, so that the output's field names can be checked. Cheap: no
  /// solve, no step. `ryushi check` stops after it; a run calls it once, before initialize().
  virtual void prepare(Context<dim>&) {}
  /// Called once after prepare() and before the first snapshot (the static solve, a settled start).
  virtual void initialize(Context<dim>& ctx) = 0;
  /// False for schemes without a time march (a static solve, particle generation only).
  virtual bool transient() const = 0;
  /// The largest step this scheme's stability allows from the current state, s (+infinity:
  /// no limit, the default).
  virtual Real stable_time_step(const Context<dim>&) const { return std::numeric_limits<Real>::infinity(); }
  /// True where that step may fall without bound by design (creep before rupture), so the run
  /// does not take a vanishing step for a blow-up.
  virtual bool step_may_vanish() const { return false; }
  /// The speed this scheme's particles can be expected to reach, m/s, after initialize() (the
  /// fluid: sqrt(2 |g| H) over the height H of its water, its walls' speed); 0: no scale. The
  /// run stops as blown up when a particle moves faster than simulation.max_speed (default
  /// blow_up_speed_factor times the largest scale of its schemes and initial speeds).
  virtual Real speed_scale(const Context<dim>&) const { return 0; }
  /// The step this scheme stays stable at when its particles move at speed_scale (its limits
  /// at that speed), for checking a fixed simulation.time_step; +infinity: no limit. With a
  /// few words on where it comes from ("Courant 0.2 at 3.1 m/s").
  virtual std::pair<Real, std::string> expected_stable_time_step(const Context<dim>&) const {
    return {std::numeric_limits<Real>::infinity(), ""};
  }
  /// One step from ctx.time to ctx.time + dt (a static scheme in a transient run: a new solve
  /// under the loads now), calling `exchange` at the scheme's exchange points.
  virtual void step(Context<dim>& ctx, Real dt, Exchange<dim>& exchange) = 0;
  /// Checkpoints (case/checkpoint.hpp): what the scheme keeps beyond the store's fields.
  virtual SchemeState checkpoint_state() const { return {}; }
  /// Go on from a checkpoint: in a restarted run instead of initialize() (after prepare(); the
  /// store and clock hold the checkpoint's), and in the run that wrote it, right after writing,
  /// so that both continue from the same state: a scheme drops and rebuilds there what it
  /// derives from the fields (a solid's bonds, system and factorisation; a solver's
  /// preconditioner). `state`: what checkpoint_state() returned.
  virtual void resume(Context<dim>& ctx, const SchemeState& state) = 0;
  /// Solver statistics for the run summary (iterations, residuals, ...).
  virtual std::map<std::string, double> statistics() const { return {}; }
  /// A few words on the last step for the progress line ("12 plastic iterations"); "" for none.
  virtual std::string progress_note() const { return ""; }
  /// An event that ends the run cleanly after this step (a collapse, a rupture), or none. The
  /// run writes its output at event->time and the summary's status is event->name.
  virtual std::optional<RunEvent> event() const { return std::nullopt; }
};

/// prepare() and initialize(), as a run does them: for tests and benchmarks that drive one scheme.
template <int dim>
void start(TimeScheme<dim>& s, Context<dim>& ctx) {
  s.prepare(ctx);
  s.initialize(ctx);
}

/// One step of `s` alone (no other scheme, nothing to exchange), as a run of it would take:
/// dt = next_time_step(its stable step, fixed_step, ctx.time, end_time), the step, then the
/// clock (ctx.time, ctx.step). Returns dt. For tests and benchmarks that drive one scheme.
template <int dim>
Real step_alone(TimeScheme<dim>& s, Context<dim>& ctx, Real fixed_step, Real end_time) {
  const Real dt = next_time_step(s.stable_time_step(ctx), fixed_step, ctx.time, end_time, "step_alone");
  NoExchange<dim> none;
  s.step(ctx, dt, none);
  ctx.time += dt;
  ++ctx.step;
  return dt;
}

}  // namespace ryushi::scheme

