cmake_minimum_required(VERSION 3.22)
project(octamp VERSION 0.7.0 LANGUAGES CXX)

# octamp: object-centered task and motion planning testbed (see docs/ and ../shared/DESIGN.md).
# Dependencies point one way: app -> experiments -> sim -> core. core builds without MuJoCo.
# (experiments/batch's tables need only core, so they build and test without MuJoCo too.)

option(OCTAMP_BUILD_SIM "Build the MuJoCo side (sim/, experiments that need it)" ON)
option(OCTAMP_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(OCTAMP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(OCTAMP_WERROR "Treat warnings as errors" OFF)
option(OCTAMP_SANITIZE "Build everything with AddressSanitizer and UBSan (scripts/sanitize.sh)" OFF)
option(OCTAMP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies OCTAMP_SANITIZE)" OFF)
# Unity builds: every eight sources of a target compile as one, so Eigen, MuJoCo and the standard
# library are parsed once per eight files, not per file (a clean Release build 350 s -> 253 s on
# 2 cores). Off for an edit-compile loop, where one changed file then recompiles alone.
option(OCTAMP_UNITY_BUILD "Compile each target's sources eight to a translation unit" ON)
if(OCTAMP_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# The Python package (app/python): on where pybind11 and Python's headers are found. Its
# extension links the libraries into a shared object, so they are then compiled
# position-independent (app/python/CMakeLists.txt).
option(OCTAMP_PYTHON "Build the Python package octamp (pybind11-dev, python3-dev)" ON)
set(OCTAMP_WITH_PYTHON OFF)
if(OCTAMP_PYTHON AND OCTAMP_BUILD_SIM AND NOT OCTAMP_SANITIZE AND NOT OCTAMP_FUZZ)
  # Debian's interpreter, the one python3-numpy, python3-pytest and dist-packages belong to
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(OCTAMP_WITH_PYTHON ON)
  else()
    message(STATUS "octamp: no Python package (needs pybind11-dev and python3-dev)")
  endif()
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(OCTAMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OCTAMP_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(OCTAMP_SANITIZE ON)
  # coverage for libFuzzer in every object; the fuzz targets link the fuzzer itself
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(OCTAMP_SANITIZE)
  # a report is a failure: no recovery, a readable stack
  # (with clang, line tables only: the reports' stacks name file and line, and the CI's three
  # builds spend a fifth less time compiling than with full debug information)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g>)
  add_link_options(-fsanitize=address,undefined)
  set(OCTAMP_STATIC_PLANNER OFF CACHE BOOL "" FORCE)  # the sanitizers' runtimes are shared libraries
endif()

# Warnings are a property of our own targets, never pushed onto consumers.
add_library(octamp_warnings INTERFACE)
# -Wno-restrict: GCC 12 false positives inside <string> (GCC bug 105329).
target_compile_options(octamp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<BOOL:${OCTAMP_WERROR}>:-Werror>)

# Source root: headers are included as "core/pddl/parser.hpp", "sim/world/model.hpp", ...
set(OCTAMP_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
include(GNUInstallDirs)

# Data (models/, scenarios/, the figure script) is found at run time as share/octamp beside the
# executable (core/installation/data_location.hpp). In the build tree that folder links to the
# source's, so programs run from the build read the checkout and installed ones their prefix.
set(_octamp_build_data ${CMAKE_BINARY_DIR}/share/octamp)
file(MAKE_DIRECTORY ${_octamp_build_data}/scripts)
foreach(_entry models scenarios scripts/plot_figures.py)
  if(NOT EXISTS ${_octamp_build_data}/${_entry})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${_entry} ${_octamp_build_data}/${_entry} SYMBOLIC)
  endif()
endforeach()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
# every JSON file octamp reads or writes (reports, batch.json, summaries) goes through it
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(core)

if(OCTAMP_BUILD_SIM)
  find_package(mujoco 2.2 REQUIRED)
  add_subdirectory(sim)
endif()

add_subdirectory(experiments)
add_subdirectory(app)

# ---- install tree, package config, Debian package ----
set_target_properties(octamp_planning PROPERTIES EXPORT_NAME planning)
set_target_properties(octamp_core PROPERTIES EXPORT_NAME core)
set_target_properties(octamp_experiments PROPERTIES EXPORT_NAME experiments)
set(_octamp_libraries octamp_planning octamp_core octamp_experiments)
if(TARGET octamp_sim)
  set_target_properties(octamp_sim PROPERTIES EXPORT_NAME sim)
  set_target_properties(octamp_batch PROPERTIES EXPORT_NAME batch)
  list(APPEND _octamp_libraries octamp_sim octamp_batch)
endif()
install(TARGETS ${_octamp_libraries} EXPORT octampTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/octamp)
install(TARGETS octamp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET octamp-sim)
  install(TARGETS octamp-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# headers keep their source paths, as consumers include them: "core/pddl/parser.hpp"
# *_testing.hpp are the tests' view of a module's internals, not API
install(DIRECTORY core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/octamp FILES_MATCHING PATTERN "*.hpp"
        PATTERN "*_testing.hpp" EXCLUDE)
install(DIRECTORY experiments/batch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/octamp/experiments FILES_MATCHING PATTERN "*.hpp")
if(TARGET octamp_sim)
  install(DIRECTORY sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/octamp FILES_MATCHING PATTERN "*.hpp")
endif()
install(DIRECTORY models scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/octamp)
install(FILES scripts/plot_figures.py DESTINATION ${CMAKE_INSTALL_DATADIR}/octamp/scripts)

include(CMakePackageConfigHelpers)
set(OCTAMP_CONFIG_WITH_SIM ${OCTAMP_BUILD_SIM})
configure_package_config_file(scripts/cmake/octampConfig.cmake.in ${CMAKE_BINARY_DIR}/octampConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/octamp
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/octampConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(EXPORT octampTargets NAMESPACE octamp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/octamp)
install(FILES ${CMAKE_BINARY_DIR}/octampConfig.cmake ${CMAKE_BINARY_DIR}/octampConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/octamp)

# `cpack -G DEB` in the build folder: octamp_<version>_<arch>.deb. The libraries' dependencies
# come from dpkg-shlibdeps; libOSMesa is loaded at run time (the renderer), so it is named.
set(CPACK_PACKAGE_NAME octamp)
set(CPACK_PACKAGE_VENDOR "octamp developers")
set(CPACK_PACKAGE_CONTACT "octamp developers <octamp@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Object-centered task and motion planning testbed in MuJoCo")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6")
if(OCTAMP_WITH_PYTHON)
  # the extension is built for this interpreter's ABI; render() returns NumPy arrays
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${CPACK_DEBIAN_PACKAGE_DEPENDS}, python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}.99), python3-numpy")
endif()
# building against the installed package (find_package(octamp)) needs the headers these give
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, libsqlite3-dev, libmujoco-dev, libyaml-cpp-dev, libassimp-dev, liburdfdom-dev, libpng-dev")
include(CPack)

if(OCTAMP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(OCTAMP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
