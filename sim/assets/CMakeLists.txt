# Mesh generation and import (assimp) and the robot description (urdfdom).
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
target_sources(octamp_sim PRIVATE mesh.cpp urdf_kinematics.cpp)
target_link_libraries(octamp_sim PRIVATE assimp::assimp ${urdfdom_LIBRARIES})
target_include_directories(octamp_sim PRIVATE ${urdfdom_INCLUDE_DIRS})
