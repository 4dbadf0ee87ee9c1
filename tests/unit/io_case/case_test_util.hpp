#pragma once
// Helpers of the case-reader tests: a small valid case and error capture.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/case/registry.hpp"

namespace ryushi::io::test {

inline const std::string data_dir = RYUSHI_SOURCE_DIR "/tests/unit/io_case/data";

/// A small valid 2D case; tests edit it by replacing one line.
inline const std::string small_case = R"([simulation]
dimension = 2
particle_spacing = "10 mm"
end_time = 1.0
domain_min = [-0.1, -0.1]
domain_max = [1.1, 0.8]

[materials.water]
model = "fluid"
density = "1000 kg/m^3"

[materials.steel]
model = "elastic"
density = 7850
young = "210 GPa"
poisson = 0.3

[bodies.tank]
kind = "wall"
placement = "outside"
shape = { type = "rectangle", min = [0, 0], max = [1, 0.6] }

[bodies.water]
kind = "fluid"
material = "water"
[bodies.water.shape]
type = "rectangle"
min = [0, 0]
max = [0.25, 0.5]
)";

/// `text` with the first occurrence of `from` replaced by `to` (which must exist).
inline std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the case";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The 1-based line of the first occurrence of `needle` in `text`.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << needle << "' not in the case";
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

/// The InputError message of parsing `text` as "case.toml", or "" if it parsed.
inline std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    cases::parse_case(text, "case.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("NOT AN InputError: ") + e.what();
  }
  return "";
}

}  // namespace ryushi::io::test
