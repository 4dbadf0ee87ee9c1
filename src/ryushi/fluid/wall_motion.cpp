#include "ryushi/fluid/wall_motion.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"

namespace ryushi::fluid {

io::TypeSchema motion_boundary_schema() {
  using V = io::KeySchema::Value;
  namespace dims = io::dims;
  // The wall and dummy particles of the region move rigidly by d(t) along `direction`.
  return {"motion",
          {{"law", V::string, dims::none, true, {"harmonic", "wave_maker", "table"}, ""},
           {"direction", V::vector, dims::none, true, {}, ""},
           {"amplitude", V::number, dims::length, false, {}, ""},
           {"period", V::number, dims::time, false, {}, ""},
           {"frequency", V::number, io::per_time, false, {}, ""},
           {"angular_frequency", V::number, io::per_time, false, {}, ""},
           {"file", V::string, dims::none, false, {}, ""}}};
}
namespace {

std::string where(const io::BoundarySpec& b, const std::string& key) {
  return fmt::format("{}:{}: key 'boundary.{}.{}'", b.source.file, b.source.line, b.name, key);
}

bool has(const io::BoundarySpec& b, const std::string& key) { return b.values.count(key) > 0; }

Real positive(const io::BoundarySpec& b, const std::string& key, const std::string& law) {
  if (!has(b, key)) throw InputError(fmt::format("{}: missing (required by law '{}')", where(b, key), law));
  const Real v = b.values.at(key).at(0);
  if (!(v > 0 && std::isfinite(v)))
    throw InputError(fmt::format("{}: must be > 0 (got {}){}", where(b, key), v,
                                 key == "amplitude" ? "; reverse 'direction' for the opposite sense" : ""));
  return v;
}

/// omega of a periodic law from exactly one of period, frequency, angular_frequency.
Real angular_frequency(const io::BoundarySpec& b, const std::string& law) {
  const char* keys[] = {"period", "frequency", "angular_frequency"};
  std::vector<std::string> given;
  for (const char* k : keys)
    if (has(b, k)) given.emplace_back(k);
  if (given.empty())
    throw InputError(fmt::format("{}: missing: law '{}' needs one of 'period' (s), 'frequency' (Hz) or "
                                 "'angular_frequency' (rad/s)", where(b, "period"), law));
  if (given.size() > 1)
    throw InputError(fmt::format("{}: give only one of 'period', 'frequency', 'angular_frequency' (got '{}' and '{}')",
                                 where(b, given[1]), given[0], given[1]));
  const Real v = positive(b, given[0], law);
  if (given[0] == "period") return 2 * std::numbers::pi / v;
  if (given[0] == "frequency") return 2 * std::numbers::pi * v;
  return v;
}

MotionLaw motion_law(const io::BoundarySpec& b, Real end_time) {
  const std::string law = b.options.at("law");
  const auto file = b.options.find("file");
  const bool has_file = file != b.options.end() && !file->second.empty();
  if (law == "table") {
    for (const char* k : {"amplitude", "period", "frequency", "angular_frequency"})
      if (has(b, k)) throw InputError(fmt::format("{}: not used by law 'table' (the table gives d(t))", where(b, k)));
    if (!has_file) throw InputError(fmt::format("{}: missing (required by law 'table')", where(b, "file")));
    MotionLaw m = read_motion_table(file->second);
    const Real eps = 1e-12 * std::max<Real>(1, end_time);
    if (m.first_time() > eps || m.last_time() < end_time - eps)
      throw InputError(fmt::format("{}: table '{}' covers [{}, {}] s but the run needs [0, {}] s "
                                   "(simulation.end_time); outside its rows a table is an error, not held",
                                   where(b, "file"), file->second, m.first_time(), m.last_time(), end_time));
    return m;
  }
  if (has_file) throw InputError(fmt::format("{}: only law 'table' reads a file (law is '{}')", where(b, "file"), law));
  const Real amplitude = positive(b, "amplitude", law);
  const Real omega = angular_frequency(b, law);
  return law == "harmonic" ? MotionLaw::harmonic(amplitude, omega) : MotionLaw::wave_maker(amplitude, omega);
}

}  // namespace

template <int dim>
std::vector<WallMotion<dim>> wall_motions(const io::CaseSpec& spec) {
  std::vector<WallMotion<dim>> motions;
  const auto ids = geometry::body_ids(spec);
  const Real tol = 1e-9 * spec.simulation.particle_spacing;
  for (const auto& b : spec.boundaries) {
    if (b.type != "motion") continue;
    const auto& d = b.values.at("direction");
    Vec<dim> e = Vec<dim>::Zero();
    for (int a = 0; a < dim && a < static_cast<int>(d.size()); ++a) e[a] = d[static_cast<std::size_t>(a)];
    const Real norm = e.norm();
    if (!(norm > 0 && std::isfinite(norm)))
      throw InputError(fmt::format("{}: must be a non-zero vector (the direction of the motion)", where(b, "direction")));
    motions.push_back(WallMotion<dim>{b.name, geometry::Region<dim>(b.region, ids, tol), e / norm,
                                      motion_law(b, spec.simulation.end_time), b.source});
  }
  return motions;
}

template <int dim>
void attach_wall_motions(ParticleStore<dim>& particles, const std::vector<WallMotion<dim>>& motions, Real time) {
  if (motions.empty()) return;
  auto& index = particles.template add<field::WallMotionIndex>();
  auto& reference = particles.template add<field::WallReferencePosition>();
  const auto& kind = particles.template get<field::ParticleKind>();
  const auto& x = particles.template get<field::Position>();
  const auto& id = particles.template get<field::Id>();
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const auto& motion = motions[m];
    const auto selected = motion.region.select(particles);
    if (selected.empty())
      throw InputError(fmt::format("{}: boundary '{}' (motion) selects no particle", motion.source.where(), motion.name));
    for (const Index i : selected) {
      const auto k = static_cast<std::size_t>(i);
      if (kind[k] != Kind::wall && kind[k] != Kind::dummy)
        throw InputError(fmt::format("{}: boundary '{}' (motion) selects a {} particle (id {}): a motion moves wall "
                                     "and dummy particles only; restrict its region (e.g. bodies = [the tank])",
                                     motion.source.where(), motion.name, to_string(kind[k]), id[k]));
      if (index[k] != 0)
        throw InputError(fmt::format("{}: boundary '{}' (motion) selects particle {} (id {}) of motion '{}' too: a "
                                     "particle moves by one motion", motion.source.where(), motion.name, i, id[k],
                                     motions[static_cast<std::size_t>(index[k] - 1)].name));
      index[k] = static_cast<std::int32_t>(m + 1);
      reference[k] = x[k];
    }
  }
  move_walls(particles, motions, time);
}

