#pragma once
// Case files: TOML -> a validated CaseSpec in SI units. Every key, its type, unit, default and
// range is documented in docs/case-format.md.
//
// Errors are InputError "FILE:LINE: key 'a.b.c': what is wrong (expected ...)"; a TOML syntax
// error is "FILE:LINE:COLUMN: TOML syntax error: ..."; a key set by --set reads "--set: key ...".
#include <string>
#include <string_view>
#include <vector>

#include "ryushi/io/case_schema.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::io {

/// Read and validate the case file at `path` against `schema` (the registered solvers,
/// boundary and probe types: cases::read_case passes the built-in ones). `overrides` are
/// "a.b.c=VALUE" strings from `--set`, applied to the parsed tree before validation (see
/// case_overrides.hpp). Relative paths in the case (a body's csv_file) are resolved against the
/// case file's directory.
/// The longest simulation.name: the output files add at most 16 characters to it
/// ("NAME_000000.vtu"), within the 255 of a file name.
inline constexpr std::size_t max_output_name_length = 200;

/// The most snapshots output.interval may ask for over simulation.end_time.
inline constexpr double max_snapshots = 100000;

/// Why `name` cannot name a run's output files ("" if it can): one path component of ASCII
/// letters, digits, '_', '-', '.', starting with a letter or digit, at most
/// max_output_name_length characters.
std::string output_name_problem(const std::string& name);

CaseSpec read_case(const std::string& path, const std::vector<std::string>& overrides, const CaseSchema& schema);

/// The same from text; `source_name` names the text in messages and its directory resolves
/// relative paths.
CaseSpec parse_case(std::string_view toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides, const CaseSchema& schema);

}  // namespace ryushi::io
