#include "ryushi/io/case_registry.hpp"

namespace ryushi::io {

namespace {
using V = KeySchema::Value;
/// N/m: a 2D load per unit thickness.
constexpr Dimension force_per_length{{1, 0, -2, 0}};
/// 1/s: frequencies (Hz) and angular frequencies (rad/s).
constexpr Dimension per_time{{0, 0, -1, 0}};

/// `keys` followed by the keys of an exact-solution function (`function` and its parameters),
/// shared by prescribed displacements and tractions.
std::vector<KeySchema> with_function_keys(std::vector<KeySchema> keys) {
  const std::vector<KeySchema> function_keys = {
      {"function", V::string, dims::none, false, {"constant", "timoshenko", "kirsch"}, "constant"},
      {"load", V::number, force_per_length, false, {}, ""},
      {"length", V::number, dims::length, false, {}, ""},
      {"depth", V::number, dims::length, false, {}, ""},
      {"stress", V::number, dims::pressure, false, {}, ""},
      {"radius", V::number, dims::length, false, {}, ""}};
  keys.insert(keys.end(), function_keys.begin(), function_keys.end());
  return keys;
}
}  // namespace

const std::vector<TypeSchema>& boundary_types() {
  static const std::vector<TypeSchema> types = {
      // Sets the velocity of the region's particles at the start.
      {"initial_velocity", {{"value", V::vector, dims::velocity, true, {}, ""}}},
      // Static solid: prescribed displacement (constant or an exact solution) on the region.
      {"displacement",
       with_function_keys(
           {{"value", V::vector, dims::length, false, {}, ""},
            {"components", V::string, dims::none, false, {"all", "x", "y", "z", "xy", "xz", "yz"}, "all"}})},
      // Static solid: traction (force per area) on a face: a flat one with outward `normal`, or
      // a curved one whose normal points to or away from `center` (`normal_from`, `axis` for a
      // cylinder in 3D); `pressure` adds t = -p n.
      {"traction",
       with_function_keys({{"normal", V::vector, dims::none, false, {}, ""},
                           {"normal_from", V::string, dims::none, false, {"radial_inward", "radial_outward"}, ""},
                           {"center", V::vector, dims::length, false, {}, ""},
                           {"axis", V::vector, dims::none, false, {}, ""},
                           {"pressure", V::number, dims::pressure, false, {}, ""},
                           {"value", V::vector, dims::pressure, false, {}, ""}})},
      // Static solid: a plane of mirror symmetry through the region's particles, normal to a
      // coordinate axis (`normal`: outward from the body, across the cut; symmetry_planes.hpp).
      {"symmetry", {{"normal", V::vector, dims::none, true, {}, ""}}},
      // MPS fluid: the wall and dummy particles of the region move rigidly by d(t) along
      // `direction` (fluid/wall_motion.hpp); the law's keys are checked by wall_motions().
      {"motion",
       {{"law", V::string, dims::none, true, {"harmonic", "wave_maker", "table"}, ""},
        {"direction", V::vector, dims::none, true, {}, ""},
        {"amplitude", V::number, dims::length, false, {}, ""},
        {"period", V::number, dims::time, false, {}, ""},
        {"frequency", V::number, per_time, false, {}, ""},
        {"angular_frequency", V::number, per_time, false, {}, ""},
        {"file", V::string, dims::none, false, {}, ""}}},
  };
  return types;
}

const std::vector<TypeSchema>& probe_types() {
  static const std::vector<TypeSchema> types = {
      // A statistic of one particle field over the region, written every output step.
      {"field",
       {{"field", V::string, dims::none, true, {}, ""},
        {"statistic", V::string, dims::none, false, {"mean", "min", "max", "sum", "count"},
         "mean"},
        {"component", V::string, dims::none, false, {"magnitude", "x", "y", "z"}, "magnitude"}}},
      // Fluid probes (fluid/fluid_probes.hpp, fluid/wall_force_probe.hpp): mean pressure near a
      // point, free-surface elevation on a vertical line, surge-front position, wall force.
      {"pressure", {{"point", V::vector, dims::length, true, {}, ""}, {"radius", V::number, dims::length, true, {}, ""}}},
      {"surface_elevation",
       {{"point", V::vector, dims::length, true, {}, ""}, {"width", V::number, dims::length, false, {}, ""},
        {"follow", V::string, dims::none, false, {}, ""},
        {"method", V::string, dims::none, false, {"top", "kernel"}, "top"},
        {"radius", V::number, dims::length, false, {}, ""}}},
      {"surge_front", {{"direction", V::vector, dims::none, true, {}, ""}}},
      {"wall_force", {}},
  };
  return types;
}

const std::vector<std::string>& solver_names() {
  static const std::vector<std::string> names = {"mps_fluid", "none", "static_solid"};  // sorted, as the scheme registry lists them
  return names;
}

const TypeSchema* find_type(const std::vector<TypeSchema>& types, const std::string& type) {
  for (const auto& t : types)
    if (t.type == type) return &t;
  return nullptr;
}

std::vector<std::string> type_names(const std::vector<TypeSchema>& types) {
  std::vector<std::string> names;
  for (const auto& t : types) names.push_back(t.type);
  return names;
}

}  // namespace ryushi::io
