#pragma once
// A run's output folder (-o DIR, default out/NAME):
//   NAME.pvd, snapshots/NAME_NNNNNN.vtu, probes/PROBE.csv, summary.json, NAME.png,
//   checkpoint.ryushi.
// A folder reused by a later run of the same case is cleared of these files first, so that no
// snapshot or probe of the earlier run stays beside the new ones (a snapshot count that fell,
// a probe that was renamed); other files are left alone.
#include <filesystem>
#include <string>

namespace ryushi::io {

struct ClearedOutput {
  int snapshots = 0;  ///< snapshots/NAME_NNNNNN.vtu removed
  int probes = 0;     ///< probes/*.csv removed
  int others = 0;     ///< NAME.pvd, NAME.png, summary.json, checkpoints removed
  int total() const { return snapshots + probes + others; }
};

/// Removes the earlier output of case `name` from `folder` (nothing if it does not exist).
/// Throws Error naming the file that cannot be removed.
ClearedOutput clear_earlier_output(const std::filesystem::path& folder, const std::string& name);

/// Removes snapshots/NAME_NNNNNN.vtu with NNNNNN >= `from` (a restarted run's: what the stopped
/// run wrote after its checkpoint); returns how many.
int remove_later_snapshots(const std::filesystem::path& folder, const std::string& name, long from);

}  // namespace ryushi::io
