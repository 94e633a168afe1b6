#include "sim/execution/execution_loop.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <optional>

#include "core/profiling/time_ledger.hpp"
#include "core/predicates/predicate_reader.hpp"
#include "core/schema/knowledge_base.hpp"
#include "core/schema/schema_builder.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/execution/demonstration_recorder.hpp"
#include "sim/execution/physical_monitor.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/scenario/shape_classes.hpp"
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


// A flag raised for a scope, lowered however the scope ends.
class RaisedWhile {
 public:
  explicit RaisedWhile(bool& flag) : flag_(flag) { flag_ = true; }
  ~RaisedWhile() { flag_ = false; }
  RaisedWhile(const RaisedWhile&) = delete;
  RaisedWhile& operator=(const RaisedWhile&) = delete;

 private:
  bool& flag_;
};

// What one step of a plan came to, for the plan loop to go on, replan or stop.
enum class StepEnd { Done, Replan, Stop };

// One problem as solve() runs it: its world, robot and observers, the facts believed, and the
// report being written. Each step of a plan: look the context up, replay or demonstrate,
// observe the effects, learn from a demonstration that worked, record.
class Episode {
 public:
  Episode(const ExecutionLoop::Parts& parts, const std::vector<Perturbation>& pushes, const StepObserver& observer,
          const PhysicsObserver& physics_observer)
      : p_(parts), pushes_(pushes), observer_(observer), physics_observer_(physics_observer), world_(parts.scene.model()),
        robot_(parts.scene.model()), monitor_(parts.scene, robot_), player_(parts.scene, parts.config.player) {}

  execution::ProblemReport run(std::uint64_t seed, const std::vector<statespace::SymbolicState>& states) {
    const auto wall_start = Clock::now();
    report_.task = p_.scene.spec().task;
    report_.seed = seed;
    report_.mode = p_.config.keying ? p_.config.keying.name : execution::to_string(p_.config.mode);
    std::vector<int> push_bodies;
    for (const auto& push : pushes_) push_bodies.push_back(p_.scene.objectBody(push.object));  // unknown object: throws
    const RealisedState realised = [&] {
      const profiling::Scope scope("realise scene");
      return ScenarioRealiser(p_.scene).realise(world_, statespace::draw_state(states, seed), seed);
    }();
    report_.initial_state = realised.observed;
    atoms_ = realised.observed;
    double table_top = -std::numeric_limits<double>::infinity();
    for (const auto& part : p_.scene.spec().table_parts)
      table_top = std::max(table_top, world_.worldBoundingBox(p_.scene.partBody(part)).max().z());
    schedule_ = PerturbationSchedule(pushes_, push_bodies, world_.time(),
                                     p_.scene.spec().table_parts.empty() ? std::nullopt : std::optional<double>(table_top));
    robot_.setObserver([&](const World&) {
      monitor_.sample(world_);
      if (recorder_) recorder_->sample(world_);
      if (!pushes_.empty())
        schedule_.update(world_, robot_.arm().tcpPose(world_).position, replaying_,
                         [&] { return robot_.gripper().graspedBody(world_); });
      if (physics_observer_) physics_observer_(moment_);
    });
    const std::int64_t acs_before = p_.database.size();
    const double sim_start = world_.time();
    for (int plan_index = 0; runPlan(plan_index); ++plan_index) {
    }
    // a disturbance late in the last action, or during this wait, gets its displacement measured
    robot_.wait(world_, std::max(0.6, schedule_.secondsToMeasure(world_.time()) + 0.01));
    while (schedule_.secondsToMeasure(world_.time()) > 0.0) robot_.wait(world_, schedule_.secondsToMeasure(world_.time()) + 0.01);
    report_.events = schedule_.fired();
    for (std::size_t i = 0; i < pushes_.size(); ++i)
      report_.disturbances.push_back({pushes_[i].text, schedule_.hasFired(i), schedule_.displacements()[i]});
    robot_.setObserver({});
    report_.acs_total = p_.database.size();
    report_.new_acs = report_.acs_total - acs_before;
    report_.sim_seconds = world_.time() - sim_start;
    report_.wall_seconds = secondsSince(wall_start);
    return report_;
  }

