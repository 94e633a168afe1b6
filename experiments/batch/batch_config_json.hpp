#pragma once
// The configuration as a JSON object: batch.json is its text, summary.json nests it. Internal to
// octamp::experiments (the public headers stay free of the JSON library).

#include <nlohmann/json.hpp>

#include "experiments/batch/batch_config.hpp"

namespace octamp::experiments {

/// batch.json's object, keys in the order to_json() writes them.
[[nodiscard]] nlohmann::ordered_json config_object(const BatchConfig& config);

}  // namespace octamp::experiments
