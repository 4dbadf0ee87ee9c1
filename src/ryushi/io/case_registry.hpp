#pragma once
// The known boundary-condition and probe types, and the type-specific keys each allows, so the
// case reader validates them without knowing the physics. A later issue adds a type by adding
// one line to boundary_types() or probe_types() (and a row in docs/case-format.md).
#include <string>
#include <vector>

#include "ryushi/io/units.hpp"

namespace ryushi::io {

/// One type-specific key.
struct KeySchema {
  enum class Value { number, vector, string };
  std::string name;
  Value value = Value::number;
  Dimension dimension = dims::none;  ///< number / vector keys: the unit's dimension
  bool required = false;
  std::vector<std::string> choices;  ///< string keys: allowed values (empty = any)
  std::string fallback;              ///< string keys that are not required: the default
};

/// A registered type and its keys (besides `type` and `region`, which every entry has).
struct TypeSchema {
  std::string type;
  std::vector<KeySchema> keys;
};

/// [boundary.NAME] types. Numeric keys go to BoundarySpec::values (SI), strings to options.
const std::vector<TypeSchema>& boundary_types();

/// [probes.NAME] types. Numeric keys go to ProbeSpec::values (SI), strings to options.
const std::vector<TypeSchema>& probe_types();

/// simulation.solver values.
const std::vector<std::string>& solver_names();

/// The schema of `type` in `types`, nullptr if unknown.
const TypeSchema* find_type(const std::vector<TypeSchema>& types, const std::string& type);

/// The names of `types`, in registry order.
std::vector<std::string> type_names(const std::vector<TypeSchema>& types);

}  // namespace ryushi::io