 private:
  // Plans from the facts believed and executes the plan; whether to plan again.
  bool runPlan(int plan_index) {
    const execution::PlanResult pr = [&] {
      const profiling::Scope scope("plan");
      return p_.config.avoid_refused ? p_.planner.plan(atoms_, p_.database.refusals()) : p_.planner.plan(atoms_);
    }();
    report_.plan_ms += pr.milliseconds;
    report_.plans.push_back({static_cast<int>(pr.plan.size()), pr.milliseconds, pr.status == planning::SearchStatus::Solved,
                             pr.avoided, pr.refusals_ignored});
    if (plan_index == 0) report_.plan_length = static_cast<int>(pr.plan.size());
    if (pr.status != planning::SearchStatus::Solved) {
      report_.end = "no plan from the observed state (" + planning::to_string(pr.status) + ")";
      return false;
    }
    if (pr.plan.empty()) {
      report_.solved = execution::TaskPlanner::goal_holds(pr.task, atoms_);
      report_.end = "goal reached";
      return false;
    }
    for (std::size_t t = 0; t < pr.plan.size(); ++t) {
      const StepEnd end = runStep(pr, plan_index, t);
      if (end == StepEnd::Replan) return true;
      if (end == StepEnd::Stop) return false;
    }
    report_.solved = execution::TaskPlanner::goal_holds(pr.task, atoms_);
    report_.end = report_.solved ? "goal reached" : "plan executed, goal not observed";
    return false;
  }

  // The stored schema of the context, bound to this step's target, when it is to be played.
  // A stored turn-over learned holding the object the other way up is no motion for this grasp,
  // and a motion that failed here once, physically, is asked for again rather than trusted: the
  // learner asks for a demonstration, which replaces it if it succeeds. Without a teacher, what
  // is stored is all there is, and is played.
  std::optional<schema::Schema> motionToPlay(const std::optional<schemadb::StoredSchema>& stored, const std::string& target) const {
    if (!stored || !stored->schema.is_grounded()) return std::nullopt;
    std::optional<schema::Schema> bound = schema::bind_target(stored->schema, target);
    if (p_.teacher && !player_.suitsPresentGrasp(world_, robot_, *bound)) return std::nullopt;
    if (p_.teacher && p_.config.redemonstrate_failed && stored->failed_replays > 0) return std::nullopt;
    return bound;
  }

  // The teacher performs the action in its context while the robot records it.
  std::string demonstrate(const execution::StepKey& key, const std::string& target, execution::ActionRecord& rec,
                          std::optional<demonstration::DemonstrationRecord>& record) {
    if (!p_.teacher)
      throw MissingDemonstration(rec.key, rec.step, report_.actions.empty() || report_.actions.back().ok
                                                        ? std::string()
                                                        : report_.actions.back().action + ": " + report_.actions.back().cause);
    rec.demonstrated = true;
    moment_.demonstrated = true;
    ++report_.demonstrations;
    recorder_ = std::make_unique<DemonstrationRecorder>(p_.scene, robot_, target, "oracle");
    const TeacherOutcome taught = p_.teacher->demonstrate(world_, robot_, {key.observed.pre, key.observed.now, key.observed.post});
    record = recorder_->finish();
    recorder_.reset();
    return taught.completed ? std::string() : "teacher: " + taught.failure;
  }

