#pragma once
// Helpers of the probe tests that run a small case: a 10 x 10 water tank (mps_fluid, dt = 1 ms
// fixed) with a wall_force and a surge_front probe, and CSV readers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ryushi/case/particle_run.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/case/registry.hpp"
#include "unit/fluid/water_tank_case.hpp"

namespace ryushi::cases::test {

namespace fs = std::filesystem;

/// The water tank of the fluid tests (unit/fluid/water_tank_case.hpp), named "tank", to
/// 0.0505 s at dt = 1 ms, snapshots every 0.02 s, with a floor-force and a front probe.
inline std::string tank_case() {
  ryushi::test::WaterTank t;
  t.name = "tank";
  t.time_step = "1e-3";
  t.end_time = "0.0505";
  t.domain_max = "[0.3, 0.4]";
  t.output = "interval = 0.02\npicture = false";
  t.tank_height = 0.3;
  t.tables = R"([probes.floor]
type = "wall_force"
region = { kinds = ["wall"], shape = { type = "rectangle", min = [-0.1, -0.1], max = [0.3, 0.0] } }

[probes.front]
type = "surge_front"
direction = [1, 0]
region = { kinds = ["fluid"] }
)";
  return ryushi::test::water_tank_case(t);
}

inline fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ryushi_probe_test_" + name);
  fs::remove_all(p);
  return p;
}

/// The rows of a CSV file as numbers (the header dropped).
inline std::vector<std::vector<double>> rows_of(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

inline std::vector<double> times_of(const fs::path& file) {
  std::vector<double> t;
  for (const auto& r : rows_of(file)) t.push_back(r.at(0));
  return t;
}

inline void expect_times(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << "row " << k;
}

inline RunResult run_tank(const std::string& name, const std::vector<std::string>& set) {
  set_num_threads(1);  // a 400-particle run: threads only add barrier waits
  auto spec = cases::parse_case(tank_case(), "case.toml", set);
  ParticleRun<2> run(spec);
  RunOptions options;
  options.output_dir = scratch(name);
  options.progress = false;
  return run.run(options);
}

}  // namespace ryushi::cases::test
