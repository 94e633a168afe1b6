# octamp::sim — the MuJoCo side. Depends on core; GL is loaded only by the renderer.
add_library(octamp_sim)
add_library(octamp::sim ALIAS octamp_sim)
target_compile_features(octamp_sim PUBLIC cxx_std_20)
target_include_directories(octamp_sim PUBLIC $<BUILD_INTERFACE:${OCTAMP_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/octamp>)
target_link_libraries(octamp_sim PUBLIC octamp::core mujoco::mujoco PRIVATE $<BUILD_INTERFACE:octamp_warnings>)

file(GLOB _sim_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir IN LISTS _sim_modules)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
