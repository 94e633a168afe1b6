#include "experiments/batch/batch_run.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "experiments/batch/batch_tables.hpp"
#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/durable_file.hpp"
#include "core/profiling/time_ledger.hpp"
#include "core/schemadb/schema_database.hpp"
#include "sim/execution/execution_loop.hpp"
#include "experiments/batch/run_settings.hpp"
#include "sim/world/error.hpp"

namespace octamp::experiments {

namespace fs = std::filesystem;

namespace {

/// Byte offset where physical line `line` (1-based) starts.
std::size_t offset_of_line(const std::string& text, int line) {
  std::size_t pos = 0;
  for (int l = 1; l < line; ++l) {
    pos = text.find('\n', pos);
    if (pos == std::string::npos) return text.size();
    ++pos;
  }
  return pos;
}

/// Offset just past the line end that closes the CSV row starting at `start` (a quoted field
/// may hold line ends).
std::size_t row_end(const std::string& text, std::size_t start) {
  bool quoted = false;
  for (std::size_t p = start; p < text.size(); ++p) {
    if (text[p] == '"') quoted = !quoted;
    else if (text[p] == '\n' && !quoted) return p + 1;
  }
  return text.size();
}

/// Keeps the rows of `path` whose `problem` column is below `done`; the rest (and any row cut
/// short) is cut off. Rows are in problem order, so what goes is a tail.
void keep_rows_before(const fs::path& path, int done, const std::vector<std::string>& header) {
  if (!fs::exists(path)) {
    write_atomically(path.string(), csv_row(header));
    return;
  }
  const std::string text = read_text_file(path.string());
  const CsvTable t = parse_csv(text, path.string(), true);
  if (t.header != header) throw CsvError(path.string() + ":1: not the header of this table; the folder holds something else");
  const std::size_t problem = t.column("problem");
  std::size_t cut = t.rows.empty() ? row_end(text, 0) : row_end(text, offset_of_line(text, t.lines.back()));
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.integer(i, problem) >= done) {
      cut = offset_of_line(text, t.lines[i]);
      break;
    }
  if (cut < text.size()) truncate_durably(path.string(), cut);
}

}  // namespace

fs::path RunFolder::checkpoint(int problem) const {
  char name[48];
  std::snprintf(name, sizeof name, "after_problem_%04d.sqlite", problem);
  return dir / "checkpoints" / name;
}

BatchRun::BatchRun(const sim::TaskScene& scene, BatchConfig config, int run, RunFolder folder, execution::CustomKeying keying)
    : scene_(&scene), config_(std::move(config)), run_(run), folder_(std::move(folder)), keying_(std::move(keying)) {}

int BatchRun::prepare() {
  fs::create_directories(folder_.dir / "checkpoints");
  int done = 0;
  if (fs::exists(folder_.problems())) {
    const CsvTable t = read_csv(folder_.problems().string(), true);
    if (t.header != problems_header()) {
      const auto& now = problems_header();
      const bool older = t.header.size() < now.size() && std::equal(t.header.begin(), t.header.end(), now.begin());
      throw CsvError(folder_.problems().string() + ":1: " +
                     (older ? std::string("written by an earlier octamp, without the columns disturbance, disturbed, moved_mm; "
                                          "run the batch again in a new folder")
                            : std::string("not a problems table of this octamp; the folder holds something else")));
    }
    const auto rows = read_problem_rows(t);
    failed_.clear();
    for (const auto& r : rows) {
      if (r.run != run_ || r.problem != done || r.seed != problem_seed(config_.seed, run_, done))
        throw CsvError(folder_.problems().string() + ":" + std::to_string(t.lines[static_cast<std::size_t>(done)]) +
                       ": row of run " + std::to_string(r.run) + " problem " + std::to_string(r.problem) +
                       " does not continue run " + std::to_string(run_) + " of this batch");
      failed_.push_back(r.failures > 0);
      ++done;
    }
  }
  keep_rows_before(folder_.problems(), done, problems_header());
  keep_rows_before(folder_.actions(), done, actions_header());
  keep_rows_before(folder_.plans(), done, plans_header());
  // the database as it was after the last finished problem; a later checkpoint belongs to the
  // problem that was in progress
  fs::remove(folder_.database());
  fs::remove(fs::path(folder_.database().string() + "-journal"));
  for (const auto& e : fs::directory_iterator(folder_.dir / "checkpoints")) {
    const std::string name = e.path().filename().string();
    int k = -1;
    if (std::sscanf(name.c_str(), "after_problem_%d.sqlite", &k) != 1 || name.ends_with(".tmp") || k >= done) fs::remove(e.path());
  }
  if (done > 0) {
    if (!fs::exists(folder_.checkpoint(done - 1)))
      throw FileError(folder_.checkpoint(done - 1).string() + " is missing: the schema database after problem " +
                      std::to_string(done) + " cannot be restored");
    fs::copy_file(folder_.checkpoint(done - 1), folder_.database());
  }
  done_ = done;
  return done;
}

