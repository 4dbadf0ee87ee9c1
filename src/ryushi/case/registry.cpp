#include "ryushi/case/registry.hpp"

#include "ryushi/case/particle_setup.hpp"
#include "ryushi/case/probe_registry.hpp"
#include "ryushi/case/scheme_registry.hpp"
#include "ryushi/io/case_reader.hpp"

namespace ryushi::cases {

const scheme::SchemeInfo* Registry::find_scheme(const std::string& name) const {
  for (const auto& s : schemes)
    if (s.schema.name == name) return &s;
  return nullptr;
}

const scheme::CouplingInfo* Registry::find_coupling(const std::string& name) const {
  for (const auto& c : couplings)
    if (c.schema.name == name) return &c;
  return nullptr;
}

const scheme::ProbeInfo* Registry::find_probe(const std::string& type) const {
  for (const auto& p : probes)
    if (p.schema.type == type) return &p;
  return nullptr;
}

std::vector<std::string> Registry::scheme_names() const {
  std::vector<std::string> names;
  for (const auto& s : schemes) names.push_back(s.schema.name);
  return names;
}

io::CaseSchema Registry::case_schema() const {
  io::CaseSchema c;
  for (const auto& s : schemes) c.solvers.push_back(s.schema);
  for (const auto& k : couplings) c.couplings.push_back(k.schema);
  for (const auto& p : probes) c.probes.push_back(p.schema);
  c.boundaries = boundaries;
  return c;
}

const Registry& builtin_registry() {
  static const Registry r{register_builtin_schemes(), register_builtin_couplings(), register_builtin_probes(),
                          generic_boundary_types()};
  return r;
}

io::CaseSpec read_case(const std::string& path, const std::vector<std::string>& overrides, const Registry& registry) {
  return io::read_case(path, overrides, registry.case_schema());
}

io::CaseSpec parse_case(std::string_view toml_text, const std::string& source_name,
                        const std::vector<std::string>& overrides, const Registry& registry) {
  return io::parse_case(toml_text, source_name, overrides, registry.case_schema());
}

}  // namespace ryushi::cases
