target_sources(octamp_sim PRIVATE teaching_oracle.cpp)
