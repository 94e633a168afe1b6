// Where octamp finds models/ and scenarios/: an explicit folder, then $OCTAMP_DATA_DIR, then
// share/octamp beside the executable; a folder named explicitly but empty is an error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/installation/build_version.hpp"
#include "core/installation/data_location.hpp"
#include "tests/scratch_path.hpp"

using namespace octamp;
namespace fs = std::filesystem;

namespace {

fs::path data_folder(const std::string& leaf) {
  const fs::path dir = test::scratch_path(leaf);
  fs::create_directories(dir / "models");
  fs::create_directories(dir / "scenarios");
  return dir;
}

// every test leaves the process as it found it: no explicit folder, no variable
struct DataLocation : ::testing::Test {
  void SetUp() override { ::unsetenv("OCTAMP_DATA_DIR"); }
  void TearDown() override {
    installation::set_data_dir({});
    ::unsetenv("OCTAMP_DATA_DIR");
  }
};

}  // namespace

TEST_F(DataLocation, TheBuildTreeIsFoundBesideTheExecutable) {
  // tests run from <build>/tests/core, two folders below <build>/share/octamp
  const auto found = installation::locate_data();
  EXPECT_EQ(found.found_by, "beside the executable");
  EXPECT_EQ(found.root.filename(), "octamp");
  EXPECT_TRUE(fs::exists(found.root / "scenarios" / "stacking" / "domain.pddl")) << found.root;
}

TEST_F(DataLocation, TheEnvironmentVariableWinsOverTheExecutablesFolder) {
  const fs::path dir = data_folder("env-data");
  ::setenv("OCTAMP_DATA_DIR", dir.c_str(), 1);
  const auto found = installation::locate_data();
  EXPECT_EQ(found.found_by, "OCTAMP_DATA_DIR");
  EXPECT_EQ(found.root, fs::absolute(dir).lexically_normal());
}

TEST_F(DataLocation, AnExplicitFolderWinsOverTheEnvironment) {
  const fs::path env_dir = data_folder("env-data");
  const fs::path explicit_dir = data_folder("explicit-data");
  ::setenv("OCTAMP_DATA_DIR", env_dir.c_str(), 1);
  installation::set_data_dir(explicit_dir);
  const auto found = installation::locate_data();
  EXPECT_EQ(found.found_by, "--data-dir");
  EXPECT_EQ(found.root, fs::absolute(explicit_dir).lexically_normal());
}

TEST_F(DataLocation, ANamedFolderWithoutDataIsAnErrorNotAFallback) {
  const fs::path empty = test::scratch_path("no-data");
  fs::create_directories(empty / "models");  // no scenarios/
  ::setenv("OCTAMP_DATA_DIR", empty.c_str(), 1);
  try {
    (void)installation::data_dir();
    FAIL() << "an OCTAMP_DATA_DIR without data was accepted";
  } catch (const installation::DataNotFound& e) {
    EXPECT_NE(std::string(e.what()).find("OCTAMP_DATA_DIR names " + empty.string()), std::string::npos) << e.what();
  }
  installation::set_data_dir(empty / "typo");
  try {
    (void)installation::data_dir();
    FAIL() << "a --data-dir without data was accepted";
  } catch (const installation::DataNotFound& e) {
    EXPECT_NE(std::string(e.what()).find("--data-dir names"), std::string::npos) << e.what();
  }
}

TEST_F(DataLocation, TheVersionNamesTheProjectVersion) {
  EXPECT_FALSE(installation::project_version().empty());
  EXPECT_EQ(installation::build_version().rfind(installation::project_version(), 0), 0u);
}
