# `octamp report` in a real browser: a small comparison with failures, its page loaded by
# headless Chromium, the DOM's tables checked, every image and video it names decoded, and a
# screenshot kept in <build>/test-artifacts. Exit 77 (skipped) where Chromium is not installed.
if(NOT TARGET octamp-sim)
  return()
endif()
add_test(NAME Report.APageWithFailuresLoadsInChromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_report_page.sh $<TARGET_FILE:octamp> ${CMAKE_BINARY_DIR}/test-artifacts)
set_tests_properties(Report.APageWithFailuresLoadsInChromium PROPERTIES LABELS report TIMEOUT 600 SKIP_RETURN_CODE 77)
