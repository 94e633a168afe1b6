target_sources(octamp_core PRIVATE predicate_reader.cpp)
