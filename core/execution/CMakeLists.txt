target_sources(octamp_core PRIVATE context_keyer.cpp execution_report.cpp keyings.cpp task_planner.cpp)
