// The reader's keys and errors of the probes, the probe registry, and the probe cadence of
// [output] probe_interval.
#include <gtest/gtest.h>

#include "probe_run_util.hpp"
#include "probe_test_util.hpp"
#include "ryushi/case/probe_registry.hpp"
#include "ryushi/case/registry.hpp"

namespace ryushi::cases {
namespace {

using namespace test;

TEST(ProbeRegistry, EveryReaderTypeIsBuilt) {
  const Registry& r = builtin_registry();
  for (const auto& p : r.probes) {
    io::ProbeSpec spec =
        probe_spec(p.schema.type, {Kind::fluid}, {{"point", {0.5, 0.5}}, {"radius", {0.1}}, {"direction", {1, 0}}});
    spec.field = "pressure";
    // crack_length names a crack of a body of the case.
    io::CaseSpec with_crack;
    with_crack.bodies.emplace_back().cracks.push_back({"c", {{0.0, 0.0}, {1.0, 0.0}}, {}});
    scheme::ProbeSetup setup = setup2;
    if (p.schema.type == "crack_length") {
      spec.options["crack"] = "c";
      setup.spec = &with_crack;
    }
    EXPECT_NO_THROW(make_probe<2>(spec, setup, r)) << p.schema.type;
  }
  auto unknown = probe_spec("sonar", {Kind::fluid});
  EXPECT_THROW(make_probe<2>(unknown, setup2, r), InputError);
}

std::string error_of(const std::string& text, const std::vector<std::string>& set = {}) {
  return message_of([&] { cases::parse_case(text, "case.toml", set); });
}

TEST(ProbeReader, KeysAndErrors) {
  const auto spec = cases::parse_case(
      tank_case(), "case.toml",
      {"probes.p.type=\"pressure\"", "probes.p.point=[0.05, \"5 mm\"]", "probes.p.radius=\"15 mm\"",
       "probes.p.region.kinds=[\"fluid\"]", "output.probe_interval=\"5 ms\""});
  ASSERT_EQ(spec.probes.size(), 3u);
  const auto& p = spec.probes[2];
  EXPECT_EQ(p.type, "pressure");
  EXPECT_EQ(p.values.at("point"), (std::vector<Real>{0.05, 0.005}));
  EXPECT_DOUBLE_EQ(p.values.at("radius").at(0), 0.015);
  EXPECT_DOUBLE_EQ(spec.output.probe_interval.value(), 0.005);
  EXPECT_FALSE(cases::parse_case(tank_case(), "case.toml").output.probe_interval.has_value());

  const std::vector<std::string> pressure = {"probes.p.type=\"pressure\"", "probes.p.point=[0.05, 0.005]",
                                             "probes.p.region.kinds=[\"fluid\"]"};
  std::string e = error_of(tank_case(), pressure);
  EXPECT_NE(e.find("key 'probes.p.radius': missing required key"), std::string::npos) << e;
  auto three = pressure;
  three[1] = "probes.p.point=[0.05, 0.005, 0.1]";
  three.push_back("probes.p.radius=0.01");
  e = error_of(tank_case(), three);
  EXPECT_NE(e.find("key 'probes.p.point'"), std::string::npos) << e;
  EXPECT_NE(e.find("2"), std::string::npos) << e;
  e = error_of(tank_case(), {"probes.front.radius=0.01"});
  EXPECT_NE(e.find("key 'probes.front.radius': unknown key"), std::string::npos) << e;
  e = error_of(tank_case(), {"probes.front.direction=\"east\""});
  EXPECT_NE(e.find("key 'probes.front.direction'"), std::string::npos) << e;
  e = error_of(tank_case(), {"output.probe_interval=-0.1"});
  EXPECT_NE(e.find("key 'output.probe_interval': must be >= 0"), std::string::npos) << e;
  // Range checks of the builders: when the run is built (`ryushi check`).
  const auto zero = cases::parse_case(tank_case(), "case.toml", {"probes.front.direction=[0, 0]"});
  e = message_of([&] { make_simulation(zero); });
  EXPECT_NE(e.find("probe 'front': key 'direction' must not be zero"), std::string::npos) << e;
}

TEST(ProbeCadence, ProbeIntervalSamplesIndependentlyOfSnapshots) {
  // dt = 1 ms fixed; end 50.5 ms: steps land on 1, 2, ... 49 ms, then the last 1.5 ms is split
  // in two (time_step.cpp avoids a sliver): 49.75, 50.5 ms. A sample at t = 0, at the first
  // step at or after each multiple of the interval, and at the last step.
  const fs::path out = scratch("interval");
  run_tank("interval", {"output.probe_interval=0.01"});
  expect_times(times_of(out / "probes" / "front.csv"), {0, 0.01, 0.02, 0.03, 0.04, 0.0505});
  run_tank("interval", {"output.probe_interval=0.0125"});
  expect_times(times_of(out / "probes" / "front.csv"), {0, 0.013, 0.025, 0.038, 0.0505});
  const auto rows = rows_of(out / "probes" / "floor.csv");
  ASSERT_EQ(rows.at(0).size(), 3u);  // time, fx, fy

  // Unset: with the snapshots (every 20 ms, and the last step).
  run_tank("interval", {});
  expect_times(times_of(out / "probes" / "front.csv"), {0, 0.02, 0.04, 0.0505});

  // 0: every step.
  const RunResult every = run_tank("interval", {"output.probe_interval=0"});
  const auto t = times_of(out / "probes" / "front.csv");
  ASSERT_EQ(static_cast<long>(t.size()), every.summary.steps + 1);
  EXPECT_NEAR(t.at(49), 0.049, 1e-12);
  EXPECT_NEAR(t.at(50), 0.04975, 1e-12);
  EXPECT_NEAR(t.back(), 0.0505, 1e-12);
  fs::remove_all(out);
}

}  // namespace
}  // namespace ryushi::cases
