# The Python package `octamp`: its C++ extension _octamp (pybind11) beside the package's own
# Python files, in <build>/python/octamp so that PYTHONPATH=<build>/python imports it from the
# build tree; installed into lib/python3/dist-packages (Debian's folder for /usr/bin/python3).
# the libraries it links go into a shared object: position-independent, and
# -fno-semantic-interposition keeps their calls to their own functions inlinable as before
foreach(_library octamp_planning octamp_core octamp_experiments octamp_sim octamp_batch octamp_commands)
  set_target_properties(${_library} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${_library} PRIVATE -fno-semantic-interposition)
endforeach()
pybind11_add_module(_octamp module.cpp)
target_link_libraries(_octamp PRIVATE octamp_commands octamp_warnings)
set_target_properties(_octamp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/octamp)

file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/python/octamp)
set(_octamp_python_files __init__.py errors.py batch.py)
foreach(_file ${_octamp_python_files})
  # links, as share/octamp's: an edit of the package is seen without a rebuild
  if(NOT EXISTS ${CMAKE_BINARY_DIR}/python/octamp/${_file})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/octamp/${_file} ${CMAKE_BINARY_DIR}/python/octamp/${_file} SYMBOLIC)
  endif()
endforeach()

set(OCTAMP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package is installed, relative to the prefix")
install(TARGETS _octamp LIBRARY DESTINATION ${OCTAMP_PYTHON_INSTALL_DIR}/octamp)
list(TRANSFORM _octamp_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/octamp/)
install(FILES ${_octamp_python_files} DESTINATION ${OCTAMP_PYTHON_INSTALL_DIR}/octamp)
