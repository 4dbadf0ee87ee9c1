#include "ryushi/geometry/body_generator.hpp"

#include <fmt/format.h>

#include <cmath>

#include "ryushi/core/error.hpp"
#include "ryushi/geometry/box.hpp"
#include "ryushi/geometry/conforming_arrangement.hpp"
#include "ryushi/geometry/lattice.hpp"
#include "ryushi/geometry/line_segment.hpp"
#include "ryushi/geometry/particle_csv.hpp"
#include "ryushi/geometry/shape.hpp"

namespace ryushi::geometry {
namespace {

constexpr Real relative_tolerance = 1e-9;

template <int dim>
void fill_inside(const Shape<dim>& shape, const io::BodySpec& body, Real l0, const Vec<dim>& offset,
                 ParticleBatch<dim>& out) {
  const auto lattice = kernels::packing_lattice<dim>(body.lattice, l0);
  const Real tol = relative_tolerance * l0;
  const BoundingBox<dim> box = shape.bounding_box();
  const bool layered = body.kind == Kind::wall && body.wall_layers + body.dummy_layers > 0;
  const Real wall_depth = body.wall_layers * l0 - tol;
  const Real dummy_depth = (body.wall_layers + body.dummy_layers) * l0 - tol;
  for_each_lattice_point<dim>(box.min, box.max, lattice, offset, [&](const Vec<dim>& x) {
    if (shape.signed_distance(x) > tol) return;
    if (!layered) {
      out.push_back(x, body.kind, l0);
      return;
    }
    const Real depth = -shape.layer_distance(x);
    if (depth < wall_depth)
      out.push_back(x, Kind::wall, l0);
    else if (depth < dummy_depth)
      out.push_back(x, Kind::dummy, l0);
  });
}

template <int dim>
void shell_outside(const Shape<dim>& shape, const io::BodySpec& body, Real l0, const Vec<dim>& offset,
                   ParticleBatch<dim>& out) {
  const Real tol = relative_tolerance * l0;
  const Real wall_d = body.wall_layers * l0 + tol;
  const Real dummy_d = (body.wall_layers + body.dummy_layers) * l0 + tol;
  const auto lattice = kernels::packing_lattice<dim>(body.lattice, l0);
  // Open faces of a box cavity: per axis, whether the min / max side is open.
  std::array<bool, dim> open_min{}, open_max{};
  const auto* cavity = dynamic_cast<const Box<dim>*>(&shape);
  for (const auto& side : body.open_sides) {
    if (!cavity)
      throw InputError(
          fmt::format("open_sides needs a {} shape, not a {}", dim == 2 ? "rectangle" : "box", shape.name()));
    bool known = false;
    for (int a = 0; a < dim; ++a) {
      const std::string axis(1, "xyz"[a]);
      if (side == axis + "min") open_min[static_cast<std::size_t>(a)] = known = true;
      if (side == axis + "max") open_max[static_cast<std::size_t>(a)] = known = true;
    }
    if (!known)
      throw InputError(
          fmt::format("open_sides: unknown side '{}' (expected {})", side,
                      dim == 2 ? "xmin, xmax, ymin, ymax" : "xmin, xmax, ymin, ymax, zmin, zmax"));
  }
  BoundingBox<dim> box = shape.bounding_box();
  box.min.array() -= dummy_d;
  box.max.array() += dummy_d;
  for_each_lattice_point<dim>(box.min, box.max, lattice, offset, [&](const Vec<dim>& x) {
    const Real d = shape.layer_distance(x);
    if (d <= tol || d > dummy_d) return;
    if (cavity) {
      for (int a = 0; a < dim; ++a) {
        const auto s = static_cast<std::size_t>(a);
        if ((open_min[s] && x[a] < cavity->min()[a] - tol) || (open_max[s] && x[a] > cavity->max()[a] + tol))
          return;
      }
    }
    out.push_back(x, d <= wall_d ? Kind::wall : Kind::dummy, l0);
  });
}

template <int dim>
Real place_line(const LineSegment<dim>& line, Kind kind, Real l0, ParticleBatch<dim>& out) {
  const Real length = line.length();
  const auto n = std::max<long>(2, std::lround(length / l0) + 1);
  const Real spacing = length / static_cast<Real>(n - 1);
  for (long i = 0; i < n; ++i) {
    const Real t = static_cast<Real>(i) / static_cast<Real>(n - 1);
    out.push_back(i == n - 1 ? line.end() : Vec<dim>(line.start() + t * (line.end() - line.start())), kind,
                  spacing);
  }
  return spacing;
}

template <int dim>
ParticleBatch<dim> shape_particles(const Shape<dim>& shape, const io::BodySpec& body, Real l0, std::size_t limit) {
  ParticleBatch<dim> out;
  out.limit = limit;
  if (const auto* line = dynamic_cast<const LineSegment<dim>*>(&shape)) {
    if (body.placement != io::Placement::inside) throw InputError("a line cannot have placement 'outside'");
    place_line(*line, body.kind, l0, out);
    return out;
  }
  if (!shape.bounding_box().bounded())
    throw InputError(fmt::format("a {} is unbounded and cannot be the shape of a body", shape.name()));
  Vec<dim> offset = Vec<dim>::Constant(0.5);
  if (!body.lattice_offset.empty()) offset = to_vec<dim>(body.lattice_offset, "lattice_offset");
  if (body.wall_layers < 0 || body.dummy_layers < 0)
    throw InputError("wall_layers and dummy_layers must be >= 0");
  if (!body.open_sides.empty() && body.placement != io::Placement::outside)
    throw InputError("open_sides is only meaningful with placement 'outside'");
  if (body.placement == io::Placement::inside) {
    fill_inside(shape, body, l0, offset, out);
  } else {
    if (body.kind != Kind::wall)
      throw InputError(
          fmt::format("placement 'outside' makes wall and dummy layers; the body kind must be wall, not {}",
                      to_string(body.kind)));
    if (body.wall_layers + body.dummy_layers < 1)
      throw InputError("placement 'outside' needs at least one layer");
    shell_outside(shape, body, l0, offset, out);
  }
  return out;
}

}  // namespace

template <int dim>
ParticleBatch<dim> body_particles(const io::BodySpec& body, Real default_spacing, std::size_t limit) {
  const std::string where = fmt::format("{}: body '{}'", body.source.where(), body.name);
  const auto fail = [&](std::string_view message) {
    throw InputError(fmt::format("{}: {}", where, message));
  };
  const Real l0 = body.spacing > 0 ? body.spacing : default_spacing;
  if (!std::isfinite(l0) || !(l0 > 0)) fail("particle spacing must be > 0");
  if (body.shape && !body.csv_file.empty()) fail("give either a shape or a csv_file, not both");
  if (!body.shape && body.csv_file.empty()) fail("needs a shape or a csv_file");
  ParticleBatch<dim> out;
  if (body.shape) {
    const auto shape = make_shape<dim>(*body.shape, body.source);  // its errors name body.source
    try {
      if (body.arrangement == io::Arrangement::conforming) {
        if constexpr (dim == 2) {
          Vec<2> offset = Vec<2>::Constant(0.5);
          if (!body.lattice_offset.empty()) offset = to_vec<2>(body.lattice_offset, "lattice_offset");
          out = conforming_particles(*body.shape, body.kind, l0, offset, limit);
        } else {
          fail("arrangement 'conforming' is 2D only");
        }
      } else {
        out = shape_particles<dim>(*shape, body, l0, limit);
      }
    } catch (const ParticleLimitError&) {
      throw;
    } catch (const InputError& e) {
      fail(e.what());
    }
  } else {
    try {
      out = read_particle_csv<dim>(body.csv_file, l0, body.kind);
      if (out.size() > limit) throw ParticleLimitError("more than " + std::to_string(limit) + " particles");
    } catch (const ParticleLimitError&) {
      throw;
    } catch (const InputError& e) {
      throw InputError(fmt::format("{} (csv_file of {})", e.what(), where));
    }
  }
  if (out.size() == 0) fail("no particles generated (is the shape smaller than the spacing?)");
  return out;
}

template <int dim>
GenerationReport generate_body(const io::BodySpec& body, int body_id, Real default_spacing,
                               ParticleStore<dim>& store, std::size_t limit) {
  ParticleBatch<dim> batch = body_particles<dim>(body, default_spacing, limit);
  std::optional<Vec<dim>> velocity;
  if (!body.initial_velocity.empty()) {
    try {
      velocity = to_vec<dim>(body.initial_velocity, "initial_velocity");
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: body '{}': {}", body.source.where(), body.name, e.what()));
    }
  }
  GenerationReport report = append_batch(batch, body_id, velocity, store);
  // Lattice shapes: every particle has the body's spacing (a line: its adjusted one). CSV: the default.
  // (Conforming arrangements: their nominal spacing, every particle's is at most that.)
  const bool lattice = body.shape && body.arrangement == io::Arrangement::lattice;
  report.spacing = lattice ? batch.spacings.front() : (body.spacing > 0 ? body.spacing : default_spacing);
  return report;
}

template <int dim>
std::vector<GenerationReport> generate_bodies(const io::CaseSpec& spec, ParticleStore<dim>& store,
                                              std::size_t max_particles) {
  std::vector<GenerationReport> reports;
  for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
    const auto have = static_cast<std::size_t>(store.local_count());
    const std::size_t limit = max_particles > have ? max_particles - have : 0;
    reports.push_back(
        generate_body<dim>(spec.bodies[i], static_cast<int>(i), spec.simulation.particle_spacing, store, limit));
  }
  return reports;
}

template std::vector<GenerationReport> generate_bodies<2>(const io::CaseSpec&, ParticleStore<2>&, std::size_t);
template std::vector<GenerationReport> generate_bodies<3>(const io::CaseSpec&, ParticleStore<3>&, std::size_t);
template GenerationReport generate_body<2>(const io::BodySpec&, int, Real, ParticleStore<2>&, std::size_t);
template GenerationReport generate_body<3>(const io::BodySpec&, int, Real, ParticleStore<3>&, std::size_t);
template ParticleBatch<2> body_particles<2>(const io::BodySpec&, Real, std::size_t);
template ParticleBatch<3> body_particles<3>(const io::BodySpec&, Real, std::size_t);

}  // namespace ryushi::geometry
