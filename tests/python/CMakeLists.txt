# The Python package's tests (pytest), one ctest entry per file so that ctest runs them side by
# side. They import the package from <build>/python and run `octamp` beside it to compare.
if(NOT OCTAMP_WITH_PYTHON)
  return()
endif()
file(GLOB _octamp_python_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_test ${_octamp_python_tests})
  get_filename_component(_name ${_test} NAME_WE)
  add_test(NAME Python.${_name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_test})
  set_tests_properties(Python.${_name} PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;OCTAMP_BUILD_DIR=${CMAKE_BINARY_DIR};OCTAMP_SOURCE_DIR=${OCTAMP_SOURCE_ROOT};OCTAMP_CMAKE=${CMAKE_COMMAND}"
                       LABELS python TIMEOUT 600)
endforeach()
