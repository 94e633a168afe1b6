target_sources(octamp_sim PRIVATE arm_kinematics.cpp arm_layout.cpp cartesian_controller.cpp gripper.cpp robot.cpp scripted.cpp trials.cpp)
