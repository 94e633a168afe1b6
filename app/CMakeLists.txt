# The `octamp` command line: thin, parses arguments and calls the libraries.
#
# Two executables so that planning never pays for the physics: `octamp` links only
# octamp::planning and the C++ runtime statically (a dynamic libstdc++ alone costs ~1.5 ms of
# process start here), and hands the MuJoCo subcommands (scene, render) to `octamp-sim`, its
# sibling, by exec. `octamp-sim` has every subcommand and links the MuJoCo side; libOSMesa is
# never linked (the renderer loads it at run time).
find_package(CLI11 REQUIRED)
option(OCTAMP_STATIC_PLANNER "Link the octamp planner executable statically" ON)

add_executable(octamp main.cpp command_line.cpp planning_commands.cpp)
target_link_libraries(octamp PRIVATE octamp::planning CLI11::CLI11 nlohmann_json::nlohmann_json octamp_warnings)
target_include_directories(octamp PRIVATE ${OCTAMP_SOURCE_ROOT})

if(OCTAMP_STATIC_PLANNER)
  target_link_options(octamp PRIVATE -static)
endif()

if(TARGET octamp_sim)
  # every command, as a library: octamp-sim's main and the Python module run the same command line
  add_library(octamp_commands STATIC command_line.cpp planning_commands.cpp scene_commands.cpp render_commands.cpp
                                     solve_command.cpp batch_commands.cpp disturb_command.cpp report_command.cpp mode_choice.cpp)
  target_link_libraries(octamp_commands PUBLIC octamp::batch octamp::sim CLI11::CLI11 nlohmann_json::nlohmann_json
                                        PRIVATE octamp_warnings)
  target_include_directories(octamp_commands PUBLIC ${OCTAMP_SOURCE_ROOT})
  target_compile_definitions(octamp_commands PRIVATE OCTAMP_WITH_SIM=1)

  add_executable(octamp-sim main.cpp)
  target_link_libraries(octamp-sim PRIVATE octamp_commands octamp_warnings)
  target_compile_definitions(octamp PRIVATE OCTAMP_SIM_SIBLING=1)
  add_dependencies(octamp octamp-sim)

  if(OCTAMP_WITH_PYTHON)
    add_subdirectory(python)
  endif()
endif()