void BatchRun::finish(const ProblemObserver& observer, const StepObserverFor& steps) {
  if (done_ < 0) (void)prepare();
  schemadb::OpenOptions open;
  open.sync_to_disk = false;  // durability comes from the checkpoints, fsync'd once per problem
  open.exclusive = true;      // no `octamp solve --db` on a run's database while the run learns
  schemadb::SchemaDatabase db(folder_.database().string(), open);
  RunSettings settings = run_settings(config_.settings, keying_ ? "ac" : config_.mode, config_.max_replans);
  if (keying_) settings.loop.keying = keying_;
  for (int p = done_; p < config_.problems; ++p) {
    const std::uint64_t seed = problem_seed(config_.seed, run_, p);
    // a new teacher per problem, seeded by the problem: its variation depends on the problem
    // and the request alone, never on the learner
    sim::TeachingOracle teacher(*scene_, seed, settings.teacher);
    sim::ExecutionLoop loop(*scene_, db, &teacher, settings.loop);
    execution::ProblemReport report;
    std::vector<sim::Perturbation> disturbances;
    if (auto d = sim::draw_disturbance(scene_->spec(), settings.disturbance, seed)) disturbances.push_back(std::move(*d));
    try {
      report = loop.solve(seed, disturbances, steps ? steps(p) : sim::StepObserver{});
    } catch (const sim::DivergenceError& e) {
      report = {};
      report.task = config_.task;
      report.seed = seed;
      report.mode = config_.mode;
      report.acs_total = db.size();
      report.end = std::string("diverged: ") + e.what();
      // what was given; whether it happened before the divergence is not known (disturbed 0)
      for (const auto& d : disturbances) report.disturbances.push_back({d.text, false, -1.0});
    }
    std::optional<profiling::Scope> store_scope(std::in_place, "checkpoint and tables");
    const fs::path tmp = folder_.checkpoint(p).string() + ".tmp";
    fs::remove(tmp);
    try {
      db.copy_to(tmp.string());
      sync_file(tmp.string());  // VACUUM INTO leaves the copy in the page cache
    } catch (const schemadb::SchemaDatabaseError& e) {
      // the working database is fine; the checkpoint could not be written (SQLite says "I/O
      // error" for a full disk, "unable to open" for a folder that refuses new files): an output
      // fault, and no half copy is left behind (resume would remove it too)
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw experiments::FileError(std::string(e.what()) +
                                   " — is the disk full, a file-size limit reached, or the folder unwritable?");
    } catch (...) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw;
    }
    fs::rename(tmp, folder_.checkpoint(p));
    sync_directory((folder_.dir / "checkpoints").string());
    append_durably(folder_.actions().string(), action_rows(run_, p, report));
    append_durably(folder_.plans().string(), plan_rows(run_, p, report));
    append_durably(folder_.problems().string(), to_csv(problem_row(run_, p, report)));
    failed_.resize(static_cast<std::size_t>(p));
    failed_.push_back(report.failures > 0);
    // the two latest restore a resumed run; an older one stays when it is the database the
    // problem after it started from and that problem had a failure (its replay needs it)
    if (p >= 2 && !failed_[static_cast<std::size_t>(p - 1)]) fs::remove(folder_.checkpoint(p - 2));
    store_scope.reset();
    done_ = p + 1;
    if (observer) observer(p, report);
  }
}

}  // namespace octamp::experiments
