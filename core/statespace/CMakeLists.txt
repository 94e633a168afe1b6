target_sources(octamp_planning PRIVATE initial_states.cpp blocks_world.cpp)
