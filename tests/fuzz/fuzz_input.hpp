#pragma once
// One fuzz input, run as `ryushi check` would (tests/fuzz/README in docs/fuzzing.md). The first
// byte picks the target, the rest is its input:
//   case       a case file's text: parsed, its particles built, every scheme, coupling and
//              probe prepared (cases::make_simulation, Simulation::prepare);
//   overrides  lines of --set key=value applied to a seed case (the first line names it);
//   csv        a particle CSV, read as a 2D and as a 3D file.
// An input may fail only with a ryushi::Error (a clear message); any other exception aborts,
// so that the fuzzer (libFuzzer, or tests/fuzz/fuzz_driver.cpp) reports it as a finding, as
// it does a crash, a sanitizer report or a hang.
#include <cstddef>
#include <cstdint>
#include <string>

namespace ryushi::fuzz {

enum class Target : std::uint8_t { case_text = 0, overrides = 1, csv = 2 };

enum class Outcome { accepted, rejected };

/// Runs one input: accepted, or rejected with a ryushi::Error; aborts otherwise.
/// `base_dir`: where relative csv_file names and seed cases are looked up.
Outcome run_input(const std::uint8_t* data, std::size_t size, const std::string& base_dir);

}  // namespace ryushi::fuzz
