# Fuzzing (docs/fuzzing.md). fuzz_driver: the mutation fuzzer every build has; CTest runs it for
# a fixed, seeded budget (under ASan + UBSan in scripts/test.sh). With clang and
# -DRYUSHI_FUZZ=ON, fuzz_libfuzzer: the same inputs under libFuzzer.
add_library(ryushi_fuzz_input STATIC fuzz_input.cpp)
target_link_libraries(ryushi_fuzz_input PUBLIC ryushi_lib)

add_executable(fuzz_driver fuzz_driver.cpp)
target_link_libraries(fuzz_driver PRIVATE ryushi_fuzz_input)

file(GLOB fuzz_seeds ${PROJECT_SOURCE_DIR}/cases/*/case.toml ${PROJECT_SOURCE_DIR}/cases/*/*.csv
     ${PROJECT_SOURCE_DIR}/tests/regression/bad/*.toml ${PROJECT_SOURCE_DIR}/tests/regression/bad/*.csv)
# 3000 inputs, seed 1: a few seconds in Release, about a minute under ASan.
add_test(NAME fuzz.check COMMAND fuzz_driver --base ${PROJECT_SOURCE_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_out
                                 --runs 3000 --seed 1 --timeout 120 ${fuzz_seeds})
set_tests_properties(fuzz.check PROPERTIES LABELS "regression")

if(RYUSHI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RYUSHI_FUZZ=ON needs clang (libFuzzer): CXX=clang++ cmake -DRYUSHI_FUZZ=ON ...")
  endif()
  add_executable(fuzz_libfuzzer libfuzzer_main.cpp)
  target_compile_definitions(fuzz_libfuzzer PRIVATE RYUSHI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_libfuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_libfuzzer PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_libfuzzer PRIVATE ryushi_fuzz_input)
endif()
