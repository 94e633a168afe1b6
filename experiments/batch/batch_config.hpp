#pragma once
// What defines a batch (paper Sec. IV: 10 runs × 50 problems, each run from an empty schema
// database): the task, the sizes, the seed, the key mode and the loop's settings. Every
// problem's seed, and with it its initial state and the teacher's variation, is derived from
// the batch seed, so one number reproduces a figure.

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace octamp::experiments {

/// A setting's value as batch.json holds it: a number, a switch, or a named choice (an enum's
/// name). `--set` texts arrive as strings; RunSettings' description types them (run_settings.hpp).
using SettingValue = std::variant<double, bool, std::string>;

/// One `--set key=value` of a parameter sweep: a setting of the loop or the teacher.
struct Setting {
  std::string key;
  SettingValue value;
  friend bool operator==(const Setting&, const Setting&) = default;
};

/// The value as `--set` would write it: shortest round-trip number, true/false, or the name.
[[nodiscard]] std::string to_string(const SettingValue& value);

/// A batch's configuration, as written to batch.json and summary.json.
struct BatchConfig {
  std::string task;           ///< "stacking" or "pouring"
  int runs = 10;
  int problems = 50;
  std::uint64_t seed = 1;
  std::string mode = "ac";    ///< "ac" or "sa"
  int max_replans = 3;
  std::string version{};      ///< octamp version and git commit that ran it
  std::vector<Setting> settings{};  ///< sweep settings, sorted by key (empty: the defaults)
  int shard = 0;              ///< this folder's part of the runs: those with run % shards == shard
  int shards = 1;
  /// A scenario file of the user's (absolute path) instead of scenarios/<task>/scenario.yaml:
  /// the same task on a changed scene, objects or tolerances. "" = the task's own.
  std::string scenario{};

  /// Whether run `run` belongs to this shard.
  [[nodiscard]] bool runs_here(int run) const { return run % shards == shard; }
};

/// Splits "key=value"; the value stays text until the setting's description types it.
/// @throws std::invalid_argument when there is no key or no value.
[[nodiscard]] Setting parse_setting(const std::string& text);

/// Parses "I/N" with 0 <= I < N. @throws std::invalid_argument saying why not.
[[nodiscard]] std::pair<int, int> parse_shard(const std::string& text);

/// The seed of problem `problem` of run `run`: its initial state and its teacher's variation.
/// Independent of the key mode, so SA and AC meet the same problems; run 0 of a batch with
/// seed S meets the problems of `octamp compare --seed S`.
[[nodiscard]] std::uint64_t problem_seed(std::uint64_t batch_seed, int run, int problem);

/// The configuration as a JSON object, one key per line (batch.json is compared line by line
/// when a batch is resumed or shards are merged). Settings are written as "set <key>" lines, a
/// user's scenario file as "scenario" and the shard as "shard": "I/N", each only when present.
[[nodiscard]] std::string to_json(const BatchConfig& config);

/// Lines in which two batch.json texts differ, "" when they are the same batch.
[[nodiscard]] std::string config_difference(const std::string& stored, const std::string& requested);

/// The configuration a batch.json holds. Accepts only what to_json() writes (it reads the
/// text back and compares), so a hand-edited or foreign file is refused, not half understood.
/// @throws std::invalid_argument naming `file` and the first line that is not this format.
[[nodiscard]] BatchConfig read_batch_json(const std::string& text, const std::string& file);

/// The batch.json text without its shard line: what every shard of one batch has in common.
[[nodiscard]] std::string without_shard(const std::string& batch_json);

/// A field of a batch.json or shard.json ("task", "mode", "runs" ...): a string's content or a
/// number's text; "" when absent or when the text is no JSON object.
[[nodiscard]] std::string batch_json_field(const std::string& text, const std::string& key);

}  // namespace octamp::experiments
