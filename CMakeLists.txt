cmake_minimum_required(VERSION 3.25)
project(ryushi VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Portable release flags: -O3, no -march=native (binaries run on any x86-64).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(RYUSHI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RYUSHI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RYUSHI_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RYUSHI_FUZZ "Build the libFuzzer target tests/fuzz (clang only, docs/fuzzing.md)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(RYUSHI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library: every .cpp under src/ryushi (one folder per concern).
file(GLOB_RECURSE RYUSHI_SOURCES CONFIGURE_DEPENDS src/ryushi/*.cpp)
add_library(ryushi_lib ${RYUSHI_SOURCES})
set_target_properties(ryushi_lib PROPERTIES OUTPUT_NAME ryushi)
target_include_directories(ryushi_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(ryushi_lib PUBLIC RYUSHI_VERSION="${PROJECT_VERSION}"
                                             EIGEN_MPL2_ONLY)
target_link_libraries(ryushi_lib PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus fmt::fmt
                                        OpenMP::OpenMP_CXX)
# Optional: SuiteSparse UMFPACK for the "umfpack" linear solver (Debian libsuitesparse-dev).
find_library(UMFPACK_LIBRARY umfpack)
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)
if(UMFPACK_LIBRARY AND UMFPACK_INCLUDE_DIR)
  target_link_libraries(ryushi_lib PUBLIC ${UMFPACK_LIBRARY})
  target_include_directories(ryushi_lib PUBLIC ${UMFPACK_INCLUDE_DIR})
  target_compile_definitions(ryushi_lib PUBLIC RYUSHI_HAVE_UMFPACK)
else()
  message(STATUS "UMFPACK not found: linear solver 'umfpack' disabled")
endif()
# Optional: hypre BoomerAMG for the "gmres_amg", "bicgstab_amg", "cg_amg" linear solvers (Debian
# libhypre-dev, which brings OpenMPI; used sequentially, no mpirun needed).
option(RYUSHI_WITH_HYPRE "Use hypre for the AMG linear solvers if it is found" ON)
if(RYUSHI_WITH_HYPRE)
  find_library(HYPRE_LIBRARY HYPRE)
  find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API of MPI only
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(RYUSHI_WITH_HYPRE AND HYPRE_LIBRARY AND HYPRE_INCLUDE_DIR AND MPI_CXX_FOUND)
  # Only hypre_amg.cpp sees hypre and MPI headers (the rest of the library keeps its flags).
  set_source_files_properties(src/ryushi/linsolve/hypre_amg.cpp PROPERTIES
    COMPILE_DEFINITIONS RYUSHI_HAVE_HYPRE
    INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR};${MPI_CXX_INCLUDE_DIRS}")
  target_link_libraries(ryushi_lib PUBLIC ${HYPRE_LIBRARY} ${MPI_CXX_LIBRARIES})
else()
  message(STATUS "hypre (or MPI) not found: linear solvers 'gmres_amg', 'bicgstab_amg', 'cg_amg' disabled")
endif()

add_executable(ryushi apps/ryushi/main.cpp)
target_link_libraries(ryushi PRIVATE ryushi_lib CLI11::CLI11)
target_compile_definitions(ryushi PRIVATE RYUSHI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Fixtures shared by the tests and the benchmarks (model linear systems), not part of the library.
if(RYUSHI_BUILD_TESTS OR RYUSHI_BUILD_BENCH)
  add_library(ryushi_test_support STATIC tests/support/model_problems.cpp)
  target_include_directories(ryushi_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(ryushi_test_support PUBLIC ryushi_lib)
endif()

if(RYUSHI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(validation)
endif()
if(RYUSHI_BUILD_BENCH AND NOT RYUSHI_SANITIZE)
  add_subdirectory(bench)
endif()
