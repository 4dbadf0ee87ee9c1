#pragma once
// What the case reader must know of the physics, given to it by case/ (case/registry.hpp):
// the solvers with their sections and readers, and the typed tables ([boundary.NAME],
// [probes.NAME]) with the keys each type allows. io/ itself knows no physics: a new solver,
// boundary or probe type is registered beside its code, never listed here.
#include <any>
#include <functional>
#include <string>
#include <vector>

#include "ryushi/io/units.hpp"


namespace ryushi::io {

class TableReader;
struct CaseSpec;

/// One type-specific key of a typed table.
struct KeySchema {
  enum class Value { number, vector, string };
  std::string name;
  Value value = Value::number;
  Dimension dimension = dims::none;  ///< number / vector keys: the unit's dimension
  bool required = false;
  std::vector<std::string> choices;  ///< string keys: allowed values (empty = any)
  std::string fallback;              ///< string keys that are not required: the default
};

/// A type of [boundary.NAME] or [probes.NAME] and its keys (besides `type` and `region`, which
/// every entry has). Numeric keys are read into the spec's values (SI), strings into options.
struct TypeSchema {
  std::string type;
  std::vector<KeySchema> keys;
};

/// A solver (a simulation.solver value) as the case reader sees it.
struct SolverSchema {
  std::string name;
  /// Its table of settings ("" = none). Every key it reads is documented under this heading in
  /// docs/case-format.md.
  std::string section;
  /// Reads and validates the section into the solver's settings (TableReader::finish() is
  /// called after), given the case read so far ([simulation], [mps], [output]: the dimension,
  /// the spacing). An absent section is read as an empty table: every default applies.
  std::function<std::any(TableReader&, const CaseSpec&)> read;
  /// Boundary types that act with this solver only (a case naming one without the solver is
  /// an error, not a silent no-op).
  std::vector<TypeSchema> boundaries;
};

/// A coupling of several solvers in one run, as the case reader sees it: the solvers it joins
/// (a case whose simulation.solver lists exactly these runs with it; they step in this
/// order) and its section of settings.
struct CouplingSchema {
  std::string name;
  std::vector<std::string> solvers;
  std::string section;
  std::function<std::any(TableReader&, const CaseSpec&)> read;
};

struct CaseSchema {
  std::vector<SolverSchema> solvers;
  std::vector<CouplingSchema> couplings;
  std::vector<TypeSchema> boundaries;  ///< boundary types that act with any solver
  std::vector<TypeSchema> probes;
  const SolverSchema* find_solver(const std::string& name) const;
  std::vector<std::string> solver_names() const;
};

/// The schema of `type` in `types`, nullptr if unknown.
const TypeSchema* find_type(const std::vector<TypeSchema>& types, const std::string& type);

/// The names of `types`, in registry order.
std::vector<std::string> type_names(const std::vector<TypeSchema>& types);

/// N/m: a 2D load per unit thickness.
inline constexpr Dimension force_per_length{{1, 0, -2, 0}};
/// 1/s: frequencies (Hz) and angular frequencies (rad/s).
inline constexpr Dimension per_time{{0, 0, -1, 0}};

}  // namespace ryushi::io
