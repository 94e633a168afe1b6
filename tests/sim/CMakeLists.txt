# sim suites: one line per test file.
octamp_add_test(test_render test_render.cpp LIBS octamp::sim)
octamp_add_test(test_render_loading test_render_loading.cpp LIBS octamp::sim)
octamp_add_test(test_render_sheet test_render_sheet.cpp LIBS octamp::sim)
octamp_add_test(test_render_sequence test_render_sequence.cpp LIBS octamp::sim)
octamp_add_test(test_render_scenes test_render_scenes.cpp LIBS octamp::sim)
