# Needs the MuJoCo side; skipped in core-only builds.
if(NOT TARGET octamp_sim)
  return()
endif()
# Rendering tools: render_scene (MJCF -> PNG / contact sheet from the scene's cameras) and the
# bench_render benchmark. They link octamp::sim only; libOSMesa is loaded at run time.
find_package(CLI11 REQUIRED)

add_executable(render_scene render_scene.cpp)
target_link_libraries(render_scene PRIVATE octamp::sim CLI11::CLI11 octamp_warnings)

if(OCTAMP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE octamp::sim benchmark::benchmark octamp_warnings)
endif()

# The hooks in a real run: scripted stacking motions snapshotted per action and per step.
add_executable(render_pick_place render_pick_place.cpp)
target_link_libraries(render_pick_place PRIVATE octamp::sim CLI11::CLI11 octamp_warnings)
