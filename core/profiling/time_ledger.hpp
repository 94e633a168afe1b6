#pragma once
// Where a process's wall time goes: nested named scopes, each charged its own (exclusive) time.

#include <string>
#include <vector>

namespace octamp::profiling {

/// One scope's account: `path` names it inside its enclosing scopes ("play/mujoco step").
struct LedgerEntry {
  std::string path;
  double exclusive_seconds = 0.0;  ///< time in the scope minus the time in scopes nested in it
  double inclusive_seconds = 0.0;
  long count = 0;                  ///< times the scope was entered
};

/// The process's ledger. Off by default, and then a Scope costs one relaxed atomic load: the
/// scopes stay in the code, and a benchmark (bench_batch) switches the ledger on and prints it.
/// Scopes are per thread; the accounts of every thread are summed.
class TimeLedger {
 public:
  static void enable(bool on);
  [[nodiscard]] static bool enabled();
  /// The accounts so far, one per path, in path order.
  [[nodiscard]] static std::vector<LedgerEntry> entries();
  static void reset();
};

/// Charges the block it lives in to `name` (a string literal: scopes are told apart by
/// address), nested in the innermost Scope open on this thread. Not copyable or movable.
class Scope {
 public:
  explicit Scope(const char* name) noexcept;
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;
  ~Scope();

 private:
  bool open_ = false;
};

}  // namespace octamp::profiling
