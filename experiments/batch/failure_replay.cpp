#include "experiments/batch/failure_replay.hpp"

#include <memory>
#include <algorithm>
#include <optional>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/installation/data_location.hpp"
#include "core/schemadb/schema_database.hpp"
#include "experiments/batch/batch_run.hpp"
#include "experiments/batch/durable_file.hpp"
#include "experiments/batch/run_settings.hpp"
#include "sim/execution/disturbance_draw.hpp"
#include "sim/execution/execution_loop.hpp"
#include "sim/render/frame_sequence.hpp"
#include "sim/render/snapshot_recorder.hpp"
#include "sim/teaching/teaching_oracle.hpp"

namespace octamp::experiments {

namespace fs = std::filesystem;

namespace {

// The database problem `p` started from, copied to `file`; says how it was had.
std::string restore_database(const BatchFolder& batch, const sim::TaskScene& scene, const FailedProblem& p, const fs::path& out,
                             const fs::path& file) {
  fs::remove(file);
  if (p.problem == 0) return "empty (the run's first problem)";
  const RunFolder run{batch.run_dir(p.run)};
  const fs::path kept = run.checkpoint(p.problem - 1);
  if (fs::exists(kept)) {
    fs::copy_file(kept, file);
    return "the batch's checkpoint after problem " + std::to_string(p.problem - 1);
  }
  // a batch made before checkpoints were kept for failures: its earlier problems run again
  BatchConfig config = batch.config;
  config.problems = p.problem;
  const fs::path again = out / "earlier_problems";
  fs::remove_all(again);
  BatchRun rerun(scene, config, p.run, RunFolder{again});
  rerun.finish();
  fs::copy_file(RunFolder{again}.database(), file);
  fs::remove_all(again);
  return "rebuilt by running problems 0-" + std::to_string(p.problem - 1) + " of the run again";
}

}  // namespace

ReplayOutcome replay_failed_problem(const BatchFolder& batch, const FailedProblem& p, const fs::path& out, const ReplayMedia& media) {
  fs::create_directories(out);
  const sim::TaskScene scene(batch.config.scenario.empty() ? scenario::load_task_scenario(batch.config.task, installation::data_dir())
                                                           : scenario::load_scenario(batch.config.scenario, installation::data_dir()));
  ReplayOutcome outcome;
  const fs::path db_file = out / "schemata.sqlite";
  outcome.database = restore_database(batch, scene, p, out, db_file);
  schemadb::OpenOptions open;
  open.sync_to_disk = false;
  // the batch's own loop: the same settings, a teacher seeded by the problem, its disturbance
  const RunSettings settings = run_settings(batch.config.settings, batch.config.mode, batch.config.max_replans);
  std::optional<ReplayOutcome> result;
  {
    schemadb::SchemaDatabase db(db_file.string(), open);
    sim::TeachingOracle teacher(scene, p.seed, settings.teacher);
    sim::ExecutionLoop loop(scene, db, &teacher, settings.loop);
    std::vector<sim::Perturbation> disturbances;
    if (auto d = sim::draw_disturbance(scene.spec(), settings.disturbance, p.seed)) disturbances.push_back(std::move(*d));

    sim::RendererOptions ropts;
    ropts.max_width = std::max(media.width, 640);
    ropts.max_height = std::max(media.height, 480);
    sim::OffscreenRenderer renderer(*scene.model().raw(), ropts);
    sim::SnapshotRecorder sheet(renderer);
    std::vector<std::unique_ptr<sim::FrameSequenceRecorder>> clips;
    for (std::size_t i = 0; i < p.failures.size() && media.videos; ++i) {
      sim::FrameSequenceOptions f;
      f.directory = (out / ("frames_" + std::to_string(i))).string();
      f.frames_per_second = media.frames_per_second;
      f.settings.width = media.width;
      f.settings.height = media.height;
      f.settings.shadows = false;  // software GL: shadows would cost most of the frame
      f.overlay_time = true;
      fs::remove_all(f.directory);
      clips.push_back(std::make_unique<sim::FrameSequenceRecorder>(renderer, f));
    }
    const execution::ProblemReport report = loop.solve(
        p.seed, disturbances,
        [&](const sim::World& w, const execution::ActionRecord& a) { sheet.after_action(*w.raw(), a.action + (a.ok ? "" : " (failed)")); },
        [&](const sim::PhysicsMoment& m) {
          for (std::size_t i = 0; i < clips.size(); ++i)
            if (m.plan == p.failures[i].plan && m.step == p.failures[i].step) clips[i]->observe(*m.world.raw());
        });
    ReplayOutcome o = outcome;
    if (!sheet.snapshots().empty()) {
      sheet.write_contact_sheet((out / "contact_sheet.png").string());
      o.contact_sheet = "contact_sheet.png";
    }
    for (std::size_t i = 0; i < clips.size(); ++i) {
      const std::string name = "failure_" + std::to_string(i) + ".mp4";
      const sim::VideoResult v = clips[i]->frames_written() > 0
                                     ? sim::encode_mp4(clips[i]->frame_pattern(), media.frames_per_second, (out / name).string())
                                     : sim::VideoResult{};
      o.videos.push_back(v.status == sim::VideoResult::Status::written ? name : "");
      // the clip's last frame, where the failure shows: the video's poster, and the picture when no video could be made
      std::string poster;
      if (!clips[i]->files().empty()) {
        poster = "failure_" + std::to_string(i) + ".png";
        fs::copy_file(clips[i]->files().back(), out / poster, fs::copy_options::overwrite_existing);
      }
      o.posters.push_back(poster);
      fs::remove_all(clips[i]->options().directory);
    }
    // shown only as the batch's failure when it is one: the replay must have run as the batch did
    const std::vector<RecordedAction>& expected = p.recorded;
    std::vector<RecordedAction> got;
    for (const auto& a : report.actions) got.emplace_back(a.plan, a.step, a.action, a.ok ? "ok" : "failed", a.cause);
    o.reproduced = expected == got;
    for (std::size_t i = 0; !o.reproduced && i < std::max(expected.size(), got.size()); ++i) {
      const auto text = [](const std::vector<RecordedAction>& l, std::size_t k) {
        if (k >= l.size()) return std::string("nothing");
        return std::get<2>(l[k]) + " " + std::get<3>(l[k]) + (std::get<4>(l[k]).empty() ? "" : " (" + std::get<4>(l[k]) + ")");
      };
      if (i >= expected.size() || i >= got.size() || expected[i] != got[i]) {
        o.difference = "action " + std::to_string(i) + ": the batch recorded " + text(expected, i) + ", the replay " + text(got, i);
        break;
      }
    }
    result = std::move(o);
  }
  fs::remove(db_file);
  nlohmann::ordered_json j;
  j["run"] = p.run;
  j["problem"] = p.problem;
  j["seed"] = p.seed;
  j["database"] = result->database;
  j["reproduced"] = result->reproduced;
  j["difference"] = result->difference;
  j["contact_sheet"] = result->contact_sheet;
  j["videos"] = result->videos;
  j["posters"] = result->posters;
  write_atomically((out / "replay.json").string(), j.dump(1) + "\n");
  return *result;
}

}  // namespace octamp::experiments
