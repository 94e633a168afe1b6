target_sources(octamp_sim PRIVATE data_pool.cpp model.cpp mujoco_errors.cpp world.cpp water.cpp)
