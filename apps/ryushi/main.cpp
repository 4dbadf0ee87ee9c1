// ryushi: the command line.
//   ryushi run CASE [-o DIR | --restart DIR] [--threads N] [--set key=value]... [--quiet]
//   ryushi check CASE [--set key=value]...
//   ryushi --version
// Any error ends with a one-line message on stderr and a non-zero exit code; SIGINT/SIGTERM end
// a run after its current step with summary.json "status": "interrupted" and exit code 130/143.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>

#include "ryushi/case/simulation.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/core/interrupt.hpp"
#include "ryushi/core/parallel.hpp"

namespace fs = std::filesystem;

namespace {

/// scripts/render.py beside the build tree's source, or RYUSHI_RENDER if set.
fs::path render_script() {
  if (const char* env = std::getenv("RYUSHI_RENDER")) return env;
  return fs::path(RYUSHI_SOURCE_DIR) / "scripts" / "render.py";
}

/// Render the last snapshot to PNG; a missing Python/matplotlib is a warning, not an error.
bool render_picture(const fs::path& vtu, const std::string& field, const fs::path& png, bool quiet) {
  const fs::path script = render_script();
  if (!fs::exists(script) || !fs::exists("/usr/bin/python3")) {
    if (!quiet) std::cerr << "ryushi: no picture (" << script.string() << " or /usr/bin/python3 missing)\n";
    return false;
  }
  const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' -f '{}' -o '{}' > /dev/null 2>&1",
                                      script.string(), vtu.string(), field, png.string());
  if (std::system(cmd.c_str()) != 0) {
    if (!quiet) std::cerr << "ryushi: the picture could not be rendered (" << cmd << ")\n";
    return false;
  }
  return true;
}

int run_case(const std::string& case_file, const std::string& out_dir, const std::string& restart_dir, int threads,
             const std::vector<std::string>& overrides, bool quiet) {
  if (threads > 0) ryushi::set_num_threads(threads);
  const auto spec = ryushi::cases::read_case(case_file, overrides);
  auto sim = ryushi::cases::make_simulation(spec);
  const std::string name = spec.simulation.name.empty() ? fs::path(case_file).stem().string() : spec.simulation.name;
  if (!restart_dir.empty() && !out_dir.empty())
    throw ryushi::InputError("--restart DIR goes on in DIR: give no -o with it");
  const fs::path out = !restart_dir.empty() ? fs::path(restart_dir) : out_dir.empty() ? fs::path("out") / name : fs::path(out_dir);
  if (!quiet) {
    std::cout << fmt::format("ryushi {}: case '{}' ({}D, solver '{}'), {} particles, {} threads\n",
                             RYUSHI_VERSION, name, sim->dimension(), spec.solver_label(),
                             sim->particle_count(), ryushi::num_threads())
              << sim->describe();
  }
  ryushi::cases::RunOptions options;
  options.output_dir = out;
  options.progress = !quiet;
  options.terminal = isatty(STDERR_FILENO) != 0;
  options.restart = !restart_dir.empty();
  const auto result = sim->run(options);
  if (result.signal != 0) {
    if (!quiet) std::cout << "Run summary:     " << fs::absolute(result.summary_file).string() << " (interrupted)\n";
    return 128 + result.signal;
  }

  bool picture = false;
  const fs::path png = out / (name + ".png");
  if (spec.output.picture) picture = render_picture(result.last_snapshot, spec.output.picture_field, png, quiet);
  if (!quiet) {
    std::cout << fmt::format("done: {} steps, simulated {:.4g} s in {:.3g} s wall\n", result.summary.steps,
                             result.summary.simulated_time, result.summary.wall_time_s);
    const auto removed = result.summary.statistics.find("fluid_particles_removed");
    if (removed != result.summary.statistics.end() && removed->second > 0)
      std::cout << fmt::format("note: {} fluid particles left the domain and were removed (simulation.outside_domain)\n",
                               removed->second);
    std::cout << "ParaView series: " << fs::absolute(result.pvd).string() << "\n";
    if (picture) std::cout << "Picture:         " << fs::absolute(png).string() << "\n";
    std::cout << "Run summary:     " << fs::absolute(result.summary_file).string() << "\n";
  }
  return 0;
}

int check_case(const std::string& case_file, const std::vector<std::string>& overrides) {
  const auto spec = ryushi::cases::read_case(case_file, overrides);
  auto sim = ryushi::cases::make_simulation(spec);
  sim->prepare();
  std::cout << fmt::format("{}: ok ({}D, solver '{}', {} bodies, {} particles)\n", case_file, sim->dimension(),
                           spec.solver_label(), spec.bodies.size(), sim->particle_count())
            << sim->describe();
  for (const auto& w : sim->warnings()) std::cout << "warning: " << w << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ryushi: particle-method (MPS) simulator for free-surface flow, structures and their coupling"};
  app.set_version_flag("--version", std::string("ryushi ") + RYUSHI_VERSION);
  app.require_subcommand(1);

  std::string case_file, out_dir, restart_dir;
  int threads = 0;
  bool quiet = false;
  std::vector<std::string> overrides;

  auto* run = app.add_subcommand("run", "Run a case and write its output");
  run->add_option("case", case_file, "Case file (TOML)")->required();
  run->add_option("-o,--output", out_dir, "Output directory (default: out/<case name>)");
  run->add_option("--restart", restart_dir,
                  "Go on from the checkpoint in DIR (an earlier run's output directory) and write on there");
  run->add_option("--threads", threads, "Number of threads (default: all cores)")->check(CLI::PositiveNumber);
  run->add_option("--set", overrides, "Override a case key: --set simulation.end_time=0.5")->take_all()->allow_extra_args(false);
  run->add_flag("-q,--quiet", quiet, "No progress line or messages, only errors");

  auto* check = app.add_subcommand("check", "Parse and validate a case, build its particles, run nothing");
  check->add_option("case", case_file, "Case file (TOML)")->required();
  check->add_option("--set", overrides, "Override a case key")->take_all()->allow_extra_args(false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  ryushi::install_interrupt_handlers();
  try {
    if (*run) return run_case(case_file, out_dir, restart_dir, threads, overrides, quiet);
    if (*check) return check_case(case_file, overrides);
  } catch (const ryushi::Error& e) {
    std::cerr << "ryushi: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "ryushi: error: out of memory: the run needed more than the machine could give, beyond the "
                 "estimate that let it start (docs/case-format.md, simulation.max_memory); a larger "
                 "simulation.particle_spacing or an iterative linear solver needs less\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ryushi: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
