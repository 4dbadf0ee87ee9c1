#include "ryushi/io/case_body_reader.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <filesystem>

#include "ryushi/core/error.hpp"
#include "ryushi/io/case_shape_reader.hpp"

namespace ryushi::io {

namespace {

/// A key that must not appear here, with the reason.
void reject(TableReader& t, std::string_view key, const std::string& why) {
  if (t.has(key)) t.fail(key, why);
}

/// Every edge of the polygon is parallel to an axis.
bool axis_aligned(const PolygonShape& p) {
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    const Point& a = p.vertices[i];
    const Point& b = p.vertices[(i + 1) % p.vertices.size()];
    if (a[0] != b[0] && a[1] != b[1]) return false;
  }
  return true;
}

}  // namespace

void check_name(const TableReader& parent, const std::string& name) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  parent.check(ok, name, "a name may contain only letters, digits, '_' and '-'");
}

namespace {

/// The keys of the inelastic models; each is refused in a model it does not belong to.
void read_inelastic_keys(TableReader& t, MaterialSpec& m) {
  const bool yields = m.model == "elastic_plastic" || m.model == "viscoplastic";
  const auto positive = [&](const char* key, Real v, const char* what) {
    t.check(v > 0 && std::isfinite(v), key, fmt::format("must be > 0 (got {}): {}", v, what));
  };
  const auto in_range = [&](const char* key, Real v, Real lo, Real hi, const char* what) {
    t.check(v >= lo && v <= hi, key, fmt::format("must be in [{}, {}] (got {}): {}", lo, hi, v, what));
  };
  if (yields) {
    m.yield_stress = t.required_quantity("yield_stress", dims::pressure);
    positive("yield_stress", m.yield_stress, "the von Mises stress at which the material yields");
    m.hardening = t.optional_quantity("hardening", dims::pressure, 0.0);
    t.check(m.hardening >= 0 && std::isfinite(m.hardening), "hardening",
            fmt::format("must be >= 0 (got {}): 0 is perfect plasticity", m.hardening));
  } else {
    for (const char* k : {"yield_stress", "hardening"})
      reject(t, k, "a key of models 'elastic_plastic' and 'viscoplastic'");
  }
  if (m.model == "viscoplastic") {
    m.viscosity = t.required_quantity("viscosity", dims::dynamic_viscosity);
    positive("viscosity", m.viscosity, "eta = 1/gamma of the viscoplastic flow rule, in Pa s");
  } else {
    reject(t, "viscosity", "a key of model 'viscoplastic' (a fluid takes kinematic_viscosity)");
  }
  const char* creep_keys[] = {"creep_rate", "reference_stress", "creep_exponent", "damage_rate",
                              "damage_stress_exponent", "damage_exponent", "critical_damage"};
  if (m.model != "creep") {
    for (const char* k : creep_keys) reject(t, k, "a key of model 'creep'");
    return;
  }
  m.creep_rate = t.required_quantity("creep_rate", dims::rate);
  positive("creep_rate", m.creep_rate, "the Norton creep rate at reference_stress, in 1/s");
  m.reference_stress = t.required_quantity("reference_stress", dims::pressure);
  positive("reference_stress", m.reference_stress, "the stress at which creep_rate and damage_rate are given");
  m.creep_exponent = t.required_quantity("creep_exponent", dims::none);
  in_range("creep_exponent", m.creep_exponent, 1, 20, "Norton's n");
  m.damage_rate = t.optional_quantity("damage_rate", dims::rate, 0.0);
  t.check(m.damage_rate >= 0 && std::isfinite(m.damage_rate), "damage_rate",
          fmt::format("must be >= 0 (got {}): the damage rate of the undamaged material at reference_stress, "
                      "in 1/s (0: no damage)", m.damage_rate));
  m.damage_stress_exponent = t.optional_quantity("damage_stress_exponent", dims::none, m.creep_exponent);
  in_range("damage_stress_exponent", m.damage_stress_exponent, 0, 20, "chi of Kachanov-Rabotnov's law");
  m.damage_exponent = t.optional_quantity("damage_exponent", dims::none, m.creep_exponent);
  in_range("damage_exponent", m.damage_exponent, 0, 50, "phi of Kachanov-Rabotnov's law");
  m.critical_damage = t.optional_quantity("critical_damage", dims::none, 0.99);
  t.check(m.critical_damage > 0 && m.critical_damage < 1, "critical_damage",
          fmt::format("must be in (0, 1) (got {}): the damage at which a particle ruptures", m.critical_damage));
}

/// A crack of body key `cracks`: 2D `from`, `to`; 3D `corners` (a planar convex polygon).
CrackSpec read_crack(const std::string& name, TableReader& t, int dimension) {
  CrackSpec c;
  c.name = name;
  c.source = t.ref();
  const auto to_vec = [&](const Point& p) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < p.size(); ++a) v[static_cast<Eigen::Index>(a)] = p[a];
    return v;
  };
  if (dimension == 2) {
    reject(t, "corners", "a key of 3D cracks (a planar patch); a 2D crack is the segment from, to");
    c.points = {t.required_vector("from", dims::length, 2), t.required_vector("to", dims::length, 2)};
    t.check((to_vec(c.points[1]) - to_vec(c.points[0])).norm() > 0, "to", "the crack has no length: to = from");
  } else {
    for (const char* k : {"from", "to"}) reject(t, k, "a key of 2D cracks; a 3D crack is a planar patch: corners");
    c.points = t.required_vectors("corners", dims::length, 3);
    t.check(c.points.size() >= 3, "corners", fmt::format("a planar patch needs at least 3 corners (got {})", c.points.size()));
    const Eigen::Vector3d o = to_vec(c.points[0]);
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    Real size = 0;
    for (std::size_t k = 1; k + 1 < c.points.size(); ++k)
      normal += (to_vec(c.points[k]) - o).cross(to_vec(c.points[k + 1]) - o);
    for (const auto& p : c.points) size = std::max(size, (to_vec(p) - o).norm());
    t.check(normal.norm() > 1e-12 * size * size, "corners", "the corners lie on a line: the patch has no area");
    const Eigen::Vector3d n = normal.normalized();
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      t.check(std::abs(n.dot(to_vec(c.points[k]) - o)) <= 1e-9 * size, "corners",
              fmt::format("corner {} is not in the plane of the others: a crack is a planar patch", k + 1));
      const Eigen::Vector3d a = to_vec(c.points[k]), b = to_vec(c.points[(k + 1) % c.points.size()]),
                            e = to_vec(c.points[(k + 2) % c.points.size()]);
      t.check((b - a).cross(e - b).dot(n) > 0, "corners",
              "the corners do not go round a convex polygon in order");
    }
  }
  t.finish();
  return c;
}

}  // namespace

