#pragma once
// The seed arithmetic octamp's reproducibility rests on, fixed by this code and not by the
// standard library (std::hash and the distributions differ between implementations): the same
// seed gives the same states, problems and demonstrations on every platform.

#include <cstdint>
#include <string_view>

namespace octamp::statespace {

/// splitmix64's finaliser: a well-mixed 64-bit value from any 64-bit value.
[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// The FNV-1a offset basis, where a hash of text starts.
inline constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;

/// FNV-1a of `text`, continuing from `hash`.
[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view text, std::uint64_t hash = kFnvOffsetBasis) {
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

}  // namespace octamp::statespace
