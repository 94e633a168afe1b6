#pragma once
// The blocks-world series the planner tests and benchmarks scale with: n blocks in one tower
// b1 (bottom) .. bn, to be reversed. For the 4-operator domain in
// tests/core/data/blocksworld-domain.pddl; the optimal plan has 2n steps (n >= 2).

#include <string>

namespace octamp::statespace {

/// PDDL problem text "rev" of the reversed tower of `n` blocks.
[[nodiscard]] std::string reverse_tower_problem(int n);

}  // namespace octamp::statespace
