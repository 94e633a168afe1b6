target_sources(octamp_core PRIVATE batch_config.cpp batch_summary.cpp batch_tables.cpp comparison.cpp csv_table.cpp
                                   durable_file.cpp timing_tables.cpp)
