target_sources(octamp_sim PRIVATE model.cpp world.cpp water.cpp)
