# Mesh generation and import (assimp) and the robot description (urdfdom).
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
target_sources(octamp_sim PRIVATE mesh.cpp urdf_kinematics.cpp)
# the imported target, not urdfdom_LIBRARIES (absolute paths): the exported octamp::sim finds it again
target_link_libraries(octamp_sim PRIVATE assimp::assimp urdfdom::urdfdom_model)
