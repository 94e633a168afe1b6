target_sources(octamp_core PRIVATE batch_config.cpp batch_summary.cpp batch_tables.cpp comparison.cpp csv_table.cpp
                                   durable_file.cpp timing_tables.cpp)
# The version a batch records (summary.json, batch.json): the project version and, from a
# checkout, the commit being built. Written at every build into a generated header that only
# changes (and so only recompiles batch_config.cpp) when the commit does.
set(_octamp_version_header ${CMAKE_BINARY_DIR}/generated/octamp_build_version.hpp)
add_custom_target(octamp_build_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${OCTAMP_SOURCE_ROOT} -DOUT=${_octamp_version_header}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  BYPRODUCTS ${_octamp_version_header}
  COMMENT "octamp build version")
add_dependencies(octamp_core octamp_build_version)
target_include_directories(octamp_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
