# GoogleTest suites, one file per unit under test, registered with ctest.
include(GoogleTest)

# The sim tests that take seconds, not minutes, even under ASan + UBSan: CI builds just these
# (target octamp_quick_sim_tests) in a sanitized build and runs them (ctest -L quick-sim).
add_custom_target(octamp_quick_sim_tests)

# Every test file parses GoogleTest, Eigen and much of the standard library (and the sim tests
# MuJoCo's headers) again: half the build's CPU time went there. One precompiled header per
# side, reused by every test of that side, parses them once. GCC only: GCC ignores a PCH whose
# flags do not match and parses the headers as usual, clang refuses it.
option(OCTAMP_TEST_PCH "Precompile the headers every test includes (GCC)" ON)
set(_octamp_pch_headers <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <algorithm> <chrono> <cmath> <filesystem>
    <fstream> <map> <optional> <random> <set> <sstream> <string> <thread> <vector>)
# The tests' own code is compiled for compile time, not speed: the work they start (planning,
# physics, learning) runs in the libraries, optimised as usual, while -O3 on the test files
# themselves doubled their compile time. -Og keeps the debugger's view of them as well.
add_library(octamp_test_flags INTERFACE)
target_compile_options(octamp_test_flags INTERFACE $<$<AND:$<CXX_COMPILER_ID:GNU>,$<CONFIG:Release>>:-Og>)
if(OCTAMP_TEST_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_library(octamp_test_pch_core OBJECT pch_anchor.cpp)
  target_link_libraries(octamp_test_pch_core PRIVATE octamp::core GTest::gtest octamp_warnings octamp_test_flags)
  target_compile_definitions(octamp_test_pch_core PRIVATE OCTAMP_SOURCE_DIR="${OCTAMP_SOURCE_ROOT}")
  target_precompile_headers(octamp_test_pch_core PRIVATE ${_octamp_pch_headers})
  if(OCTAMP_BUILD_SIM)
    add_library(octamp_test_pch_sim OBJECT pch_anchor.cpp)
    target_link_libraries(octamp_test_pch_sim PRIVATE octamp::sim GTest::gtest octamp_warnings octamp_test_flags)
    target_compile_definitions(octamp_test_pch_sim PRIVATE OCTAMP_SOURCE_DIR="${OCTAMP_SOURCE_ROOT}")
    target_precompile_headers(octamp_test_pch_sim PRIVATE ${_octamp_pch_headers} <mujoco/mujoco.h>)
  endif()
endif()

# octamp_add_test(NAME source.cpp LIBS ... [QUICK_SIM]) — one CMake line per test file.
function(octamp_add_test name source)
  cmake_parse_arguments(ARG "QUICK_SIM" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main octamp_warnings octamp_test_flags)
  target_compile_definitions(${name} PRIVATE OCTAMP_SOURCE_DIR="${OCTAMP_SOURCE_ROOT}")
  if(TARGET octamp_test_pch_sim AND "octamp::sim" IN_LIST ARG_LIBS)
    target_precompile_headers(${name} REUSE_FROM octamp_test_pch_sim)
  elseif(TARGET octamp_test_pch_core)
    target_precompile_headers(${name} REUSE_FROM octamp_test_pch_core)
  endif()
  if(ARG_QUICK_SIM)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS quick-sim)
    add_dependencies(octamp_quick_sim_tests ${name})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Each area keeps its own list so modules can be added independently.
file(GLOB _test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir IN LISTS _test_areas)
  # tests/fuzz is built only by a fuzzing build (OCTAMP_FUZZ, the top-level CMakeLists)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt AND NOT _dir MATCHES "/fuzz$")
    if(NOT OCTAMP_BUILD_SIM AND NOT _dir MATCHES "/(core|experiments)$")
      continue()
    endif()
    add_subdirectory(${_dir})
  endif()
endforeach()
