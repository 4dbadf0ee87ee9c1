// Runs a static-solid case text through the whole simulation (parse, build, solve, write) for
// the structure tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>
#include <sstream>
#include <string>

#include "ryushi/case/simulation.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::structure::test {

/// Runs TEXT as NAME.toml, quietly, into the temporary directory ryushi_structure_NAME; returns
/// the run summary. Case errors propagate (InputError names NAME.toml).
inline io::RunSummary run_case(const std::string& text, const std::string& name) {
  const auto spec = cases::parse_case(text, name + ".toml", {});
  auto sim = cases::make_simulation(spec);
  std::ostringstream log;
  cases::RunOptions options;
  options.output_dir = std::filesystem::temp_directory_path() / ("ryushi_structure_" + name);
  options.progress = false;
  options.log = &log;
  return sim->run(options).summary;
}

/// The InputError message of a 2D static-solid case TEXT when it is read and its scheme made
/// (empty: none).
inline std::string scheme_error(const std::string& text) {
  try {
    const auto spec = cases::parse_case(text, "bar.toml");
    StaticSolidScheme<2> scheme(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// The rows (time, first column) of probe `name` of the run NAME of run_case.
inline std::vector<std::pair<Real, Real>> probe_rows(const std::string& run, const std::string& name) {
  std::ifstream in(std::filesystem::temp_directory_path() / ("ryushi_structure_" + run) / "probes" / (name + ".csv"));
  std::vector<std::pair<Real, Real>> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    rows.emplace_back(std::stod(line.substr(0, comma)), std::stod(line.substr(comma + 1)));
  }
  return rows;
}

}  // namespace ryushi::structure::test
