#pragma once
// Interns packed states: each distinct state is stored once, contiguously, and named by a
// dense id. Open addressing keeps lookups cache-friendly and allocation-free in steady state.

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace octamp::planning {

/// Distinct-state store with dense ids.
class StateRegistry {
 public:
  explicit StateRegistry(int words) : words_(words), slots_(1024, -1) {}

  /// Returns (id, inserted) for `s`.
  std::pair<int, bool> insert(const std::uint64_t* s) {
    if (2 * (size() + 1) > slots_.size()) grow();
    std::size_t i = hash(s) & (slots_.size() - 1);
    while (slots_[i] >= 0) {
      if (std::memcmp(get(slots_[i]), s, bytes()) == 0) return {slots_[i], false};
      i = (i + 1) & (slots_.size() - 1);
    }
    const int id = static_cast<int>(size());
    data_.insert(data_.end(), s, s + words_);
    slots_[i] = id;
    return {id, true};
  }

  [[nodiscard]] const std::uint64_t* get(int id) const { return data_.data() + static_cast<std::size_t>(id) * words_; }
  [[nodiscard]] std::size_t size() const { return data_.size() / static_cast<std::size_t>(words_); }
  /// Bytes held: the stored states and the hash slots (capacity, not just what is used).
  [[nodiscard]] std::size_t memory_bytes() const {
    return data_.capacity() * sizeof(std::uint64_t) + slots_.capacity() * sizeof(int);
  }

 private:
  [[nodiscard]] std::size_t bytes() const { return static_cast<std::size_t>(words_) * sizeof(std::uint64_t); }
  [[nodiscard]] std::uint64_t hash(const std::uint64_t* s) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (int w = 0; w < words_; ++w) {
      h ^= s[w] + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
      h *= 0xBF58476D1CE4E5B9ULL;
    }
    return h ^ (h >> 31);
  }
  void grow() {
    std::vector<int> next(slots_.size() * 2, -1);
    for (int id = 0; id < static_cast<int>(size()); ++id) {
      std::size_t i = hash(get(id)) & (next.size() - 1);
      while (next[i] >= 0) i = (i + 1) & (next.size() - 1);
      next[i] = id;
    }
    slots_ = std::move(next);
  }

  int words_;
  std::vector<std::uint64_t> data_;
  std::vector<int> slots_;
};

}  // namespace octamp::planning
