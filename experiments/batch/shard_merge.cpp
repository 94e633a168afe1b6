#include "experiments/batch/shard_merge.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "core/installation/exit_code.hpp"
#include "experiments/batch/batch_folder.hpp"
#include "experiments/batch/batch_summary.hpp"
#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/durable_file.hpp"
#include "experiments/batch/figure_plotter.hpp"

namespace octamp::experiments {

namespace fs = std::filesystem;

namespace {

// Hard links (the same file system) or copies `from` into `to`, recursively.
void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::create_hard_links, ec);
  if (ec) {
    fs::remove_all(to);
    fs::copy(from, to, fs::copy_options::recursive);
  }
}

}  // namespace

int merge_shards(const std::string& out_dir, const std::vector<std::string>& dirs) {
  const fs::path out(out_dir);
  if (fs::exists(out) && (!fs::is_directory(out) || !fs::is_empty(out))) {
    throw UsageError("octamp merge: " + out.string() + " exists and is not an empty folder; choose a new one");
  }
  std::string common;
  BatchConfig config;
  std::vector<std::string> shard_of;  // folder of each shard index
  double elapsed = 0.0;
  int jobs = 0;
  for (const auto& d : dirs) {
    const fs::path stored = fs::path(d) / "batch.json";
    if (!fs::exists(stored)) {
      std::cerr << "octamp merge: " << d << " is no shard folder (no batch.json)\n";
      return kBadInput;
    }
    const std::string text = read_text_file(stored.string());
    BatchConfig c;
    try {
      c = read_batch_json(text, stored.string());
    } catch (const std::invalid_argument& e) {
      std::cerr << "octamp merge: " << e.what() << "\n";
      return kBadInput;
    }
    if (common.empty()) {
      common = without_shard(text);
      config = c;
      shard_of.assign(static_cast<std::size_t>(c.shards), "");
    } else if (const std::string diff = config_difference(common, without_shard(text)); !diff.empty()) {
      std::cerr << "octamp merge: " << d << " is a shard of another batch than " << shard_of[static_cast<std::size_t>(config.shard)]
                << " (task, scenario, seed, settings or octamp version differ):\n" << diff;
      return kBadInput;
    } else if (c.shards != config.shards) {
      std::cerr << "octamp merge: " << d << " is shard " << c.shard << "/" << c.shards << ", the others are of "
                << config.shards << " shards\n";
      return kBadInput;
    }
    std::string& slot = shard_of[static_cast<std::size_t>(c.shard)];
    if (!slot.empty()) {
      std::cerr << "octamp merge: " << slot << " and " << d << " are both shard " << c.shard << "/" << c.shards << "\n";
      return kBadInput;
    }
    slot = d;
    const fs::path done = fs::path(d) / (c.shards > 1 ? "shard.json" : "summary.json");
    if (!fs::exists(done) || !fs::exists(fs::path(d) / "problems.csv")) {
      std::cerr << "octamp merge: " << d << " holds an unfinished shard " << c.shard << "/" << c.shards
                << ": finish it with the same `octamp run … --shard " << c.shard << "/" << c.shards << " --resume`\n";
      return kBadInput;
    }
    if (c.shards > 1) {
      const std::string t = read_text_file(done.string());
      try {
        elapsed = std::max(elapsed, std::stod(batch_json_field(t, "elapsed_seconds")));
        jobs += std::stoi(batch_json_field(t, "jobs"));
      } catch (const std::exception&) {
        std::cerr << "octamp merge: " << done.string() << ": no elapsed_seconds and jobs\n";
        return kBadInput;
      }
    }
  }
  for (std::size_t i = 0; i < shard_of.size(); ++i)
    if (shard_of[i].empty()) {
      std::cerr << "octamp merge: shard " << i << "/" << shard_of.size() << " is missing\n";
      return kBadInput;
    }
  BatchFolder b;
  b.config = config;
  b.config.shard = 0;
  b.config.shards = 1;
  b.dir = out;
  try {
    fs::create_directories(out / "runs");
    for (std::size_t i = 0; i < shard_of.size(); ++i) {
      BatchFolder shard;
      shard.config = config;
      shard.config.shard = static_cast<int>(i);
      shard.dir = shard_of[i];
      for (const int r : shard.runs()) link_or_copy(shard.run_dir(r), b.run_dir(r));
    }
    write_atomically((out / "batch.json").string(), to_json(b.config));
    merge_tables(b);
    const BatchSummary s = summarise_folder(b);
    // the shards ran side by side: the batch took as long as the slowest, on all their cores
    write_atomically((out / "summary.json").string(), summary_json(b.config, s, elapsed, std::max(jobs, 1)));
    std::cout << summary_text(b.config, s, elapsed, std::max(jobs, 1)) << " (" << shard_of.size() << " shards)\n";
    std::cout << "tables: " << (out / "problems.csv").string() << ", " << (out / "actions.csv").string() << ", "
              << (out / "plans.csv").string() << ", " << (out / "summary.json").string() << "\n";
    draw_batch_figures({b}, out);
    return kSuccess;
  } catch (const CsvError& e) {
    std::cerr << "octamp merge: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "octamp merge: " << e.what() << "\n";
    return kOutputError;
  }
}

}  // namespace octamp::experiments
