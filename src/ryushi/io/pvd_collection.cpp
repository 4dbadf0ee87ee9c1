#include "ryushi/io/pvd_collection.hpp"

#include <fmt/format.h>

#include "ryushi/core/error.hpp"
#include "ryushi/io/atomic_file.hpp"
#include "ryushi/io/xml_escape.hpp"

namespace ryushi::io {
PvdCollection::PvdCollection(std::filesystem::path pvd_file) : path_(std::move(pvd_file)) { write(); }

PvdCollection::PvdCollection(std::filesystem::path pvd_file, std::vector<Entry> entries)
    : path_(std::move(pvd_file)), entries_(std::move(entries)) {
  write();
}

void PvdCollection::add(double time, const std::filesystem::path& vtu_relative) {
  if (!entries_.empty() && time < entries_.back().time)
    throw Error(fmt::format("PVD collection '{}': snapshot '{}' at time {} is before the last one ({})",
                            path_.string(), vtu_relative.generic_string(), time, entries_.back().time));
  entries_.push_back({time, vtu_relative.generic_string()});
  write();
}

std::filesystem::path snapshot_relative_path(std::string_view case_name, long index) {
  return std::filesystem::path("snapshots") / fmt::format("{}_{:06d}.vtu", case_name, index);
}

void PvdCollection::write() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const Entry& e : entries_)
    xml += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time,
                       xml_escape(e.file));
  xml += "  </Collection>\n</VTKFile>\n";
  write_text_atomically(path_, xml);
}

}  // namespace ryushi::io
