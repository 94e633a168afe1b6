target_sources(octamp_core PRIVATE pose.cpp)
