#include "ryushi/io/vtu_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <vector>

#include "ryushi/io/atomic_file.hpp"
#include "ryushi/io/xml_escape.hpp"

namespace ryushi::io {
namespace {


/// One array of the appended block: either a view of the store's memory or an owned buffer
/// (3-component padding of 2D vectors, the cell arrays).
struct Block {
  std::string name;
  ScalarType type;
  int components;  ///< as written (1 or 3)
  const char* view;     ///< the store's memory, when not owned
  std::uint64_t size;   ///< bytes
  std::vector<char> owned;
  const char* bytes() const { return owned.empty() ? view : owned.data(); }
};

Block view_block(const FieldArray& f, Index n) {
  const std::uint64_t bytes =
      static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(f.components()) * scalar_bytes(f.scalar_type());
  if (f.components() == 1 || f.components() == 3)
    return {std::string(f.label()), f.scalar_type(), f.components(),
            static_cast<const char*>(f.data()), bytes, {}};
  // 2 components: pad to 3 with zero (vectors in 2D; VTK wants 3-vectors for glyphs).
  const std::size_t s = scalar_bytes(f.scalar_type());
  Block b{std::string(f.label()), f.scalar_type(), 3, nullptr, 0, {}};
  b.owned.assign(static_cast<std::size_t>(n) * 3 * s, 0);
  const char* src = static_cast<const char*>(f.data());
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
    std::memcpy(b.owned.data() + i * 3 * s, src + i * 2 * s, 2 * s);
  b.size = b.owned.size();
  return b;
}

template <class T>
Block owned_block(std::string name, ScalarType type, const std::vector<T>& values) {
  Block b{std::move(name), type, 1, nullptr, 0, {}};
  b.owned.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(b.owned.data(), values.data(), b.owned.size());
  b.size = b.owned.size();
  return b;
}

std::string data_array_tag(const Block& b, std::uint64_t offset) {
  std::string tag = fmt::format(R"(<DataArray type="{}" Name="{}")", vtk_type_name(b.type), xml_escape(b.name));
  if (b.components != 1) tag += fmt::format(R"( NumberOfComponents="{}")", b.components);
  tag += fmt::format(R"( format="appended" offset="{}"/>)", offset);
  return tag;
}

}  // namespace

std::string_view vtk_type_name(ScalarType type) {
  switch (type) {
    case ScalarType::float64: return "Float64";
    case ScalarType::int64: return "Int64";
    case ScalarType::int32: return "Int32";
    case ScalarType::uint8: return "UInt8";
  }
  return "Float64";
}

template <int dim>
void write_vtu(const std::filesystem::path& path, const ParticleStore<dim>& store, double time,
               std::span<const std::string> fields) {
  const std::vector<const FieldArray*> all = store.fields();
  for (const std::string& want : fields) {
    const bool known = std::any_of(all.begin(), all.end(), [&](const FieldArray* f) { return f->label() == want; });
    if (!known) {
      std::string have;
      for (const FieldArray* f : all) {
        if (!have.empty()) have += ", ";
        have += f->label();
      }
      throw Error(fmt::format("VTU output '{}': unknown field '{}' (the particles have: {})", path.string(), want,
                              have));
    }
  }
  const auto selected = [&](std::string_view label) {
    return fields.empty() || std::find(fields.begin(), fields.end(), label) != fields.end();
  };

  const Index n = store.local_count();
  const FieldArray* position = nullptr;
  std::vector<Block> point_data;
  for (const FieldArray* f : all) {
    if (f->label() == field::Position::label) position = f;
    else if (selected(f->label())) point_data.push_back(view_block(*f, n));
  }
  Block points = view_block(*position, n);
  std::vector<std::int32_t> connectivity(static_cast<std::size_t>(n)), offsets(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    connectivity[static_cast<std::size_t>(i)] = i;
    offsets[static_cast<std::size_t>(i)] = i + 1;
  }
  std::vector<Block> cells;
  cells.push_back(owned_block("connectivity", ScalarType::int32, connectivity));
  cells.push_back(owned_block("offsets", ScalarType::int32, offsets));
  cells.push_back(owned_block("types", ScalarType::uint8, std::vector<std::uint8_t>(static_cast<std::size_t>(n), 1)));

  // Header, with offsets in the order the blocks are appended.
  std::uint64_t offset = 0;
  const auto tag = [&](const Block& b) {
    std::string t = data_array_tag(b, offset);
    offset += sizeof(std::uint64_t) + b.size;
    return t;
  };
  const char* byte_order = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
  std::string xml = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n"
      "  <UnstructuredGrid>\n"
      "    <FieldData>\n"
      "      <DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">{}</DataArray>\n"
      "    </FieldData>\n"
      "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n"
      "      <PointData>\n",
      byte_order, time, n, n);
  for (const Block& b : point_data) xml += "        " + tag(b) + "\n";
  xml += "      </PointData>\n      <Points>\n        " + tag(points) + "\n      </Points>\n      <Cells>\n";
  for (const Block& b : cells) xml += "        " + tag(b) + "\n";
  xml += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";

  write_file_atomically(path, [&](std::ostream& out) {
    out.write(xml.data(), static_cast<std::streamsize>(xml.size()));
    const auto append = [&](const Block& b) {
      out.write(reinterpret_cast<const char*>(&b.size), sizeof(b.size));
      if (b.size) out.write(b.bytes(), static_cast<std::streamsize>(b.size));
    };
    for (const Block& b : point_data) append(b);
    append(points);
    for (const Block& b : cells) append(b);
    out << "\n  </AppendedData>\n</VTKFile>\n";
  });
}

template void write_vtu<2>(const std::filesystem::path&, const ParticleStore<2>&, double,
                           std::span<const std::string>);
template void write_vtu<3>(const std::filesystem::path&, const ParticleStore<3>&, double,
                           std::span<const std::string>);

}  // namespace ryushi::io
