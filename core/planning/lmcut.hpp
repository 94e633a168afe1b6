#pragma once
// LM-cut (heuristics.hpp says what it computes; lmcut.cpp how it charges conditional effects),
// for make_heuristic. Internal to the heuristics.

#include <memory>

#include "core/planning/ground_task.hpp"
#include "core/planning/heuristics.hpp"

namespace octamp::planning::detail {

/// LM-cut charging conditional effects as `charging`, with the default cap on the operator
/// copies context splitting adds (make_lmcut in heuristics_testing.hpp takes the cap).
[[nodiscard]] std::unique_ptr<Heuristic> make_lmcut(const GroundTask& task, LmCutConditionalEffects charging);

}  // namespace octamp::planning::detail
