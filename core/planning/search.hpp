#pragma once
// Forward state-space search over a GroundTask: A* (cost-optimal with an admissible
// heuristic, zero-cost actions included), greedy best-first (satisficing) and breadth-first
// (optimal for unit costs, used as the reference in tests). Runs under node, time and memory
// limits and reports a typed outcome.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/planning/ground_task.hpp"
#include "core/planning/heuristics.hpp"

namespace octamp::planning {

/// Search algorithms.
enum class SearchAlgorithm { AStar, Gbfs, BreadthFirst };
[[nodiscard]] std::string to_string(SearchAlgorithm a);
/// Parses "astar", "gbfs", "bfs". @throws std::invalid_argument otherwise.
[[nodiscard]] SearchAlgorithm algorithm_from_string(const std::string& s);

/// Outcome of a search. Unsolvable means proved: the reachable space (pruned only by
/// dead-end-safe heuristic values) was exhausted, or the goal is relaxed-unreachable.
enum class SearchStatus { Solved, Unsolvable, LimitReached };
[[nodiscard]] std::string to_string(SearchStatus s);

/// Resource limits; the first one hit ends the search with LimitReached.
struct SearchLimits {
  std::uint64_t max_expansions = std::numeric_limits<std::uint64_t>::max();
  double max_seconds = std::numeric_limits<double>::infinity();
  /// bytes of the search's own tables (stored states, their hash slots, node records, open
  /// list); the ground task and the heuristic's fixed buffers are not counted
  std::uint64_t max_memory_bytes = std::numeric_limits<std::uint64_t>::max();
};

/// What to run. The default, A* with the automatic heuristic, is optimal: h^max on small
/// tasks such as the paper's, whose cheap evaluations win there, LM-cut on larger ones,
/// whose fewer expansions win there (HeuristicKind::Auto; docs/planner.md has the figures).
struct SearchConfig {
  SearchAlgorithm algorithm = SearchAlgorithm::AStar;
  HeuristicKind heuristic = HeuristicKind::Auto;
  SearchLimits limits;
  /// how LM-cut charges cuts on tasks with conditional effects (docs/planner.md)
  LmCutConditionalEffects lmcut = LmCutConditionalEffects::PerAction;
};

/// Counters of one search.
struct SearchStatistics {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::uint64_t evaluated = 0;
  std::uint64_t dead_ends = 0;
  int initial_h = 0;
};

/// Result of one search: the plan as action indices into the task.
struct SearchResult {
  SearchStatus status = SearchStatus::LimitReached;
  std::vector<int> plan;
  std::int64_t cost = 0;  ///< sum of the plan's action costs
  SearchStatistics stats;
  double seconds = 0.0;
  std::string limit_hit;  ///< "expansions", "time" or "memory" when LimitReached
  std::uint64_t peak_memory_bytes = 0;  ///< of the tables SearchLimits::max_memory_bytes counts
  HeuristicKind heuristic = HeuristicKind::Blind;  ///< the one used (Auto resolved); Blind for bfs
};

/// A transition the search leaves out: `action` (an index into the task's actions) applied in
/// any state where all of `facts` hold (a packed set of the task's facts, StateLayout's words;
/// a whole state forbids the action in that state alone). It carries what the symbols cannot
/// say, e.g. that an action failed physically with the table laid out so.
struct ForbiddenTransition {
  std::vector<std::uint64_t> facts;
  int action = -1;
};

/// Searches `task` from its initial state.
[[nodiscard]] SearchResult search(const GroundTask& task, const SearchConfig& config);
/// Searches `task` from its initial state without taking any of the `forbidden` transitions.
/// Unsolvable then means: no plan avoids them. @throws std::invalid_argument when a
/// transition's action index or fact set size does not fit the task.
[[nodiscard]] SearchResult search(const GroundTask& task, const SearchConfig& config,
                                  const std::vector<ForbiddenTransition>& forbidden);

}  // namespace octamp::planning
