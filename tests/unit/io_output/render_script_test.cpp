// scripts/render.py on snapshots written by write_vtu, and Python's json module on the summary:
// the output tools read what the library writes. Skipped only if /usr/bin/python3 lacks
// numpy or matplotlib.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>

#include "ryushi/io/pvd_collection.hpp"
#include "ryushi/io/run_summary.hpp"
#include "ryushi/io/vtu_writer.hpp"
#include "unit/io_output/test_support.hpp"

namespace ryushi::io {
namespace {

using test::ScratchDir;

const std::string python = "/usr/bin/python3";
const std::string script = std::string(RYUSHI_SOURCE_DIR) + "/scripts/render.py";

bool have_matplotlib() {
  static const bool ok = std::system((python + " -c 'import numpy, matplotlib' >/dev/null 2>&1").c_str()) == 0;
  return ok;
}

/// Run a shell command; its exit status (stderr kept in `log`).
int run(const std::string& command, const test::fs::path& log) {
  const int status = std::system((command + " >" + log.string() + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool is_png(const test::fs::path& p) {
  if (!test::fs::exists(p)) return false;
  const std::string head = test::read_all(p).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

/// A 2D tank: fluid block, wall and dummy rows, with a pressure field.
void tank(ParticleStore<2>& s) {
  auto& p = s.add<field::Pressure>();
  (void)p;
  const double l0 = 0.01;
  for (int i = -2; i < 32; ++i)
    for (int j = -2; j < 20; ++j) {
      const bool inside = i >= 0 && i < 30 && j >= 0;
      if (inside && (i >= 12 || j >= 15)) continue;
      const Kind k = inside ? Kind::fluid : (i == -1 || i == 30 || j == -1) ? Kind::wall : Kind::dummy;
      const Index n = s.add_particle(Vec<2>((i + 0.5) * l0, (j + 0.5) * l0), k, k == Kind::fluid ? 0 : 1);
      s.get<field::Pressure>()[n] = 1000 * 9.81 * (15 - j) * l0;
    }
}

TEST(RenderScript, DrawsTwoDimensionalSnapshotsAndSeries) {
  if (!have_matplotlib()) GTEST_SKIP() << python << " lacks numpy or matplotlib";
  ScratchDir dir;
  test::fs::create_directory(dir / "snapshots");
  ParticleStore<2> s;
  tank(s);
  write_vtu(dir / "snapshots" / "tank_000000.vtu", s, 0.0);
  write_vtu(dir / "snapshots" / "tank_000001.vtu", s, 0.5);
  PvdCollection pvd(dir / "tank.pvd");
  pvd.add(0.0, "snapshots/tank_000000.vtu");
  pvd.add(0.5, "snapshots/tank_000001.vtu");

  const auto log = dir / "log.txt";
  EXPECT_EQ(run(python + " " + script + " " + (dir / "tank.pvd").string() + " -f kind -o " +
                    (dir / "kind.png").string(),
                log),
            0)
      << test::read_all(log);
  EXPECT_TRUE(is_png(dir / "kind.png"));
  EXPECT_EQ(run(python + " " + script + " " + (dir / "snapshots" / "tank_000000.vtu").string() +
                    " -f pressure --size 5 --title 'hydrostatic'",
                log),
            0)
      << test::read_all(log);
  EXPECT_TRUE(is_png(dir / "snapshots" / "tank_000000.png"));  // default name: beside the snapshot
}

TEST(RenderScript, ProjectsThreeDimensionalSnapshots) {
  if (!have_matplotlib()) GTEST_SKIP() << python << " lacks numpy or matplotlib";
  ScratchDir dir;
  ParticleStore<3> s;
  auto& v = s.add<field::Velocity>();
  (void)v;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 8; ++k) {
        const Index n = s.add_particle(Vec<3>(0.1 * i, 0.1 * j, 0.1 * k), k == 0 ? Kind::wall : Kind::fluid, 0);
        s.get<field::Velocity>()[n] = Vec<3>(0, 0, -0.1 * k);
      }
  write_vtu(dir / "box.vtu", s, 1.0);
  const auto log = dir / "log.txt";
  EXPECT_EQ(run(python + " " + script + " " + (dir / "box.vtu").string() + " -f velocity --component 2 --plane xz -o " +
                    (dir / "box.png").string(),
                log),
            0)
      << test::read_all(log);
  EXPECT_TRUE(is_png(dir / "box.png"));
}

TEST(RenderScript, UnknownFieldAndBadFileExitNonZeroWithOneLine) {
  if (!have_matplotlib()) GTEST_SKIP() << python << " lacks numpy or matplotlib";
  ScratchDir dir;
  ParticleStore<2> s;
  tank(s);
  write_vtu(dir / "t.vtu", s, 0.0);
  const auto log = dir / "log.txt";
  EXPECT_EQ(run(python + " " + script + " " + (dir / "t.vtu").string() + " -f presure -o " + (dir / "x.png").string(), log), 1);
  const std::string msg = test::read_all(log);
  EXPECT_NE(msg.find("unknown field 'presure'"), std::string::npos) << msg;
  EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 1) << msg;
  EXPECT_FALSE(test::fs::exists(dir / "x.png"));

  // A truncated snapshot: the header promises more data than the file has.
  const std::string full = test::read_all(dir / "t.vtu");
  {
    std::ofstream(dir / "cut.vtu", std::ios::binary) << full.substr(0, full.size() / 2);
  }
  EXPECT_EQ(run(python + " " + script + " " + (dir / "cut.vtu").string() + " -o " + (dir / "y.png").string(), log), 1);
  EXPECT_NE(test::read_all(log).find("cut.vtu"), std::string::npos) << test::read_all(log);
  EXPECT_FALSE(test::fs::exists(dir / "y.png"));
}

TEST(RenderScript, SummaryParsesWithPythonJson) {
  if (!have_matplotlib()) GTEST_SKIP() << python << " lacks numpy or matplotlib";
  ScratchDir dir;
  RunSummary r;
  r.case_file = "a \"quoted\" \\ path\n";
  r.statistics = {{"residual", 1e-12}, {"nan", std::nan("")}};
  r.info = {{"ctrl", std::string("\x01\t", 2)}};
  write_run_summary(dir / "summary.json", r);
  const std::string check =
      "import json,sys; d=json.load(open(sys.argv[1])); "
      "assert d['case_file']=='a \"quoted\" \\\\ path\\n', d['case_file']; "
      "assert d['statistics']=={'residual':1e-12,'nan':None}; assert d['info']['ctrl']=='\\x01\\t'";
  const auto script_file = dir / "check.py";
  std::ofstream(script_file) << check;
  EXPECT_EQ(run(python + " " + script_file.string() + " " + (dir / "summary.json").string(), dir / "log.txt"), 0)
      << test::read_all(dir / "log.txt");
}

}  // namespace
}  // namespace ryushi::io
