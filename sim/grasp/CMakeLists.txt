target_sources(octamp_sim PRIVATE held_object.cpp)
