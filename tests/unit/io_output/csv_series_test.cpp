// CsvSeries: header once, exact round trip of every double, and a complete file after every append.
#include "ryushi/io/csv_series.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <utility>

#include "ryushi/core/error.hpp"
#include "unit/io_output/test_support.hpp"

namespace ryushi::io {
namespace {

using test::ScratchDir;
using test::split_lines;

std::vector<double> parse_row(const std::string& line) {
  std::vector<double> out;
  const char* p = line.c_str();
  while (*p) {
    char* end = nullptr;
    out.push_back(std::strtod(p, &end));
    EXPECT_NE(end, p) << line;
    p = *end == ',' ? end + 1 : end;
    if (end == p && *p) break;
  }
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CsvSeries, RowsRoundTripExactlyAndTheFileIsCompleteAfterEachAppend) {
  ScratchDir dir;
  CsvSeries csv(dir / "p.csv", {"time", "pressure", "count"});
  EXPECT_EQ(test::read_all(dir / "p.csv"), "time,pressure,count\n");

  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> rows = {
      {0.0, 0.1, 3},
      {1.0 / 3.0, -0.0, 5e-324},
      {2.2250738585072014e-308, 1.7976931348623157e308, -inf},
      {0.1 + 0.2, 123456789.123456789, 1e22},
      {std::nextafter(1.0, 2.0), -2.5e-7, 9007199254740993.0},
  };
  for (std::size_t k = 0; k < rows.size(); ++k) {
    csv.append(rows[k]);
    const std::string text = test::read_all(dir / "p.csv");
    ASSERT_EQ(text.back(), '\n');  // never a half line
    const auto lines = split_lines(text);
    ASSERT_EQ(lines.size(), k + 2);
    EXPECT_EQ(lines[0], "time,pressure,count");
    for (std::size_t j = 0; j <= k; ++j) {
      const auto got = parse_row(lines[j + 1]);
      ASSERT_EQ(got.size(), 3u) << lines[j + 1];
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(same_bits(got[c], rows[j][c])) << lines[j + 1] << " column " << c;
    }
  }
  EXPECT_EQ(csv.rows(), rows.size());
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"p.csv"});
}

TEST(CsvSeries, NanIsWrittenAsNan) {
  ScratchDir dir;
  CsvSeries csv(dir / "n.csv", {"a"});
  csv.append({std::nan("")});
  EXPECT_EQ(test::read_all(dir / "n.csv"), "a\nnan\n");
}

