find_package(yaml-cpp REQUIRED)
target_sources(octamp_core PRIVATE scenario_spec.cpp)
target_link_libraries(octamp_core PRIVATE yaml-cpp)
