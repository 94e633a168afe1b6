target_sources(octamp_core PRIVATE lds.cpp dmp.cpp quaternion_dmp.cpp primitive.cpp roll_reversal.cpp)
