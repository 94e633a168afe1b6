target_sources(octamp_core PRIVATE symbolic_action.cpp behaviour.cpp knowledge_base.cpp schema_builder.cpp
                                   schema_traversal.cpp
                                   held_grasp.cpp)
