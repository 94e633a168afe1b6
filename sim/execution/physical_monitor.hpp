#pragma once
// Watches the physics while an action runs and, when the predicates or the controller say the
// action failed, names what happened: which object the robot struck, with which of its links and
// how hard, what the held object struck, an object knocked over or off the table, water outside
// every container. It never decides that an
// action failed; it only explains a failure the predicates or the controller reported.

#include <string>
#include <vector>

#include "sim/control/robot.hpp"
#include "sim/scenario/task_scene.hpp"

namespace octamp::sim {

/// Per-action record of the robot's contacts with the scene objects.
class PhysicalMonitor {
 public:
  PhysicalMonitor(const TaskScene& scene, const Robot& robot);

  /// Starts a new action: forgets the previous peaks. `target` is the object the action works
  /// on (its contacts with the fingers are the grasp, not a strike); `participants` are the
  /// action's other arguments (a held cup touching the cup it is stacked on, or the bottle the
  /// cup it pours into, is the action itself).
  void begin(const World& world, const std::string& target, const std::vector<std::string>& participants = {});
  /// Takes the contacts of the current step; call after every physics step.
  void sample(const World& world);
  /// What the physics shows went wrong, "" when nothing notable happened.
  [[nodiscard]] std::string explain(const World& world) const;

 private:
  [[nodiscard]] std::string nameOf(int body) const;  // a scene object's name, else the body's

  const TaskScene* scene_;
  const Robot* robot_;
  std::vector<int> object_body_;     // per scenario object
  std::vector<double> peak_force_;   // per scenario object: robot contact force, N
  std::vector<int> peak_link_;       // per scenario object: the robot body that gave the peak
  std::vector<double> held_force_;   // per scenario object: force from the held object, N
  std::vector<int> held_by_;         // per scenario object: the held body that gave that peak
  std::vector<bool> participant_;    // per scenario object: named in the action
  std::vector<double> start_tilt_;   // per scenario object, rad
  std::string target_;
  int spilled_at_start_ = 0;
};

}  // namespace octamp::sim