MaterialSpec read_material(const std::string& name, TableReader& t, int dimension) {
  MaterialSpec m;
  m.name = name;
  m.source = t.ref();
  m.model = t.required_choice("model", {"fluid", "elastic", "elastic_plastic", "viscoplastic", "creep"});
  m.density = t.required_quantity("density", dims::density);
  t.check(m.density > 0, "density", fmt::format("must be > 0 (got {})", m.density));
  if (m.model == "fluid") {
    for (const char* k : {"young", "poisson", "plane"}) reject(t, k, "a key of the solid models, not of model 'fluid'");
    read_inelastic_keys(t, m);
    m.kinematic_viscosity = t.optional_quantity("kinematic_viscosity", dims::kinematic_viscosity, 0);
    t.check(m.kinematic_viscosity >= 0, "kinematic_viscosity",
            fmt::format("must be >= 0 (got {})", m.kinematic_viscosity));
  } else {
    reject(t, "kinematic_viscosity", "a key of model 'fluid', not of model 'elastic'");
    m.young = t.required_quantity("young", dims::pressure);
    t.check(m.young > 0, "young", fmt::format("must be > 0 (got {})", m.young));
    m.poisson = t.required_quantity("poisson", dims::none);
    t.check(m.poisson >= 0 && m.poisson < 0.5, "poisson",
            fmt::format("must be in [0, 0.5) (got {})", m.poisson));
    if (dimension == 3) reject(t, "plane", "only for 2D cases (plane stress or plane strain)");
    m.plane = t.optional_choice("plane", {"stress", "strain"}, "stress");
    read_inelastic_keys(t, m);
  }
  t.finish();
  return m;
}

