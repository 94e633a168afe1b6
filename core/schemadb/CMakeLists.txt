target_sources(octamp_core PRIVATE sqlite_handle.cpp schema_database.cpp)
