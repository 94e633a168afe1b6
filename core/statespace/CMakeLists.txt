target_sources(octamp_core PRIVATE initial_states.cpp)
