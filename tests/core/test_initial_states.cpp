// The symbolic generator enumerates every valid initial state exactly once and draws
// reproducibly from a seed.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

#include "core/statespace/initial_states.hpp"

using namespace octamp::statespace;

TEST(InitialStates, CountsMatchTheCombinatorics) {
  EXPECT_EQ(enumerate_stacking_states().size(), 60U);  // 3! orders x C(5,2) ways to cut into 3 stacks
  // 3 bottle parts x (8 uncovered + 8 covered + 4 nested: which cup is below, on which free part)
  EXPECT_EQ(enumerate_pouring_states().size(), 60U);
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

TEST(InitialStates, EveryPouringStateIsConsistent) {
  int nested = 0;
  for (const auto& s : enumerate_pouring_states()) {
    EXPECT_TRUE(s.contains("(in hand air)"));
    for (const std::string obj : {"bottle", "whitec", "redc"}) {
      for (const std::string rel : {"on", "under", "side"}) {
        int n = 0;
        for (const auto& a : s.atoms) n += a.rfind("(" + rel + " " + obj + " ", 0) == 0 ? 1 : 0;
        EXPECT_EQ(n, 1) << rel << " " << obj;  // each side of each object touches one thing
      }
    }
    for (const std::string part : {"tablel", "tablem", "tabler"}) {
      int n = 0;
      for (const auto& a : s.atoms) n += a.rfind("(on " + part + " ", 0) == 0 ? 1 : 0;
      EXPECT_EQ(n, 1) << part;  // a part holds one object or air
    }
    // a nested pair touches both ways: the upper cup's top on the lower cup's bottom
    for (const auto& [c, d] : {std::pair{"whitec", "redc"}, std::pair{"redc", "whitec"}}) {
      const bool up = s.contains("(on " + std::string(c) + " " + d + ")");
      EXPECT_EQ(up, s.contains("(under " + std::string(d) + " " + c + ")"));
      nested += up ? 1 : 0;
    }
  }
  EXPECT_EQ(nested, 12);  // 3 bottle parts x which cup is below x which free part
}

TEST(InitialStates, DrawsAreReproducibleAndSpread) {
  const auto states = enumerate_stacking_states();
  EXPECT_EQ(draw_state(states, 7), draw_state(states, 7));
  std::set<std::vector<std::string>> drawn;
  for (std::uint64_t seed = 0; seed < 200; ++seed) drawn.insert(draw_state(states, seed).atoms);
  EXPECT_GT(drawn.size(), 40U);
  EXPECT_THROW((void)enumerate_states("juggling"), std::invalid_argument);
}
