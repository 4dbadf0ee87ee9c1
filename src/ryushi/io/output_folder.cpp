#include "ryushi/io/output_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "ryushi/core/error.hpp"

namespace ryushi::io {
namespace {

namespace fs = std::filesystem;

/// NAME_NNNNNN.vtu with digits only after the underscore.
bool is_snapshot_of(const std::string& file, const std::string& name) {
  const std::string suffix = ".vtu";
  if (file.size() <= name.size() + 1 + suffix.size() || file.rfind(name + "_", 0) != 0) return false;
  if (file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  const auto digits = file.substr(name.size() + 1, file.size() - name.size() - 1 - suffix.size());
  return std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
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
  if (fs::is_directory(folder / "snapshots", ec))
    for (const auto& e : fs::directory_iterator(folder / "snapshots", ec))
      if (is_snapshot_of(e.path().filename().string(), name)) remove_file(e.path(), cleared.snapshots);
  if (fs::is_directory(folder / "probes", ec))
    for (const auto& e : fs::directory_iterator(folder / "probes", ec))
      if (e.path().extension() == ".csv") remove_file(e.path(), cleared.probes);
  for (const std::string f : {name + ".pvd", name + ".png", std::string("summary.json")})
    remove_file(folder / f, cleared.others);
  return cleared;
}

}  // namespace ryushi::io
