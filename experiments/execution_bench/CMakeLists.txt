# Speed of the execution loop: one problem end to end, the loop's share of each
# control step, grounding an action context.
if(NOT OCTAMP_BUILD_SIM)
  return()
endif()
add_executable(bench_execution bench_execution.cpp)
target_link_libraries(bench_execution PRIVATE octamp::sim octamp_warnings)
target_compile_definitions(bench_execution PRIVATE OCTAMP_SOURCE_DIR="${OCTAMP_SOURCE_ROOT}")