  // Replays `bound` or, when there is none (or the player declines it), has the teacher
  // demonstrate; then lets the scene settle. The failure's text, "" when it went through.
  // `key` and `was_stored` change when a refining keying splits the key on a struck rehearsal.
  std::string perform(std::optional<schema::Schema>& bound, execution::StepKey& key, bool& was_stored, const std::string& target,
                      double query_ms, execution::ActionRecord& rec, std::optional<demonstration::DemonstrationRecord>& record) {
    std::string failure;
    // A stored motion and the teacher alike begin from the arm's rest posture: the arm's
    // redundancy (the elbow, the wrist's two branches) follows the path it came by, so a stored
    // motion begun from where earlier replays left the arm can take another branch than its
    // demonstration. Done before the teacher's recording begins, so no demonstration holds it;
    // its steps belong to the action they prepare.
    moment_.demonstrated = !bound;
    {
      const profiling::Scope scope("return to rest");
      robot_.returnToRestPosture(world_, p_.config.return_to_rest);
    }
    if (bound) {
      const profiling::Scope scope("play");
      const PlayOutcome played = [&] {
        const RaisedWhile replaying(replaying_);
        return player_.play(world_, robot_, *bound, p_.teacher != nullptr && p_.config.ask_when_struck);
      }();
      rec.timings = played.timings;
      if (played.declined) {
        bound.reset();
        // its rehearsal struck here: a refining keying splits the key rather than replace the motion
        if (key.refined && key.lookup != *key.refined) {
          (void)p_.database.count_failed_replay(key.lookup);
          key.lookup = *key.refined;
          rec.key = key.lookup.str();
          was_stored = p_.database.find(key.lookup).has_value();
        }
      } else if (!played.completed) {
        failure = played.failure;
      }
    }
    if (!bound) {
      const profiling::Scope scope("demonstrate");
      failure = demonstrate(key, target, rec, record);
    }
    rec.timings.query_ms = query_ms;
    const profiling::Scope scope("settle");
    robot_.wait(world_, p_.config.settle_time);
    return failure;
  }

  // Learns the schema of a demonstration whose effects were observed.
  void learn(const execution::PlanResult& pr, std::size_t t, const execution::StepKey& key, const std::string& target,
             bool was_stored, const demonstration::DemonstrationRecord& record) {
    std::vector<schema::Condition> post;
    for (const auto& a : execution::TaskPlanner::adds(pr.task, pr.plan[t], atoms_)) post.push_back(conditionOf(a));
    const schema::Schema abstract = schema::make_abstract_schema(schema::schema_label(key.lookup), target, post);
    const schema::Schema learned = schema::learn_from_demonstration(abstract, record, p_.segmenter, p_.config.grounding);
    if (was_stored) p_.database.replace(key.lookup, learned, schemadb::provenance_of(record));
    else p_.database.insert(key.lookup, key.observed, learned, schemadb::provenance_of(record));
  }

  // A failed step: its physical cause, and what the database keeps of it. The teacher sees the
  // scene and still could not do it: evidence that the action is out of this cell's reach from
  // here, which no symbol says. A stored motion that fails is not: another demonstration may do
  // better, and that is what AC and SA are compared on.
  void recordFailure(const execution::PlanResult& pr, std::size_t t, const execution::StepKey& key, const std::string& failure,
                     bool diverged, bool replayed, execution::ActionRecord& rec) {
    const std::string physical = diverged ? "" : monitor_.explain(world_);
    rec.cause = physical.empty() ? failure : physical + " (" + failure + ")";
    ++report_.failures;
    if (rec.demonstrated && !diverged && p_.config.avoid_refused && p_.database.refuse({atoms_, pr.plan[t], rec.cause, {}}))
      ++report_.refusals;
    if (replayed && !diverged) (void)p_.database.count_failed_replay(key.lookup);
  }

