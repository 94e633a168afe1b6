#pragma once
// The simulated teacher of kinesthetic teaching: a person who sees the scene, is told the
// action to perform and the actions around it (a_{t-1}, a_t, a_{t+1}), and guides the arm
// through it. It chooses its motion from what it sees (which corridors are free, where the
// objects stand) and from the intention that a_{t+1} gives the action (paper Table II:
// pick2place, pick2pour, pick2turn ...). It never learns how the learner keys its memory,
// what is stored, or how a reused motion fared: demonstrate() is its only entrance.
// It is the only part of octamp that moves the arm with hand-written motions.

#include <cstdint>
#include <random>
#include <string>

#include "core/schema/symbolic_action.hpp"
#include "sim/control/robot.hpp"
#include "sim/scenario/task_scene.hpp"

namespace octamp::sim {

/// "Demonstrate a_t in this context": the grounded plan actions around the step.
struct TeachingRequest {
  schema::SymbolicAction previous;  ///< empty at the start of a plan
  schema::SymbolicAction now;
  schema::SymbolicAction next;      ///< empty at the end of a plan
};

/// Whether the teacher got through the action; `failure` names the phase and what went wrong.
struct TeacherOutcome {
  bool completed = false;
  std::string failure;
};

/// The teacher's habits. Heights are world z of the tool centre point, metres.
struct OracleConfig {
  double carry_height = 1.00;      ///< hand height while carrying: a held box clears a 3-box tower
  double free_height = 0.95;       ///< hand height after letting go
  /// Height above the target's origin where the last straight descent starts: inside the 0.2 m
  /// surveillance sphere (with its 1 cm hysteresis and the noise), so the descent is one segment.
  double approach_height = 0.17;
  double position_noise = 0.003;   ///< m, uniform, per waypoint: no two demonstrations alike
  double height_noise = 0.008;     ///< m, uniform, on approach and carry heights
  double speed_noise = 0.15;       ///< fraction of the controller's speed limits, uniform
  double timeout = 8.0;            ///< s per guided motion
};

/// The teacher. Deterministic: the same seed and the same request on the same scene give the
/// same motion. Each demonstration draws its variation from (seed, request) alone, so what the
/// teacher does in one context never depends on how many demonstrations the learner asked for
/// before: AC and SA learners asking for the same action in the same scene see the same motion.
class TeachingOracle {
 public:
  TeachingOracle(const TaskScene& scene, std::uint64_t seed, OracleConfig config = {});

  /// Performs `request.now` with the robot in `world`. The scene moves on as the teacher acts.
  /// @throws std::invalid_argument for an operator the teacher does not know.
  TeacherOutcome demonstrate(World& world, Robot& robot, const TeachingRequest& request);

 private:
  const TaskScene* scene_;
  OracleConfig config_;
  std::uint64_t seed_;
};

}  // namespace octamp::sim
