# The batch tables (octamp::experiments): built and run by the core-only check too.
octamp_add_test(test_batch_tables test_batch_tables.cpp LIBS octamp::experiments)
octamp_add_test(test_disturbance_tables test_disturbance_tables.cpp LIBS octamp::experiments)
octamp_add_test(test_batch_report test_batch_report.cpp LIBS octamp::experiments)
