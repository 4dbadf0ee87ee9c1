#include "ryushi/io/case_registry.hpp"

namespace ryushi::io {

namespace {
using V = KeySchema::Value;
}  // namespace

const std::vector<TypeSchema>& boundary_types() {
  static const std::vector<TypeSchema> types = {
      // Sets the velocity of the region's particles at the start.
      {"initial_velocity", {{"value", V::vector, dims::velocity, true, {}, ""}}},
  };
  return types;
}

const std::vector<TypeSchema>& probe_types() {
  static const std::vector<TypeSchema> types = {
      // A statistic of one particle field over the region, written every output step.
      {"field",
       {{"field", V::string, dims::none, true, {}, ""},
        {"statistic", V::string, dims::none, false, {"mean", "min", "max", "sum", "count"},
         "mean"}}},
  };
  return types;
}

const std::vector<std::string>& solver_names() {
  static const std::vector<std::string> names = {"none"};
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
