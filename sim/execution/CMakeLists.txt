target_sources(octamp_sim PRIVATE demonstration_recorder.cpp physical_monitor.cpp schema_player.cpp perturbation.cpp disturbance_draw.cpp
                                  execution_loop.cpp motion_trace.cpp)
