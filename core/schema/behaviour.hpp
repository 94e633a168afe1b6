#pragma once
// Schemata (paper Sec. II-B): trees of behaviours B = (label, releasers, post-conditions,
// children, emphasis). Leaves are motion segments; each owns its primitive and the gripper
// command issued when it ends. Conditions are canonical knowledge-base terms such as
// "s1(bottle).done" or "holding(hand, bottle)"; an empty conjunction is TRUE.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/motion/gripper_command.hpp"
#include "core/motion/primitive.hpp"
#include "core/schema/held_grasp.hpp"

namespace octamp::schema {

/// A condition in canonical knowledge-base syntax (see knowledge_base.hpp).
using Condition = std::string;

/// A set of conditions that currently hold. Sorted vector: small, cache-friendly, no hashing.
class ConditionSet {
 public:
  ConditionSet() = default;
  ConditionSet(std::initializer_list<Condition> items);

  void insert(const Condition& c);
  void erase(std::string_view c);
  [[nodiscard]] bool contains(std::string_view c) const;
  /// True when every element of `all` holds (so an empty conjunction, TRUE, always holds).
  [[nodiscard]] bool contains_all(const std::vector<Condition>& all) const;
  [[nodiscard]] std::size_t size() const { return items_.size(); }
  [[nodiscard]] const std::vector<Condition>& items() const { return items_; }

 private:
  std::vector<Condition> items_;
};

/// One node of a schema. Value type: a tree owns its children.
struct Behaviour {
  std::string label;                      ///< unique in its knowledge base
  std::string object;                     ///< Obj, the target object; may be empty
  std::vector<Condition> releasers;       ///< pre-conditions; empty = TRUE
  std::vector<Condition> post_conditions;
  std::vector<Behaviour> children;
  double emphasis = 0.0;                  ///< in [0, 1], updated while executing
  std::optional<motion::MotionPrimitive> primitive;  ///< leaves of a grounded schema only
  motion::GripperCommand gripper_at_end = motion::GripperCommand::None;

  [[nodiscard]] bool is_leaf() const { return children.empty(); }
  /// "label(object)", or "label" without an object: the node's name in the knowledge base.
  [[nodiscard]] std::string head() const { return object.empty() ? label : label + "(" + object + ")"; }
  /// The condition a segment sets when done: "label(object).done".
  [[nodiscard]] Condition done_condition() const { return head() + ".done"; }
};

/// Structure, conditions, gripper commands and primitives (compared by their exact text) equal;
/// emphasis, being run-time state, is ignored.
[[nodiscard]] bool same_schema_node(const Behaviour& a, const Behaviour& b);

/// A schema: the tree under `root`, whose label is the m of its action context.
struct Schema {
  Behaviour root;
  /// What the hand held when the demonstration began (none for a schema that starts empty-handed):
  /// a replay maps the motion through the grasp it has then (held_grasp.hpp).
  std::optional<HeldGrasp> held{};
  /// Yaw (rad, robot base frame) of the target's frame when the demonstration began. A target
  /// that looks the same turned by its symmetry has several frames; a replay takes the one
  /// nearest this, so the learned approach comes back within half a symmetry step of the
  /// demonstrated one (sim/scenario/target_frame.hpp). None (schemata stored before layout 5):
  /// the frame nearest the table's x axis, as the demonstration's was taken.
  std::optional<double> frame_yaw{};

  [[nodiscard]] const std::string& label() const { return root.label; }
  /// Leaves in depth-first order (the demonstrated order of segments).
  [[nodiscard]] std::vector<const Behaviour*> leaves() const;
  /// Grounded: it has leaves and every leaf owns a motion primitive (an abstract schema has none).
  [[nodiscard]] bool is_grounded() const;
  /// Node with `label`, or nullptr.
  [[nodiscard]] const Behaviour* find(std::string_view label) const;

  friend bool operator==(const Schema& a, const Schema& b) {
    return a.held == b.held && a.frame_yaw == b.frame_yaw && same_schema_node(a.root, b.root);
  }
};

/// The schema with every node's object set to `target`: a stored schema is learned on one
/// object and grounded on another (its Obj is a variable, paper Sec. II-B), e.g. the motion of
/// "place-top box box" learned onto whiteb and replayed onto blueb. Conditions keep their text:
/// the segments' ".done" conditions are renamed with their nodes, so the chain stays intact.
[[nodiscard]] Schema bind_target(const Schema& schema, const std::string& target);

}  // namespace octamp::schema
