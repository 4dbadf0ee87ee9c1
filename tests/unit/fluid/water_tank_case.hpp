#pragma once
// Test helper: the case text of the small water tank the fluid tests run through the CLI path:
// 10 particles (l0 = 0.01 m; 10 x 10 on the square lattice) across a 0.1 m wide tank of 2 wall + 2 dummy layers, open top,
// solver mps_fluid, water density 1000, viscosity 1e-6. Each test changes what it needs.
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "ryushi/case/particle_run.hpp"
#include "ryushi/case/registry.hpp"

namespace ryushi::test {

struct WaterTank {
  std::string name;                        ///< simulation.name; empty: none
  std::string end_time = "0.1";
  std::string time_step;                   ///< empty: the automatic step
  std::string gravity = "[0.0, -9.81]";
  std::string domain_max = "[0.3, 0.3]";
  std::string output = "picture = false";  ///< the lines of [output]
  double water_height = 0.1;               ///< m
  double tank_height = 0.2;                ///< m
  std::string tables;                      ///< appended: [mps_fluid], [boundary.*], [probes.*], ...
  std::string lattice;                     ///< of water and tank; empty: the default packing
};

inline std::string water_tank_case(const WaterTank& t) {
  std::ostringstream s;
  const std::string lattice_line = t.lattice.empty() ? "" : "lattice = \"" + t.lattice + "\"\n";
  s << "[simulation]\n";
  if (!t.name.empty()) s << "name = \"" << t.name << "\"\n";
  s << "dimension = 2\nsolver = \"mps_fluid\"\nparticle_spacing = 0.01\n";
  if (!t.time_step.empty()) s << "time_step = " << t.time_step << "\n";
  s << "end_time = " << t.end_time << "\ndomain_min = [-0.1, -0.1]\ndomain_max = " << t.domain_max
    << "\ngravity = " << t.gravity << "\n[output]\n" << t.output << "\n"
    << "[materials.water]\nmodel = \"fluid\"\ndensity = 1000.0\nkinematic_viscosity = 1e-6\n"
    << "[bodies.water]\nkind = \"fluid\"\nmaterial = \"water\"\n" << lattice_line
    << "shape = { type = \"rectangle\", min = [0.0, 0.0], max = [0.1, " << t.water_height << "] }\n"
    << "[bodies.tank]\nkind = \"wall\"\nplacement = \"outside\"\nwall_layers = 2\ndummy_layers = 2\n" << lattice_line
    << "open_sides = [\"ymax\"]\n"
    << "shape = { type = \"rectangle\", min = [0.0, 0.0], max = [0.1, " << t.tank_height << "] }\n"
    << t.tables;
  return s.str();
}

/// A finished 2D run: the simulation (for its particles) and its summary.
struct FinishedRun {
  std::unique_ptr<cases::Simulation> sim;
  io::RunSummary summary;
  const scheme::Context<2>& ctx() const { return dynamic_cast<const cases::ParticleRun<2>&>(*sim).context(); }
};

/// Runs a case text as NAME.toml, quietly, into the temporary directory ryushi_fluid_NAME.
inline FinishedRun run_case_text(const std::string& text, const std::string& name) {
  FinishedRun f;
  f.sim = cases::make_simulation(cases::parse_case(text, name + ".toml", {}));
  std::ostringstream log;
  cases::RunOptions options;
  options.output_dir = std::filesystem::temp_directory_path() / ("ryushi_fluid_" + name);
  options.progress = false;
  options.log = &log;
  f.summary = f.sim->run(options).summary;
  return f;
}

}  // namespace ryushi::test
