// The symbolic generator enumerates every valid initial state exactly once and draws
// reproducibly from a seed.
#include <gtest/gtest.h>

#include <set>

#include "core/statespace/initial_states.hpp"

using namespace octamp::statespace;

TEST(InitialStates, CountsMatchTheCombinatorics) {
  EXPECT_EQ(enumerate_stacking_states().size(), 60U);  // 3! orders x C(5,2) ways to cut into 3 stacks
  EXPECT_EQ(enumerate_pouring_states().size(), 48U);   // 3 bottle parts x (8 uncovered + 8 covered)
}

TEST(InitialStates, AreDistinct) {
  for (const std::string task : {"stacking", "pouring"}) {
    const auto states = enumerate_states(task);
    std::set<std::vector<std::string>> seen;
    for (const auto& s : states) EXPECT_TRUE(seen.insert(s.atoms).second) << task;
  }
}

TEST(InitialStates, EveryStackingStateIsConsistent) {
  for (const auto& s : enumerate_stacking_states()) {
    EXPECT_TRUE(s.contains("(in hand air)"));
    for (const std::string box : {"whiteb", "blueb", "greenb"}) {
      int below = 0, above = 0;
      for (const auto& a : s.atoms) {
        if (a.rfind("(under " + box + " ", 0) == 0) ++below;
        if (a.rfind("(on " + box + " ", 0) == 0) ++above;
      }
      EXPECT_EQ(below, 1) << box;  // exactly one thing under each box
      EXPECT_EQ(above, 1) << box;  // its top touches exactly one thing (a box or air)
    }
  }
}

TEST(InitialStates, PouringCoversAtMostOneCupAndWaterIsInTheBottle) {
  int covered = 0;
  for (const auto& s : enumerate_pouring_states()) {
    EXPECT_TRUE(s.contains("(in bottle water)"));
    const bool w = s.contains("(in whitec bottle)"), r = s.contains("(in redc bottle)");
    EXPECT_FALSE(w && r);
    covered += (w || r);
    EXPECT_EQ(s.contains("(on bottle air)"), !(w || r));
  }
  EXPECT_EQ(covered, 24);
}

TEST(InitialStates, DrawsAreReproducibleAndSpread) {
  const auto states = enumerate_stacking_states();
  EXPECT_EQ(draw_state(states, 7), draw_state(states, 7));
  std::set<std::vector<std::string>> drawn;
  for (std::uint64_t seed = 0; seed < 200; ++seed) drawn.insert(draw_state(states, seed).atoms);
  EXPECT_GT(drawn.size(), 40U);
  EXPECT_THROW((void)enumerate_states("juggling"), std::invalid_argument);
}
