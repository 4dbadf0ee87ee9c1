// The checkpoint file (case/checkpoint.hpp): an exact round trip, and every way a file can be
// wrong (another case, another format version, cut short, a flipped byte) an InputError naming it.
#include "ryushi/case/checkpoint.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ryushi/core/error.hpp"

namespace ryushi::cases {
namespace {

namespace fs = std::filesystem;

RunCheckpoint sample() {
  RunCheckpoint c;
  c.version = "0.1.0";
  c.fingerprint = "2D; solvers mps_fluid; 10 particles at the start";
  c.time = 0.125;
  c.step = 42;
  c.snapshot = 3;
  c.loop.next_output = 0.2;
  c.loop.next_probe = 0.13;
  c.loop.next_checkpoint = 0.25;
  c.loop.speed_limit = 47.5;
  c.loop.first_limit = 4e-3;
  c.loop.written = false;
  c.loop.probed = true;
  c.pvd = {{0.0, "snapshots/a_000000.vtu"}, {0.1, "snapshots/a_000001.vtu"}};
  c.probes = {{"front", 7, 321}};
  c.local_count = 2;
  c.next_id = 11;
  c.fields = {{"position", ScalarType::float64, 2, std::vector<unsigned char>(32, 7)},
              {"kind", ScalarType::uint8, 1, {0, 1}}};
  c.schemes = {{"mps_fluid", {{"counters", {1.0, -0.0, 5e-324}}}}};
  c.couplings = {};
  return c;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ryushi_checkpoint_" + name);
  fs::remove(p);
  return p;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_all(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

std::string input_error(const fs::path& p, const std::string& fingerprint) {
  try {
    read_checkpoint(p, fingerprint);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Checkpoint, RoundTripIsExact) {
  const auto p = scratch("round_trip");
  const RunCheckpoint c = sample();
  write_checkpoint(p, c);
  const RunCheckpoint r = read_checkpoint(p, c.fingerprint);
  EXPECT_EQ(r.version, c.version);
  EXPECT_EQ(r.time, c.time);
  EXPECT_EQ(r.step, c.step);
  EXPECT_EQ(r.snapshot, c.snapshot);
  EXPECT_EQ(r.loop.next_output, c.loop.next_output);
  EXPECT_EQ(r.loop.next_probe, c.loop.next_probe);
  EXPECT_EQ(r.loop.next_checkpoint, c.loop.next_checkpoint);
  EXPECT_EQ(r.loop.speed_limit, c.loop.speed_limit);
  EXPECT_EQ(r.loop.first_limit, c.loop.first_limit);
  EXPECT_EQ(r.loop.written, c.loop.written);
  EXPECT_EQ(r.loop.probed, c.loop.probed);
  ASSERT_EQ(r.pvd.size(), 2u);
  EXPECT_EQ(r.pvd[1].file, "snapshots/a_000001.vtu");
  ASSERT_EQ(r.probes.size(), 1u);
  EXPECT_EQ(r.probes[0].rows, 7u);
  EXPECT_EQ(r.probes[0].bytes, 321u);
  EXPECT_EQ(r.local_count, 2);
  EXPECT_EQ(r.next_id, 11);
  ASSERT_EQ(r.fields.size(), 2u);
  EXPECT_EQ(r.fields[0].bytes, c.fields[0].bytes);
  EXPECT_EQ(r.fields[1].type, ScalarType::uint8);
  const auto& counters = r.schemes.at(0).second.at("counters");
  EXPECT_EQ(counters[2], 5e-324);
  EXPECT_TRUE(std::signbit(counters[1]));
}

TEST(Checkpoint, AnotherCaseIsRefusedNamingBoth) {
  const auto p = scratch("other_case");
  write_checkpoint(p, sample());
  const std::string m = input_error(p, "3D; solvers static_solid");
  EXPECT_NE(m.find("written for another case: 2D; solvers mps_fluid"), std::string::npos) << m;
  EXPECT_NE(m.find("this case: 3D; solvers static_solid"), std::string::npos) << m;
}

TEST(Checkpoint, AnotherFormatVersionIsRefused) {
  const auto p = scratch("version");
  write_checkpoint(p, sample());
  std::string bytes = read_all(p);
  bytes[std::string("ryushi-checkpoint\n").size()] = 9;  // the format version's low byte
  write_all(p, bytes);
  const std::string m = input_error(p, sample().fingerprint);
  EXPECT_NE(m.find("format version 9, this ryushi reads version 1 only"), std::string::npos) << m;
}

TEST(Checkpoint, ACutOrFlippedFileIsRefused) {
  const auto p = scratch("damaged");
  write_checkpoint(p, sample());
  const std::string whole = read_all(p);
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, whole.size() / 2, whole.size() - 1}) {
    write_all(p, whole.substr(0, cut));
    const std::string m = input_error(p, sample().fingerprint);
    EXPECT_TRUE(m.find("not a ryushi checkpoint") != std::string::npos ||
                m.find("truncated or corrupt") != std::string::npos) << cut << ": " << m;
  }
  std::string flipped = whole;
  flipped[whole.size() / 2] ^= 0x40;
  write_all(p, flipped);
  const std::string m = input_error(p, sample().fingerprint);
  EXPECT_NE(m.find("truncated or corrupt (its checksum does not match)"), std::string::npos) << m;
  EXPECT_NE(m.find(p.string()), std::string::npos) << m;
}

TEST(Checkpoint, AMissingFileSaysWhereOneComesFrom) {
  const std::string m = input_error(scratch("missing"), "x");
  EXPECT_NE(m.find("cannot be read (no checkpoint there: output.checkpoint_interval writes one)"), std::string::npos) << m;
}

}  // namespace
}  // namespace ryushi::cases
