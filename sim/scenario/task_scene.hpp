#pragma once
// A task's scene as the planner sees it: the scenario, its compiled model, and the mapping
// from MuJoCo bodies to the names the predicates speak of (objects, table parts, hand), so
// that the object-centered state can be read off any World of the scene.

#include <string>
#include <vector>

#include "core/predicates/predicate_reader.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "sim/control/gripper.hpp"
#include "sim/scenario/object_geometry.hpp"
#include "sim/world/model.hpp"
#include "sim/world/water.hpp"
#include "sim/world/world.hpp"

namespace octamp::sim {

/// Scenario + compiled scene + body naming. Immutable once built; shared by every run.
class TaskScene {
 public:
  /// Compiles the scenario's scene and resolves its bodies.
  /// @throws scenario::ScenarioError naming the scenario file when a body is missing or the
  /// scene does not compile.
  explicit TaskScene(scenario::ScenarioSpec spec);

  TaskScene(const TaskScene&) = delete;
  TaskScene& operator=(const TaskScene&) = delete;

  [[nodiscard]] const scenario::ScenarioSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] const Model& model() const noexcept { return model_; }
  [[nodiscard]] const ArmLayout& arm() const noexcept { return layout_; }
  [[nodiscard]] const Water& water() const noexcept { return water_; }
  /// Body id of a scenario object (by PDDL name).
  [[nodiscard]] int objectBody(const std::string& name) const;
  /// An object's size from the model (by PDDL name).
  [[nodiscard]] const ObjectGeometry& geometry(const std::string& name) const;
  /// Body id of a table part (by name).
  [[nodiscard]] int partBody(const std::string& name) const;
  /// World height of a part's top surface and its x-y region.
  [[nodiscard]] const predicates::TablePartRegion& partRegion(const std::string& name) const;
  [[nodiscard]] double partTop(const std::string& name) const;

  /// Everything the predicate reader needs from the current state of `world`.
  [[nodiscard]] predicates::Observation observe(const World& world) const;
  /// The object-centered facts of `world`, sorted. @throws predicates::PredicateError.
  [[nodiscard]] std::vector<std::string> readFacts(const World& world) const;

 private:
  scenario::ScenarioSpec spec_;
  Model model_;
  ArmLayout layout_;
  Gripper gripper_;  // used for grasp detection only
  Water water_;
  std::vector<std::string> body_name_;  // per body: object / part name, "hand", or "" (ignored)
  std::vector<int> object_body_;        // in spec order
  std::vector<ObjectGeometry> object_geometry_;  // in spec order
  std::vector<int> part_body_;          // in spec order
  std::vector<predicates::TablePartRegion> part_region_;
  std::vector<double> part_top_;
};

}  // namespace octamp::sim
