#pragma once
// Simulation: the non-template face of a run. make_simulation(spec) switches on the case's
// dimension once and builds everything (particles, scheme, probes), so `ryushi check` catches
// the input errors of the case; prepare() those that need the built particles (regions,
// fields, the solids held); run() then marches and writes the output.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "ryushi/case/registry.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/io/run_summary.hpp"

namespace ryushi::cases {

struct RunOptions {
  std::filesystem::path output_dir;  ///< created if absent
  bool progress = true;              ///< print a progress line on `log`
  bool terminal = false;             ///< redraw the progress line in place
  std::ostream* log = nullptr;       ///< progress and messages; null = std::cerr
  /// Go on from output_dir/checkpoint.ryushi (case/checkpoint.hpp) instead of starting; the
  /// output continues in output_dir.
  bool restart = false;
};

struct RunResult {
  io::RunSummary summary;
  std::filesystem::path pvd;            ///< the ParaView time series
  std::filesystem::path last_snapshot;  ///< the last VTU written
  std::filesystem::path summary_file;   ///< summary.json
  int checkpoints = 0;                  ///< checkpoints written
  int signal = 0;                       ///< SIGINT/SIGTERM that stopped the run early (core/interrupt.hpp), or 0
};

class Simulation {
 public:
  virtual ~Simulation() = default;
  virtual int dimension() const = 0;
  virtual long particle_count() const = 0;
  /// One line per body: name, kind and particle counts.
  virtual std::string describe() const = 0;
  /// Every input check a run makes before its first step (each scheme's, coupling's and
  /// probe's prepare(), the output fields); `ryushi check` ends here. Once; run() calls it.
  virtual void prepare() = 0;
  /// What prepare() found doubtful but not wrong (a fixed step above the stable estimate), one
  /// line each: `check` prints them, `run` shows them before its first progress line.
  virtual std::vector<std::string> warnings() const = 0;
  virtual RunResult run(const RunOptions& options) = 0;
};

/// Builds particles, scheme and probes from the registry's factories; throws InputError for
/// anything wrong in the case.
std::unique_ptr<Simulation> make_simulation(const io::CaseSpec& spec, const Registry& registry = builtin_registry());

}  // namespace ryushi::cases
