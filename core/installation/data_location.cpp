#include "core/installation/data_location.hpp"

#include <cstdlib>
#include <optional>
#include <vector>

namespace octamp::installation {

namespace {

namespace fs = std::filesystem;

// set once by the command line before any scene is read; a process has one data folder
std::optional<fs::path>& explicit_dir() {
  static std::optional<fs::path> dir;
  return dir;
}

fs::path running_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self;
}

DataLocation named(const fs::path& dir, const std::string& by) {
  if (!holds_data(dir))
    throw DataNotFound(by + " names " + dir.string() + ", which holds no octamp data (models/ and scenarios/)");
  return {fs::absolute(dir).lexically_normal(), by};
}

}  // namespace

bool holds_data(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "models", ec) && fs::is_directory(dir / "scenarios", ec);
}

void set_data_dir(const fs::path& dir) {
  if (dir.empty()) explicit_dir().reset();
  else explicit_dir() = dir;
}

DataLocation locate_data() {
  if (explicit_dir()) return named(*explicit_dir(), "--data-dir");
  if (const char* env = std::getenv("OCTAMP_DATA_DIR"); env != nullptr && *env != '\0')
    return named(env, "OCTAMP_DATA_DIR");
  std::vector<fs::path> tried;
  if (const fs::path exe = running_executable(); !exe.empty()) {
    // two levels up covers <prefix>/bin/octamp and <build>/tests/sim/test_x; further up would
    // reach /usr/share/octamp from an unrelated /usr/local/bin
    fs::path folder = exe.parent_path();
    for (int up = 0; up < 3 && !folder.empty(); ++up, folder = folder.parent_path()) {
      const fs::path candidate = folder / "share" / "octamp";
      if (holds_data(candidate)) return {candidate.lexically_normal(), "beside the executable"};
      tried.push_back(candidate);
      if (folder == folder.root_path()) break;
    }
  }
#ifdef OCTAMP_INSTALLED_DATA_DIR
  if (holds_data(OCTAMP_INSTALLED_DATA_DIR)) return {OCTAMP_INSTALLED_DATA_DIR, "the configured prefix"};
  tried.emplace_back(OCTAMP_INSTALLED_DATA_DIR);
#endif
  std::string where;
  for (const auto& t : tried) where += "\n  " + t.string();
  throw DataNotFound("cannot find octamp's data (models/ and scenarios/); looked in:" + where +
                     "\nname the folder with --data-dir DIR or the environment variable OCTAMP_DATA_DIR");
}

fs::path data_dir() { return locate_data().root; }

}  // namespace octamp::installation
