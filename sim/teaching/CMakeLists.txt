target_sources(octamp_sim PRIVATE teaching_oracle.cpp lesson.cpp skill.cpp grasp_from_above.cpp grasp_by_side.cpp
                                 set_down_from_above.cpp set_down_by_side.cpp turn_in_hand.cpp ways_off.cpp pour.cpp)
