# Google Benchmark programs (bench/run.sh builds Release and runs them with 2 threads).
find_package(benchmark REQUIRED)
foreach(name bench_neighbors bench_operators bench_stream bench_linsolve)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ryushi_lib ryushi_test_support benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# One timed static-solid solve per run (no Google Benchmark loop: one case is seconds to a
# minute); bench/solid_scaling.sh drives it over sizes and solvers.
add_executable(bench_solid bench_solid.cpp)
target_link_libraries(bench_solid PRIVATE ryushi_lib)

# One timed run of the MPS fluid step on a 2D or 3D dam break, split into its parts (CSV line);
# bench/fluid_scaling.sh runs it over N and solvers.
add_executable(bench_fluid bench_fluid.cpp)
target_link_libraries(bench_fluid PRIVATE ryushi_lib)
target_compile_definitions(bench_fluid PRIVATE RYUSHI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
