#include "sim/execution/disturbance_draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/statespace/seed_mixing.hpp"

namespace octamp::sim {

namespace {
// the draw's own stream: the scene's realisation and the teacher draw from the seed too
constexpr std::uint64_t kDisturbanceStream = 0xd15a7b5ec0ffee11ULL;

std::string decimals(double v, int places) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", places, v);
  return buf;
}
}  // namespace

std::optional<Perturbation> draw_disturbance(const scenario::ScenarioSpec& spec, const DisturbanceConfig& config,
                                             std::uint64_t seed) {
  if (spec.objects.empty()) return std::nullopt;
  std::mt19937_64 rng(statespace::splitmix64(seed ^ kDisturbanceStream));
  // every number is drawn whatever the outcome, so the probability changes which problems are
  // disturbed and nothing else
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double chance = unit(rng);
  const auto object = static_cast<std::size_t>(unit(rng) * static_cast<double>(spec.objects.size()));
  const double direction = 2.0 * std::numbers::pi * unit(rng);
  const double turn = config.turn * (2.0 * unit(rng) - 1.0);
  if (chance >= config.probability || (config.size <= 0.0 && (config.turn <= 0.0 || config.kind == DisturbanceKind::Knock)))
    return std::nullopt;
  const bool knock = config.kind == DisturbanceKind::Knock;
  std::string text = spec.objects[std::min(object, spec.objects.size() - 1)].name + (knock ? ":knock=" : ":move=") +
                     decimals(config.size * std::cos(direction), 4) + "," + decimals(config.size * std::sin(direction), 4);
  if (!knock && config.turn > 0.0) text += "," + decimals(turn, 1);
  text += ":" + decimals(knock ? 0.3 : config.duration, 3) + "@" + (config.during_replay_only ? "replay," : "") +
          "near=" + decimals(config.near, 4);
  return parse_perturbation(text);
}

}  // namespace octamp::sim