template <int dim>
void move_walls(ParticleStore<dim>& particles, const std::vector<WallMotion<dim>>& motions, Real time) {
  if (motions.empty()) return;
  std::vector<Vec<dim>> shift, velocity;
  for (const auto& m : motions) {
    shift.push_back(m.law.displacement(time) * m.direction);
    velocity.push_back(m.law.velocity(time) * m.direction);
  }
  const auto& index = particles.template get<field::WallMotionIndex>();
  const auto& reference = particles.template get<field::WallReferencePosition>();
  auto& x = particles.template get<field::Position>();
  auto& u = particles.template add<field::Velocity>();
  parallel_for(particles.local_count(), [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    if (index[k] == 0) return;
    const auto m = static_cast<std::size_t>(index[k] - 1);
    x[k] = reference[k] + shift[m];
    u[k] = velocity[m];
  });
}

template <int dim>
Real max_wall_speed(const std::vector<WallMotion<dim>>& motions) {
  Real v = 0;
  for (const auto& m : motions) v = std::max(v, m.law.max_speed());
  return v;
}

template std::vector<WallMotion<2>> wall_motions<2>(const io::CaseSpec&);
template std::vector<WallMotion<3>> wall_motions<3>(const io::CaseSpec&);
template void attach_wall_motions<2>(ParticleStore<2>&, const std::vector<WallMotion<2>>&, Real);
template void attach_wall_motions<3>(ParticleStore<3>&, const std::vector<WallMotion<3>>&, Real);
template void move_walls<2>(ParticleStore<2>&, const std::vector<WallMotion<2>>&, Real);
template void move_walls<3>(ParticleStore<3>&, const std::vector<WallMotion<3>>&, Real);
template Real max_wall_speed<2>(const std::vector<WallMotion<2>>&);
template Real max_wall_speed<3>(const std::vector<WallMotion<3>>&);

}  // namespace ryushi::fluid
