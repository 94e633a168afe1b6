# GoogleTest suites, one file per unit under test, registered with ctest.
include(GoogleTest)

# The sim tests that take seconds, not minutes, even under ASan + UBSan: CI builds just these
# (target octamp_quick_sim_tests) in a sanitized build and runs them (ctest -L quick-sim).
add_custom_target(octamp_quick_sim_tests)

# octamp_add_test(NAME source.cpp LIBS ... [QUICK_SIM]) — one CMake line per test file.
function(octamp_add_test name source)
  cmake_parse_arguments(ARG "QUICK_SIM" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main octamp_warnings)
  target_compile_definitions(${name} PRIVATE OCTAMP_SOURCE_DIR="${OCTAMP_SOURCE_ROOT}")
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
    if(NOT OCTAMP_BUILD_SIM AND NOT _dir MATCHES "/core$")
      continue()
    endif()
    add_subdirectory(${_dir})
  endif()
endforeach()
