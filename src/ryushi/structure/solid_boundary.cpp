#include "ryushi/structure/solid_boundary.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <functional>
#include <optional>
#include <span>

#include "ryushi/core/error.hpp"
#include "ryushi/geometry/region.hpp"
#include "ryushi/structure/exact_solutions.hpp"
#include "ryushi/structure/traction_load.hpp"

namespace ryushi::structure {

std::vector<io::TypeSchema> solid_boundary_schemas() {
  using V = io::KeySchema::Value;
  namespace dims = io::dims;
  // `keys` followed by the keys of an exact-solution function (`function` and its parameters),
  // shared by prescribed displacements and tractions.
  auto with_function_keys = [](std::vector<io::KeySchema> keys) {
    const std::vector<io::KeySchema> function_keys = {
        {"function", V::string, dims::none, false, {"constant", "timoshenko", "kirsch", "hydrostatic"}, "constant"},
        {"load", V::number, io::force_per_length, false, {}, ""},
        {"length", V::number, dims::length, false, {}, ""},
        {"depth", V::number, dims::length, false, {}, ""},
        {"stress", V::number, dims::pressure, false, {}, ""},
        {"radius", V::number, dims::length, false, {}, ""},
        {"density", V::number, dims::density, false, {}, ""},
        {"level", V::number, dims::length, false, {}, ""},
        // The load history (load_history.hpp): the values above times f(t).
        {"history", V::string, dims::none, false, {"constant", "ramp", "table"}, "constant"},
        {"ramp_time", V::number, dims::time, false, {}, ""},
        {"file", V::string, dims::none, false, {}, ""}};
    keys.insert(keys.end(), function_keys.begin(), function_keys.end());
    return keys;
  };
  return {
      // Prescribed displacement (constant or an exact solution) on the region.
      {"displacement",
       with_function_keys({{"value", V::vector, dims::length, false, {}, ""},
                           {"components", V::string, dims::none, false, {"all", "x", "y", "z", "xy", "xz", "yz"}, "all"}})},
      // Traction (force per area) on a face: a flat one with outward `normal`, or a curved one
      // whose normal points to or away from `center` (`normal_from`, `axis` for a cylinder in
      // 3D); `pressure` adds t = -p n.
      {"traction",
       with_function_keys({{"normal", V::vector, dims::none, false, {}, ""},
                           {"normal_from", V::string, dims::none, false, {"radial_inward", "radial_outward"}, ""},
                           {"center", V::vector, dims::length, false, {}, ""},
                           {"axis", V::vector, dims::none, false, {}, ""},
                           {"pressure", V::number, dims::pressure, false, {}, ""},
                           {"value", V::vector, dims::pressure, false, {}, ""}})},
      // A plane of mirror symmetry through the region's particles, normal to a coordinate axis
      // (`normal`: outward from the body, across the cut; symmetry_planes.hpp).
      {"symmetry", {{"normal", V::vector, dims::none, true, {}, ""}}},
  };
}

namespace {

std::string where(const io::BoundarySpec& b, const std::string& key) {
  return fmt::format("{}:{}: key 'boundary.{}.{}'", b.source.file, b.source.line, b.name, key);
}

Real number(const io::BoundarySpec& b, const std::string& key) {
  const auto it = b.values.find(key);
  if (it == b.values.end())
    throw InputError(fmt::format("{}: missing (required by function '{}')", where(b, key), b.options.at("function")));
  return it->second.at(0);
}

std::string option(const io::BoundarySpec& b, const std::string& key, const std::string& fallback) {
  const auto it = b.options.find(key);
  return it == b.options.end() || it->second.empty() ? fallback : it->second;
}

template <int dim>
Vec<dim> vector(const io::BoundarySpec& b, const std::string& key) {
  Vec<dim> v = Vec<dim>::Zero();
  if (const auto it = b.values.find(key); it != b.values.end())
    for (int a = 0; a < dim; ++a) v[a] = it->second.at(static_cast<std::size_t>(a));
  return v;
}

/// The exact stress and displacement fields of `function` (2D), nullopt for "constant".
struct ExactField {
  std::function<Vec<2>(const Vec<2>&)> displacement;
  std::function<PlaneStress(const Vec<2>&)> stress;
};

std::optional<ExactField> exact_field(const io::BoundarySpec& b, const ElasticConstants& c, int dim) {
  const std::string f = option(b, "function", "constant");
  for (const char* k : {"density", "level"})
    if (b.values.count(k) && f != "hydrostatic") throw InputError(fmt::format("{}: a key of function 'hydrostatic'", where(b, k)));
  if (f == "constant") return std::nullopt;
  if (f == "hydrostatic") {
    if (b.type != "traction") throw InputError(fmt::format("{}: 'hydrostatic' is a traction", where(b, "function")));
    for (const char* k : {"load", "length", "depth", "stress", "radius"})
      if (b.values.count(k)) throw InputError(fmt::format("{}: not a key of function 'hydrostatic'", where(b, k)));
    return std::nullopt;  // a pressure, not an elasticity solution: add_traction reads it
  }
  for (const char* k : {"value"})
    if (b.values.count(k)) throw InputError(fmt::format("{}: not allowed with function '{}'", where(b, k), f));
  if (dim != 2) throw InputError(fmt::format("{}: function '{}' is a 2D solution", where(b, "function"), f));
  if (f == "timoshenko") {
    for (const char* k : {"stress", "radius"})
      if (b.values.count(k)) throw InputError(fmt::format("{}: a key of function 'kirsch'", where(b, k)));
    const TimoshenkoBeam beam{number(b, "load"), number(b, "length"), number(b, "depth"), c.young,
                              c.poisson, c.plane_strain};
    if (!(beam.length > 0 && beam.depth > 0))
      throw InputError(fmt::format("{}: length and depth must be > 0", where(b, "length")));
    return ExactField{[beam](const Vec<2>& x) { return beam.displacement(x); },
                      [beam](const Vec<2>& x) { return beam.stress(x); }};
  }
  for (const char* k : {"load", "length", "depth"})
    if (b.values.count(k)) throw InputError(fmt::format("{}: a key of function 'timoshenko'", where(b, k)));
  const KirschPlate plate{number(b, "stress"), number(b, "radius"), c.young, c.poisson, c.plane_strain};
  if (!(plate.radius > 0)) throw InputError(fmt::format("{}: must be > 0", where(b, "radius")));
  return ExactField{[plate](const Vec<2>& x) { return plate.displacement(x); },
                    [plate](const Vec<2>& x) { return plate.stress(x); }};
}

std::uint8_t component_mask(const io::BoundarySpec& b, int dim) {
  const std::string c = option(b, "components", "all");
  if (c == "all") return static_cast<std::uint8_t>((1u << dim) - 1);
  std::uint8_t m = 0;
  for (const char ch : c) {
    const int a = ch - 'x';
    if (a < 0 || a >= dim)
      throw InputError(fmt::format("{}: component '{}' does not exist in {}D", where(b, "components"), ch, dim));
    m |= static_cast<std::uint8_t>(1u << a);
  }
  return m;
}

template <int dim>
struct FaceNormal {
  std::function<Vec<dim>(const Vec<dim>&)> at;
  bool flat = false;
};

/// The outward normal of a traction boundary at x: the flat face's `normal`, or radial about
/// `center` (about the line through `center` along `axis` if given); neither given: that of the
/// region's `edge` (a straight edge's normal, or radial about an arc's centre).
template <int dim>
FaceNormal<dim> face_normal(const io::BoundarySpec& b) {
  bool flat = b.values.count("normal") > 0;
  std::string from = option(b, "normal_from", "");
  if (!flat && from.empty() && b.region.edge) {
    const io::EdgeSpec& e = *b.region.edge;
    if (!e.normal.empty()) {
      Vec<dim> nn;
      for (int a = 0; a < dim; ++a) nn[a] = e.normal[static_cast<std::size_t>(a)];
      return {[nn](const Vec<dim>&) { return nn; }, true};
    }
    Vec<dim> center;
    for (int a = 0; a < dim; ++a) center[a] = e.center[static_cast<std::size_t>(a)];
    const Real sign = e.radial;
    return {[=](const Vec<dim>& p) {
              const Vec<dim> r = p - center;
              return r.norm() > 0 ? Vec<dim>(sign * r.normalized()) : Vec<dim>(Vec<dim>::Zero());
            },
            false};
  }
  if (flat == !from.empty())
    throw InputError(fmt::format("{}: give exactly one of 'normal' (a flat face) and 'normal_from' "
                                 "(a curved one), or a region `edge` whose normal it takes",
                                 where(b, flat ? "normal_from" : "normal")));
  if (flat) {
    for (const char* k : {"center", "axis"})
      if (b.values.count(k)) throw InputError(fmt::format("{}: a key of 'normal_from'", where(b, k)));
    const Vec<dim> normal = vector<dim>(b, "normal");
    if (!(normal.norm() > 0)) throw InputError(fmt::format("{}: must not be zero", where(b, "normal")));
    return {[nn = Vec<dim>(normal.normalized())](const Vec<dim>&) { return nn; }, true};
  }
  if (!b.values.count("center")) throw InputError(fmt::format("{}: missing (required by 'normal_from')", where(b, "center")));
  const Vec<dim> center = vector<dim>(b, "center");
  Vec<dim> axis = vector<dim>(b, "axis");
  if (b.values.count("axis") && !(axis.norm() > 0)) throw InputError(fmt::format("{}: must not be zero", where(b, "axis")));
  if (axis.norm() > 0) axis.normalize();
  const Real sign = from == "radial_outward" ? 1 : -1;
  return {[=](const Vec<dim>& p) {
            Vec<dim> r = p - center;
            r -= r.dot(axis) * axis;
            const Real len = r.norm();
            return len > 0 ? Vec<dim>(sign * r / len) : Vec<dim>(Vec<dim>::Zero());
          },
          false};
}

/// Traction boundary b on the solid particles `sel`: pointwise traction and normal, and the
/// particle forces of the springs treatment (flat faces: integrated over the tributary face,
/// traction_load.hpp; curved faces: t(x_i) times the particle's face share l0^(dim-1)).
template <int dim>
void add_traction(const io::BoundarySpec& b, const std::vector<Index>& sel, std::span<const Vec<dim>> x,
                  const std::optional<ExactField>& exact, const Vec<dim>& gravity, Real l0, SolidLoads<dim>& loads) {
  const FaceNormal<dim> face = face_normal<dim>(b);
  const auto& normal_at = face.at;
  const Vec<dim> value = vector<dim>(b, "value");
  const Real pressure = b.values.count("pressure") ? b.values.at("pressure").at(0) : 0;
  TractionField<dim> t = [=](const Vec<dim>& p) { return Vec<dim>(value - pressure * normal_at(p)); };
  if (option(b, "function", "constant") == "hydrostatic") {
    // The pressure of a liquid at rest of `density` whose surface is at height `level` (along
    // -gravity): p = density |g| max(0, level - x . up).
    const Real density = number(b, "density"), level = number(b, "level");
    if (!(density > 0)) throw InputError(fmt::format("{}: must be > 0", where(b, "density")));
    if (!(gravity.norm() > 0))
      throw InputError(fmt::format("{}: function 'hydrostatic' needs simulation.gravity", where(b, "function")));
    const Vec<dim> up = -gravity.normalized();
    const Real g = gravity.norm();
    t = [=](const Vec<dim>& p) {
      const Real depth = std::max<Real>(0, level - p.dot(up));
      return Vec<dim>(value - (pressure + density * g * depth) * normal_at(p));
    };
  }
  if constexpr (dim == 2)
    if (exact)
      t = [=, stress = exact->stress](const Vec<2>& p) {
        const PlaneStress s = stress(p);
        const Vec<2> nn = normal_at(p);
        return Vec<2>(Vec<2>(s[0] * nn.x() + s[2] * nn.y(), s[2] * nn.x() + s[1] * nn.y()) - pressure * nn);
      };
  const Real volume = std::pow(l0, dim);
  std::vector<Vec<dim>> forces;
  if (face.flat) {
    forces = traction_forces<dim>(x, sel, normal_at(x[static_cast<std::size_t>(sel.front())]), l0, t);
  } else {
    for (const Index i : sel) forces.push_back(t(x[static_cast<std::size_t>(i)]) * std::pow(l0, dim - 1));
  }
  for (std::size_t k = 0; k < sel.size(); ++k) {
    const auto i = static_cast<std::size_t>(sel[k]);
    const Vec<dim> nn = normal_at(x[i]);
    if (!(nn.squaredNorm() > 0))
      throw InputError(fmt::format("{}: particle {} lies on the centre (or axis) of 'normal_from'",
                                   where(b, "center"), sel[k]));
    loads.traction_force[i] += forces[k] / volume;
    loads.traction_normal[i] += nn;
    loads.traction[i] += t(x[i]);
  }
}

/// The plane of a "symmetry" boundary, through the particles its region selects, with u_axis = 0
/// prescribed on them. Checks that the normal is a coordinate axis, that the selected particles
/// lie on one plane, that no solid particle lies beyond it and that every solid particle on it
/// is selected.
template <int dim>
SymmetryPlane symmetry_plane(const io::BoundarySpec& b, const std::vector<Index>& sel, std::span<const Vec<dim>> x,
                             const std::vector<const ElasticConstants*>& material, Real l0, SolidLoads<dim>& loads) {
  const Vec<dim> normal = vector<dim>(b, "normal");
  int axis = -1, nonzero = 0;
  for (int a = 0; a < dim; ++a)
    if (normal[a] != 0) {
      axis = a;
      ++nonzero;
    }
  if (nonzero != 1)
    throw InputError(fmt::format("{}: a symmetry plane must be normal to a coordinate axis (got [{}])",
                                 where(b, "normal"), fmt::join(normal.data(), normal.data() + dim, ", ")));
  const Real tol = 1e-6 * l0, side = normal[axis] > 0 ? 1 : -1;
  const Real c = x[static_cast<std::size_t>(sel.front())][axis];
  auto at = [&](std::size_t k) { return fmt::format("({})", fmt::join(x[k].data(), x[k].data() + dim, ", ")); };
  const char* name = "xyz";
  for (const Index i : sel)
    if (std::abs(x[static_cast<std::size_t>(i)][axis] - c) > tol)
      throw InputError(fmt::format("{}:{}: boundary '{}' (symmetry): its region selects particles off one plane {} = "
                                   "const: particle {} at {} against {} = {}", b.source.file, b.source.line, b.name,
                                   name[axis], i, at(static_cast<std::size_t>(i)), name[axis], c));
  std::vector<bool> selected(x.size(), false);
  for (const Index i : sel) selected[static_cast<std::size_t>(i)] = true;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!material[k]) continue;
    const Real d = side * (x[k][axis] - c);
    if (d > tol)
      throw InputError(fmt::format("{}:{}: boundary '{}' (symmetry): solid particle {} at {} lies beyond the plane {} = "
                                   "{} (the normal must point out of the body, across the cut)", b.source.file,
                                   b.source.line, b.name, k, at(k), name[axis], c));
    if (std::abs(d) <= tol && !selected[k])
      throw InputError(fmt::format("{}:{}: boundary '{}' (symmetry): solid particle {} at {} lies on the plane {} = {} "
                                   "but the region does not select it", b.source.file, b.source.line, b.name, k,
                                   at(k), name[axis], c));
  }
  for (const Index i : sel) {
    loads.fixed[static_cast<std::size_t>(i)] |= static_cast<std::uint8_t>(1u << axis);
    loads.fixed_value[static_cast<std::size_t>(i)][axis] = 0;
  }
  return {axis, c};
}

}  // namespace

