#pragma once
// The two named sets of problem sequences every headline figure is reported on. A batch seed
// with its runs 0, 1, ... draws a fixed list of problems; the development sequences are the
// ones octamp's defaults (teacher, loop, player) were tuned on, so their figures are
// optimistic; the held-out sequences are never looked at while a change is being made, only
// after, to judge it.

#include <cstdint>
#include <string>

namespace octamp::experiments {

inline constexpr std::uint64_t kDevelopmentSeed = 1;
inline constexpr std::uint64_t kHeldOutSeed = 2027;
inline constexpr int kNamedRuns = 6;  ///< runs 0-5 of each seed

/// Which named set a batch's sequences belong to.
enum class SequenceSet { Development, HeldOut, Neither };

[[nodiscard]] SequenceSet sequence_set(std::uint64_t seed);

/// One line saying which set `runs` sequences of batch seed `seed` are (and, beyond the named
/// runs, that the rest are in neither), for the commands to print before their figures.
[[nodiscard]] std::string sequence_set_text(std::uint64_t seed, int runs);

}  // namespace octamp::experiments
