target_sources(octamp_planning PRIVATE initial_states.cpp reachable_states.cpp blocks_world.cpp)
