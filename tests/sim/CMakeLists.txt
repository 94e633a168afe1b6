# sim suites: one line per test file.
octamp_add_test(test_render test_render.cpp LIBS octamp::sim)
