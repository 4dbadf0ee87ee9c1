#include "ryushi/geometry/particle_csv.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "ryushi/core/error.hpp"

namespace ryushi::geometry {
namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// Column indices of one file's header; -1 when absent.
struct Columns {
  std::array<int, 3> x{-1, -1, -1};
  int kind = -1, body = -1, spacing = -1;
  std::size_t count = 0;
};

class CsvReader {
 public:
  explicit CsvReader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(std::string_view message) const {
    throw InputError(line_ > 0 ? fmt::format("{}:{}: {}", path_, line_, message)
                               : fmt::format("{}: {}", path_, message));
  }
  void set_line(int line) { line_ = line; }
  const std::string& path() const { return path_; }

  template <int dim>
  Columns header(std::string_view line) {
    Columns c;
    const auto cells = split(line);
    c.count = cells.size();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string_view name = cells[i];
      int* slot = nullptr;
      if (name == "x")
        slot = &c.x[0];
      else if (name == "y")
        slot = &c.x[1];
      else if (name == "z") {
        if (dim == 2) fail("column 'z' in a 2D case (wrong dimension)");
        slot = &c.x[2];
      } else if (name == "kind")
        slot = &c.kind;
      else if (name == "body")
        slot = &c.body;
      else if (name == "spacing")
        slot = &c.spacing;
      else
        fail(fmt::format("unknown column '{}' (expected x, y{}, kind, body, spacing)", name,
                         dim == 3 ? ", z" : ""));
      if (*slot >= 0) fail(fmt::format("column '{}' appears twice", name));
      *slot = static_cast<int>(i);
    }
    for (int a = 0; a < dim; ++a)
      if (c.x[static_cast<std::size_t>(a)] < 0)
        fail(fmt::format("missing column '{}' (a {}D case needs x, y{})", "xyz"[a], dim,
                         dim == 3 ? ", z" : ""));
    if (c.kind < 0) fail("missing column 'kind'");
    return c;
  }

  Real number(std::string_view cell, std::string_view column) const {
    std::string_view s = cell;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    Real v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      fail(fmt::format("column '{}': '{}' is not a number", column, cell));
    if (!std::isfinite(v)) fail(fmt::format("column '{}': '{}' is not finite", column, cell));
    return v;
  }

 private:
  std::string path_;
  int line_ = 0;
};

}  // namespace

bool kind_fits_body(Kind row, Kind body) { return row == body || row == Kind::wall || row == Kind::dummy; }

template <int dim>
ParticleBatch<dim> read_particle_csv(const std::string& path, Real default_spacing, std::optional<Kind> body_kind) {
  CsvReader reader(path);
  std::ifstream in(path);
  if (!in) reader.fail("cannot open particle file");
  ParticleBatch<dim> out;
  std::optional<Columns> columns;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::string_view row = trim(text);
    if (row.empty() || row.front() == '#') continue;
    reader.set_line(line);
    if (!columns) {
      columns = reader.header<dim>(row);
      continue;
    }
    const auto cells = split(row);
    if (cells.size() != columns->count)
      reader.fail(fmt::format("expected {} columns, got {}", columns->count, cells.size()));
    Vec<dim> x;
    for (int a = 0; a < dim; ++a)
      x[a] = reader.number(cells[static_cast<std::size_t>(columns->x[static_cast<std::size_t>(a)])],
                           std::string_view("xyz" + a, 1));
    const std::string_view kind_name = cells[static_cast<std::size_t>(columns->kind)];
    const auto kind = kind_from_string(kind_name);
    if (!kind)
      reader.fail(
          fmt::format("unknown kind '{}' (expected fluid, wall, dummy, solid, thin_wall)", kind_name));
    if (body_kind && !kind_fits_body(*kind, *body_kind))
      reader.fail(fmt::format("kind '{}' does not fit the body's kind '{}': a {} row takes the body's material, so "
                              "its body must be of kind {} (wall and dummy rows fit any body)", kind_name,
                              to_string(*body_kind), kind_name, kind_name));
    if (columns->body >= 0) {
      const std::string_view b = cells[static_cast<std::size_t>(columns->body)];
      long id = 0;
      const auto [end, ec] = std::from_chars(b.data(), b.data() + b.size(), id);
      if (b.empty() || ec != std::errc() || end != b.data() + b.size())
        reader.fail(fmt::format("column 'body': '{}' is not an integer", b));
    }
    Real spacing = default_spacing;
    if (columns->spacing >= 0) {
      spacing = reader.number(cells[static_cast<std::size_t>(columns->spacing)], "spacing");
      if (!(spacing > 0)) reader.fail(fmt::format("column 'spacing': {} must be > 0", spacing));
    }
    out.push_back(x, *kind, spacing);
  }
  if (in.bad()) reader.fail("read error");
  reader.set_line(0);
  if (!columns) reader.fail("empty file: expected a header line (x, y[, z], kind[, body][, spacing])");
  if (out.size() == 0) reader.fail("no particle rows after the header");
  return out;
}

template <int dim>
void write_particle_csv(const std::string& path, const ParticleStore<dim>& store) {
  std::ofstream out(path);
  if (!out) throw Error(fmt::format("{}: cannot open for writing", path));
  const bool has_spacing = store.template has<field::Spacing>();
  out << (dim == 2 ? "x,y" : "x,y,z") << ",kind,body" << (has_spacing ? ",spacing" : "") << '\n';
  const auto& x = store.template get<field::Position>();
  const auto& kind = store.template get<field::ParticleKind>();
  const auto& body = store.template get<field::Body>();
  for (Index i = 0; i < store.local_count(); ++i) {
    for (int a = 0; a < dim; ++a) out << fmt::format("{},", x[i][a]);
    out << to_string(kind[i]) << ',' << body[i];
    if (has_spacing) out << fmt::format(",{}", store.template get<field::Spacing>()[i]);
    out << '\n';
  }
  if (!out) throw Error(fmt::format("{}: write failed", path));
}

template ParticleBatch<2> read_particle_csv<2>(const std::string&, Real, std::optional<Kind>);
template ParticleBatch<3> read_particle_csv<3>(const std::string&, Real, std::optional<Kind>);
template void write_particle_csv<2>(const std::string&, const ParticleStore<2>&);
template void write_particle_csv<3>(const std::string&, const ParticleStore<3>&);

}  // namespace ryushi::geometry
