# octamp::core — everything symbolic and mathematical. Never MuJoCo or GL (checked in CI).
#
# octamp::planning is the part of core that needs nothing but the standard library (PDDL,
# grounding, search, symbolic initial states). The planner command links only it, statically,
# so `octamp plan` starts without loading shared libraries it does not use.
add_library(octamp_planning STATIC)
add_library(octamp::planning ALIAS octamp_planning)
target_compile_features(octamp_planning PUBLIC cxx_std_20)
target_include_directories(octamp_planning PUBLIC $<BUILD_INTERFACE:${OCTAMP_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/octamp>)
target_link_libraries(octamp_planning PRIVATE $<BUILD_INTERFACE:octamp_warnings>)
set(OCTAMP_PLANNING_MODULES installation pddl planning statespace)

add_library(octamp_core)
add_library(octamp::core ALIAS octamp_core)
target_compile_features(octamp_core PUBLIC cxx_std_20)
target_include_directories(octamp_core PUBLIC $<BUILD_INTERFACE:${OCTAMP_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/octamp>)
target_link_libraries(octamp_core PUBLIC octamp::planning Eigen3::Eigen SQLite::SQLite3 PRIVATE nlohmann_json::nlohmann_json
                                                                                             $<BUILD_INTERFACE:octamp_warnings>)

# One folder per module; each folder's CMakeLists.txt adds its sources with target_sources()
# to octamp_core, or to octamp_planning for the modules listed above.
file(GLOB _core_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir IN LISTS _core_modules)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
