# Writes OUT (a header defining OCTAMP_VERSION and OCTAMP_GIT_COMMIT) from VERSION and the
# commit of SOURCE_ROOT ("" outside a checkout), rewriting it only when it changes.
set(commit "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${SOURCE_ROOT}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_ROOT}
                  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_ROOT}
                  OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(commit AND dirty)
    set(commit "${commit}+changes")
  endif()
endif()
set(text "#pragma once\n#define OCTAMP_VERSION \"${VERSION}\"\n#define OCTAMP_GIT_COMMIT \"${commit}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
