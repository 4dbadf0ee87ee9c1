// libFuzzer entry point (clang -fsanitize=fuzzer; cmake -DRYUSHI_FUZZ=ON, docs/fuzzing.md).
// RYUSHI_FUZZ_BASE: the folder of the seed cases the overrides target names (default: the
// source tree).
#include <cstdlib>
#include <string>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = std::getenv("RYUSHI_FUZZ_BASE") ? std::getenv("RYUSHI_FUZZ_BASE") : RYUSHI_SOURCE_DIR;
  ryushi::fuzz::run_input(data, size, base);
  return 0;
}
