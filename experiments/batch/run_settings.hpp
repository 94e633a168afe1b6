#pragma once
// The settings an experiment may change (`--set key=value` on run, compare and solve): the
// execution loop's (segmentation, primitive classification, schema playing, the loop's
// additions to the paper's loop) and the teacher's (its human-like variation). Each field is
// described once, with its type, unit, range and meaning; parsing, checking, `--help` and the
// values batch.json records all come from that one description (visit_settings).

#include <string>
#include <vector>

#include "experiments/batch/batch_config.hpp"
#include "sim/execution/disturbance_draw.hpp"
#include "sim/execution/execution_loop.hpp"
#include "sim/teaching/teaching_oracle.hpp"

namespace octamp::experiments {

/// What a run is configured with besides the batch's mode and replans.
struct RunSettings {
  sim::LoopConfig loop;
  sim::OracleConfig teacher;
  sim::DisturbanceConfig disturbance;  ///< what each problem's disturbance is drawn from
};

/// What a setting is: its key, unit and meaning; a number's allowed range.
struct SettingInfo {
  std::string key;   ///< e.g. "segmentation.radius"
  std::string unit;  ///< "m", "rad", "s", "1"; "" for switches and choices
  std::string what;
  double min = 0.0;  ///< numbers only: allowed values, inclusive
  double max = 0.0;
};

/// Sees every setting of a RunSettings, typed, and may read or change it.
class SettingVisitor {
 public:
  virtual ~SettingVisitor() = default;
  virtual void number(const SettingInfo& info, double& value) = 0;
  virtual void flag(const SettingInfo& info, bool& value) = 0;
  /// An enum: `names[i]` is the name of its value i.
  virtual void choice(const SettingInfo& info, const std::vector<std::string>& names, int& value) = 0;
};

/// Shows `visitor` every setting of `settings`, in the order `--help` lists them.
void visit_settings(RunSettings& settings, SettingVisitor& visitor);

/// Checks `settings` (known keys, each once, values of the setting's type and in range) and
/// returns them typed (a switch as true/false, a choice by name) and sorted by key.
/// @throws std::invalid_argument naming the key and what it takes.
[[nodiscard]] std::vector<Setting> checked_settings(std::vector<Setting> settings);

/// Parses and checks `--set` texts ("key=value").
/// @throws std::invalid_argument as parse_setting() and checked_settings().
[[nodiscard]] std::vector<Setting> parse_settings(const std::vector<std::string>& texts);

/// The loop and teacher configuration with `settings` applied to the defaults.
/// @throws std::invalid_argument as checked_settings().
[[nodiscard]] RunSettings run_settings(const std::vector<Setting>& settings);

/// The loop of one problem as a batch or `octamp solve` runs it: `settings` applied, then the
/// key mode and the replans.
/// @throws std::invalid_argument as checked_settings().
[[nodiscard]] RunSettings run_settings(const std::vector<Setting>& settings, const std::string& mode, int max_replans);

/// The settings a named loop stands for: "octamp" none (the defaults), "paper" the paper's own
/// loop (Sec. III-C: no stored pick rehearsed and asked for when it would strike, no refused
/// action planned around, a failed stored motion replayed again). They go before a command's
/// own --set texts, which may not repeat them. @throws std::invalid_argument for another name.
[[nodiscard]] std::vector<std::string> loop_setting_texts(const std::string& loop);

/// The settings, their defaults, ranges and meaning, one per line (for --help and docs).
[[nodiscard]] std::string setting_help();

}  // namespace octamp::experiments
