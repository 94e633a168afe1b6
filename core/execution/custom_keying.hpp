#pragma once
// A keying other than the built-in two (ac, sa): a function from a plan step to its lookup key.
// Apart from its own header so that the planner-only command line can carry one without the
// scenario's headers.

#include <cstddef>
#include <functional>
#include <span>
#include <string>

#include "core/schema/symbolic_action.hpp"

namespace octamp::execution {

/// What a keying of one's own is asked: step t of a plan, the scenario's object abstraction
/// (stacking keys ignore box colours) and the scene's shape classes (objects and table parts
/// of the same shape and size share one name) for it to apply or not.
struct KeyRequest {
  std::span<const schema::SymbolicAction> plan;
  std::size_t t = 0;
  const schema::ObjectAbstraction* abstraction = nullptr;
  const schema::ObjectAbstraction* classes = nullptr;  ///< null where no scene is at hand
  /// The facts believed when step t begins ("(on tablel bottle)"): what the scene showed after
  /// the step before; empty where only the plan is known.
  std::span<const std::string> facts;
  /// The scenario's table parts, for keyings that look at what stands on them.
  std::span<const std::string> table_parts;
};

/// A keying other than ac and sa (the Python module's hook): its name is the batch's mode, its
/// function the lookup key of a step. Every other part of the loop is the built-in modes'.
struct CustomKeying {
  std::string name;
  std::function<schema::ActionContextKey(const KeyRequest&)> key;
  /// For a refining keying: the finer key a step takes once the motion stored under `key` has
  /// failed or its rehearsal struck (the split the physics showed); empty for the others.
  std::function<schema::ActionContextKey(const KeyRequest&)> refined;
  [[nodiscard]] explicit operator bool() const { return static_cast<bool>(key); }
};

}  // namespace octamp::execution
