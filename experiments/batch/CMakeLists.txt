# The experiment batches of paper Sec. IV. Two libraries, so the tables build and test without
# MuJoCo (the core-only check):
#   octamp::experiments  the batch configuration, its tables, summaries, Table III and timings
#                        (CSV and JSON files; core only)
#   octamp::batch        running batches: one run's problems on a database, the runs over
#                        processes, shard merge, progress, figures, the typed run settings (sim)
find_package(nlohmann_json 3 REQUIRED)

add_library(octamp_experiments)
add_library(octamp::experiments ALIAS octamp_experiments)
target_sources(octamp_experiments PRIVATE batch_config.cpp batch_summary.cpp batch_tables.cpp comparison.cpp csv_table.cpp disturbance_tables.cpp
                                          durable_file.cpp sequence_sets.cpp timing_tables.cpp batch_report.cpp)
target_compile_features(octamp_experiments PUBLIC cxx_std_20)
target_include_directories(octamp_experiments PUBLIC $<BUILD_INTERFACE:${OCTAMP_SOURCE_ROOT}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/octamp>)
target_link_libraries(octamp_experiments PUBLIC octamp::core PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:octamp_warnings>)

if(NOT TARGET octamp_sim)
  return()
endif()
add_library(octamp_batch)
add_library(octamp::batch ALIAS octamp_batch)
target_sources(octamp_batch PRIVATE batch_execution.cpp batch_folder.cpp batch_run.cpp figure_plotter.cpp folder_lock.cpp
                                    process_pool.cpp progress_display.cpp run_settings.cpp shard_merge.cpp failure_replay.cpp)
target_compile_features(octamp_batch PUBLIC cxx_std_20)
target_include_directories(octamp_batch PUBLIC $<BUILD_INTERFACE:${OCTAMP_SOURCE_ROOT}>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/octamp>)
target_link_libraries(octamp_batch PUBLIC octamp::experiments octamp::sim PRIVATE nlohmann_json::nlohmann_json
                                                                                  $<BUILD_INTERFACE:octamp_warnings>)
