#pragma once
// A run's checkpoint (output.checkpoint_interval; `ryushi run CASE --restart DIR`): what a run
// needs to go on as if it had not stopped. One file, DIR/checkpoint.ryushi, rewritten
// atomically at every checkpoint and when a run is interrupted:
//
//   "ryushi-checkpoint\n", the format version, the ryushi version that wrote it, the case's
//   fingerprint; the clock (time, step); the output cadence (next snapshot, probe, checkpoint,
//   the snapshot count, the blow-up speed and first step limit); the PVD's entries; each probe
//   file's rows and bytes (the CSV is cut back to them); every field of the particles as bytes;
//   each scheme's and coupling's state (TimeScheme::checkpoint_state); an FNV-1a checksum.
//
// A checkpoint of another format version, of a case with another fingerprint (dimension,
// solvers, coupling, spacing, bodies, initial particle count), truncated or corrupt, is an
// InputError naming the file and what differs.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/io/pvd_collection.hpp"
#include "ryushi/scheme/checkpoint_state.hpp"

namespace ryushi::cases {

inline constexpr std::uint32_t checkpoint_format_version = 1;
inline constexpr const char* checkpoint_file_name = "checkpoint.ryushi";

/// The time loop's cadence and flags, as the run keeps them and a checkpoint stores them.
struct RunLoop {
  double next_output = 0, next_probe = 0, next_checkpoint = 0;
  double speed_limit = 0;  ///< the blow-up speed, fixed at the start
  double first_limit = 0;  ///< the first step's limit (the time-step floor)
  bool written = true, probed = true;  ///< the last step wrote a snapshot / sampled the probes
};

struct RunCheckpoint {
  std::string version;      ///< of ryushi
  std::string fingerprint;  ///< case_fingerprint()
  double time = 0;
  long step = 0;
  long snapshot = 0;        ///< snapshots written
  RunLoop loop;
  std::vector<io::PvdCollection::Entry> pvd;
  struct ProbeFile {
    std::string name;
    std::uint64_t rows = 0, bytes = 0;
  };
  std::vector<ProbeFile> probes;
  std::int64_t local_count = 0, next_id = 0;
  std::vector<RawField> fields;
  std::vector<std::pair<std::string, scheme::SchemeState>> schemes, couplings;
};

/// What must not change between a run and its restart: dimension, solvers, coupling, spacing,
/// the bodies' names and kinds, and the particles generated at the start.
std::string case_fingerprint(const io::CaseSpec& spec, long initial_particles);

void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& c);

/// InputError naming `path` if it cannot be read, is of another format version or fingerprint,
/// truncated or corrupt.
RunCheckpoint read_checkpoint(const std::filesystem::path& path, const std::string& fingerprint);

}  // namespace ryushi::cases
