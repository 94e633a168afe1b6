# Speed of a batch against the physics it simulates: one run of a task's batch in-process,
# MuJoCo's share of it and the cost of stepping the same scene alone.
if(NOT OCTAMP_BUILD_SIM)
  return()
endif()
add_executable(bench_batch bench_batch.cpp)
target_link_libraries(bench_batch PRIVATE octamp::batch octamp::sim octamp_warnings)
target_compile_definitions(bench_batch PRIVATE OCTAMP_SOURCE_DIR="${OCTAMP_SOURCE_ROOT}")
