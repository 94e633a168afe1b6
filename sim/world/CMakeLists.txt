target_sources(octamp_sim PRIVATE model.cpp mujoco_errors.cpp world.cpp water.cpp)
