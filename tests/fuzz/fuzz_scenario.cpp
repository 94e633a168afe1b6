// libFuzzer target: a scenario.yaml, written to a file of its own and loaded against the
// repository's data (its domain and goal files). Only a scenario or a ScenarioError may come out.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/scenario/scenario_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace octamp;
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("octamp-fuzz-scenario-" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)scenario::load_scenario(file, OCTAMP_SOURCE_DIR);
  } catch (const scenario::ScenarioError&) {
  }
  return 0;
}
