#include "experiments/batch/batch_execution.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "core/installation/data_location.hpp"
#include "core/installation/exit_code.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/schemadb/schema_database.hpp"
#include "experiments/batch/batch_run.hpp"
#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/durable_file.hpp"
#include "experiments/batch/exit_status.hpp"
#include "experiments/batch/folder_lock.hpp"
#include "experiments/batch/process_pool.hpp"
#include "experiments/batch/progress_display.hpp"
#include "sim/render/render_error.hpp"
#include "sim/render/snapshot_recorder.hpp"

namespace octamp::experiments {

namespace fs = std::filesystem;

namespace {

// Fig. 5: a contact sheet per problem for the first `count` problems of a run; the renderer
// only reads the scene, so the numbers are those of a run without it.
class ContactSheets {
 public:
  ContactSheets(const sim::TaskScene& scene, fs::path dir, int count) : scene_(&scene), dir_(std::move(dir)), count_(count) {
    fs::create_directories(dir_);
  }
  ~ContactSheets() = default;
  ContactSheets(const ContactSheets&) = delete;
  ContactSheets& operator=(const ContactSheets&) = delete;

  // the observer of problem `p`'s actions; the sheet of the problem before is written first
  sim::StepObserver forProblem(int p) {
    flush();
    if (p >= count_) return {};
    if (!renderer_) renderer_ = std::make_unique<sim::OffscreenRenderer>(*scene_->model().raw());
    sheet_ = std::make_unique<sim::SnapshotRecorder>(*renderer_);
    problem_ = p;
    return [this](const sim::World& w, const execution::ActionRecord& a) {
      sheet_->after_action(*w.raw(), a.action + (a.ok ? "" : " (failed)"));
    };
  }

  void flush() {
    if (sheet_ && !sheet_->snapshots().empty()) {
      char name[40];
      std::snprintf(name, sizeof name, "problem_%03d.png", problem_);
      sheet_->write_contact_sheet((dir_ / name).string());
    }
    sheet_.reset();
  }

 private:
  const sim::TaskScene* scene_;
  fs::path dir_;
  int count_;
  std::unique_ptr<sim::OffscreenRenderer> renderer_;
  std::unique_ptr<sim::SnapshotRecorder> sheet_;
  int problem_ = -1;
};

// One run in its child process; the exit code says how it ended.
int run_one(const BatchFolder& b, int r, bool first_unit, const ExecutionOptions& o) {
  const std::string who = "octamp " + o.command + ": " + b.config.task + " " + b.config.mode + " run " + std::to_string(r) + ": ";
  try {
    const sim::TaskScene scene(b.config.scenario.empty() ? scenario::load_task_scenario(b.config.task, installation::data_dir())
                                                         : scenario::load_scenario(b.config.scenario, installation::data_dir()));
    // once per command, not once per run
    if (first_unit)
      for (const auto& w : scene.spec().pddl_warnings) std::cerr << w << "\n";
    // a hook keys only the batch named after it (a comparison runs built-in keyings beside it)
    BatchRun run(scene, b.config, r, RunFolder{b.run_dir(r)},
                 b.config.mode == o.keying.name ? o.keying : execution::CustomKeying{});
    (void)run.prepare();
    std::unique_ptr<ContactSheets> sheets;
    StepObserverFor steps;
    if (r == 0 && o.snapshots > 0) {
      sheets = std::make_unique<ContactSheets>(scene, b.dir / "snapshots", o.snapshots);
      steps = [&](int p) { return sheets->forProblem(p); };
    }
    run.finish({}, steps);
    if (sheets) sheets->flush();
    return kSuccess;
  } catch (const FileError& e) {
    std::cerr << who << e.what() << "\n";
    return kOutputError;
  } catch (const fs::filesystem_error& e) {
    std::cerr << who << e.what() << "\n";
    return kOutputError;
  } catch (const schemadb::SchemaDatabaseError& e) {
    const bool io = e.kind() == schemadb::SchemaDatabaseError::Kind::Io;
    std::cerr << who << e.what() << (io ? " — is the disk full, a file-size limit reached, or the folder unwritable?" : "") << "\n";
    if (e.kind() == schemadb::SchemaDatabaseError::Kind::Locked) return kBusy;
    return io ? kOutputError : kBadInput;
  } catch (const CsvError& e) {
    std::cerr << who << e.what() << "\n";
    return kBadInput;
  } catch (const sim::RenderError& e) {
    std::cerr << who << "snapshots: " << e.what() << "\n";
    return kOutputError;
  } catch (...) {
    // a bad scenario or PDDL file, a diverging scene: as `octamp solve` reports them
    std::cerr << who;
    return report_sim_command_error(o.command, std::current_exception());
  }
}

}  // namespace

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

int execute_batches(const std::vector<BatchFolder>& batches, const ExecutionOptions& o) {
  for (const auto& b : batches)
    if (const std::string why = folder_refusal(b, o.resume); !why.empty()) throw UsageError("octamp " + o.command + ": " + why);
  std::vector<FolderLock> locks;  // held until every run has ended and the tables are merged
  try {
    for (const auto& b : batches) {
      // batch.json first: a kill at any moment leaves a folder --resume recognises (or one
      // holding nothing but the lock file, which counts as empty)
      fs::create_directories(b.dir);
      locks.emplace_back(b.dir);
      if (!fs::exists(b.dir / "batch.json")) write_atomically((b.dir / "batch.json").string(), to_json(b.config));
      fs::create_directories(b.dir / "runs");
    }
  } catch (const FolderBusy& e) {
    std::cerr << "octamp " << o.command << ": " << e.what() << "\n";
    return kBusy;
  } catch (const std::exception& e) {
    std::cerr << "octamp " << o.command << ": " << e.what() << "\n";
    return kOutputError;
  }
  std::vector<std::pair<std::size_t, int>> units;  // (batch, run)
  int total = 0;
  for (std::size_t i = 0; i < batches.size(); ++i)
    for (const int r : batches[i].runs()) {
      units.emplace_back(i, r);
      total += batches[i].config.problems;
    }
  ProgressDisplay progress(batches, total);
  const auto unit = [&](int u) {
    const auto& [bi, r] = units[static_cast<std::size_t>(u)];
    return run_one(batches[bi], r, u == 0, o);
  };
  std::vector<int> codes;
  if (o.keying) {
    for (int u = 0; u < static_cast<int>(units.size()); ++u) {
      codes.push_back(unit(u));
      progress.update();
    }
  } else {
    codes = run_in_processes(static_cast<int>(units.size()), o.jobs, unit, [&] { progress.update(); });
  }
  progress.close();
  int failed = 0, code = kSuccess;
  for (const int c : codes)
    if (c != 0) {
      ++failed;
      if (code == kSuccess) code = c > 127 ? kInternalError : c;
    }
  if (failed > 0) {
    std::cerr << "octamp " << o.command << ": " << failed << " of " << codes.size()
              << " runs did not finish; every problem finished so far is stored, --resume continues from there\n";
    return code;
  }
  try {
    for (const auto& b : batches) merge_tables(b);
  } catch (const std::exception& e) {
    std::cerr << "octamp " << o.command << ": " << e.what() << "\n";
    return kOutputError;
  }
  return kSuccess;
}

}  // namespace octamp::experiments
