# bench_learning: the paper's action-grounding timings (schema query, traversal, trajectory
# generation with DMP and LDS) measured on core alone.
if(OCTAMP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_learning bench_learning.cpp)
  target_link_libraries(bench_learning PRIVATE octamp::core benchmark::benchmark octamp_warnings)
endif()
