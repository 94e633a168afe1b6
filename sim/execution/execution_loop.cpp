#include "sim/execution/execution_loop.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "core/predicates/predicate_reader.hpp"
#include "core/schema/knowledge_base.hpp"
#include "core/schema/schema_builder.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/execution/demonstration_recorder.hpp"
#include "sim/execution/physical_monitor.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/world/error.hpp"

namespace octamp::sim {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// "(on tablem whiteb)" -> "on(tablem, whiteb)": the planner's effects as schema conditions
schema::Condition conditionOf(const std::string& atom) {
  const schema::SymbolicAction a = schema::SymbolicAction::parse(atom);
  return schema::condition_from_atom(a.name, a.args);
}

std::string factDifference(const std::vector<std::string>& expected, const std::vector<std::string>& observed) {
  std::string missing, extra;
  for (const auto& f : expected)
    if (!std::binary_search(observed.begin(), observed.end(), f)) missing += (missing.empty() ? "" : " ") + f;
  for (const auto& f : observed)
    if (!std::binary_search(expected.begin(), expected.end(), f)) extra += (extra.empty() ? "" : " ") + f;
  std::string out = "post-condition not observed:";
  if (!missing.empty()) out += " expected " + missing;
  if (!extra.empty()) out += (missing.empty() ? " observed " : "; observed ") + extra;
  return out;
}

}  // namespace

ExecutionLoop::ExecutionLoop(const TaskScene& scene, schemadb::SchemaDatabase& database, TeachingOracle* teacher,
                             LoopConfig config)
    : scene_(&scene), database_(&database), teacher_(teacher), config_(std::move(config)),
      keyer_(scene.spec(), config_.mode), planner_(scene.spec()), segmenter_(config_.segmenter),
      states_(statespace::enumerate_states(scene.spec().task)) {}

