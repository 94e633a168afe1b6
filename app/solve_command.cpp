// solve: one seeded problem end to end — realise in MuJoCo, plan, execute through action
// contexts (demonstrations on a miss), check every action's effects in the physics.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "core/installation/data_location.hpp"
#include "app/commands.hpp"
#include "app/seed_option.hpp"
#include "core/execution/context_keyer.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/schemadb/schema_database.hpp"
#include "sim/execution/execution_loop.hpp"
#include "sim/execution/motion_trace.hpp"
#include "sim/render/frame_sequence.hpp"
#include "sim/render/snapshot_recorder.hpp"
#include "sim/world/error.hpp"
#include "experiments/batch/exit_status.hpp"
#include "experiments/batch/run_settings.hpp"

namespace octamp::app {

namespace {

struct SolveOptions {
  std::string task;
  std::string scenario;
  std::string seed = "0";
  std::string mode = "ac";
  std::string loop = "octamp";
  std::string db;
  std::string teacher = "on";
  std::string teacher_seed;
  std::vector<std::string> perturb;
  std::string snapshots;
  std::string frames;
  double fps = 10.0;
  std::string trace;
  int trace_every = 1;
  int max_replans = 3;
  std::vector<std::string> sets;  ///< KEY=VALUE, as `octamp run --set`
  bool json = false;
};

void print_human(const execution::ProblemReport& r) {
  std::cout << std::fixed << std::setprecision(2);
  for (const auto& a : r.actions) {
    std::cout << "plan " << a.plan << " step " << std::setw(2) << a.step << "  " << std::left << std::setw(34) << a.action
              << std::right << (a.demonstrated ? " demonstrated" : " hit         ") << "  " << (a.ok ? "ok    " : "FAILED")
              << "  sim " << std::setw(5) << a.sim_seconds << " s  wall " << std::setw(5) << a.wall_seconds << " s"
              << "  key [" << a.key << "]";
    if (!a.ok) std::cout << "\n    cause: " << a.cause;
    std::cout << "\n";
  }
  std::cout << r.task << " seed " << r.seed << " (" << r.mode << "): " << (r.solved ? "solved" : "NOT solved") << ", "
            << r.end << "; plan length " << r.plan_length << ", " << r.actions.size() << " actions, "
            << r.demonstrations << " demonstrations, " << r.failures << " failures, " << r.replans << " replans, "
            << r.refusals << " refused, " << r.new_acs << " new ACs (" << r.acs_total << " stored); sim " << r.sim_seconds << " s, wall "
            << r.wall_seconds << " s\n";
  for (std::size_t i = 0; i < r.plans.size(); ++i)
    if (r.plans[i].avoided > 0)
      std::cout << "  plan " << i << (r.plans[i].refusals_ignored ? " could not avoid " : " avoids ") << r.plans[i].avoided
                << " action" << (r.plans[i].avoided == 1 ? "" : "s") << " the teacher could not perform there\n";
  for (const auto& e : r.events) std::cout << "  event: " << e << "\n";
}


// What the run is watched by: a contact sheet per action, frames of the whole execution, a
// motion trace. Rendering and tracing only read the data, so the numbers are those without them.
class SolveRecorders {
 public:
  SolveRecorders(const SolveOptions& o, const sim::TaskScene& scene) : o_(&o) {
    if (!o.snapshots.empty() || !o.frames.empty()) renderer_ = std::make_unique<sim::OffscreenRenderer>(*scene.model().raw());
    if (!o.snapshots.empty()) {
      std::filesystem::create_directories(o.snapshots);
      snapshots_ = std::make_unique<sim::SnapshotRecorder>(*renderer_);
    }
    if (!o.frames.empty()) {
      sim::FrameSequenceOptions f;
      f.directory = o.frames;
      f.frames_per_second = o.fps;
      f.overlay_time = true;
      frames_ = std::make_unique<sim::FrameSequenceRecorder>(*renderer_, f);
    }
    if (!o.trace.empty()) {
      // an unwritable trace file is bad input, found before the run
      std::vector<sim::MotionTrace::TracedObject> traced;
      for (const auto& obj : scene.spec().objects) traced.push_back({obj.name, scene.objectBody(obj.name)});
      try {
        trace_.emplace(o.trace, o.trace_every, std::move(traced));
      } catch (const std::runtime_error& e) {
        throw TraceFileError(e.what());
      }
    }
  }

  /// An unwritable trace file.
  class TraceFileError : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
  };

  [[nodiscard]] sim::StepObserver stepObserver() {
    if (!snapshots_) return {};
    return [this](const sim::World& w, const execution::ActionRecord& a) {
      snapshots_->after_action(*w.raw(), a.action + (a.ok ? "" : " (failed)"));
    };
  }

