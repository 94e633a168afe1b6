#include "experiments/batch/batch_folder.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/installation/exit_code.hpp"
#include "experiments/batch/batch_tables.hpp"
#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/durable_file.hpp"

namespace octamp::experiments {

namespace fs = std::filesystem;

fs::path BatchFolder::run_dir(int r) const {
  char name[32];
  std::snprintf(name, sizeof name, "run_%03d", r);
  return dir / "runs" / name;
}

std::vector<int> BatchFolder::runs() const {
  std::vector<int> out;
  for (int r = 0; r < config.runs; ++r)
    if (config.runs_here(r)) out.push_back(r);
  return out;
}

std::string folder_refusal(const BatchFolder& folder, bool resume) {
  if (!fs::exists(folder.dir)) return "";
  if (!fs::is_directory(folder.dir)) return folder.dir.string() + " is a file, not a folder";
  const fs::path stored = folder.dir / "batch.json";
  if (fs::exists(stored)) {
    const std::string text = read_text_file(stored.string());
    if (!resume)
      return folder.dir.string() + " holds a batch already (" + batch_json_field(text, "task") + ", " +
             batch_json_field(text, "mode") + ", seed " + batch_json_field(text, "seed") +
             "): --resume continues it; choose another --out for a new batch";
    const std::string diff = config_difference(text, to_json(folder.config));
    if (!diff.empty()) return folder.dir.string() + " holds a different batch; --resume continues only the same one:\n" + diff;
    return "";
  }
  // a batch killed before its batch.json landed leaves its lock file, and perhaps the half-written
  // batch.json.tmp (written again from the start): that folder counts as empty
  for (const auto& e : fs::directory_iterator(folder.dir))
    if (e.path().filename() != ".octamp-lock" && e.path().filename() != "batch.json.tmp")
      return folder.dir.string() + " holds files that are not an octamp batch (no batch.json); choose an empty or new folder";
  return "";
}

namespace {

void merge_table(const BatchFolder& folder, const char* name) {
  std::string out;
  bool first = true;
  for (const int r : folder.runs()) {
    const std::string text = read_text_file((folder.run_dir(r) / name).string());
    const auto eol = text.find('\n');
    if (first) out += text.substr(0, eol + 1);
    first = false;
    out += text.substr(eol + 1);
  }
  write_atomically((folder.dir / name).string(), out);
}

}  // namespace

BatchSummary summarise_folder(const BatchFolder& folder) {
  return summarise(read_problem_rows(read_csv((folder.dir / "problems.csv").string())), folder.config.problems);
}

void merge_tables(const BatchFolder& folder) {
  for (const char* t : {"problems.csv", "actions.csv", "plans.csv"}) merge_table(folder, t);
  write_atomically((folder.dir / "per_problem.csv").string(), per_problem_csv(summarise_folder(folder)));
}

BatchFolder read_finished_folder(const std::string& dir) {
  const fs::path stored = fs::path(dir) / "batch.json";
  if (!fs::exists(stored)) throw UsageError(dir + " is no batch folder (no batch.json)");
  const nlohmann::json j = nlohmann::json::parse(read_text_file(stored.string()), nullptr, false);
  BatchFolder b;
  b.dir = dir;
  // read leniently: a folder of another octamp version is still drawn from its tables
  if (!j.is_object() || !j.value("task", nlohmann::json()).is_string() || !j.value("runs", nlohmann::json()).is_number_integer() ||
      !j.value("problems", nlohmann::json()).is_number_integer())
    throw UsageError(stored.string() + ": task, runs or problems missing");
  b.config.task = j["task"].get<std::string>();
  b.config.mode = j.value("mode", std::string());
  b.config.runs = j["runs"].get<int>();
  b.config.problems = j["problems"].get<int>();
  if (!fs::exists(b.dir / "problems.csv"))
    throw UsageError(dir + " holds an unfinished batch (no problems.csv): finish it with --resume");
  return b;
}

std::string shard_json(double elapsed, int jobs) {
  nlohmann::ordered_json j;
  // milliseconds are what a wall clock over a shard means
  j["elapsed_seconds"] = std::round(elapsed * 1000.0) / 1000.0;
  j["jobs"] = jobs;
  return j.dump(2) + "\n";
}

std::string runs_text(const std::vector<int>& runs) {
  std::string t;
  for (const int r : runs) t += (t.empty() ? "" : ", ") + std::to_string(r);
  return t;
}

}  // namespace octamp::experiments
