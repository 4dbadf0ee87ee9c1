#include "ryushi/io/output_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <vector>

#include "ryushi/core/error.hpp"

namespace ryushi::io {
namespace {

namespace fs = std::filesystem;

/// The index of snapshot file NAME_NNNNNN.vtu (digits only after the underscore), or -1.
long snapshot_index(const std::string& file, const std::string& name) {
  const std::string suffix = ".vtu";
  if (file.size() <= name.size() + 1 + suffix.size() || file.rfind(name + "_", 0) != 0) return -1;
  if (file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0) return -1;
  const auto digits = file.substr(name.size() + 1, file.size() - name.size() - 1 - suffix.size());
  if (digits.size() > 12 || !std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return -1;
  return std::stol(digits);
}

/// The entries of `dir` (none if it is not a directory), listed before any is removed.
std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path());
  return out;
}

void remove_file(const fs::path& p, int& count) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(p, ec))) return;
  if (!fs::remove(p, ec) || ec)
    throw Error(fmt::format("cannot clear the earlier output '{}': {}", p.string(), ec.message()));
  ++count;
}

}  // namespace

ClearedOutput clear_earlier_output(const fs::path& folder, const std::string& name) {
  ClearedOutput cleared;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return cleared;
  for (const auto& p : files_in(folder / "snapshots"))
    if (snapshot_index(p.filename().string(), name) >= 0) remove_file(p, cleared.snapshots);
  for (const auto& p : files_in(folder / "probes"))
    if (p.extension() == ".csv") remove_file(p, cleared.probes);
  for (const std::string f : {name + ".pvd", name + ".png", std::string("summary.json"), std::string("checkpoint.ryushi")})
    remove_file(folder / f, cleared.others);
  return cleared;
}

int remove_later_snapshots(const fs::path& folder, const std::string& name, long from) {
  int removed = 0;
  for (const auto& p : files_in(folder / "snapshots"))
    if (snapshot_index(p.filename().string(), name) >= from) remove_file(p, removed);
  return removed;
}

}  // namespace ryushi::io
