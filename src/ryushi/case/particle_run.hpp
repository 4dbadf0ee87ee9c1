#pragma once
// ParticleRun<dim>: a Simulation over one particle store: the time loop, the output cadence
// (VTU snapshots + PVD series, probe CSVs, the run summary) and the progress line. The physics
// is the scheme::TimeScheme named by the case.
//
// Cadence: snapshots at t = 0, at the first step at or after each multiple of output.interval
// and at the last step; probes likewise with output.probe_interval (0: every step; unset: with
// the snapshots).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ryushi/case/checkpoint.hpp"
#include "ryushi/case/particle_setup.hpp"
#include "ryushi/io/csv_series.hpp"
#include "ryushi/io/pvd_collection.hpp"
#include "ryushi/case/scheme_registry.hpp"
#include "ryushi/case/simulation.hpp"
#include "ryushi/scheme/probe.hpp"
#include "ryushi/scheme/time_scheme.hpp"

namespace ryushi::cases {

/// Blow-up: a particle faster than simulation.max_speed, by default this factor times the
/// case's speed scale (the largest of the schemes' speed_scale, e.g. the fluid's free-fall
/// speed over its water's height, and the initial particle speeds), stops the run with a
/// NumericalError naming the step and the particle, whatever the size of the domain.
inline constexpr Real blow_up_speed_factor = 20;
/// A time step below this fraction of the first one stops the run the same way.
inline constexpr Real time_step_floor_fraction = 1e-6;

template <int dim>
class ParticleRun final : public Simulation {
 public:
  explicit ParticleRun(const io::CaseSpec& spec, const Registry& registry = builtin_registry());
  int dimension() const override { return dim; }
  long particle_count() const override { return ctx_.particles.local_count(); }
  std::string describe() const override;
  void prepare() override;
  std::vector<std::string> warnings() const override { return warnings_; }
  RunResult run(const RunOptions& options) override;

  const scheme::Context<dim>& context() const { return ctx_; }

 private:
  using States = std::vector<std::pair<std::string, scheme::SchemeState>>;
  /// Every scheme's and coupling's checkpoint_state(), by name.
  std::pair<States, States> state_of_schemes() const;
  /// Every scheme's and coupling's resume() with its state.
  void resume_schemes(const std::pair<States, States>& states);
  RunCheckpoint checkpoint_of(const RunLoop& loop, long snapshot, const io::PvdCollection& pvd,
                              const std::vector<io::CsvSeries>& probe_files) const;
  /// The particles, clock and schemes of `c`; its loop state.
  RunLoop resume_from(const RunCheckpoint& c);
  /// The smallest stable_time_step of the transient schemes now.
  Real stable_limit() const;
  /// The step from now under `limit` (the fixed step, or stable_limit()), landing on end_time
  /// (scheme::next_time_step).
  Real next_time_step(Real limit) const;
  /// A fixed simulation.time_step above a scheme's expected_stable_time_step: a warning.
  void check_fixed_time_step();
  /// The speed above which the run stops as blown up (+infinity: no scale).
  Real blow_up_speed() const;
  /// NumericalError naming the step and the fastest particle if it moves faster than
  /// `limit`, or if the step's limit dt fell below time_step_floor_fraction of the first step's, dt0.
  void check_blow_up(Real limit, Real dt, Real dt0) const;
  /// output.fields and output.picture_field name fields of the run (InputError naming the key).
  void check_output_fields() const;
  /// Every scheme's and coupling's statistics; a key two of them report is kept as SOLVER.key.
  std::map<std::string, double> statistics() const;

  io::CaseSpec spec_;
  std::vector<geometry::GenerationReport> body_reports_;
  scheme::Context<dim> ctx_;
  SchemeSet<dim> schemes_;
  bool transient_ = false;  ///< some scheme marches in time
  bool prepared_ = false;
  long initial_particles_ = 0;  ///< generated at the start (the checkpoint's fingerprint)
  std::vector<std::string> warnings_;
  std::vector<std::unique_ptr<scheme::Probe<dim>>> probes_;
};

}  // namespace ryushi::cases
