# Needs the MuJoCo side; skipped in core-only builds.
if(NOT TARGET octamp_sim OR NOT OCTAMP_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(bench_scenario bench_scenario.cpp)
target_link_libraries(bench_scenario PRIVATE octamp::sim benchmark::benchmark octamp_warnings)
