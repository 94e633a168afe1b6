# Where this octamp came from (version, commit) and where it reads models/ and scenarios/.
# Part of octamp::planning: the static planner prints `octamp --version` and reads the examples.
target_sources(octamp_planning PRIVATE build_version.cpp data_location.cpp interruption.cpp)

# The version a build reports (octamp --version, summary.json): the project version and, from
# a checkout, the commit being built. Written at every build into a generated header that only
# changes (and so only recompiles build_version.cpp) when the commit does.
set(_octamp_version_header ${CMAKE_BINARY_DIR}/generated/octamp_build_version.hpp)
add_custom_target(octamp_build_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${OCTAMP_SOURCE_ROOT} -DOUT=${_octamp_version_header}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  BYPRODUCTS ${_octamp_version_header}
  COMMENT "octamp build version")
add_dependencies(octamp_planning octamp_build_version)
target_include_directories(octamp_planning PRIVATE ${CMAKE_BINARY_DIR}/generated)

# The installed data folder as configured: the last place an octamp looks when it finds no data
# beside its executable (a program of another project linking octamp::sim, with octamp
# installed where it was configured to be).
include(GNUInstallDirs)
set_property(SOURCE data_location.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             OCTAMP_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/octamp")
