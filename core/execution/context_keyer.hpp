#pragma once
// Plan step -> action-context key (paper Sec. III-A): the context (a_{t-1}, a_t, a_{t+1}) of
// step t, or a_t alone for the single-action baseline, with the scenario's object abstraction
// applied (stacking keys ignore box colours). Both modes share everything but this choice.

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/execution/custom_keying.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/schema/symbolic_action.hpp"

namespace octamp::execution {

/// The two keys of one plan step: as observed in the plan, and as looked up in the database.
struct StepKey {
  schema::ActionContextKey observed;  ///< grounded actions, no abstraction
  schema::ActionContextKey lookup;    ///< abstracted (and SA-reduced) key the database is asked for
  /// A refining keying's finer key: taken instead of `lookup` once the motion stored under
  /// `lookup` failed or its rehearsal struck.
  std::optional<schema::ActionContextKey> refined;
};

/// Builds the keys of plan steps for one scenario and one keying mode.
class ContextKeyer {
 public:
  /// `custom`, when set, gives the lookup keys in place of `kind`; `shape_classes` maps objects
  /// and table parts to their shape class (ShapeClasses in sim), for the keyings that use it.
  ContextKeyer(const scenario::ScenarioSpec& spec, schema::KeyKind kind, CustomKeying custom = {},
               std::optional<std::map<std::string, std::string>> shape_classes = std::nullopt);

  /// Keys of step t; `facts` are those believed as it begins (for keyings that read the scene's
  /// facts). @throws std::out_of_range if t >= plan.size().
  [[nodiscard]] StepKey key_at(std::span<const schema::SymbolicAction> plan, std::size_t t,
                               std::span<const std::string> facts = {}) const;
  /// The object whose frame the motion of `action` is learned and replayed in.
  /// @throws std::invalid_argument if the action has no argument at the scenario's target index.
  [[nodiscard]] std::string target_object(const schema::SymbolicAction& action) const;

  [[nodiscard]] schema::KeyKind kind() const noexcept { return kind_; }

 private:
  schema::KeyKind kind_;
  CustomKeying custom_;
  schema::ObjectAbstraction abstraction_;
  std::optional<schema::ObjectAbstraction> classes_;
  scenario::ContextKeying keying_;
  std::vector<std::string> table_parts_;
};

/// "ac" or "sa". @throws std::invalid_argument otherwise.
[[nodiscard]] schema::KeyKind key_kind_from_string(const std::string& text);
[[nodiscard]] const char* to_string(schema::KeyKind kind);

}  // namespace octamp::execution
