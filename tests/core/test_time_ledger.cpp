// The time ledger charges each scope its own time, nested scopes apart, and nothing when off.

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>
#include <thread>

#include "core/profiling/time_ledger.hpp"

namespace octamp::profiling {
namespace {

void busy(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
  }
}

std::map<std::string, LedgerEntry> byPath() {
  std::map<std::string, LedgerEntry> out;
  for (const auto& e : TimeLedger::entries()) out[e.path] = e;
  return out;
}

class TimeLedgerTest : public ::testing::Test {
 protected:
  void SetUp() override { TimeLedger::reset(); }
  void TearDown() override {
    TimeLedger::enable(false);
    TimeLedger::reset();
  }
};

TEST_F(TimeLedgerTest, NestedScopesAreChargedTheirOwnTime) {
  TimeLedger::enable(true);
  {
    const Scope outer("outer");
    busy(0.02);
    for (int i = 0; i < 3; ++i) {
      const Scope inner("inner");
      busy(0.01);
    }
  }
  const auto ledger = byPath();
  ASSERT_EQ(ledger.size(), 2U);
  const LedgerEntry& outer = ledger.at("outer");
  const LedgerEntry& inner = ledger.at("outer/inner");
  EXPECT_EQ(outer.count, 1);
  EXPECT_EQ(inner.count, 3);
  EXPECT_GE(inner.exclusive_seconds, 0.03);
  EXPECT_DOUBLE_EQ(inner.exclusive_seconds, inner.inclusive_seconds) << "nothing is nested in it";
  EXPECT_GE(outer.exclusive_seconds, 0.02);
  // charged with the inner scopes it would have 0.05 s or more
  EXPECT_LT(outer.exclusive_seconds, 0.045) << "the inner scopes' time is not the outer's own";
  EXPECT_NEAR(outer.inclusive_seconds, outer.exclusive_seconds + inner.inclusive_seconds, 1e-9);
}

TEST_F(TimeLedgerTest, OffItRecordsNothingAndTheSameNameElsewhereIsAnotherPath) {
  {
    const Scope quiet("quiet");
    busy(0.001);
  }
  EXPECT_TRUE(TimeLedger::entries().empty());
  TimeLedger::enable(true);
  {
    const Scope a("a");
    const Scope step("step");
  }
  {
    const Scope b("b");
    const Scope step("step");
  }
  { const Scope step("step"); }
  const auto ledger = byPath();
  EXPECT_EQ(ledger.count("a/step"), 1U);
  EXPECT_EQ(ledger.count("b/step"), 1U);
  EXPECT_EQ(ledger.count("step"), 1U);
}

TEST_F(TimeLedgerTest, ThreadsKeepTheirOwnNestingAndTheirTimesAreSummed) {
  TimeLedger::enable(true);
  const auto work = [] {
    const Scope job("job");
    busy(0.01);
  };
  std::thread t1(work), t2(work);
  t1.join();
  t2.join();
  const auto ledger = byPath();
  ASSERT_EQ(ledger.count("job"), 1U) << "a thread's scope is not nested in another thread's";
  EXPECT_EQ(ledger.at("job").count, 2);
  EXPECT_GE(ledger.at("job").exclusive_seconds, 0.02);
}

}  // namespace
}  // namespace octamp::profiling