  [[nodiscard]] sim::PhysicsObserver physicsObserver() {
    if (!frames_ && !trace_) return {};
    return [this](const sim::PhysicsMoment& m) {
      if (frames_) frames_->observe(*m.world.raw());
      if (trace_) trace_->observe(m);
    };
  }

  /// The frames encoded, reported also when the run ends in an error: a diverging simulation is
  /// what one most wants to watch.
  void finishFrames() {
    if (!frames_) return;
    const sim::VideoResult video =
        sim::encode_mp4(frames_->frame_pattern(), o_->fps, (std::filesystem::path(o_->frames) / "execution.mp4").string());
    std::cerr << "octamp solve: " << frames_->frames_written() << " frames in " << o_->frames << "; " << video.message << "\n";
    frames_.reset();
  }

  /// The trace closed and the contact sheet written, after a run that ended.
  void finish() {
    if (trace_) std::cerr << "octamp solve: " << trace_->rows() << " trace rows in " << o_->trace << "\n";
    trace_.reset();
    if (snapshots_ && !snapshots_->snapshots().empty())
      snapshots_->write_contact_sheet((std::filesystem::path(o_->snapshots) / "execution.png").string());
  }

 private:
  const SolveOptions* o_;
  std::unique_ptr<sim::OffscreenRenderer> renderer_;
  std::unique_ptr<sim::SnapshotRecorder> snapshots_;
  std::unique_ptr<sim::FrameSequenceRecorder> frames_;
  std::optional<sim::MotionTrace> trace_;
};

// The options checked before anything is loaded; a bad one is a usage error.
struct CheckedSolve {
  std::uint64_t seed = 0;
  std::uint64_t teacher_seed = 0;
  std::vector<sim::Perturbation> pushes;
  experiments::RunSettings settings;
};

CheckedSolve check(const SolveOptions& o, const execution::CustomKeying& keying) {
  const std::uint64_t seed = seed_option(o.seed, "solve");
  CheckedSolve c{seed, o.teacher_seed.empty() ? seed : seed_option(o.teacher_seed, "solve", "--teacher-seed"), {}, {}};
  try {
    for (const auto& p : o.perturb) c.pushes.push_back(sim::parse_perturbation(p));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("octamp solve: ") + e.what());
  }
  try {
    // the loop a batch problem runs with: `octamp solve --set` rebuilds any of them alone
    std::vector<std::string> texts = experiments::loop_setting_texts(o.loop);
    texts.insert(texts.end(), o.sets.begin(), o.sets.end());
    c.settings = experiments::run_settings(experiments::parse_settings(texts), keying ? "ac" : o.mode, o.max_replans);
    if (keying) c.settings.loop.keying = keying;
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("octamp solve: --set ") + e.what());
  }
  if (o.task.empty() == o.scenario.empty()) throw UsageError("octamp solve: give --task or --scenario (one of them)");
  // frames of an earlier run left in the folder would run on after this run's in the video
  if (!o.frames.empty() && std::filesystem::exists(o.frames) &&
      (!std::filesystem::is_directory(o.frames) || !std::filesystem::is_empty(o.frames)))
    throw UsageError("octamp solve: --frames " + o.frames + " is not an empty folder; choose a new one");
  return c;
}

schemadb::SchemaDatabase open_database(const std::string& file) {
  schemadb::OpenOptions open;
  if (file.empty()) open.sync_to_disk = false;
  // a learner must be the only one writing its database: a batch or another solve on the same
  // file is refused, not interleaved
  open.exclusive = !file.empty();
  // an in-memory database is SQLite's ":memory:"; a file is created when missing
  return schemadb::SchemaDatabase(file.empty() ? ":memory:" : file, open);
}

