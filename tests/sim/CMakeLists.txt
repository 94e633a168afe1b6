# MuJoCo world tests (sim/). Each file is one unit; the fixture in sim_test_support.hpp fails a
# test on any MuJoCo warning.
octamp_add_test(test_render test_render.cpp LIBS octamp::sim)
octamp_add_test(test_render_loading test_render_loading.cpp LIBS octamp::sim)
octamp_add_test(test_render_sheet test_render_sheet.cpp LIBS octamp::sim)
octamp_add_test(test_render_sequence test_render_sequence.cpp LIBS octamp::sim)
octamp_add_test(test_render_scenes test_render_scenes.cpp LIBS octamp::sim)
octamp_add_test(test_scenario_realiser test_scenario_realiser.cpp LIBS octamp::sim)