BodySpec read_body(const std::string& name, TableReader& t, const CaseSpec& spec,
                   const std::string& base_dir) {
  const int d = spec.simulation.dimension;
  BodySpec b;
  b.name = name;
  b.source = t.ref();
  if (t.has("kind") && t.node("kind")->value<std::string>() == "dummy")
    t.fail("kind", "a 'dummy' body makes no sense on its own: wall bodies get dummy layers "
                   "(dummy_layers) behind their wall layers");
  b.kind = *kind_from_string(t.required_choice("kind", {"fluid", "wall", "solid", "thin_wall"}));
  const bool wall = b.kind == Kind::wall;

  // Material: none for walls; fluid -> model fluid, solid / thin_wall -> model elastic.
  if (wall) {
    reject(t, "material", "wall bodies take no material");
  } else {
    b.material = t.required<std::string>("material");
    const MaterialSpec* m = spec.find_material(b.material);
    if (!m) {
      std::vector<std::string> names;
      for (const auto& mat : spec.materials) names.push_back(mat.name);
      const std::string near = closest_match(b.material, names);
      t.fail("material", fmt::format("no material '{}' (materials: {}){}", b.material,
                                     names.empty() ? "none" : join(names),
                                     near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
    }
    const std::string wanted = b.kind == Kind::fluid ? "fluid" : "elastic";
    const bool fits = m->model == wanted || (b.kind == Kind::solid && m->inelastic());
    t.check(fits, "material",
            fmt::format("material '{}' has model '{}', but a {} body needs model '{}'{}", m->name, m->model,
                        to_string(b.kind), wanted, b.kind == Kind::solid ? " (or 'elastic_plastic', 'viscoplastic', 'creep')" : ""));
  }

  // Geometry: exactly one of shape and csv_file.
  const bool has_shape = t.has("shape"), has_csv = t.has("csv_file");
  if (has_shape && has_csv) t.fail("csv_file", "give either shape or csv_file, not both");
  if (!has_shape && !has_csv)
    t.fail("shape", "missing: a body needs a shape (table with type = ...) or a csv_file");
  if (has_shape) {
    TableReader s = t.required_table("shape");
    b.shape = read_shape(s, d);
    const std::string type = shape_type(*b.shape, d);
    if (type == "line")
      s.check(b.kind == Kind::thin_wall || wall, "type",
              fmt::format("a line makes a row of particles: only for thin_wall or wall bodies, "
                          "not {}", to_string(b.kind)));
    else if (b.kind == Kind::thin_wall && d == 2)
      s.check(false, "type", fmt::format("a 2D thin_wall body is a row of particles: "
                                         "type must be 'line' (got '{}')", type));
  } else {
    b.csv_file = t.required<std::string>("csv_file");
    t.check(!b.csv_file.empty(), "csv_file", "must not be empty");
    std::filesystem::path p(b.csv_file);
    if (p.is_relative() && !base_dir.empty()) b.csv_file = (std::filesystem::path(base_dir) / p).lexically_normal().string();
  }

  b.spacing = t.optional_quantity("spacing", dims::length, spec.simulation.particle_spacing);
  t.check(b.spacing > 0, "spacing", fmt::format("must be > 0 (got {})", b.spacing));
  b.lattice_offset = t.optional_vector("lattice_offset", dims::none, d, Point(d, 0.5));
  for (Real o : b.lattice_offset)
    t.check(o >= 0 && o < 1, "lattice_offset",
            fmt::format("components are fractions of spacing in [0, 1) (got {})", o));
  b.lattice_given = t.has("lattice");
  if (b.lattice_given) {
    t.check(!b.shape.has_value() || !std::holds_alternative<LineShape>(*b.shape), "lattice",
            "not for a line (a line sets its own positions); for a csv_file it names the packing its particles "
            "lie on (n0 and lambda0 come from it)");
    b.lattice = t.optional_choice("lattice", {"square", "hexagonal"}, "square") == "hexagonal"
                    ? kernels::Packing::hexagonal
                    : kernels::Packing::square;
  }

  // Arrangement: a solid whose shape has curved or slanted edges is conforming by default and
  // cannot be a lattice (its staircase surface has no normals the solver could use).
  const bool curved = b.shape && (std::holds_alternative<BallShape>(*b.shape) ||
                                  std::holds_alternative<AnnulusShape>(*b.shape) ||
                                  (std::holds_alternative<PolygonShape>(*b.shape) &&
                                   !axis_aligned(std::get<PolygonShape>(*b.shape))));
  const bool conforming_default = b.kind == Kind::solid && curved && d == 2;
  const std::string arrangement =
      t.optional_choice("arrangement", {"lattice", "conforming"}, conforming_default ? "conforming" : "lattice");
  b.arrangement = arrangement == "conforming" ? Arrangement::conforming : Arrangement::lattice;
  if (b.arrangement == Arrangement::conforming) {
    const bool shaped = b.shape && (std::holds_alternative<BoxShape>(*b.shape) ||
                                    std::holds_alternative<PolygonShape>(*b.shape) ||
                                    std::holds_alternative<BallShape>(*b.shape) ||
                                    std::holds_alternative<AnnulusShape>(*b.shape));
    t.check(d == 2 && shaped, "arrangement",
            "'conforming' is for 2D rectangle, polygon, circle and annulus shapes");
    t.check(b.kind == Kind::solid || b.kind == Kind::fluid, "arrangement",
            fmt::format("'conforming' is for solid and fluid bodies, not {}", to_string(b.kind)));
  } else if (b.kind == Kind::solid && curved && t.has("arrangement")) {
    t.fail("arrangement",
           fmt::format("a solid {} on the lattice has a staircase for a surface, whose steps the solver takes for "
                       "faces (a deflection several times too large); use arrangement = 'conforming' (the default)",
                       shape_type(*b.shape, d)));
  }

  const std::string placement = t.optional_choice("placement", {"inside", "outside"}, "inside");
  b.placement = placement == "outside" ? Placement::outside : Placement::inside;
  t.check(b.placement == Placement::inside || b.arrangement == Arrangement::lattice, "placement",
          "a conforming arrangement fills its shape: placement must be 'inside'");
  if (b.placement == Placement::outside) {
    t.check(wall, "placement", fmt::format("'outside' (a tank around the shape) is only for wall "
                                           "bodies, not {}", to_string(b.kind)));
    t.check(b.shape.has_value(), "placement", "'outside' needs a shape, not a csv_file");
    t.check(!std::holds_alternative<LineShape>(*b.shape), "placement",
            "a line has no outside: use placement = 'inside'");
  }

  if (wall) {
    b.wall_layers = t.optional<int>("wall_layers", 2);
    b.dummy_layers = t.optional<int>("dummy_layers", 2);
    // At most 16 each: the deepest neighbour of a wall particle is re <= 8 l0 away (mps.re_*).
    t.check(b.wall_layers >= 0 && b.wall_layers <= 16, "wall_layers",
            fmt::format("must be in [0, 16] (got {}): more layers than the largest radius, 8 l0, reaches", b.wall_layers));
    t.check(b.dummy_layers >= 0 && b.dummy_layers <= 16, "dummy_layers",
            fmt::format("must be in [0, 16] (got {}): more layers than the largest radius, 8 l0, reaches", b.dummy_layers));
    t.check(b.wall_layers + b.dummy_layers >= 1, "wall_layers",
            "wall_layers + dummy_layers must be at least 1");
  } else {
    for (const char* k : {"wall_layers", "dummy_layers"})
      reject(t, k, fmt::format("only for wall bodies, not {}", to_string(b.kind)));
  }

  if (t.has("open_sides")) {
    const bool box = b.shape && std::holds_alternative<BoxShape>(*b.shape);
    t.check(wall && b.placement == Placement::outside && box, "open_sides",
            fmt::format("only for wall bodies with placement = 'outside' around a {}",
                        d == 2 ? "rectangle" : "box"));
    std::vector<std::string> sides = {"xmin", "xmax", "ymin", "ymax"};
    if (d == 3) sides.insert(sides.end(), {"zmin", "zmax"});
    b.open_sides = t.required<std::vector<std::string>>("open_sides");
    for (std::size_t i = 0; i < b.open_sides.size(); ++i) {
      const auto& s = b.open_sides[i];
      t.check(std::find(sides.begin(), sides.end(), s) != sides.end(), "open_sides",
              fmt::format("'{}' is not a side (expected any of {})", s, join(sides)));
      t.check(std::find(b.open_sides.begin(), b.open_sides.begin() + i, s) ==
                  b.open_sides.begin() + i,
              "open_sides", fmt::format("'{}' is given twice", s));
    }
    t.check(b.open_sides.size() < sides.size(), "open_sides", "every side is open: no wall left");
  }

  b.initial_velocity = t.optional_vector("initial_velocity", dims::velocity, d, {});
  if (t.has("bonded_to")) {
    t.check(b.kind == Kind::solid, "bonded_to", fmt::format("only solid bodies are bonded, not {}", to_string(b.kind)));
    b.bonded_to = t.required<std::vector<std::string>>("bonded_to");
    b.bonded_to_source = t.ref("bonded_to");
  }
  if (auto cracks = t.optional_table("cracks")) {
    t.check(b.kind == Kind::solid, "cracks", fmt::format("only solid bodies have cracks, not {}", to_string(b.kind)));
    for (auto& [crack_name, c] : cracks->sub_tables()) {
      check_name(*cracks, crack_name);
      b.cracks.push_back(read_crack(crack_name, c, d));
    }
  }
  t.finish();
  return b;
}

}  // namespace ryushi::io
