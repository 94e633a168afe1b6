target_sources(octamp_sim PRIVATE task_scene.cpp scenario_realiser.cpp target_frame.cpp object_geometry.cpp shape_classes.cpp)
