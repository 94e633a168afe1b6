#pragma once
// The grounded task the search runs on: facts are dense indices, actions are index lists,
// states are bitsets. Immutable once built; search never sees names. Actions may have
// conditional effects; their conditions are evaluated in the state the action is applied to.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace octamp::planning {

/// Effects that happen only when `pre` holds and `pre_neg` is false in the state before the action.
struct ConditionalEffect {
  std::vector<int> pre;
  std::vector<int> pre_neg;
  std::vector<int> add;
  std::vector<int> del;
};

/// A grounded action (operator instance) over fact indices.
struct GroundAction {
  std::string name;               ///< operator name, lower-case
  std::vector<std::string> args;  ///< object names (the operator's parameters)
  std::vector<int> pre;           ///< facts that must be true
  std::vector<int> pre_neg;       ///< facts that must be false
  std::vector<int> add;           ///< unconditional effects
  std::vector<int> del;
  std::vector<ConditionalEffect> conditional;
  int cost = 1;
  /// compiled from a disjunctive goal (adds the goal fact); never part of a printed plan
  bool internal = false;

  /// "(name arg ...)": the plan-file form VAL and Fast Downward read.
  [[nodiscard]] std::string str() const;
};

/// A ground rule of a derived predicate: `head` is derived when the facts `pre` hold and
/// `pre_neg` do not. Rules of stratum k read derived facts of strata below k only negatively.
struct GroundAxiom {
  std::vector<int> pre;
  std::vector<int> pre_neg;
  int head = -1;
  int stratum = 0;
};

/// A grounded task. `unreachable_goal` is set when a positive goal atom can never become true
/// (the grounder proved the task unsolvable by relaxed reachability).
struct GroundTask {
  std::vector<std::string> facts;  ///< "(pred arg ...)" per fact index
  std::vector<GroundAction> actions;
  std::vector<GroundAxiom> axioms;  ///< sorted by stratum
  std::vector<int> derived;         ///< the facts axioms derive (no action changes them)
  std::vector<int> init;            ///< basic facts true initially (derived ones follow from them)
  std::vector<int> goal_pos;
  std::vector<int> goal_neg;
  bool unreachable_goal = false;

  [[nodiscard]] int num_facts() const { return static_cast<int>(facts.size()); }
  [[nodiscard]] int num_actions() const { return static_cast<int>(actions.size()); }
  /// Index of the fact named "(pred a b)", or -1.
  [[nodiscard]] int find_fact(const std::string& name) const;
  /// True when every action costs 1 (what Fast Downward prints as "unit cost").
  [[nodiscard]] bool is_unit_cost() const;
};

/// A state as a packed bitset over the task's facts; `words` 64-bit words per state.
class StateLayout {
 public:
  explicit StateLayout(int num_facts) : words_(std::max(1, (num_facts + 63) / 64)) {}
  [[nodiscard]] int words() const { return words_; }
  [[nodiscard]] static bool test(const std::uint64_t* s, int f) { return (s[f >> 6] >> (f & 63)) & 1U; }
  static void set(std::uint64_t* s, int f) { s[f >> 6] |= std::uint64_t{1} << (f & 63); }
  static void reset(std::uint64_t* s, int f) { s[f >> 6] &= ~(std::uint64_t{1} << (f & 63)); }

 private:
  int words_;
};

/// True when every precondition of `a` holds in packed state `s`.
[[nodiscard]] bool is_applicable(const GroundAction& a, const std::uint64_t* s);
/// True when the condition of `e` holds in `s`.
[[nodiscard]] bool triggers(const ConditionalEffect& e, const std::uint64_t* s);
/// Writes the successor of `before` under `a` to `after`, which must hold a copy of `before`:
/// conditions are read from `before`; all deletes happen, then all adds (PDDL semantics).
void apply(const GroundAction& a, const std::uint64_t* before, std::uint64_t* after);
/// Applies `a` to `s` in place, with the same semantics (the conditions that trigger are
/// decided before anything changes).
void apply(const GroundAction& a, std::uint64_t* s);
/// True when the goal holds in `s`.
[[nodiscard]] bool is_goal(const GroundTask& t, const std::uint64_t* s);

}  // namespace octamp::planning
