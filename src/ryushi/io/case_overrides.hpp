#pragma once
// Command-line overrides `--set a.b.c=VALUE`, applied to the parsed TOML tree before the case
// is validated, so an overridden value is checked exactly like one from the file.
//
// VALUE is read as a TOML value (3, 2.5e-3, true, "text", [1, 2], { type = "circle" }); a value
// that is not valid TOML and does not start with a quote, '[' or '{' is taken as a bare string
// (fluid, 5 mm). Missing tables on the way are created; a path through a value that is not a
// table is an error.
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace ryushi::io {

/// Apply `overrides` ("a.b.c=VALUE") in order to `root`. Returns the dotted keys that were set.
/// Throws InputError "--set 'OVERRIDE': why" for a malformed override.
std::vector<std::string> apply_overrides(toml::table& root,
                                         const std::vector<std::string>& overrides);

}  // namespace ryushi::io
