#include "ryushi/case/checkpoint.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "ryushi/core/error.hpp"
#include "ryushi/io/atomic_file.hpp"
#include "ryushi/io/binary_record.hpp"

namespace ryushi::cases {
namespace {

constexpr std::string_view magic = "ryushi-checkpoint\n";

void put_states(io::BinaryWriter& w, const std::vector<std::pair<std::string, scheme::SchemeState>>& states) {
  w.put<std::uint64_t>(states.size());
  for (const auto& [name, state] : states) {
    w.put_string(name);
    w.put<std::uint64_t>(state.size());
    for (const auto& [key, values] : state) {
      w.put_string(key);
      w.put_doubles(values);
    }
  }
}

/// A count of items that each take at least `bytes` bytes: no more than what is left can hold.
std::size_t get_count(io::BinaryReader& r, std::size_t bytes) {
  const auto n = r.get<std::uint64_t>();
  if (n > r.left() / bytes) r.fail("truncated or corrupt (a count of " + std::to_string(n) + ")");
  return static_cast<std::size_t>(n);
}

std::vector<std::pair<std::string, scheme::SchemeState>> get_states(io::BinaryReader& r) {
  std::vector<std::pair<std::string, scheme::SchemeState>> states(get_count(r, 16));
  for (auto& [name, state] : states) {
    name = r.get_string();
    const std::size_t entries = get_count(r, 16);
    for (std::size_t e = 0; e < entries; ++e) {
      std::string key = r.get_string();
      state[key] = r.get_doubles();
    }
  }
  return states;
}

}  // namespace

std::string case_fingerprint(const io::CaseSpec& spec, long initial_particles) {
  const auto& s = spec.simulation;
  std::string solvers, bodies;
  for (const auto& n : s.solvers) solvers += (solvers.empty() ? "" : ", ") + n;
  for (const auto& b : spec.bodies) bodies += fmt::format("{}{} ({})", bodies.empty() ? "" : ", ", b.name, to_string(b.kind));
  return fmt::format("{}D; solvers {}{}; particle_spacing {}; bodies {}; {} particles at the start", s.dimension,
                     solvers, spec.coupling.empty() ? "" : "; coupling " + spec.coupling, s.particle_spacing, bodies,
                     initial_particles);
}

void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& c) {
  io::BinaryWriter w;
  w.put<std::uint32_t>(checkpoint_format_version);
  w.put_string(c.version);
  w.put_string(c.fingerprint);
  w.put<double>(c.time);
  w.put<std::int64_t>(c.step);
  w.put<std::int64_t>(c.snapshot);
  const RunLoop& l = c.loop;
  for (const double v : {l.next_output, l.next_probe, l.next_checkpoint, l.speed_limit, l.first_limit}) w.put<double>(v);
  w.put<std::uint8_t>(l.written);
  w.put<std::uint8_t>(l.probed);
  w.put<std::uint64_t>(c.pvd.size());
  for (const auto& e : c.pvd) {
    w.put<double>(e.time);
    w.put_string(e.file);
  }
  w.put<std::uint64_t>(c.probes.size());
  for (const auto& p : c.probes) {
    w.put_string(p.name);
    w.put<std::uint64_t>(p.rows);
    w.put<std::uint64_t>(p.bytes);
  }
  w.put<std::int64_t>(c.local_count);
  w.put<std::int64_t>(c.next_id);
  w.put<std::uint64_t>(c.fields.size());
  for (const auto& f : c.fields) {
    w.put_string(f.label);
    w.put<std::uint8_t>(static_cast<std::uint8_t>(f.type));
    w.put<std::int32_t>(f.components);
    w.put_bytes(f.bytes.data(), f.bytes.size());
  }
  put_states(w, c.schemes);
  put_states(w, c.couplings);
  const std::string& body = w.bytes();
  const std::uint64_t sum = io::fnv1a(body);
  io::write_file_atomically(path, [&](std::ostream& out) {
    out.write(magic.data(), static_cast<std::streamsize>(magic.size()));
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
  });
}

RunCheckpoint read_checkpoint(const std::filesystem::path& path, const std::string& fingerprint) {
  const std::string what = fmt::format("checkpoint '{}'", path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + ": cannot be read (no checkpoint there: output.checkpoint_interval writes one)");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  if (all.size() < magic.size() + 8 || all.compare(0, magic.size(), magic) != 0)
    throw InputError(what + ": not a ryushi checkpoint");
  const std::string_view body(all.data() + magic.size(), all.size() - magic.size() - 8);
  std::uint64_t sum = 0;
  std::memcpy(&sum, all.data() + all.size() - 8, 8);
  io::BinaryReader r(body, what);
  const auto format = r.get<std::uint32_t>();
  if (format != checkpoint_format_version)
    r.fail(fmt::format("format version {}, this ryushi reads version {} only", format, checkpoint_format_version));
  if (sum != io::fnv1a(body)) r.fail("truncated or corrupt (its checksum does not match)");
  RunCheckpoint c;
  c.version = r.get_string();
  c.fingerprint = r.get_string();
  if (c.fingerprint != fingerprint)
    r.fail(fmt::format("written for another case: {}; this case: {}", c.fingerprint, fingerprint));
  c.time = r.get<double>();
  c.step = r.get<std::int64_t>();
  c.snapshot = r.get<std::int64_t>();
  RunLoop& l = c.loop;
  for (double* v : {&l.next_output, &l.next_probe, &l.next_checkpoint, &l.speed_limit, &l.first_limit}) *v = r.get<double>();
  l.written = r.get<std::uint8_t>() != 0;
  l.probed = r.get<std::uint8_t>() != 0;
  c.pvd.resize(get_count(r, 16));
  for (auto& e : c.pvd) {
    e.time = r.get<double>();
    e.file = r.get_string();
  }
  c.probes.resize(get_count(r, 24));
  for (auto& p : c.probes) {
    p.name = r.get_string();
    p.rows = r.get<std::uint64_t>();
    p.bytes = r.get<std::uint64_t>();
  }
  c.local_count = r.get<std::int64_t>();
  c.next_id = r.get<std::int64_t>();
  if (c.local_count < 0) r.fail("truncated or corrupt (a negative particle count)");
  c.fields.resize(get_count(r, 21));
  for (auto& f : c.fields) {
    f.label = r.get_string();
    const auto type = r.get<std::uint8_t>();
    if (type > static_cast<std::uint8_t>(ScalarType::uint8)) r.fail("truncated or corrupt (a field of unknown type)");
    f.type = static_cast<ScalarType>(type);
    f.components = r.get<std::int32_t>();
    f.bytes = r.get_bytes();
  }
  c.schemes = get_states(r);
  c.couplings = get_states(r);
  if (r.left() != 0) r.fail("truncated or corrupt (bytes after the end)");
  return c;
}

}  // namespace ryushi::cases
