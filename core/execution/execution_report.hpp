#pragma once
// What one problem's execution produced: per executed action the key, whether it was
// demonstrated, its outcome with the physical cause of a failure, and the grounding timings;
// per problem the totals the experiments aggregate. Plain values, printable as JSON.

#include <cstdint>
#include <string>
#include <vector>

namespace octamp::execution {

/// Grounding an action context inside the loop (paper Sec. IV: 5.7 / 10 / 10.6 ms).
struct GroundingTimings {
  double query_ms = 0.0;       ///< schema database lookup
  double traversal_ms = 0.0;   ///< schema ticks (emphasis, preemption, traversal), summed
  double trajectory_ms = 0.0;  ///< primitive rollouts mapped to the base frame, summed
};

/// One executed plan step.
struct ActionRecord {
  int step = 0;               ///< position in the plan being executed (0-based)
  int plan = 0;               ///< 0 for the first plan, k after the k-th replan
  std::string action;         ///< grounded, "pick-top whiteb blueb"
  std::string key;            ///< the lookup key, ActionContextKey::str()
  bool demonstrated = false;  ///< the teacher performed it (a miss); otherwise a stored schema ran
  bool ok = false;
  std::string cause;          ///< empty when ok: what the physics and the predicates showed
  GroundingTimings timings;
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
};

/// One call of the planner inside a problem (the first plan or a replan): for Fig. 7.
struct PlanRecord {
  int length = 0;            ///< actions in the plan found
  double milliseconds = 0.0; ///< planner wall time
  bool solved = false;       ///< false: no plan from the observed state
  int avoided = 0;           ///< refused actions the search left out
  bool refusals_ignored = false;  ///< no plan avoided them, so this one does not
};

/// A disturbance the scenario was given (`--perturb`, or drawn for a disturbed batch).
struct DisturbanceRecord {
  std::string spec;          ///< its text form, as `--perturb` takes it
  bool happened = false;     ///< its trigger came (a hand that never comes near: false)
  double moved_m = -1.0;     ///< horizontal displacement the physics realised (-1: none measured)
  friend bool operator==(const DisturbanceRecord&, const DisturbanceRecord&) = default;
};

/// One problem: realise, plan, execute (with replanning).
struct ProblemReport {
  std::string task;
  std::uint64_t seed = 0;
  std::string mode;                         ///< "ac" or "sa"
  std::vector<std::string> initial_state;   ///< atoms read off the settled scene
  bool solved = false;                      ///< the goal holds in the final observed state
  int plan_length = 0;                      ///< of the first plan
  int demonstrations = 0;
  int failures = 0;
  int replans = 0;
  int refusals = 0;                         ///< actions the teacher could not perform, newly stored as refused
  std::int64_t new_acs = 0;                 ///< action contexts stored during this problem
  std::int64_t acs_total = 0;               ///< in the database afterwards
  double plan_ms = 0.0;                     ///< planner time, all plans
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  std::string end;                          ///< why the problem ended, e.g. "goal reached"
  std::vector<std::string> events;          ///< scenario events that happened (pushes and their effect)
  std::vector<DisturbanceRecord> disturbances;  ///< one per disturbance given, in order
  std::vector<PlanRecord> plans;            ///< every planner call, in order
  std::vector<ActionRecord> actions;
};

/// Whether JSON carries wall-clock figures (they differ between identical runs).
enum class JsonTimings { Include, Omit };

/// The report as one JSON object (keys as documented for `octamp solve --json`).
[[nodiscard]] std::string to_json(const ProblemReport& report, JsonTimings timings = JsonTimings::Include);

}  // namespace octamp::execution
