# The experiment tools answer --help (and refuse bad numbers) without running or writing anything.
set(_tools bench_sim settle_water pick_place_rates make_meshes render_pick_place render_scene)
set(_paths "")
foreach(_t IN LISTS _tools)
  if(TARGET ${_t})
    list(APPEND _paths $<TARGET_FILE:${_t}>)
  endif()
endforeach()
add_test(NAME Tools.HelpWritesNothingAndBadNumbersAreRefused
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_help.sh ${_paths})
