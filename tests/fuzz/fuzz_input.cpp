#include "fuzz_input.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "ryushi/case/registry.hpp"
#include "ryushi/case/simulation.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/geometry/particle_csv.hpp"

namespace ryushi::fuzz {
namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: an exception that is not a ryushi::Error: %s\n", what);
  std::abort();
}

void check_case(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  const auto spec = cases::parse_case(text, source, overrides);
  auto sim = cases::make_simulation(spec);
  sim->prepare();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void run_overrides(std::string_view text, const std::string& base_dir) {
  // (An input that names no readable seed case is run as accepted: nothing to check.)
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at <= text.size()) {
    const auto end = text.find('\n', at);
    lines.emplace_back(text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at));
    if (end == std::string_view::npos) break;
    at = end + 1;
  }
  if (lines.empty() || lines.front().empty() || lines.front().find("..") != std::string::npos) return;
  const std::string seed = base_dir + "/" + lines.front();
  const std::string case_text = read_file(seed);
  if (case_text.empty()) return;
  lines.erase(lines.begin());
  lines.push_back("simulation.max_memory=0.5");
  check_case(case_text, seed, lines);
}

/// Throws the 3D read's Error if both reads fail (the 2D one is read as a solid body's rows).
void run_csv(std::string_view text) {
  static const std::string path = "/tmp/ryushi_fuzz_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  bool read = false;
  try {
    geometry::read_particle_csv<2>(path, 0.01, Kind::solid);
    read = true;
  } catch (const Error&) {
  }
  try {
    geometry::read_particle_csv<3>(path, 0.01);
  } catch (const Error&) {
    if (!read) throw;
  }
}

}  // namespace

Outcome run_input(const std::uint8_t* data, std::size_t size, const std::string& base_dir) {
  if (size == 0) return Outcome::rejected;
  const auto target = static_cast<Target>(data[0] % 3);
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (target) {
      case Target::case_text:
        // At most 0.5 GB of particles, so that every input is quick (the override target sets it too).
        check_case(std::string(text), base_dir + "/fuzz_case.toml", {"simulation.max_memory=0.5"});
        break;
      case Target::overrides: run_overrides(text, base_dir); break;
      case Target::csv: run_csv(text); break;
    }
  } catch (const Error&) {
    return Outcome::rejected;  // the expected outcome of a bad input
  } catch (const std::exception& e) {
    finding(e.what());
  } catch (...) {
    finding("(not a std::exception)");
  }
  return Outcome::accepted;
}

}  // namespace ryushi::fuzz
