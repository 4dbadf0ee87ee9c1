#pragma once
// ParticleRun<dim>: a Simulation over one particle store: the time loop, the output cadence
// (VTU snapshots + PVD series, probe CSVs, the run summary) and the progress line. The physics
// is the scheme::TimeScheme named by the case.
//
// Cadence: snapshots at t = 0, at the first step at or after each multiple of output.interval
// and at the last step; probes likewise with output.probe_interval (0: every step; unset: with
// the snapshots).
#include <memory>
#include <vector>

#include "ryushi/case/particle_setup.hpp"
#include "ryushi/case/scheme_registry.hpp"
#include "ryushi/case/simulation.hpp"
#include "ryushi/scheme/probe.hpp"
#include "ryushi/scheme/time_scheme.hpp"

namespace ryushi::cases {

template <int dim>
class ParticleRun final : public Simulation {
 public:
  explicit ParticleRun(const io::CaseSpec& spec, const Registry& registry = builtin_registry());
  int dimension() const override { return dim; }
  long particle_count() const override { return ctx_.particles.local_count(); }
  std::string describe() const override;
  void prepare() override;
  RunResult run(const RunOptions& options) override;

  const scheme::Context<dim>& context() const { return ctx_; }

 private:
  /// The step from now: the fixed step, or the smallest limit of the transient schemes, landing
  /// on end_time (scheme::next_time_step).
  Real next_time_step() const;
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
  std::vector<std::unique_ptr<scheme::Probe<dim>>> probes_;
};

}  // namespace ryushi::cases
