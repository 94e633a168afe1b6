#pragma once
// Turns a symbolic initial state into a physical one: places every object as the atoms say
// (stacks on parts, cups upright or upside down, a cup covering the bottle), jittered within
// the part and in yaw from a seed, fills the water, lets the scene settle with the arm held at
// its rest posture, and reads the state back.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/statespace/initial_states.hpp"
#include "sim/scenario/task_scene.hpp"
#include "sim/world/world.hpp"

namespace octamp::sim {

/// The outcome of realising one initial state.
struct RealisedState {
  std::vector<std::string> intended;  ///< the symbolic state asked for, sorted
  std::vector<std::string> observed;  ///< the state read off the settled physics, sorted
  double settled_time = 0.0;          ///< s of simulated time spent settling
  [[nodiscard]] bool matches() const { return intended == observed; }
};

/// One fixed perturbation instead of a seeded draw, as fractions of the scenario's jitter
/// ranges in [-1, 1]: (1, 1, 1) puts every object at +position_jitter in x and y and
/// +yaw_jitter_deg, a corner of the range. With `alternate`, every second object in placement
/// order gets the opposite sign, so a box on a box is turned by twice the yaw range relative to
/// the one below and shifted by the two offsets against each other.
struct FixedJitter {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  bool alternate = false;
};

/// Physical realisation of symbolic states in a TaskScene. Deterministic in the seed.
class ScenarioRealiser {
 public:
  explicit ScenarioRealiser(const TaskScene& scene) : scene_(&scene) {}

  /// Resets `world`, places the objects for `state` with jitter drawn from `seed`, settles and
  /// reads the state. @throws scenario::ScenarioError when the atoms do not describe a
  /// placement (an object with no support), or a FixedJitter outside [-1, 1];
  /// DivergenceError if the physics diverges.
  RealisedState realise(World& world, const statespace::SymbolicState& state, std::uint64_t seed) const;
  /// The same with every object perturbed by `jitter` (stacked boxes by half of it relative to
  /// the box below, as the seeded draw does).
  RealisedState realise(World& world, const statespace::SymbolicState& state, const FixedJitter& jitter) const;

 private:
  /// A perturbation within +-limit of the `object`-th placed object; `axis` 0, 1 for x, y and 2
  /// for yaw.
  using Perturbation = std::function<double(int object, int axis, double limit)>;
  RealisedState realise(World& world, const statespace::SymbolicState& state, const Perturbation& perturb) const;

  const TaskScene* scene_;
};

}  // namespace octamp::sim
