# Offscreen rendering (OSMesa, headless) and PNG output. libOSMesa is never linked: it is
# dlopen'ed when the first OffscreenRenderer is made, because linking it (and the LLVM it
# pulls in) costs every octamp process ~17 ms at start, rendering or not.
find_package(PNG REQUIRED)
target_sources(octamp_sim PRIVATE
  image.cpp
  osmesa_loader.cpp
  offscreen_renderer.cpp
  contact_sheet.cpp
  frame_sequence.cpp
  snapshot_recorder.cpp)
target_link_libraries(octamp_sim PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
