#include "ryushi/io/case_reader.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ryushi/core/error.hpp"
#include "ryushi/io/case_body_reader.hpp"
#include "ryushi/io/case_overrides.hpp"
#include "ryushi/io/case_registry.hpp"
#include "ryushi/io/case_shape_reader.hpp"
#include "ryushi/io/toml_table_reader.hpp"
#include "ryushi/linsolve/solver_registry.hpp"

namespace ryushi::io {

namespace {

SimulationSpec read_simulation(TableReader& t, const std::string& default_name) {
  SimulationSpec s;
  s.name = t.optional<std::string>("name", default_name);
  s.dimension = t.required<int>("dimension");
  t.check(s.dimension == 2 || s.dimension == 3, "dimension",
          fmt::format("must be 2 or 3 (got {})", s.dimension));
  const int d = s.dimension;
  s.solver = t.optional_choice("solver", solver_names(), "none");
  s.particle_spacing = t.required_quantity("particle_spacing", dims::length);
  t.check(s.particle_spacing > 0, "particle_spacing",
          fmt::format("must be > 0 (got {})", s.particle_spacing));
  s.end_time = t.optional_quantity("end_time", dims::time, 0);
  t.check(s.end_time >= 0, "end_time", fmt::format("must be >= 0 (got {})", s.end_time));
  s.time_step = t.optional_quantity("time_step", dims::time, 0);
  t.check(s.time_step >= 0, "time_step", fmt::format("must be >= 0 (got {})", s.time_step));
  t.check(s.end_time == 0 || s.time_step <= s.end_time, "time_step",
          fmt::format("{} exceeds end_time {}", s.time_step, s.end_time));
  s.domain_min = t.required_vector("domain_min", dims::length, d);
  s.outside_domain = t.optional_choice("outside_domain", {"error", "remove_fluid"}, "error");
  s.max_fluid_removed = t.optional_quantity("max_fluid_removed", dims::none, s.max_fluid_removed);
  t.check(s.max_fluid_removed >= 0 && s.max_fluid_removed <= 1, "max_fluid_removed",
          fmt::format("must be in [0, 1] (a fraction of the fluid particles; got {})", s.max_fluid_removed));
  s.domain_max = t.required_vector("domain_max", dims::length, d);
  for (int i = 0; i < d; ++i)
    t.check(s.domain_min[i] < s.domain_max[i], "domain_max",
            fmt::format("component {} ({}) must exceed domain_min's ({})", i, s.domain_max[i],
                        s.domain_min[i]));
  s.gravity = t.optional_vector("gravity", dims::acceleration, d, Point(d, 0.0));
  t.finish();
  return s;
}

MpsSpec read_mps(TableReader& t) {
  MpsSpec m;
  auto radius = [&](const char* key, Real fallback) {
    const Real r = t.optional_quantity(key, dims::none, fallback);
    t.check(r > 1, key, fmt::format("must be > 1 (in units of particle_spacing; got {})", r));
    return r;
  };
  m.re_number_density = radius("re_number_density", m.re_number_density);
  m.re_gradient = radius("re_gradient", m.re_gradient);
  m.re_laplacian = radius("re_laplacian", m.re_laplacian);
  m.surface_threshold = t.optional_quantity("surface_threshold", dims::none, m.surface_threshold);
  t.check(m.surface_threshold > 0 && m.surface_threshold < 1, "surface_threshold",
          fmt::format("must be in (0, 1) (got {})", m.surface_threshold));
  if (t.has("surface_neighbor_threshold")) {
    m.surface_neighbor_threshold = t.required_quantity("surface_neighbor_threshold", dims::none);
    t.check(m.surface_neighbor_threshold > 0 && m.surface_neighbor_threshold <= 1, "surface_neighbor_threshold",
            fmt::format("must be in (0, 1] (got {})", m.surface_neighbor_threshold));
  }
  t.finish();
  return m;
}

OutputSpec read_output(TableReader& t) {
  OutputSpec o;
  o.interval = t.optional_quantity("interval", dims::time, 0);
  t.check(o.interval >= 0, "interval", fmt::format("must be >= 0 (got {})", o.interval));
  if (t.has("probe_interval")) {
    o.probe_interval = t.required_quantity("probe_interval", dims::time);
    t.check(*o.probe_interval >= 0, "probe_interval", fmt::format("must be >= 0 (got {})", *o.probe_interval));
  }
  o.fields = t.optional<std::vector<std::string>>("fields", {});
  o.picture = t.optional<bool>("picture", o.picture);
  o.picture_field = t.optional<std::string>("picture_field", o.picture_field);
  t.check(!o.picture_field.empty(), "picture_field", "must not be empty");
  t.finish();
  return o;
}

StaticSolidSpec read_static_solid(TableReader& t) {
  StaticSolidSpec s;
  s.source = t.ref();
  s.linear_solver = t.optional_choice("linear_solver", linsolve::builtin_solver_names(), s.linear_solver);
  s.tolerance = t.optional_quantity("tolerance", dims::none, s.tolerance);
  t.check(s.tolerance > 0 && s.tolerance < 1, "tolerance", fmt::format("must be in (0, 1) (got {})", s.tolerance));
  s.max_iterations = t.optional<int>("max_iterations", s.max_iterations);
  t.check(s.max_iterations >= 1, "max_iterations", fmt::format("must be >= 1 (got {})", s.max_iterations));
  s.gradient = t.optional_choice("gradient", {"mps", "corrected", "quadratic", "cubic"}, s.gradient);
  s.surface = t.optional_choice("surface", {"springs", "traction"}, s.surface);
  s.surface_fit = t.optional_choice("surface_fit", {"quadratic", "cubic"}, s.surface_fit);
  s.eliminate = t.optional<bool>("eliminate", s.eliminate);
  s.amg_preconditioner = t.optional_choice("amg_preconditioner", {"auto", "springs", "operator"}, s.amg_preconditioner);
  t.finish();
  return s;
}

MpsFluidSpec read_mps_fluid(TableReader& t) {
  MpsFluidSpec s;
  s.source = t.ref();
  s.pressure_source = t.optional_choice("pressure_source", {"number_density", "mixed"}, s.pressure_source);
  s.pressure_gradient = t.optional_choice("pressure_gradient", {"minimum", "symmetric", "symmetric_corrected", "symmetric_relative"}, s.pressure_gradient);
  s.relaxation = t.optional_quantity("relaxation", dims::none, s.relaxation);
  t.check(s.relaxation >= 0 && s.relaxation <= 1, "relaxation", fmt::format("must be in [0, 1] (got {})", s.relaxation));
  if (t.has("relaxation_time")) {
    if (t.has("relaxation")) t.fail("relaxation_time", "give either relaxation (per step) or relaxation_time, not both");
    t.check(s.pressure_source == "mixed", "relaxation_time",
            fmt::format("applies to pressure_source = \"mixed\" only (this case has \"{}\")", s.pressure_source));
    s.relaxation_time = t.optional_quantity("relaxation_time", dims::time, s.relaxation_time);
    t.check(s.relaxation_time > 0 && std::isfinite(s.relaxation_time), "relaxation_time",
            fmt::format("must be a time > 0 (got {} s)", s.relaxation_time));
  }
  s.source_relaxation = t.optional_quantity("source_relaxation", dims::none, s.source_relaxation);
  t.check(s.source_relaxation > 0 && s.source_relaxation <= 1, "source_relaxation",
          fmt::format("must be in (0, 1] (got {})", s.source_relaxation));
  s.compressibility = t.optional_quantity("compressibility", dims::pressure.pow(-1), s.compressibility);
  t.check(s.compressibility >= 0, "compressibility", fmt::format("must be >= 0 (got {})", s.compressibility));
  s.clamp_negative_pressure = t.optional<bool>("clamp_negative_pressure", s.clamp_negative_pressure);
  s.collision_distance = t.optional_quantity("collision_distance", dims::none, s.collision_distance);
  t.check(s.collision_distance >= 0 && s.collision_distance < 1, "collision_distance",
          fmt::format("must be in [0, 1) (in units of particle_spacing; got {})", s.collision_distance));
  s.restitution = t.optional_quantity("restitution", dims::none, s.restitution);
  t.check(s.restitution >= 0 && s.restitution <= 1, "restitution", fmt::format("must be in [0, 1] (got {})", s.restitution));
  s.settle_steps = t.optional<int>("settle_steps", s.settle_steps);
  t.check(s.settle_steps >= 0, "settle_steps", fmt::format("must be >= 0 (got {})", s.settle_steps));
  s.dynamic_stabilization = t.optional_quantity("dynamic_stabilization", dims::none, s.dynamic_stabilization);
  t.check(s.dynamic_stabilization >= 0 && s.dynamic_stabilization <= 1.5, "dynamic_stabilization",
          fmt::format("must be in [0, 1.5] (in units of particle_spacing; got {})", s.dynamic_stabilization));
  s.courant = t.optional_quantity("courant", dims::none, s.courant);
  t.check(s.courant > 0 && s.courant <= 1, "courant", fmt::format("must be in (0, 1] (got {})", s.courant));
  s.diffusion_number = t.optional_quantity("diffusion_number", dims::none, s.diffusion_number);
  t.check(s.diffusion_number > 0 && s.diffusion_number <= 1, "diffusion_number",
          fmt::format("must be in (0, 1] (got {})", s.diffusion_number));
  s.linear_solver = t.optional_choice("linear_solver", linsolve::builtin_solver_names(), s.linear_solver);
  s.tolerance = t.optional_quantity("tolerance", dims::none, s.tolerance);
  t.check(s.tolerance > 0 && s.tolerance < 1, "tolerance", fmt::format("must be in (0, 1) (got {})", s.tolerance));
  s.max_iterations = t.optional<int>("max_iterations", s.max_iterations);
  t.check(s.max_iterations >= 1, "max_iterations", fmt::format("must be >= 1 (got {})", s.max_iterations));
  t.finish();
  return s;
}

/// The registered keys of `schema`, into `values` (SI) and `options`.
void read_typed_keys(TableReader& t, const TypeSchema& schema, int dimension,
                     std::map<std::string, std::vector<Real>>& values,
                     std::map<std::string, std::string>& options) {
  for (const auto& k : schema.keys) {
    switch (k.value) {
      case KeySchema::Value::number:
        if (k.required || t.has(k.name)) values[k.name] = {t.required_quantity(k.name, k.dimension)};
        break;
      case KeySchema::Value::vector:
        if (k.required || t.has(k.name))
          values[k.name] = t.required_vector(k.name, k.dimension, dimension);
        break;
      case KeySchema::Value::string:
        if (!k.choices.empty())
          options[k.name] = k.required ? t.required_choice(k.name, k.choices)
                                       : t.optional_choice(k.name, k.choices, k.fallback);
        else
          options[k.name] = k.required ? t.required<std::string>(k.name)
                                       : t.optional<std::string>(k.name, k.fallback);
        break;
    }
  }
}

std::vector<std::string> body_names(const CaseSpec& spec) {
  std::vector<std::string> names;
  for (const auto& b : spec.bodies) names.push_back(b.name);
  return names;
}

/// The keys every [boundary.NAME] and [probes.NAME] table has: `type` (one of `types`), `region`,
/// and the type's own keys from the registry.
template <class Spec>
Spec read_typed_entry(const std::string& name, TableReader& t, const CaseSpec& spec,
                      const std::vector<TypeSchema>& types) {
  Spec e;
  e.name = name;
  e.source = t.ref();
  e.type = t.required_choice("type", type_names(types));
  TableReader region = t.required_table("region");
  e.region = read_region(region, spec.simulation.dimension, body_names(spec));
  read_typed_keys(t, *find_type(types, e.type), spec.simulation.dimension, e.values, e.options);
  return e;
}

/// The solver a boundary type acts with ("" for any): a boundary the case's solver would
/// ignore is an error, not a silent no-op.
std::string solver_of_boundary(const std::string& type) {
  if (type == "displacement" || type == "traction" || type == "symmetry") return "static_solid";
  if (type == "motion") return "mps_fluid";
  return "";
}

BoundarySpec read_boundary(const std::string& name, TableReader& t, const CaseSpec& spec) {
  BoundarySpec b = read_typed_entry<BoundarySpec>(name, t, spec, boundary_types());
  if (const std::string solver = solver_of_boundary(b.type); !solver.empty() && solver != spec.simulation.solver)
    throw InputError(fmt::format("{}: boundary '{}' of type '{}' acts only with solver '{}' (the case's "
                                 "simulation.solver is '{}')", b.source.where(), name, b.type, solver,
                                 spec.simulation.solver));
  // A `file` (the table of a "motion") is relative to the case file's folder, like csv_file.
  if (auto f = b.options.find("file"); f != b.options.end() && !f->second.empty()) {
    const std::filesystem::path p(f->second), base = std::filesystem::path(spec.file).parent_path();
    if (p.is_relative() && !base.empty()) f->second = (base / p).lexically_normal().string();
  }
  t.finish();
  return b;
}

ProbeSpec read_probe(const std::string& name, TableReader& t, const CaseSpec& spec) {
  ProbeSpec p = read_typed_entry<ProbeSpec>(name, t, spec, probe_types());
  if (auto f = p.options.find("field"); f != p.options.end()) p.field = f->second;
  if (auto s = p.options.find("statistic"); s != p.options.end()) p.statistic = s->second;
  t.finish();
  return p;
}

}  // namespace

CaseSpec parse_case(std::string_view toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", source_name,
                                 e.source().begin.line, e.source().begin.column,
                                 e.description()));
  }
  const TomlContext context{source_name, apply_overrides(root, overrides)};
  TableReader top(root, "", context, 1);
  // The top-level tables first, so a misspelt one is reported before what it leaves missing.
  for (const char* name : {"simulation", "mps", "output", "materials", "bodies", "boundary", "probes",
                           "static_solid", "mps_fluid"})
    top.node(name);
  top.finish();
  const std::filesystem::path file(source_name);
  const std::string base_dir = file.parent_path().string();

  CaseSpec spec;
  spec.file = source_name;
  {
    TableReader t = top.required_table("simulation");
    spec.simulation = read_simulation(t, file.stem().string());
  }
  const int d = spec.simulation.dimension;
  if (auto t = top.optional_table("mps")) spec.mps = read_mps(*t);
  if (auto t = top.optional_table("output")) spec.output = read_output(*t);
  if (auto t = top.optional_table("static_solid")) spec.static_solid = read_static_solid(*t);
  if (auto t = top.optional_table("mps_fluid")) spec.mps_fluid = read_mps_fluid(*t);
  if (auto t = top.optional_table("materials"))
    for (auto& [name, m] : t->sub_tables()) {
      check_name(*t, name);
      spec.materials.push_back(read_material(name, m, d));
    }
  {
    if (!top.has("bodies")) top.fail("bodies", "missing: a case needs at least one [bodies.NAME]");
    TableReader t = top.required_table("bodies");
    for (auto& [name, b] : t.sub_tables()) {
      check_name(t, name);
      spec.bodies.push_back(read_body(name, b, spec, base_dir));
    }
    if (spec.bodies.empty())
      throw InputError(t.ref().where() + ": no bodies: a case needs at least one [bodies.NAME]");
  }
  if (auto t = top.optional_table("boundary"))
    for (auto& [name, b] : t->sub_tables()) {
      check_name(*t, name);
      spec.boundaries.push_back(read_boundary(name, b, spec));
    }
  if (auto t = top.optional_table("probes"))
    for (auto& [name, p] : t->sub_tables()) {
      check_name(*t, name);
      spec.probes.push_back(read_probe(name, p, spec));
    }
  return spec;
}

CaseSpec read_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the case file", path));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case(text.str(), path, overrides);
}

}  // namespace ryushi::io
