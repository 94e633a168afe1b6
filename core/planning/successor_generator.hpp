#pragma once
// Finds the actions applicable in a state without scanning every action: each action is
// filed under one of its positive preconditions (its trigger), so only actions whose
// trigger is true are checked.

#include <cstdint>
#include <vector>

#include "core/planning/ground_task.hpp"

namespace octamp::planning {

/// Index from trigger fact to actions; built once per task.
class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundTask& task);

  /// Appends the indices of the actions applicable in `s` to `out` (cleared first).
  void applicable(const std::uint64_t* s, std::vector<int>& out) const;

 private:
  const GroundTask* task_;
  int words_;
  std::vector<std::vector<int>> by_trigger_;  ///< fact -> actions triggered by it
  std::vector<int> always_;                   ///< actions with no positive precondition
};

}  // namespace octamp::planning
