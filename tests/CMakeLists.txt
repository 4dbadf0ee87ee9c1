find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per source folder: tests/unit/<concern>/*.cpp -> test_<concern>.
file(GLOB unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${unit_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(concern ${dir} NAME)
    file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(test_sources)
      add_executable(test_${concern} ${test_sources})
      target_link_libraries(test_${concern} PRIVATE ryushi_lib ryushi_test_support GTest::gtest GTest::gtest_main)
      target_include_directories(test_${concern} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_compile_definitions(test_${concern} PRIVATE
        RYUSHI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      gtest_discover_tests(test_${concern} DISCOVERY_TIMEOUT 60
        PROPERTIES LABELS "unit;${concern}")
    endif()
  endif()
endforeach()

# The layers of src/ryushi: no include runs upward (docs/architecture.md).
add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py)
set_tests_properties(layers PROPERTIES LABELS "unit")

# Regression tests: the CLI on every case under cases/, coarse.
add_subdirectory(regression)

# The fuzzer of the case reader, --set overrides and the CSV import.
add_subdirectory(fuzz)
