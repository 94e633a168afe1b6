#include "experiments/batch/sequence_sets.hpp"

namespace octamp::experiments {

SequenceSet sequence_set(std::uint64_t seed) {
  if (seed == kDevelopmentSeed) return SequenceSet::Development;
  if (seed == kHeldOutSeed) return SequenceSet::HeldOut;
  return SequenceSet::Neither;
}

std::string sequence_set_text(std::uint64_t seed, int runs) {
  const std::string named = "runs 0-" + std::to_string(kNamedRuns - 1);
  const std::string beyond = runs > kNamedRuns ? "; runs " + std::to_string(kNamedRuns) + "-" + std::to_string(runs - 1) +
                                                     " are in neither named set"
                                               : std::string();
  switch (sequence_set(seed)) {
    case SequenceSet::Development:
      return "sequences: development (seed " + std::to_string(kDevelopmentSeed) + ", " + named +
             "): octamp's defaults were tuned on them, so these figures are optimistic; the held-out ones are --seed " +
             std::to_string(kHeldOutSeed) + beyond;
    case SequenceSet::HeldOut:
      return "sequences: held-out (seed " + std::to_string(kHeldOutSeed) + ", " + named +
             "): never looked at while a change is made, the figures to quote" + beyond;
    case SequenceSet::Neither:
      break;
  }
  return "sequences: seed " + std::to_string(seed) + " is neither the development (--seed " +
         std::to_string(kDevelopmentSeed) + ") nor the held-out set (--seed " + std::to_string(kHeldOutSeed) + ")";
}

}  // namespace octamp::experiments
