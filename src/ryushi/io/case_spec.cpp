#include "ryushi/io/case_spec.hpp"

#include <fmt/format.h>

#include "ryushi/core/error.hpp"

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

void resolve_default_lattices(CaseSpec& spec) {
  using kernels::Packing;
  for (auto& b : spec.bodies)
    if (b.kind == Kind::solid && !b.lattice_given) b.lattice = Packing::square;
  const Packing fluid = spec.packing_of(Kind::solid).value_or(Packing::hexagonal);
  for (auto& b : spec.bodies)
    if (b.kind == Kind::fluid && !b.lattice_given) b.lattice = fluid;
  const Packing wall = spec.packing_of(Kind::fluid).value_or(Packing::square);
  for (auto& b : spec.bodies)
    if (b.kind == Kind::wall && !b.lattice_given) b.lattice = wall;
}

std::optional<kernels::Packing> CaseSpec::packing_of(Kind kind) const {
  const BodySpec* first = nullptr;
  for (const auto& b : bodies) {
    if (b.kind != kind) continue;
    if (!first) first = &b;
    else if (b.lattice != first->lattice)
      throw InputError(fmt::format(
          "{}: body '{}': lattice '{}' differs from the lattice '{}' of {} body '{}': the reference number "
          "density n0 of the {} comes from one packing, so all its bodies must use the same",
          b.source.where(), b.name, kernels::to_string(b.lattice), kernels::to_string(first->lattice),
          to_string(kind), first->name, to_string(kind)));
  }
  if (!first) return std::nullopt;
  return first->lattice;
}

}  // namespace ryushi::io
