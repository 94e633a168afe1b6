# A project of a researcher's own that builds on an installed octamp.
cmake_minimum_required(VERSION 3.22)
project(octamp_consumer LANGUAGES CXX)
find_package(octamp 0.7 REQUIRED)
add_executable(plan_stacking plan_stacking.cpp)
target_link_libraries(plan_stacking PRIVATE octamp::core)
add_executable(load_scene load_scene.cpp)
target_link_libraries(load_scene PRIVATE octamp::sim)
# the package tells where its data is; programs outside the prefix are pointed at it
target_compile_definitions(plan_stacking PRIVATE OCTAMP_DATA="${octamp_DATA_DIR}")
target_compile_definitions(load_scene PRIVATE OCTAMP_DATA="${octamp_DATA_DIR}")