  StepEnd runStep(const execution::PlanResult& pr, int plan_index, std::size_t t) {
    const auto action_wall = Clock::now();
    const double action_sim = world_.time();
    execution::StepKey key = p_.keyer.key_at(pr.plan, t, atoms_);
    const std::string target = p_.keyer.target_object(pr.plan[t]);
    execution::ActionRecord rec;
    rec.step = static_cast<int>(t);
    rec.plan = plan_index;
    rec.action = pr.plan[t].str();
    rec.key = key.lookup.str();
    monitor_.begin(world_, target, pr.plan[t].args);
    schedule_.actionStarted();
    moment_action_ = rec.action;
    moment_.plan = plan_index;
    moment_.step = rec.step;
    moment_.action = moment_action_;
    moment_.demonstrated = false;

    const auto query_start = Clock::now();
    std::optional<profiling::Scope> query_scope(std::in_place, "query");
    std::optional<schemadb::StoredSchema> stored = p_.database.find(key.lookup);
    // a refining keying: where the coarse key's motion failed (or its rehearsal struck) the step
    // takes the finer key; without a teacher a missing finer motion falls back on the coarse one
    if (key.refined && stored && stored->failed_replays > 0) {
      std::optional<schemadb::StoredSchema> finer = p_.database.find(*key.refined);
      if (finer || p_.teacher) {
        key.lookup = *key.refined;
        rec.key = key.lookup.str();
        stored = std::move(finer);
      }
    }
    std::optional<schema::Schema> bound = motionToPlay(stored, target);
    query_scope.reset();
    const double query_ms = std::chrono::duration<double, std::milli>(Clock::now() - query_start).count();

    std::string failure;
    bool diverged = false;
    bool was_stored = stored.has_value();
    std::optional<demonstration::DemonstrationRecord> record;
    try {
      failure = perform(bound, key, was_stored, target, query_ms, rec, record);
    } catch (const DivergenceError& e) {
      recorder_.reset();
      failure = std::string("the simulation diverged: ") + e.what();
      diverged = true;
    }

    // the effects read off the settled scene against the operator's
    std::vector<std::string> observed;
    bool readable = !diverged;
    std::optional<profiling::Scope> read_scope(std::in_place, "read facts");
    if (readable) {
      try {
        observed = p_.scene.readFacts(world_);
      } catch (const predicates::PredicateError& e) {
        readable = false;
        if (failure.empty()) failure = std::string("the scene is no state of the domain: ") + e.what();
      }
    }
    if (readable) {
      const std::vector<std::string> expected = execution::TaskPlanner::predict(pr.task, pr.plan[t], atoms_);
      if (failure.empty() && observed != expected) failure = factDifference(expected, observed);
    }
    read_scope.reset();
    // only a demonstration whose effects were observed is learned
    if (failure.empty() && record) {
      const profiling::Scope scope("learn");
      learn(pr, t, key, target, was_stored, *record);
    }
    rec.ok = failure.empty();
    if (!rec.ok) recordFailure(pr, t, key, failure, diverged, bound.has_value(), rec);
    rec.sim_seconds = world_.time() - action_sim;
    rec.wall_seconds = secondsSince(action_wall);
    report_.actions.push_back(rec);
    if (observer_ && !diverged) observer_(world_, rec);

    if (rec.ok) {
      atoms_ = std::move(observed);
      return StepEnd::Done;
    }
    if (!readable) {
      report_.end = diverged ? "simulation diverged" : "failed: the observed scene is no state of the domain";
      return StepEnd::Stop;
    }
    if (report_.replans >= p_.config.max_replans) {
      report_.end = "failed: " + std::to_string(report_.replans) + " replans used";
      return StepEnd::Stop;
    }
    ++report_.replans;
    atoms_ = std::move(observed);
    return StepEnd::Replan;
  }

  const ExecutionLoop::Parts& p_;
  const std::vector<Perturbation>& pushes_;
  const StepObserver& observer_;
  const PhysicsObserver& physics_observer_;
  World world_;
  Robot robot_;
  PhysicalMonitor monitor_;
  const SchemaPlayer player_;
  std::unique_ptr<DemonstrationRecorder> recorder_;
  PerturbationSchedule schedule_;
  bool replaying_ = false;  // a stored motion is playing ("replay," triggers count only then)
  std::string moment_action_;  // owned here; the moment views it
  PhysicsMoment moment_{.world = world_, .robot = robot_, .plan = 0, .step = -1, .action = {}, .demonstrated = false};
  std::vector<std::string> atoms_;  // the facts believed: the last ones observed
  execution::ProblemReport report_;
};

}  // namespace

ExecutionLoop::ExecutionLoop(const TaskScene& scene, schemadb::SchemaDatabase& database, TeachingOracle* teacher,
                             LoopConfig config)
    : scene_(&scene), database_(&database), teacher_(teacher), config_(std::move(config)),
      keyer_(scene.spec(), config_.mode, config_.keying, shapeClasses(scene)), planner_(scene.spec()), segmenter_(config_.segmenter) {}

execution::ProblemReport ExecutionLoop::solve(std::uint64_t seed, const std::vector<Perturbation>& pushes,
                                              const StepObserver& observer, const PhysicsObserver& physics_observer) {
  const Parts parts{*scene_, *database_, teacher_, config_, keyer_, planner_, segmenter_};
  return Episode(parts, pushes, observer, physics_observer).run(seed, scene_->spec().initial_states);
}

}  // namespace octamp::sim