execution::ProblemReport ExecutionLoop::solve(std::uint64_t seed, const std::vector<Perturbation>& pushes,
                                              const StepObserver& observer, const PhysicsObserver& physics_observer) {
  const auto wall_start = Clock::now();
  execution::ProblemReport report;
  report.task = scene_->spec().task;
  report.seed = seed;
  report.mode = execution::to_string(config_.mode);

  std::vector<int> push_bodies;
  for (const auto& p : pushes) push_bodies.push_back(scene_->objectBody(p.object));  // unknown object: throws

  World world(scene_->model());
  const RealisedState realised = ScenarioRealiser(*scene_).realise(world, statespace::draw_state(states_, seed), seed);
  report.initial_state = realised.observed;
  std::vector<std::string> atoms = realised.observed;

  Robot robot(scene_->model());
  PhysicalMonitor monitor(*scene_, robot);
  PerturbationSchedule schedule(pushes, push_bodies, world.time());
  std::unique_ptr<DemonstrationRecorder> recorder;
  PhysicsMoment moment{.world = world, .robot = robot, .plan = 0, .step = -1, .action = {}, .demonstrated = false};
  std::string moment_action;  // owned here; the moment views it
  robot.setObserver([&](const World&) {
    monitor.sample(world);
    if (recorder) recorder->sample(world);
    if (!pushes.empty()) schedule.update(world, robot.arm().tcpPose(world).position);
    if (physics_observer) physics_observer(moment);
  });
  const SchemaPlayer player(*scene_, config_.player);
  const std::int64_t acs_before = database_->size();
  const double sim_start = world.time();

  bool finished = false;
  for (int plan_index = 0; !finished; ++plan_index) {
    const execution::PlanResult pr =
        config_.avoid_refused != 0.0 ? planner_.plan(atoms, database_->refusals()) : planner_.plan(atoms);
    report.plan_ms += pr.milliseconds;
    report.plans.push_back({static_cast<int>(pr.plan.size()), pr.milliseconds, pr.status == planning::SearchStatus::Solved,
                            pr.avoided, pr.refusals_ignored});
    if (plan_index == 0) report.plan_length = static_cast<int>(pr.plan.size());
    if (pr.status != planning::SearchStatus::Solved) {
      report.end = "no plan from the observed state (" + planning::to_string(pr.status) + ")";
      break;
    }
    if (pr.plan.empty()) {
      report.solved = execution::TaskPlanner::goal_holds(pr.task, atoms);
      report.end = "goal reached";
      break;
    }
    bool failed = false;
    for (std::size_t t = 0; t < pr.plan.size() && !failed; ++t) {
      const auto action_wall = Clock::now();
      const double action_sim = world.time();
      const execution::StepKey key = keyer_.key_at(pr.plan, t);
      const std::string target = keyer_.target_object(pr.plan[t]);
      execution::ActionRecord rec;
      rec.step = static_cast<int>(t);
      rec.plan = plan_index;
      rec.action = pr.plan[t].str();
      rec.key = key.lookup.str();
      monitor.begin(world, target, pr.plan[t].args);
      moment_action = rec.action;
      moment.plan = plan_index;
      moment.step = rec.step;
      moment.action = moment_action;
      moment.demonstrated = false;

      std::string failure;
      bool diverged = false;
      const auto query_start = Clock::now();
      const std::optional<schemadb::StoredSchema> stored = database_->find(key.lookup);
      // a stored turn-over learned holding the object the other way up is no motion for this
      // grasp: the learner asks for one (and keeps it in its place); without a teacher, what is
      // stored is all there is, and is played
      std::optional<schema::Schema> bound;
      if (stored && stored->schema.is_grounded()) {
        bound = schema::bind_target(stored->schema, target);
        if (teacher_ && !player.suitsPresentGrasp(world, robot, *bound)) bound.reset();
        // a motion that failed here once, physically, is asked for again rather than trusted:
        // the next demonstration of this context replaces it if it succeeds
        if (teacher_ && config_.redemonstrate_failed != 0.0 && stored->failed_replays > 0) bound.reset();
      }
      const double query_ms = std::chrono::duration<double, std::milli>(Clock::now() - query_start).count();
      std::optional<demonstration::DemonstrationRecord> record;
      try {
        // A stored motion and the teacher alike begin from an arm on its usual shoulder branch:
        // bent back, the arm reaches the same poses, but its straight-line motions run A1 into
        // its limit (pouring, two of the six sequences traced: 8 of the 34 actions begun so
        // failed, 21 of 696 others; the forearm struck the bottle it was to pick). And from the
        // same joints: the arm's redundancy (the elbow, the wrist's two branches) follows the
        // path it came by, so a stored motion begun from where earlier replays left the arm took
        // another branch than its demonstration (the wrist flipped, A2 run into its limit before
        // the fingers reached the cup). Done before the teacher's recording begins, so no
        // demonstration holds it. Its steps belong to the action they prepare: a trace labels
        // them taught or stored as that action is.
        moment.demonstrated = !bound;
        robot.returnToRestPosture(world, static_cast<Robot::RestReturn>(std::clamp(static_cast<int>(config_.return_to_rest), 0, 3)));
        if (bound) {
          // a stored motion the arm cannot follow from here, as its rehearsal shows before
          // anything moves, is asked for rather than played into its limits
          const PlayOutcome played =
              player.play(world, robot, *bound, teacher_ != nullptr && config_.ask_when_unreachable != 0.0,
                          teacher_ != nullptr && config_.ask_when_struck != 0.0);
          rec.timings = played.timings;
          if (played.declined) bound.reset();
          else if (!played.completed) failure = played.failure;
        }
        if (!bound) {
          if (!teacher_)
            throw MissingDemonstration(rec.key, rec.step, report.actions.empty() || report.actions.back().ok
                                                              ? std::string()
                                                              : report.actions.back().action + ": " + report.actions.back().cause);
          rec.demonstrated = true;
          moment.demonstrated = true;
          ++report.demonstrations;
          recorder = std::make_unique<DemonstrationRecorder>(*scene_, robot, target, "oracle");
          const TeacherOutcome taught = teacher_->demonstrate(world, robot, {key.observed.pre, key.observed.now, key.observed.post});
          record = recorder->finish();
          recorder.reset();
          if (!taught.completed) failure = "teacher: " + taught.failure;
        }
        rec.timings.query_ms = query_ms;
        robot.wait(world, config_.settle_time);
      } catch (const DivergenceError& e) {
        recorder.reset();
        failure = std::string("the simulation diverged: ") + e.what();
        diverged = true;
      }

      std::vector<std::string> observed;
      bool readable = !diverged;
      if (readable) {
        try {
          observed = scene_->readFacts(world);
        } catch (const predicates::PredicateError& e) {
          readable = false;
          if (failure.empty()) failure = std::string("the scene is no state of the domain: ") + e.what();
        }
      }
      if (readable) {
        const std::vector<std::string> expected = execution::TaskPlanner::predict(pr.task, pr.plan[t], atoms);
        if (failure.empty() && observed != expected) failure = factDifference(expected, observed);
      }
      if (failure.empty() && record) {
        // only a demonstration whose effects were observed is learned
        const schema::Schema abstract = [&] {
          std::vector<schema::Condition> post;
          for (const auto& a : execution::TaskPlanner::adds(pr.task, pr.plan[t], atoms)) post.push_back(conditionOf(a));
          return schema::make_abstract_schema(schema::schema_label(key.lookup), target, post);
        }();
        const schema::Schema learned = schema::learn_from_demonstration(abstract, *record, segmenter_, config_.grounding);
        if (stored) database_->replace(key.lookup, learned, schemadb::provenance_of(*record));
        else database_->insert(key.lookup, key.observed, learned, schemadb::provenance_of(*record));
      }
      rec.ok = failure.empty();
      if (!rec.ok) {
        const std::string physical = diverged ? "" : monitor.explain(world);
        rec.cause = physical.empty() ? failure : physical + " (" + failure + ")";
        ++report.failures;
        // The teacher sees the scene and still could not do it: evidence that the action is
        // out of this cell's reach from here, which no symbol says. A stored motion that fails
        // is not: another demonstration may do better, and that is what AC and SA are compared on.
        if (rec.demonstrated && !diverged && config_.avoid_refused != 0.0 &&
            database_->refuse({atoms, pr.plan[t], rec.cause, {}}))
          ++report.refusals;
        if (bound && !diverged) (void)database_->count_failed_replay(key.lookup);
      }
      rec.sim_seconds = world.time() - action_sim;
      rec.wall_seconds = secondsSince(action_wall);
      report.actions.push_back(rec);
      if (observer && !diverged) observer(world, rec);

      if (rec.ok) {
        atoms = std::move(observed);
        continue;
      }
      failed = true;
      if (!readable) {
        report.end = diverged ? "simulation diverged" : "failed: the observed scene is no state of the domain";
        finished = true;
      } else if (report.replans >= config_.max_replans) {
        report.end = "failed: " + std::to_string(report.replans) + " replans used";
        finished = true;
      } else {
        ++report.replans;
        atoms = std::move(observed);
      }
    }
    if (!failed && !finished) {
      report.solved = execution::TaskPlanner::goal_holds(pr.task, atoms);
      report.end = report.solved ? "goal reached" : "plan executed, goal not observed";
      finished = true;
    }
  }
  robot.wait(world, 0.6);  // a push late in the last action gets its displacement measured
  report.events = schedule.fired();
  robot.setObserver({});
  report.acs_total = database_->size();
  report.new_acs = report.acs_total - acs_before;
  report.sim_seconds = world.time() - sim_start;
  report.wall_seconds = secondsSince(wall_start);
  return report;
}

}  // namespace octamp::sim
