#pragma once
// A stored half turn of the hand about its own tool axis has no preferred way round: the held
// cup ends the same way up whichever way the wrist turns it. The last wrist joint (A7, ±170°)
// does not share that symmetry: replayed from A7 = -0.65 rad, the stored way round runs A7 into
// its limit a quarter turn short, while the other way round reaches the same end pose with A7
// at 2.47 rad.

#include "core/motion/trajectory.hpp"

namespace octamp::motion {

/// The roll about the tool axis (the pose's own z) from a trajectory's first sample to its
/// last, rad, followed continuously along the samples (so a half turn reads ±π, a turn and a
/// quarter ±5π/2, never wrapped).
[[nodiscard]] double total_roll(const Trajectory& path);

/// The same trajectory with its roll about the tool axis going the other way round to the same
/// end orientation: each sample's roll θ(t) becomes θ(t) · (θ_end − 2π·sign θ_end) / θ_end,
/// every other part of its orientation (the swing of the tool axis) and every position kept.
/// A trajectory whose total roll is below `min_roll` in magnitude is returned unchanged (a
/// small roll the long way round would be a needless near-full turn).
[[nodiscard]] Trajectory roll_the_other_way(const Trajectory& path, double min_roll);

}  // namespace octamp::motion
