#pragma once
// Seeds read strictly: CLI11 converts "-5" to 2^64 - 5 for an unsigned option, so seeds are
// taken as text and parsed here; a sign, a fraction or an overflow is a usage error.

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

#include "core/installation/exit_code.hpp"

namespace octamp::app {

/// The seed in `text`, or nullopt when it is not a plain decimal in [0, 2^64).
[[nodiscard]] inline std::optional<std::uint64_t> parse_seed(const std::string& text) {
  std::uint64_t v = 0;
  if (text.empty() || text.front() < '0' || text.front() > '9') return std::nullopt;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

/// The seed in `text`. @throws UsageError naming `command` and `option` when it is none.
[[nodiscard]] inline std::uint64_t seed_option(const std::string& text, const std::string& command,
                                               const std::string& option = "--seed") {
  const auto seed = parse_seed(text);
  if (!seed)
    throw UsageError("octamp " + command + ": " + option + " takes a non-negative integer below 2^64, got '" + text + "'");
  return *seed;
}

}  // namespace octamp::app