TEST(CsvSeries, WrongRowLengthIsAnErrorAndLeavesTheFile) {
  ScratchDir dir;
  CsvSeries csv(dir / "w.csv", {"time", "value"});
  csv.append({1.0, 2.0});
  try {
    csv.append({1.0, 2.0, 3.0});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("w.csv"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_all(dir / "w.csv"), "time,value\n1,2\n");
  csv.append({3.0, 4.5});
  EXPECT_EQ(test::read_all(dir / "w.csv"), "time,value\n1,2\n3,4.5\n");
  EXPECT_EQ(csv.rows(), 2u);
}

TEST(CsvSeries, AFailedRewriteKeepsFileAndMemoryInStep) {
  ScratchDir dir;
  CsvSeries csv(dir / "f.csv", {"x"});
  csv.append({1.0});
  // Make the rename fail: the target becomes a non-empty directory.
  test::fs::remove(dir / "f.csv");
  test::fs::create_directories(dir / "f.csv" / "blocker");
  EXPECT_THROW(csv.append({2.0}), Error);
  test::fs::remove_all(dir / "f.csv");
  csv.append({3.0});  // the failed row is not in the file
  EXPECT_EQ(test::read_all(dir / "f.csv"), "x\n1\n3\n");
}

TEST(CsvSeries, ColumnNamesAreQuotedWhenNeeded) {
  EXPECT_EQ(csv_quote("plain"), "plain");
  EXPECT_EQ(csv_quote("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_quote("say \"hi\""), "\"say \"\"hi\"\"\"");
  ScratchDir dir;
  CsvSeries csv(dir / "q.csv", {"time", "p[1,2]"});
  EXPECT_EQ(test::read_all(dir / "q.csv"), "time,\"p[1,2]\"\n");
}

ino_t inode_of(const test::fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_ino;
}

// 10^4 rows: the content exact (values with a known shortest decimal, written here without fmt),
// appended in place (the file keeps its inode: no rewrite + rename per row), and a reader that
// opened the file at the start sees complete rows after every append.
TEST(CsvSeries, TenThousandRowsAreAppendedInPlaceAndExact) {
  ScratchDir dir;
  const auto path = dir / "long.csv";
  CsvSeries csv(path, {"step", "half", "eighth"});
  const ino_t inode = inode_of(path);
  std::ifstream reader(path, std::ios::binary);  // follows the same file all along
  std::string expected = "step,half,eighth\n";
  std::string seen;
  const char* eighths[] = {"", ".125", ".25", ".375", ".5", ".625", ".75", ".875"};
  for (int k = 0; k < 10000; ++k) {
    csv.append({static_cast<double>(k), k + 0.5, k / 8.0});
    expected += std::to_string(k) + "," + std::to_string(k) + ".5," + std::to_string(k / 8) + eighths[k % 8] + "\n";
    if (k < 300 || k % 997 == 0) {
      reader.clear();
      std::string chunk(expected.size() - seen.size() + 16, '\0');
      reader.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.resize(static_cast<std::size_t>(reader.gcount()));
      seen += chunk;
      ASSERT_EQ(seen, expected) << "after row " << k;
    }
  }
  EXPECT_EQ(test::read_all(path), expected);
  EXPECT_EQ(inode_of(path), inode);
  EXPECT_EQ(csv.rows(), 10000u);
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"long.csv"});
}

TEST(CsvSeries, ARemovedFileIsWrittenAgainWithAllRows) {
  ScratchDir dir;
  CsvSeries csv(dir / "r.csv", {"t", "v"});
  csv.append({1.0, 2.0});
  csv.append({3.0, 4.0});
  test::fs::remove(dir / "r.csv");
  csv.append({5.0, 6.0});
  EXPECT_EQ(test::read_all(dir / "r.csv"), "t,v\n1,2\n3,4\n5,6\n");
  // Replaced by another file (renamed over it): the series' own rows win, and appending goes on
  // in place.
  { std::ofstream(dir / "other.csv") << "junk\n"; }
  test::fs::rename(dir / "other.csv", dir / "r.csv");
  csv.append({7.0, 8.0});
  const ino_t inode = inode_of(dir / "r.csv");
  csv.append({9.0, 10.0});
  EXPECT_EQ(test::read_all(dir / "r.csv"), "t,v\n1,2\n3,4\n5,6\n7,8\n9,10\n");
  EXPECT_EQ(inode_of(dir / "r.csv"), inode);
  EXPECT_EQ(csv.rows(), 5u);
}

TEST(CsvSeries, AMovedSeriesKeepsAppending) {
  ScratchDir dir;
  std::vector<CsvSeries> series;
  series.emplace_back(dir / "a.csv", std::vector<std::string>{"x"});
  series[0].append({1.0});
  series.emplace_back(dir / "b.csv", std::vector<std::string>{"y"});  // reallocates: moves a
  series[0].append({2.0});
  series[1].append({3.0});
  CsvSeries moved = std::move(series[0]);
  moved.append({4.0});
  EXPECT_THROW(series[0].append({5.0}), Error);  // NOLINT: the moved-from series refuses
  EXPECT_EQ(test::read_all(dir / "a.csv"), "x\n1\n2\n4\n");
  EXPECT_EQ(test::read_all(dir / "b.csv"), "y\n3\n");
}

TEST(CsvSeries, NoColumnsIsAnError) {
  ScratchDir dir;
  EXPECT_THROW(CsvSeries(dir / "e.csv", {}), Error);
}

}  // namespace
}  // namespace ryushi::io
