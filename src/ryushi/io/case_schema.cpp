#include "ryushi/io/case_schema.hpp"

namespace ryushi::io {

const SolverSchema* CaseSchema::find_solver(const std::string& name) const {
  for (const auto& s : solvers)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> CaseSchema::solver_names() const {
  std::vector<std::string> names;
  for (const auto& s : solvers) names.push_back(s.name);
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
