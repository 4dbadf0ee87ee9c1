#pragma once
// Registry: the solvers, probe types and generic boundary types a run can use. The built-in
// ones are listed once, in scheme_registry.cpp (solvers) and probe_registry.cpp (probes); a
// test may add its own (tests/unit/case/test_scheme.cpp). The case reader sees the registry as
// an io::CaseSchema; make_simulation builds schemes and probes from it.
#include <memory>
#include <string>
#include <vector>

#include "ryushi/io/case_schema.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/scheme/scheme_info.hpp"

namespace ryushi::cases {

struct Registry {
  std::vector<scheme::SchemeInfo> schemes;
  std::vector<scheme::CouplingInfo> couplings;
  std::vector<scheme::ProbeInfo> probes;
  std::vector<io::TypeSchema> boundaries;  ///< boundary types that act with any solver

  const scheme::SchemeInfo* find_scheme(const std::string& name) const;
  const scheme::CouplingInfo* find_coupling(const std::string& name) const;
  const scheme::ProbeInfo* find_probe(const std::string& type) const;
  std::vector<std::string> scheme_names() const;
  /// What the case reader needs: solvers with sections and readers, typed tables and keys.
  io::CaseSchema case_schema() const;
};

/// The built-in solvers, couplings and probes (register_builtin_schemes,
/// register_builtin_couplings, register_builtin_probes).
const Registry& builtin_registry();

/// Read / parse a case against `registry` (io::read_case, io::parse_case).
io::CaseSpec read_case(const std::string& path, const std::vector<std::string>& overrides = {},
                       const Registry& registry = builtin_registry());
io::CaseSpec parse_case(std::string_view toml_text, const std::string& source_name,
                        const std::vector<std::string>& overrides = {}, const Registry& registry = builtin_registry());

}  // namespace ryushi::cases
