#pragma once
// `octamp merge OUT DIR…`: the shard folders of one batch (octamp run --shard I/N) joined into
// its batch folder, with the tables, summary and figures one machine would have made.

#include <string>
#include <vector>

namespace octamp::experiments {

/// Every shard must come from the same batch (batch.json equal but for its shard line), all N
/// shards present once and finished. The runs are linked (or copied) in, and the tables,
/// summary and figures made as `octamp run` makes them, in run order, so they are identical.
/// Prints the summary; returns the exit code (kBadInput naming the shard that does not fit).
/// @throws UsageError when `out` exists and is not an empty folder.
[[nodiscard]] int merge_shards(const std::string& out, const std::vector<std::string>& dirs);

}  // namespace octamp::experiments