int solve_problem(const SolveOptions& o, const execution::CustomKeying& keying) {
  const CheckedSolve c = check(o, keying);
  try {
    const sim::TaskScene scene(o.scenario.empty() ? scenario::load_task_scenario(o.task, installation::data_dir())
                                                  : scenario::load_scenario(o.scenario, installation::data_dir()));
    // on stderr, as `octamp plan` shows them: a user's own scenario learns what to declare
    for (const auto& w : scene.spec().pddl_warnings) std::cerr << w << "\n";
    for (const auto& p : c.pushes) (void)scene.spec().object(p.object);  // unknown object: bad input
    // a batch problem's drawn disturbance (--set disturbance.*), after those given by hand
    std::vector<sim::Perturbation> pushes = c.pushes;
    if (auto d = sim::draw_disturbance(scene.spec(), c.settings.disturbance, c.seed)) pushes.push_back(std::move(*d));
    schemadb::SchemaDatabase db = open_database(o.db);
    std::optional<sim::TeachingOracle> teacher;
    if (o.teacher == "on") teacher.emplace(scene, c.teacher_seed, c.settings.teacher);
    sim::ExecutionLoop loop(scene, db, teacher ? &*teacher : nullptr, c.settings.loop);
    std::optional<SolveRecorders> recorders;
    try {
      recorders.emplace(o, scene);
    } catch (const SolveRecorders::TraceFileError& e) {
      std::cerr << "octamp solve: " << e.what() << "\n";
      return kBadInput;
    }
    std::optional<execution::ProblemReport> solved;
    try {
      solved = loop.solve(c.seed, pushes, recorders->stepObserver(), recorders->physicsObserver());
    } catch (...) {
      recorders->finishFrames();
      throw;
    }
    recorders->finishFrames();
    recorders->finish();
    if (o.json) std::cout << execution::to_json(*solved) << "\n";
    else print_human(*solved);
    return solved->solved ? kSuccess : kExecutionFailed;
  } catch (const sim::MissingDemonstration& e) {
    std::cerr << "octamp solve: " << e.what() << "\n";
    return kMissingDemonstration;
  } catch (const schemadb::SchemaDatabaseError& e) {
    std::cerr << "octamp solve: " << e.what() << "\n";
    return e.kind() == schemadb::SchemaDatabaseError::Kind::Locked ? kBusy : kBadInput;
  } catch (...) {
    return experiments::report_sim_command_error("solve", std::current_exception());
  }
}

}  // namespace

void add_solve_command(CLI::App& app, int& exit_code, const CommandHooks& hooks) {
  auto* cmd = app.add_subcommand(
      "solve", "Realise a seeded random problem in MuJoCo, plan it and execute it through action contexts:\n"
               "stored schemata for known contexts, a teacher's demonstration for new ones");
  auto o = std::make_shared<SolveOptions>();
  cmd->add_option("--task", o->task, "stacking or pouring")->check(CLI::IsMember({"stacking", "pouring"}));
  cmd->add_option("--scenario", o->scenario, "a scenario file of one's own instead of the task's own (its task: names the task)");
  cmd->add_option("--seed", o->seed, "seed of the random initial state (a non-negative integer, default 0)");
  cmd->add_option("--mode", o->mode, mode_help() + "\n(default ac)")->check(CLI::IsMember(hooks.mode_choices()));
  cmd->add_option("--loop", o->loop, "octamp (default) or paper: the paper's own loop, as `octamp run --loop`")
      ->check(CLI::IsMember({"octamp", "paper"}));
  cmd->add_option("--db", o->db, "schema database file kept across calls (default: a fresh one in memory)");
  cmd->add_option("--teacher", o->teacher, "on: demonstrate unknown contexts; off: an unknown context is an error")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--teacher-seed", o->teacher_seed, "seed of the teacher's variation (default: the problem seed)");
  cmd->add_option("--perturb", o->perturb, "push an object, OBJECT:FX,FY,FZ[:DURATION]@TRIGGER, slide it along the table, OBJECT:move=DX,DY[,DYAW_DEG][:DURATION]@TRIGGER, or knock its top, OBJECT:knock=DX,DY[:DURATION]@TRIGGER; TRIGGER [replay,]t=S|near=D|action=N (repeatable)");
  cmd->add_option("--snapshots", o->snapshots, "folder for a contact sheet of the execution, one tile per action");
  auto* frames_option = cmd->add_option("--frames", o->frames,
                                        "folder for a frame sequence of the whole execution (front camera, numbered PNGs with the\n"
                                        "simulated time; an mp4 beside them when ffmpeg is installed), to see how an action failed");
  cmd->add_option("--fps", o->fps, "frames per simulated second for --frames (default 10)")->check(CLI::Range(0.1, 1000.0))->needs(frames_option);
  auto* trace_option = cmd->add_option("--trace", o->trace,
                                       "CSV file of the hand at every physics step: TCP pose, commanded pose, gripper width, the arm's\n"
                                       "joint angles and the action (taught or stored) the loop is on, to lay a replay over its\n"
                                       "demonstration");
  cmd->add_option("--trace-every", o->trace_every, "one trace row every N physics steps (default 1)")
      ->check(CLI::Range(1, 100000))
      ->needs(trace_option);
  cmd->add_option("--max-replans", o->max_replans, "replans allowed after failures (default 3)")->check(CLI::Range(0, 100));
  cmd->add_option("--set", o->sets,
                  "KEY=VALUE: an experiment parameter (repeatable), as `octamp run --set`, so a batch's problem is rebuilt alone "
                  "with its settings:\n" + experiments::setting_help())
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_flag("--json", o->json, "print the report as JSON");
  cmd->callback([o, &exit_code, hooks] {
    exit_code = solve_problem(*o, hooks.keying_for(o->mode));
  });
}

}  // namespace octamp::app
