cmake_minimum_required(VERSION 3.22)
project(octamp VERSION 0.1.0 LANGUAGES CXX)

# octamp: object-centered task and motion planning testbed (see docs/ and ../shared/DESIGN.md).
# Dependencies point one way: app -> experiments -> sim -> core. core builds without MuJoCo.

option(OCTAMP_BUILD_SIM "Build the MuJoCo side (sim/, experiments that need it)" ON)
option(OCTAMP_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(OCTAMP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(OCTAMP_WERROR "Treat warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are a property of our own targets, never pushed onto consumers.
add_library(octamp_warnings INTERFACE)
# -Wno-restrict: GCC 12 false positives inside <string> (GCC bug 105329).
target_compile_options(octamp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-restrict
                       $<$<BOOL:${OCTAMP_WERROR}>:-Werror>)

# Source root: headers are included as "core/pddl/parser.hpp", "sim/world/model.hpp", ...
set(OCTAMP_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
# Data folders resolved at run time relative to this root unless OCTAMP_DATA_DIR is set.
set(OCTAMP_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE PATH "Folder holding models/ and scenarios/")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)

add_subdirectory(core)

if(OCTAMP_BUILD_SIM)
  find_package(mujoco 2.2 REQUIRED)
  add_subdirectory(sim)
endif()

add_subdirectory(experiments)
add_subdirectory(app)

if(OCTAMP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
