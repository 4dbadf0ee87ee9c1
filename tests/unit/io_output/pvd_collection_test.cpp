// PvdCollection: after every add, the .pvd on disk is a complete collection of all snapshots so far.
#include "ryushi/io/pvd_collection.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "ryushi/core/error.hpp"
#include "unit/io_output/test_support.hpp"

namespace ryushi::io {
namespace {

using test::ScratchDir;

struct Parsed {
  std::vector<double> times;
  std::vector<std::string> files;
};

Parsed parse_pvd(const test::fs::path& p) {
  const std::string xml = test::read_all(p);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n", 0), 0u);
  EXPECT_TRUE(test::tags_balanced(xml)) << xml;
  EXPECT_NE(xml.find("<VTKFile type=\"Collection\""), std::string::npos);
  Parsed out;
  static const std::regex ds(R"re(<DataSet[^>]*/>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), ds); it != std::sregex_iterator(); ++it) {
    const auto a = test::attributes(it->str());
    out.times.push_back(std::strtod(a.at("timestep").c_str(), nullptr));
    out.files.push_back(a.at("file"));
    EXPECT_EQ(a.at("part"), "0");
  }
  return out;
}

TEST(PvdCollection, EveryAddRewritesACompleteCollectionInOrder) {
  ScratchDir dir;
  PvdCollection pvd(dir / "case.pvd");
  EXPECT_TRUE(parse_pvd(dir / "case.pvd").times.empty());  // exists, valid and empty from the start

  const std::vector<double> times = {0.0, 0.1, 0.1 + 0.2, 1.0 / 3.0, 1.0 / 3.0, 12.5};
  std::vector<std::string> files;
  for (std::size_t k = 0; k < times.size(); ++k) {
    files.push_back("snapshots/case_" + std::to_string(100000 + k).substr(1) + ".vtu");
    pvd.add(times[k], files.back());
    const Parsed p = parse_pvd(dir / "case.pvd");
    ASSERT_EQ(p.times.size(), k + 1);
    for (std::size_t j = 0; j <= k; ++j) {
      EXPECT_EQ(p.times[j], times[j]) << j;  // exact: shortest round-trip decimal
      EXPECT_EQ(p.files[j], files[j]) << j;
    }
  }
  EXPECT_EQ(pvd.entries().size(), times.size());
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"case.pvd"});
}

TEST(PvdCollection, SnapshotPathsAreNumberedWithSixDigits) {
  EXPECT_EQ(snapshot_relative_path("dam", 0).generic_string(), "snapshots/dam_000000.vtu");
  EXPECT_EQ(snapshot_relative_path("dam", 42).generic_string(), "snapshots/dam_000042.vtu");
  EXPECT_EQ(snapshot_relative_path("dam", 1234567).generic_string(), "snapshots/dam_1234567.vtu");
}

TEST(PvdCollection, FileNamesAreEscaped) {
  ScratchDir dir;
  PvdCollection pvd(dir / "c.pvd");
  pvd.add(1.0, "odd \"name\" & <more>.vtu");
  const std::string xml = test::read_all(dir / "c.pvd");
  EXPECT_NE(xml.find("file=\"odd &quot;name&quot; &amp; &lt;more&gt;.vtu\""), std::string::npos) << xml;
}

TEST(PvdCollection, TimeGoingBackIsAnErrorAndLeavesTheFile) {
  ScratchDir dir;
  PvdCollection pvd(dir / "c.pvd");
  pvd.add(1.0, "a.vtu");
  const std::string before = test::read_all(dir / "c.pvd");
  EXPECT_THROW(pvd.add(0.5, "b.vtu"), Error);
  EXPECT_EQ(test::read_all(dir / "c.pvd"), before);
  EXPECT_EQ(pvd.entries().size(), 1u);
}

TEST(PvdCollection, MissingDirectoryIsAnError) {
  ScratchDir dir;
  EXPECT_THROW(PvdCollection(dir / "nope" / "c.pvd"), Error);
}

}  // namespace
}  // namespace ryushi::io
