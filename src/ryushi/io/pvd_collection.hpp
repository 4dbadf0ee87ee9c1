#pragma once
// PVD collection: the time series of VTU snapshots that ParaView opens as one data set.
//
//   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="T" group="" part="0" file="snapshots/NAME_000000.vtu"/>  (one per add)
//     </Collection>
//   </VTKFile>
//
// The .pvd is rewritten atomically on construction (empty) and after every add, so ParaView can
// open the series at any moment of a run and never sees a half-written file.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ryushi::io {

class PvdCollection {
 public:
  struct Entry {
    double time;
    std::string file;  ///< as written: relative to the .pvd's directory, '/' separated
  };

  /// Start a new (empty) collection at `pvd_file`, replacing an old one; its directory must exist.
  explicit PvdCollection(std::filesystem::path pvd_file);
  /// A collection that goes on from `entries` (a restarted run), written at once.
  PvdCollection(std::filesystem::path pvd_file, std::vector<Entry> entries);

  /// Add a snapshot at simulated `time` (not before the last one; an Error otherwise) whose VTU
  /// lies at `vtu_relative`, a path relative to the .pvd's directory; rewrite the .pvd.
  void add(double time, const std::filesystem::path& vtu_relative);

  const std::filesystem::path& path() const { return path_; }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void write() const;

  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

/// Where snapshot `index` of a case goes, relative to the output directory (and so to the .pvd
/// beside it): "snapshots/CASE_000042.vtu" (six digits, more when needed).
std::filesystem::path snapshot_relative_path(std::string_view case_name, long index);

}  // namespace ryushi::io
