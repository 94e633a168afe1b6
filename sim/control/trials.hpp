#pragma once
// Scripted pick-and-place trials from jittered starts, judged from the final physical poses
// only: the measurement behind tests/sim/test_pick_place.cpp and experiments/sim_bench.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/control/robot.hpp"

namespace octamp::sim {

/// What a trial moves and where to.
struct TrialSpec {
  enum class Kind { BoxToPart, BoxOnBox, ContainerBySide, Pour };
  Kind kind = Kind::BoxToPart;
  std::string object;       // body moved
  std::string from_part;    // table part it starts on
  std::string to_part;      // table part it ends on (BoxToPart, ContainerBySide)
  std::string onto;         // box it is stacked on (BoxOnBox), cup poured into (Pour)
  [[nodiscard]] std::string label() const;
};

/// The standard trials: every box move part -> other part, a box onto another box, the bottle
/// by its side and a cup by its side; and pouring the bottle into a cup.
[[nodiscard]] std::vector<TrialSpec> standardTrials();

/// Result of one trial.
struct TrialOutcome {
  bool success = false;
  std::string failure;            // empty on success: what the script or the judge saw
  double placement_error = 0.0;   // m, horizontal distance of the object from its goal
  int beads_delivered = 0;        // Pour: water beads in the cup at the end
  double simulated_time = 0.0;    // s
};

/// Runs one trial in a fresh World of `model` (stacking scene for boxes, pouring scene for
/// containers) with start poses jittered by `seed`: object position +-2 cm and yaw +-0.4 rad on
/// its part, goal +-1.5 cm, arm start posture +-0.1 rad per joint.
/// `observer`, when given, sees every step (recording, rendering, debugging).
[[nodiscard]] TrialOutcome runTrial(const Model& model, const TrialSpec& spec, std::uint64_t seed,
                                    const std::function<void(const World&, const Robot&)>& observer = {});

}  // namespace octamp::sim
