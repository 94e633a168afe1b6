#pragma once
// The disturbance of a problem in a disturbed batch, drawn from the problem's seed alone: a
// person sliding one of the scene's objects along the table as the hand comes near it. The
// same seed draws the same object, direction and turn whatever the size asked for, so a sweep
// over sizes meets the same disturbances, scaled.

#include <cstdint>
#include <optional>

#include "core/scenario/scenario_spec.hpp"
#include "sim/execution/perturbation.hpp"

namespace octamp::sim {

/// What is done to the object drawn.
enum class DisturbanceKind {
  Slide,  ///< slid along the table by `size` (Perturbation::move)
  Knock,  ///< its top led by `size` and let go (Perturbation::at_the_top)
};

/// What a disturbed batch draws from (the `disturbance.*` settings).
struct DisturbanceConfig {
  DisturbanceKind kind = DisturbanceKind::Slide;
  double probability = 0.0;  ///< that a problem is disturbed (0: no problem is)
  double size = 0.05;        ///< m an object (or its top, knocked) is moved, in a direction drawn uniformly
  double turn = 0.0;         ///< deg: a slide's largest turn about the vertical, drawn in [-turn, turn]
  double near = 0.2;         ///< m: the disturbance happens when the hand first comes this near the object
  double duration = 0.5;     ///< s a slide takes (a knock takes 0.3 s)
  /// only while a stored motion plays (paper Fig. 9), not while the teacher demonstrates: the
  /// experiment measures how execution copes, and the scripted teacher does not watch the
  /// object while it moves, as a person would
  bool during_replay_only = true;
};

/// The disturbance of the problem of `seed`, or none (probability, or a size and turn of 0).
/// Displacements are drawn to 0.1 mm and turns to 0.1 degree, and the disturbance is parsed
/// from its text form (Perturbation::text): what a batch records is what ran, and
/// `octamp solve --perturb TEXT` runs it again.
[[nodiscard]] std::optional<Perturbation> draw_disturbance(const scenario::ScenarioSpec& spec, const DisturbanceConfig& config,
                                                           std::uint64_t seed);

}  // namespace octamp::sim
