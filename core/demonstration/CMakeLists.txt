target_sources(octamp_core PRIVATE demonstration_record.cpp segmenter.cpp)