template <int dim>
SolidLoads<dim> build_solid_loads(const io::CaseSpec& spec, const ParticleStore<dim>& particles,
                                  const std::vector<const ElasticConstants*>& material,
                                  const std::vector<Real>& density, Real l0) {
  const Index n = particles.local_count();
  const auto& x = particles.template get<field::Position>();
  SolidLoads<dim> loads;
  loads.fixed.assign(static_cast<std::size_t>(n), 0);
  loads.fixed_value.assign(static_cast<std::size_t>(n), Vec<dim>::Zero());
  loads.body_force.assign(static_cast<std::size_t>(n), Vec<dim>::Zero());
  loads.traction_force.assign(static_cast<std::size_t>(n), Vec<dim>::Zero());
  loads.traction_normal.assign(static_cast<std::size_t>(n), Vec<dim>::Zero());
  loads.traction.assign(static_cast<std::size_t>(n), Vec<dim>::Zero());
  Vec<dim> g = Vec<dim>::Zero();
  for (int a = 0; a < dim && a < static_cast<int>(spec.simulation.gravity.size()); ++a)
    g[a] = spec.simulation.gravity[static_cast<std::size_t>(a)];
  for (Index i = 0; i < n; ++i)
    if (material[static_cast<std::size_t>(i)]) loads.body_force[static_cast<std::size_t>(i)] = density[static_cast<std::size_t>(i)] * g;

  const auto ids = geometry::body_ids(spec);
  for (const auto& b : spec.boundaries) {
    if (b.type != "displacement" && b.type != "traction" && b.type != "symmetry") continue;
    const geometry::Region<dim> region(b.region, ids, 1e-9 * l0);
    std::vector<Index> sel;
    for (const Index i : region.select(particles))
      if (material[static_cast<std::size_t>(i)]) sel.push_back(i);
    if (sel.empty())
      throw InputError(fmt::format("{}:{}: boundary '{}': its region selects no solid particle",
                                   b.source.file, b.source.line, b.name));
    loads.selected[b.name] = static_cast<Index>(sel.size());
    if (b.type == "symmetry") {
      const SymmetryPlane plane = symmetry_plane<dim>(b, sel, std::span<const Vec<dim>>(x.data(), x.size()), material,
                                                      l0, loads);
      for (std::size_t k = 0; k < loads.symmetry.size(); ++k)
        if (loads.symmetry[k].axis == plane.axis)
          throw InputError(fmt::format("{}:{}: boundary '{}' (symmetry): a second symmetry plane normal to the same "
                                       "axis as boundary '{}' (a body between two parallel mirrors is not supported)",
                                       b.source.file, b.source.line, b.name, loads.symmetry_names[k]));
      loads.symmetry.push_back(plane);
      loads.symmetry_names.push_back(b.name);
      continue;
    }
    const ElasticConstants& c = *material[static_cast<std::size_t>(sel.front())];
    const auto exact = exact_field(b, c, dim);
    if (b.type == "displacement") {
      if (b.values.count("normal")) throw InputError(fmt::format("{}: a key of type 'traction'", where(b, "normal")));
      const std::uint8_t mask = component_mask(b, dim);
      const Vec<dim> value = vector<dim>(b, "value");
      for (const Index i : sel) {
        const auto k = static_cast<std::size_t>(i);
        Vec<dim> u = value;
        if constexpr (dim == 2)
          if (exact) u = exact->displacement(x[k]);
        for (int a = 0; a < dim; ++a)
          if (mask & (1u << a)) loads.fixed_value[k][a] = u[a];
        loads.fixed[k] |= mask;
      }
    } else {
      if (b.options.count("components") && option(b, "components", "all") != "all")
        throw InputError(fmt::format("{}: a key of type 'displacement'", where(b, "components")));
      add_traction<dim>(b, sel, std::span<const Vec<dim>>(x.data(), static_cast<std::size_t>(n)), exact, g, l0, loads);
    }
  }
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Real norm = loads.traction_normal[k].norm();
    if (norm > 0) {
      loads.traction_normal[k] /= norm;
      loads.traction[k] /= norm;
    }
  }
  return loads;
}

template SolidLoads<2> build_solid_loads<2>(const io::CaseSpec&, const ParticleStore<2>&,
                                            const std::vector<const ElasticConstants*>&,
                                            const std::vector<Real>&, Real);
template SolidLoads<3> build_solid_loads<3>(const io::CaseSpec&, const ParticleStore<3>&,
                                            const std::vector<const ElasticConstants*>&,
                                            const std::vector<Real>&, Real);

}  // namespace ryushi::structure
