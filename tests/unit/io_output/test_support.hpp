#pragma once
// Helpers of the io_output tests: a scratch directory per test, whole-file reads, and a small
// independent reader of the VTU format written by io/vtu_writer (header attributes, offsets,
// raw appended blocks), so the tests can check every value bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace ryushi::io::test {

namespace fs = std::filesystem;

/// A fresh empty directory, removed with its content when the test ends.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("ryushi_io_output_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  /// File names in the directory, sorted.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

inline std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("test: cannot open " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));  // a line without its newline: a half line
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

inline std::map<std::string, std::string> attributes(const std::string& tag) {
  std::map<std::string, std::string> out;
  static const std::regex attr(R"re(([A-Za-z_]+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attr); it != std::sregex_iterator(); ++it)
    out[(*it)[1]] = (*it)[2];
  return out;
}

/// Tags balance (each opening tag closed in order, self-closing tags allowed): a minimal
/// well-formedness check of an XML document without binary content.
inline bool tags_balanced(const std::string& xml) {
  std::vector<std::string> stack;
  static const std::regex tag(R"re(<(/?)([A-Za-z_?!][A-Za-z0-9_]*)[^>]*?(/?)>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[2];
    if (name == "?xml") continue;
    if ((*it)[1] == "/") {
      if (stack.empty() || stack.back() != name) return false;
      stack.pop_back();
    } else if ((*it)[3] != "/") {
      stack.push_back(name);
    }
  }
  return stack.empty();
}

struct VtuArray {
  std::map<std::string, std::string> attr;
  std::string section;  ///< FieldData, PointData, Points or Cells
  std::vector<char> bytes;
  int components() const { return attr.count("NumberOfComponents") ? std::stoi(attr.at("NumberOfComponents")) : 1; }
  template <class T>
  T at(std::size_t k) const {
    T v;
    EXPECT_LE((k + 1) * sizeof(T), bytes.size());
    std::memcpy(&v, bytes.data() + k * sizeof(T), sizeof(T));
    return v;
  }
};

struct VtuFile {
  std::map<std::string, std::string> root;  ///< VTKFile attributes
  long points = -1, cells = -1;
  std::vector<VtuArray> arrays;             ///< in header order
  std::string trailer;                      ///< text after the last appended block
  const VtuArray* find(const std::string& section, const std::string& name) const {
    for (const auto& a : arrays)
      if (a.section == section && a.attr.at("Name") == name) return &a;
    return nullptr;
  }
  std::vector<std::string> names(const std::string& section) const {
    std::vector<std::string> out;
    for (const auto& a : arrays)
      if (a.section == section) out.push_back(a.attr.at("Name"));
    return out;
  }
};

/// Parse a VTU written by write_vtu. Appended blocks must be contiguous, in header order,
/// each a UInt64 byte count then the bytes; ascii arrays keep their text in `bytes`.
inline VtuFile read_vtu(const fs::path& p) {
  const std::string all = read_all(p);
  const std::string marker = "<AppendedData encoding=\"raw\">";
  const std::size_t m = all.find(marker);
  if (m == std::string::npos) throw std::runtime_error("test: no appended data in " + p.string());
  const std::size_t underscore = all.find('_', m + marker.size());
  const std::string header = all.substr(0, m);
  VtuFile f;
  static const std::regex root_tag(R"re(<VTKFile[^>]*>)re"), piece_tag(R"re(<Piece[^>]*>)re");
  std::smatch sm;
  if (std::regex_search(header, sm, root_tag)) f.root = attributes(sm.str());
  if (std::regex_search(header, sm, piece_tag)) {
    const auto a = attributes(sm.str());
    f.points = std::stol(a.at("NumberOfPoints"));
    f.cells = std::stol(a.at("NumberOfCells"));
  }
  static const std::regex item(R"re(<(FieldData|PointData|Points|Cells)>|<DataArray([^>]*?)(/?)>)re");
  std::string section;
  const std::size_t base = underscore + 1;
  std::size_t expected_offset = 0;
  for (auto it = std::sregex_iterator(header.begin(), header.end(), item); it != std::sregex_iterator(); ++it) {
    if ((*it)[1].matched) {
      section = (*it)[1];
      continue;
    }
    VtuArray a;
    a.attr = attributes((*it)[2]);
    a.section = section;
    if (a.attr.at("format") == "ascii") {
      const std::size_t text_begin = static_cast<std::size_t>(it->position() + it->length());
      a.bytes.assign(header.begin() + static_cast<long>(text_begin),
                     header.begin() + static_cast<long>(header.find("</DataArray>", text_begin)));
    } else {
      EXPECT_EQ(a.attr.at("format"), "appended");
      const std::size_t offset = std::stoul(a.attr.at("offset"));
      EXPECT_EQ(offset, expected_offset) << "blocks not contiguous at " << a.attr.at("Name");
      std::uint64_t n = 0;
      std::memcpy(&n, all.data() + base + offset, sizeof n);
      const char* begin = all.data() + base + offset + sizeof n;
      if (base + offset + sizeof n + n > all.size()) throw std::runtime_error("test: block past end of file");
      a.bytes.assign(begin, begin + n);
      expected_offset = offset + sizeof n + n;
    }
    f.arrays.push_back(std::move(a));
  }
  f.trailer = all.substr(base + expected_offset);
  return f;
}

}  // namespace ryushi::io::test
