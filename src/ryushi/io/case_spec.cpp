#include "ryushi/io/case_spec.hpp"

#include <fmt/format.h>

namespace ryushi::io {

std::string SourceRef::where() const {
  std::string loc = file.empty() ? std::string("<case>") : file;
  if (line > 0) loc += fmt::format(":{}", line);
  return key.empty() ? loc : fmt::format("{}: key '{}'", loc, key);
}

const MaterialSpec* CaseSpec::find_material(const std::string& name) const {
  for (const auto& m : materials)
    if (m.name == name) return &m;
  return nullptr;
}

const BodySpec* CaseSpec::find_body(const std::string& name) const {
  for (const auto& b : bodies)
    if (b.name == name) return &b;
  return nullptr;
}

bool CaseSpec::runs(const std::string& solver) const {
  for (const auto& s : simulation.solvers)
    if (s == solver) return true;
  return false;
}

std::string CaseSpec::solver_label() const {
  std::string label;
  for (const auto& s : simulation.solvers) label += (label.empty() ? "" : " + ") + s;
  return label;
}

int CaseSpec::body_id(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace ryushi::io
