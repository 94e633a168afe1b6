#pragma once
// What defines a batch (paper Sec. IV: 10 runs × 50 problems, each run from an empty schema
// database): the task, the sizes, the seed, the key mode and the loop's settings. Every
// problem's seed, and with it its initial state and the teacher's variation, is derived from
// the batch seed, so one number reproduces a figure.

#include <cstdint>
#include <string>

namespace octamp::experiments {

/// A batch's configuration, as written to batch.json and summary.json.
struct BatchConfig {
  std::string task;           ///< "stacking" or "pouring"
  int runs = 10;
  int problems = 50;
  std::uint64_t seed = 1;
  std::string mode = "ac";    ///< "ac" or "sa"
  int max_replans = 3;
  std::string version;        ///< octamp version and git commit that ran it
};

/// The seed of problem `problem` of run `run`: its initial state and its teacher's variation.
/// Independent of the key mode, so SA and AC meet the same problems; run 0 of a batch with
/// seed S meets the problems of `octamp compare --seed S`.
[[nodiscard]] std::uint64_t problem_seed(std::uint64_t batch_seed, int run, int problem);

/// The configuration as a JSON object, one key per line (batch.json is compared line by line
/// when a batch is resumed).
[[nodiscard]] std::string to_json(const BatchConfig& config);

/// Lines in which two batch.json texts differ, "" when they are the same batch.
[[nodiscard]] std::string config_difference(const std::string& stored, const std::string& requested);

/// A field of a batch.json this octamp wrote ("task", "mode", "runs" ...): a string's content
/// or a number's digits; "" when absent.
[[nodiscard]] std::string batch_json_field(const std::string& text, const std::string& key);

}  // namespace octamp::experiments
