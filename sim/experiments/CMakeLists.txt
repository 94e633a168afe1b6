target_sources(octamp_sim PRIVATE batch_run.cpp sweep_parameters.cpp)
