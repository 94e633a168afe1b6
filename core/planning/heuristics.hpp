#pragma once
// Delete-relaxation heuristics. All ignore delete effects, which only relaxes the task, so
// "infinite" (relaxed goal unreachable) is a proof of a dead end. A basic fact some condition
// or the goal wants false has a complement fact in the relaxation, true where the fact is
// false and added by the actions that delete it (as finite-domain variables keep both values).
// All use the actions' costs (zero-cost actions included). A conditional effect is a relaxed
// operator of its own with the action's precondition and the effect's condition; an axiom is
// a zero-cost relaxed operator from its positive body facts to its head.
//   blind  — 0 for goal states, else the cheapest action's cost; admissible.
//   h^max  — cost of the most expensive goal atom in the relaxation; admissible, consistent.
//   LM-cut — sum of disjunctive action landmarks (Helmert & Domshlak 2009); admissible,
//            dominates h^max; fewer expansions, dearer evaluations. With conditional effects
//            a cut is charged once per action by default, the sum max'ed with h^max; cuts
//            charged per context (Röger, Pommerening & Helmert 2014: only the part of an
//            action applied where one of its cut effects fires pays) and the larger of both
//            are there on request (see LmCutConditionalEffects).
//   h^FF   — cost of a relaxed plan from h^add best supporters; inadmissible, for GBFS.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/ground_task.hpp"

namespace octamp::planning {

/// Heuristic families offered to the search. `Auto` is h^max for tasks of at most
/// kAutoLmCutFromActions ground actions and LM-cut above (see resolve_heuristic).
enum class HeuristicKind { Blind, HMax, LmCut, FF, Auto };

[[nodiscard]] std::string to_string(HeuristicKind k);
/// Parses "blind", "hmax", "lmcut", "ff", "auto". @throws std::invalid_argument otherwise.
[[nodiscard]] HeuristicKind heuristic_from_string(const std::string& s);

/// Where the automatic choice switches from h^max to LM-cut: h^max's cheaper evaluations win
/// on the paper's domains (30 and 82 ground actions), the two tie on blocks world with 6
/// blocks (84 actions), and LM-cut's fewer expansions win from 8 blocks (144 actions) on
/// (docs/planner.md has the timings).
inline constexpr int kAutoLmCutFromActions = 100;

/// `kind`, with Auto replaced by the heuristic it stands for on `task`.
[[nodiscard]] HeuristicKind resolve_heuristic(HeuristicKind kind, const GroundTask& task);

/// A state evaluator. Not thread-safe: it owns scratch buffers reused across calls.
class Heuristic {
 public:
  static constexpr int kInfinity = std::numeric_limits<int>::max();
  virtual ~Heuristic() = default;
  /// Estimated cost to the goal from packed state `s`, or kInfinity for a proven dead end.
  [[nodiscard]] virtual int compute(const std::uint64_t* s) = 0;
  [[nodiscard]] virtual bool admissible() const = 0;
};

/// How LM-cut charges a cut that holds effects of an action with conditional effects (each
/// effect is a relaxed operator of its own). All are admissible and give the values of plain
/// LM-cut on tasks without conditional effects.
enum class LmCutConditionalEffects {
  /// The action pays once and all its effects get cheaper, those outside the cut too; the
  /// sum can then fall below h^max, so the larger of the two is returned. The default: on the
  /// IPC tasks of docs/planner.md it expands as many states as BestOfBoth, for fewer
  /// instructions where pieces split. First, so that a value-initialised one is the default.
  PerAction,
  /// The larger of ContextSplitting and PerAction (one h^max exploration, two cut loops):
  /// neither dominates the other state by state.
  BestOfBoth,
  /// Context splitting (Röger, Pommerening & Helmert 2014): the action pays only where one
  /// of its cut effects fires; it is split, within the evaluation, into that context, which
  /// pays, and the rest, which keeps its cost. Dominates h^max by construction.
  ContextSplitting,
};

/// Makes the heuristic of `kind` for `task` (which must outlive it).
[[nodiscard]] std::unique_ptr<Heuristic> make_heuristic(
    HeuristicKind kind, const GroundTask& task,
    LmCutConditionalEffects lmcut = LmCutConditionalEffects::PerAction);

}  // namespace octamp::planning
