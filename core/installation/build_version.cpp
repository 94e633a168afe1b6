#include "core/installation/build_version.hpp"

#include "octamp_build_version.hpp"  // generated at build time (core/installation/write_version.cmake)

namespace octamp::installation {

std::string project_version() { return OCTAMP_VERSION; }

std::string git_commit() { return OCTAMP_GIT_COMMIT; }

std::string build_version() {
  const std::string commit = git_commit();
  return commit.empty() ? project_version() : project_version() + " (" + commit + ")";
}

}  // namespace octamp::installation
