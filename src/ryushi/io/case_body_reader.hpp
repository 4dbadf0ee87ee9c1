#pragma once
// [materials.NAME] and [bodies.NAME] of a case file (used by case_reader).
#include <string>

#include "ryushi/io/case_spec.hpp"
#include "ryushi/io/toml_table_reader.hpp"

namespace ryushi::io {

/// Names of materials, bodies, boundaries and probes: letters, digits, '_' and '-', so that
/// `--set bodies.NAME.key=...` can reach them. Throws InputError otherwise.
void check_name(const TableReader& parent, const std::string& name);

/// Read [materials.NAME] for a case of `dimension`.
MaterialSpec read_material(const std::string& name, TableReader& table, int dimension);

/// Read [bodies.NAME]; `spec` holds the simulation and the materials read so far. A relative
/// csv_file is resolved against `base_dir`.
BodySpec read_body(const std::string& name, TableReader& table, const CaseSpec& spec,
                   const std::string& base_dir);

}  // namespace ryushi::io
