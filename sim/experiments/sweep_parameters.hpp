#pragma once
// The experiment parameters a sweep may vary (`octamp run --set key=value`): settings of the
// execution loop (segmentation, primitive classification, schema playing) and of the teacher
// (its human-like noise). Each has a range outside which the physics or the learning means
// nothing; a batch records the settings it ran with in batch.json and summary.json.

#include <string>
#include <vector>

#include "core/experiments/batch_config.hpp"
#include "sim/execution/execution_loop.hpp"
#include "sim/teaching/teaching_oracle.hpp"

namespace octamp::sim {

/// What a run is configured with besides the batch's mode and replans.
struct RunSettings {
  LoopConfig loop;
  OracleConfig teacher;
};

/// One parameter a sweep may set.
struct SweepParameter {
  std::string key;    ///< e.g. "segmentation.radius"
  double min = 0.0;   ///< allowed values, inclusive
  double max = 0.0;
  std::string unit;   ///< "m", "rad", "s", "1"
  std::string what;
  double& (*field)(RunSettings&) = nullptr;  ///< where the value goes
};

/// Every parameter `--set` knows, in the order `--help` lists them.
[[nodiscard]] const std::vector<SweepParameter>& sweep_parameters();

/// Checks `settings` (known keys, each once, values in range) and returns them sorted by key.
/// @throws std::invalid_argument naming the key and the allowed range.
[[nodiscard]] std::vector<experiments::Setting> checked_settings(std::vector<experiments::Setting> settings);

/// The loop and teacher configuration with `settings` applied to the defaults.
/// @throws std::invalid_argument as checked_settings().
[[nodiscard]] RunSettings run_settings(const std::vector<experiments::Setting>& settings);

/// The parameters, their defaults, ranges and meaning, one per line (for --help and docs).
[[nodiscard]] std::string sweep_parameter_help();

}  // namespace octamp::sim
