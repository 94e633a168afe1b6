#include "core/profiling/time_ledger.hpp"

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>

namespace octamp::profiling {

namespace {

using Clock = std::chrono::steady_clock;

struct Account {
  double exclusive = 0.0, inclusive = 0.0;
  long count = 0;
};

struct Frame {
  const char* name;
  Clock::time_point start;
  double nested = 0.0;  // seconds spent in scopes inside this one
};

std::atomic<bool> on{false};
std::mutex accounts_mutex;
std::map<std::vector<const char*>, Account>& accounts() {
  static std::map<std::vector<const char*>, Account> all;
  return all;
}
thread_local std::vector<Frame> open_frames;

}  // namespace

void TimeLedger::enable(bool enable) { on.store(enable, std::memory_order_relaxed); }
bool TimeLedger::enabled() { return on.load(std::memory_order_relaxed); }

std::vector<LedgerEntry> TimeLedger::entries() {
  const std::lock_guard lock(accounts_mutex);
  // one literal may have several addresses (one per translation unit): merged by text
  std::map<std::string, LedgerEntry> merged;
  for (const auto& [path, a] : accounts()) {
    std::string text;
    for (const char* name : path) text += (text.empty() ? "" : "/") + std::string(name);
    LedgerEntry& e = merged[text];
    e.path = text;
    e.exclusive_seconds += a.exclusive;
    e.inclusive_seconds += a.inclusive;
    e.count += a.count;
  }
  std::vector<LedgerEntry> out;
  for (auto& [text, e] : merged) out.push_back(std::move(e));
  return out;
}

void TimeLedger::reset() {
  const std::lock_guard lock(accounts_mutex);
  accounts().clear();
}

Scope::Scope(const char* name) noexcept {
  if (!on.load(std::memory_order_relaxed)) return;
  open_frames.push_back({name, Clock::now(), 0.0});
  open_ = true;
}

Scope::~Scope() {
  if (!open_) return;
  const Frame frame = open_frames.back();
  const double inclusive = std::chrono::duration<double>(Clock::now() - frame.start).count();
  std::vector<const char*> path;
  path.reserve(open_frames.size());
  for (const Frame& f : open_frames) path.push_back(f.name);
  open_frames.pop_back();
  if (!open_frames.empty()) open_frames.back().nested += inclusive;
  const std::lock_guard lock(accounts_mutex);
  Account& a = accounts()[path];
  a.exclusive += inclusive - frame.nested;
  a.inclusive += inclusive;
  ++a.count;
}

}  // namespace octamp::profiling
