// What every registered solver and probe type must provide, and that adding a solver takes its
// file pair plus one registry line (the test scheme "drift", test_scheme.hpp).
#include "ryushi/case/registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "ryushi/case/simulation.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/io/toml_table_reader.hpp"
#include "unit/case/test_scheme.hpp"

namespace ryushi::cases {
namespace {

std::string docs() {
  std::ifstream in(std::string(RYUSHI_SOURCE_DIR) + "/docs/case-format.md");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The text of the docs section under `heading` (a "## " line), up to the next "## ".
std::string docs_section(const std::string& all, const std::string& heading) {
  const auto start = all.find("\n## " + heading);
  if (start == std::string::npos) return "";
  const auto end = all.find("\n## ", start + 1);
  return all.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

/// The table row of `name` in a docs section ("| `name` | ..."), "" if none.
std::string docs_row(const std::string& section, const std::string& name) {
  const auto at = section.find("\n| `" + name + "` |");
  if (at == std::string::npos) return "";
  return section.substr(at + 1, section.find('\n', at + 1) - at - 1);
}

/// The keys a section reader allows: those it asks for when it reads an empty table.
std::vector<std::string> keys_of(const io::SolverSchema& s, const io::CaseSpec& spec) {
  toml::table empty;
  const io::TomlContext context{"docs.toml", {}};
  io::TableReader t(empty, s.section, context, 1);
  const std::any settings = s.read(t, spec);
  EXPECT_TRUE(settings.has_value()) << s.name;
  t.finish();
  return t.asked_keys();
}

TEST(Registry, EverySolverProvidesWhatTheRunNeeds) {
  const std::string all = docs();
  ASSERT_FALSE(all.empty());
  const std::string boundaries = docs_section(all, "`[boundary.NAME]`");
  // The keys of the exact-solution functions, shared by two types, have a paragraph of their own.
  const std::string function_keys = boundaries.substr(std::min(boundaries.size(), boundaries.find("Function keys")));
  io::CaseSpec spec;
  std::set<std::string> names, sections, boundary_types;
  for (const auto& b : builtin_registry().boundaries) boundary_types.insert(b.type);
  for (const auto& s : builtin_registry().schemes) {
    const auto& schema = s.schema;
    EXPECT_FALSE(schema.name.empty());
    EXPECT_TRUE(names.insert(schema.name).second) << "solver registered twice: " << schema.name;
    EXPECT_FALSE(s.summary.empty()) << schema.name;
    EXPECT_TRUE(s.make_2d && s.make_3d) << schema.name;
    // Its name is listed among simulation.solver's values.
    EXPECT_NE(docs_row(docs_section(all, "`[simulation]`"), "solver").find("`" + schema.name + "`"), std::string::npos)
        << schema.name;
    if (!schema.section.empty()) {
      EXPECT_TRUE(sections.insert(schema.section).second) << schema.section;
      ASSERT_TRUE(schema.read) << schema.name;
      const std::string section = docs_section(all, "`[" + schema.section + "]`");
      EXPECT_FALSE(section.empty()) << "docs/case-format.md has no section [" << schema.section << "]";
      for (const auto& key : keys_of(schema, spec))
        EXPECT_FALSE(docs_row(section, key).empty()) << "[" << schema.section << "] " << key << " is not documented";
    }
    for (const auto& b : schema.boundaries) {
      EXPECT_TRUE(boundary_types.insert(b.type).second) << "boundary type registered twice: " << b.type;
      const std::string row = docs_row(boundaries, b.type);
      EXPECT_FALSE(row.empty()) << "boundary type " << b.type << " is not documented";
      for (const auto& k : b.keys)
        EXPECT_TRUE(row.find("`" + k.name + "`") != std::string::npos ||
                    function_keys.find("`" + k.name + "`") != std::string::npos)
            << b.type << "." << k.name << " is not documented";
    }
  }
}

TEST(Registry, EveryCouplingJoinsRegisteredSolversAndDocumentsItsSection) {
  const std::string all = docs();
  io::CaseSpec spec;
  for (const auto& c : builtin_registry().couplings) {
    EXPECT_GE(c.schema.solvers.size(), 2u) << c.schema.name;
    for (const auto& solver : c.schema.solvers) EXPECT_TRUE(builtin_registry().find_scheme(solver)) << solver;
    EXPECT_TRUE(c.make_2d && c.make_3d) << c.schema.name;
    const std::string section = docs_section(all, "`[" + c.schema.section + "]`");
    EXPECT_NE(section.find("`" + c.schema.name + "`"), std::string::npos) << c.schema.name;
    toml::table empty;
    const io::TomlContext context{"docs.toml", {}};
    io::TableReader t(empty, c.schema.section, context, 1);
    EXPECT_TRUE(c.schema.read(t, spec).has_value());
    for (const auto& key : t.asked_keys())
      EXPECT_FALSE(docs_row(section, key).empty()) << "[" << c.schema.section << "] " << key << " is not documented";
  }
}

TEST(Registry, EveryProbeTypeIsDocumentedWithItsKeys) {
  const std::string probes = docs_section(docs(), "`[probes.NAME]`");
  std::set<std::string> types;
  for (const auto& p : builtin_registry().probes) {
    EXPECT_TRUE(types.insert(p.schema.type).second) << p.schema.type;
    EXPECT_TRUE(p.make_2d && p.make_3d) << p.schema.type;
    const std::string row = docs_row(probes, p.schema.type);
    EXPECT_FALSE(row.empty()) << "probe type " << p.schema.type << " is not documented";
    for (const auto& k : p.schema.keys) EXPECT_NE(row.find("`" + k.name + "`"), std::string::npos) << p.schema.type;
  }
}

const char* drift_case = R"([simulation]
dimension = 2
solver = "drift"
particle_spacing = 0.1
end_time = 0.5
domain_min = [-1, -1]
domain_max = [2, 2]

[drift]
velocity = [0.2, 0]
time_step = 0.125

[output]
picture = false

[bodies.block]
kind = "fluid"
material = "water"
lattice = "square"
shape = { type = "rectangle", min = [0, 0], max = [0.4, 0.2] }

[materials.water]
model = "fluid"
density = 1000

[boundary.pin]
type = "anchor"
region = { shape = { type = "rectangle", min = [0, 0], max = [0.1, 0.1] } }

[probes.mean_x]
type = "field"
field = "position"
component = "x"
region = { bodies = ["block"] }
)";

TEST(Registry, ASchemeIsItsFilePairPlusOneRegistryLine) {
  Registry registry = builtin_registry();
  registry.schemes.push_back(test::drift_scheme_info());  // the one line

  const auto spec = parse_case(drift_case, "drift.toml", {}, registry);
  auto sim = make_simulation(spec, registry);
  std::ostringstream log;
  RunOptions options;
  options.output_dir = std::filesystem::temp_directory_path() / "ryushi_drift_scheme";
  options.progress = false;
  options.log = &log;
  const auto result = sim->run(options);
  EXPECT_EQ(result.summary.steps, 4);
  EXPECT_EQ(result.summary.statistics.at("anchored"), 1);
  // 8 particles, one anchored at x = 0.05; the other 7 moved 0.2 m/s x 0.5 s = 0.1 m.
  std::ifstream csv(options.output_dir / "probes" / "mean_x.csv");
  std::string line, last;
  while (std::getline(csv, line)) last = line;
  const double mean_x = std::stod(last.substr(last.find(',') + 1));
  EXPECT_NEAR(mean_x, 0.2 + 7 * 0.1 / 8, 1e-12);

  // Its section is checked like any other: an unknown key names file, line and key.
  std::string bad = drift_case;
  bad.replace(bad.find("time_step = 0.125"), 9, "time_stp");
  try {
    parse_case(bad, "drift.toml", {}, registry);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("drift.toml:11: key 'drift.time_stp'"), std::string::npos) << e.what();
  }
  // Its boundary type is refused in a case that does not run it, and unknown to the built-ins.
  std::string other = drift_case;
  other.replace(other.find("\"drift\""), 7, "\"none\"");
  const std::string section = "[drift]\nvelocity = [0.2, 0]\ntime_step = 0.125\n";
  other.replace(other.find(section), section.size(), "");
  try {
    parse_case(other, "other.toml", {}, registry);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("acts only with solver 'drift'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_case(drift_case, "drift.toml"), InputError);  // no "drift" among the built-ins
}

TEST(Registry, ASectionOfASolverTheCaseDoesNotRunIsAnError) {
  Registry registry = builtin_registry();
  registry.schemes.push_back(test::drift_scheme_info());
  std::string text = drift_case;
  text.replace(text.find("\"drift\""), 7, "\"none\"");
  try {
    parse_case(text, "c.toml", {}, registry);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[drift] holds the settings of solver 'drift', which this case does not run"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ryushi::cases
