// The output folder (io/output_folder.hpp): a reused folder loses the case's own files only,
// and a restart removes the snapshots after its checkpoint; a probe series goes on from a
// checkpoint's row count (io/csv_series.hpp).
#include "ryushi/io/output_folder.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "ryushi/core/error.hpp"
#include "ryushi/io/csv_series.hpp"
#include "unit/io_output/test_support.hpp"

namespace ryushi::io {
namespace {

using test::read_all;
using test::ScratchDir;
namespace fs = std::filesystem;

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "x";
}

TEST(OutputFolder, AReusedFolderLosesTheCasesFilesOnly) {
  ScratchDir dir;
  for (const char* f : {"snapshots/tank_000000.vtu", "snapshots/tank_000012.vtu", "snapshots/tank_final.vtu",
                        "snapshots/other_000000.vtu", "probes/a.csv", "probes/notes.txt", "tank.pvd", "tank.png",
                        "summary.json", "checkpoint.ryushi", "my_notes.txt"})
    touch(dir / f);
  const ClearedOutput c = clear_earlier_output(dir.path(), "tank");
  EXPECT_EQ(c.snapshots, 2);
  EXPECT_EQ(c.probes, 1);
  EXPECT_EQ(c.others, 4);
  EXPECT_TRUE(fs::exists(dir / "snapshots/tank_final.vtu"));
  EXPECT_TRUE(fs::exists(dir / "snapshots/other_000000.vtu"));
  EXPECT_TRUE(fs::exists(dir / "probes/notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "my_notes.txt"));
  EXPECT_FALSE(fs::exists(dir / "tank.pvd"));
  EXPECT_EQ(clear_earlier_output(dir / "absent", "tank").total(), 0);
}

TEST(OutputFolder, ARestartRemovesTheSnapshotsAfterItsCheckpoint) {
  ScratchDir dir;
  for (const char* f : {"snapshots/tank_000000.vtu", "snapshots/tank_000001.vtu", "snapshots/tank_000002.vtu",
                        "snapshots/tank_000003.vtu"})
    touch(dir / f);
  EXPECT_EQ(remove_later_snapshots(dir.path(), "tank", 2), 2);
  EXPECT_TRUE(fs::exists(dir / "snapshots/tank_000001.vtu"));
  EXPECT_FALSE(fs::exists(dir / "snapshots/tank_000002.vtu"));
}

TEST(OutputFolder, AProbeSeriesGoesOnFromTheCheckpointsRows) {
  ScratchDir dir;
  std::size_t rows = 0, bytes = 0;
  {
    CsvSeries s(dir / "p.csv", {"time", "v"});
    s.append({0.0, 1.0});
    rows = s.rows();
    bytes = s.bytes();
    s.append({0.5, 2.0});  // written after the checkpoint
  }
  {
    CsvSeries s(dir / "p.csv", {"time", "v"}, rows, bytes);
    s.append({0.5, 3.0});
    EXPECT_EQ(s.rows(), 2u);
  }
  EXPECT_EQ(read_all(dir / "p.csv"), "time,v\n0,1\n0.5,3\n");
  EXPECT_THROW(CsvSeries(dir / "p.csv", {"time", "w"}, rows, bytes), Error);       // another header
  EXPECT_THROW(CsvSeries(dir / "p.csv", {"time", "v"}, 9, 100000), Error);       // shorter than the checkpoint
}

}  // namespace
}  // namespace ryushi::io
