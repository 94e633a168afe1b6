// A task's initial states come from its domain and scenario: every state reachable from one
// valid state, filtered by the scenario's conditions. For the paper's two tasks they are the
// 60 + 60 states counted out by hand below (the enumerators octamp used before its states
// became data), so the problems every seed draws are the same kind as the paper's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/pddl/parser.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/statespace/initial_states.hpp"
#include "core/statespace/reachable_states.hpp"

using namespace octamp;
using namespace octamp::statespace;

namespace {

const std::array<std::string, 3> kParts = {"tablel", "tablem", "tabler"};

std::string atom(const std::string& p, const std::string& a, const std::string& b) {
  return "(" + p + " " + a + " " + b + ")";
}

SymbolicState finish(std::vector<std::string> atoms) {
  std::sort(atoms.begin(), atoms.end());
  atoms.erase(std::unique(atoms.begin(), atoms.end()), atoms.end());
  return {std::move(atoms)};
}

// The states counted by hand, as a reference independent of the planner's grounding.
std::vector<SymbolicState> counted_stacking_states() {
  // Each permutation of the boxes, cut into three (possibly empty) consecutive stacks, one
  // per table part, bottom first: 3! orders x C(5,2) cuts = 60 distinct states.
  std::vector<std::string> boxes = {"blueb", "greenb", "whiteb"};
  std::vector<SymbolicState> out;
  do {
    for (std::size_t c1 = 0; c1 <= boxes.size(); ++c1) {
      for (std::size_t c2 = c1; c2 <= boxes.size(); ++c2) {
        const std::array<std::pair<std::size_t, std::size_t>, 3> ranges = {{{0, c1}, {c1, c2}, {c2, boxes.size()}}};
        std::vector<std::string> atoms = {"(in hand air)"};
        for (std::size_t p = 0; p < 3; ++p) {
          std::string below = kParts[p];
          for (std::size_t i = ranges[p].first; i < ranges[p].second; ++i) {
            atoms.push_back(atom("on", below, boxes[i]));
            atoms.push_back(atom("under", boxes[i], below));
            below = boxes[i];
          }
          atoms.push_back(atom("on", below, "air"));
        }
        out.push_back(finish(std::move(atoms)));
      }
    }
  } while (std::next_permutation(boxes.begin(), boxes.end()));
  return out;
}

std::vector<SymbolicState> counted_pouring_states() {
  std::vector<SymbolicState> out;
  const std::array<std::string, 2> cups = {"whitec", "redc"};
  auto cup_on_part = [](std::vector<std::string>& atoms, const std::string& c, const std::string& part, bool upright) {
    atoms.push_back(atom("side", c, "air"));
    atoms.push_back(atom("on", part, c));
    if (upright) {
      atoms.push_back(atom("under", c, part));
      atoms.push_back(atom("on", c, "air"));
    } else {
      atoms.push_back(atom("on", c, part));
      atoms.push_back(atom("under", c, "air"));
    }
  };
  for (std::size_t bp = 0; bp < 3; ++bp) {
    std::vector<std::string> base = {"(in hand air)", "(in bottle water)", atom("under", "bottle", kParts[bp]),
                                     atom("on", kParts[bp], "bottle"), atom("side", "bottle", "air")};
    std::vector<std::string> free_parts;
    for (std::size_t p = 0; p < 3; ++p)
      if (p != bp) free_parts.push_back(kParts[p]);
    // Neither cup covers the bottle: the cups take the two free parts, each either way up.
    for (int swap = 0; swap < 2; ++swap) {
      for (int o = 0; o < 4; ++o) {
        auto atoms = base;
        atoms.push_back(atom("on", "bottle", "air"));
        cup_on_part(atoms, cups[static_cast<std::size_t>(swap)], free_parts[0], (o & 1) != 0);
        cup_on_part(atoms, cups[static_cast<std::size_t>(1 - swap)], free_parts[1], (o & 2) != 0);
        out.push_back(finish(std::move(atoms)));
      }
    }
    // One cup covers the bottle; the other stands on one free part, either way up.
    for (std::size_t cover = 0; cover < 2; ++cover) {
      for (std::size_t fp = 0; fp < 2; ++fp) {
        for (int upright = 0; upright < 2; ++upright) {
          auto atoms = base;
          const std::string& c = cups[cover];
          atoms.push_back(atom("on", "bottle", c));
          atoms.push_back(atom("on", c, "bottle"));
          atoms.push_back(atom("in", c, "bottle"));
          atoms.push_back(atom("under", c, "air"));
          atoms.push_back(atom("side", c, "air"));
          cup_on_part(atoms, cups[1 - cover], free_parts[fp], upright != 0);
          atoms.push_back(atom("on", free_parts[1 - fp], "air"));
          out.push_back(finish(std::move(atoms)));
        }
      }
    }
    // The cups nested, both upside down: the lower one on a free part, the upper one on the
    // lower one's bottom (what stack-cup leaves); the other free part is empty.
    for (std::size_t lower = 0; lower < 2; ++lower) {
      for (std::size_t fp = 0; fp < 2; ++fp) {
        auto atoms = base;
        const std::string& d = cups[lower];
        const std::string& c = cups[1 - lower];
        atoms.push_back(atom("on", "bottle", "air"));
        cup_on_part(atoms, d, free_parts[fp], false);
        // d's bottom faces up and carries c: replace (under d air) by (under d c)
        atoms.erase(std::find(atoms.begin(), atoms.end(), atom("under", d, "air")));
        atoms.push_back(atom("under", d, c));
        atoms.push_back(atom("on", c, d));
        atoms.push_back(atom("under", c, "air"));
        atoms.push_back(atom("side", c, "air"));
        atoms.push_back(atom("on", free_parts[1 - fp], "air"));
        out.push_back(finish(std::move(atoms)));
      }
    }
  }
  return out;
}

std::vector<SymbolicState> scenario_states(const std::string& task) {
  return scenario::load_task_scenario(task, OCTAMP_SOURCE_DIR).initial_states;
}

std::set<std::vector<std::string>> as_set(const std::vector<SymbolicState>& states) {
  std::set<std::vector<std::string>> s;
  for (const auto& st : states) s.insert(st.atoms);
  return s;
}

/// The stacking domain with `boxes` over three parts, starting from one tower on tablel.
pddl::Problem tower_problem(const pddl::Domain& d, const std::vector<std::string>& boxes) {
  std::string text = "(define (problem towers) (:domain stacking) (:objects";
  for (const auto& b : boxes) text += " " + b;
  text += " - box tablel tablem tabler - tablepart) (:init (in hand air) (on tablem air) (on tabler air)";
  std::string below = "tablel";
  for (const auto& b : boxes) {
    text += " (on " + below + " " + b + ") (under " + b + " " + below + ")";
    below = b;
  }
  text += " (on " + below + " air)) (:goal (in hand air)))";
  return pddl::parse_problem(text, "towers.pddl", d);
}

}  // namespace

TEST(InitialStates, TheScenariosGiveExactlyTheStatesCountedByHand) {
  const auto stacking = scenario_states("stacking");
  const auto pouring = scenario_states("pouring");
  EXPECT_EQ(stacking.size(), 60U);  // 3! orders x C(5,2) ways to cut into 3 stacks
  // 3 bottle parts x (8 uncovered + 8 covered + 4 nested: which cup is below, on which free part)
  EXPECT_EQ(pouring.size(), 60U);
  EXPECT_EQ(as_set(stacking), as_set(counted_stacking_states()));
  EXPECT_EQ(as_set(pouring), as_set(counted_pouring_states()));
}

TEST(InitialStates, SeedsDrawThemInTheOrderTheScenarioLists) {
  // the order files keep the order of the hand count, so every batch seed draws what it drew
  EXPECT_EQ(scenario_states("stacking"), counted_stacking_states());
  EXPECT_EQ(scenario_states("pouring"), counted_pouring_states());
}

TEST(InitialStates, ReachableStatesAreDistinctAndSortedByTheirAtoms) {
  for (const std::string task : {"stacking", "pouring"}) {
    const auto spec = scenario::load_task_scenario(task, OCTAMP_SOURCE_DIR);
    const auto d = pddl::load_domain(spec.domain.string());
    const auto from = pddl::load_problem(spec.state_space.reachable_from.string(), d);
    statespace::StateFilter filter;
    for (const auto& k : spec.state_space.keep) filter.hold.push_back(k);
    const auto states = reachable_states(d, from, filter);
    EXPECT_EQ(as_set(states).size(), states.size()) << task;
    EXPECT_EQ(as_set(states), as_set(spec.initial_states)) << task;
    EXPECT_TRUE(std::is_sorted(states.begin(), states.end(),
                               [](const SymbolicState& a, const SymbolicState& b) { return a.atoms < b.atoms; }))
        << task;
    for (const auto& s : states) EXPECT_TRUE(std::is_sorted(s.atoms.begin(), s.atoms.end())) << task;
  }
}

TEST(InitialStates, EveryStackingStateIsConsistent) {
  for (const auto& s : scenario_states("stacking")) {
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
  for (const auto& s : scenario_states("pouring")) {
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
  for (const auto& s : scenario_states("pouring")) {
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

TEST(InitialStates, MoreObjectsGiveTheirStatesWithoutCode) {
  const auto d = pddl::load_domain(std::string(OCTAMP_SOURCE_DIR) + "/scenarios/stacking/domain.pddl");
  // n boxes in ordered stacks over three parts: n! orders x C(n+2, 2) cuts
  EXPECT_EQ(reachable_states(d, tower_problem(d, {"a", "b"}), {{"(in hand air)"}, {}}).size(), 2U * 6U);
  EXPECT_EQ(reachable_states(d, tower_problem(d, {"a", "b", "c", "d"}), {{"(in hand air)"}, {}}).size(), 24U * 15U);
  // without the filter the states with a box in the hand come too: n x (the states of n - 1)
  EXPECT_EQ(reachable_states(d, tower_problem(d, {"a", "b"}), {}).size(), 2U * 6U + 2U * 3U);
}

TEST(InitialStates, AFilterCanForbidAnAtomAndTheCountIsBounded) {
  const auto d = pddl::load_domain(std::string(OCTAMP_SOURCE_DIR) + "/scenarios/stacking/domain.pddl");
  const auto p = tower_problem(d, {"a", "b", "c"});
  const auto free_left = reachable_states(d, p, {{"(in hand air)"}, {"(on tablel air)"}});
  for (const auto& s : free_left) EXPECT_FALSE(s.contains("(on tablel air)"));
  // of the 60, those with tablel empty are the cuts with the first stack empty: 3! x C(4,1)
  EXPECT_EQ(free_left.size(), 60U - 24U);
  EXPECT_THROW((void)reachable_states(d, p, {}, 10), std::length_error);
}

TEST(InitialStates, DrawsAreReproducibleAndSpread) {
  const auto states = scenario_states("stacking");
  EXPECT_EQ(draw_state(states, 7), draw_state(states, 7));
  std::set<std::vector<std::string>> drawn;
  for (std::uint64_t seed = 0; seed < 200; ++seed) drawn.insert(draw_state(states, seed).atoms);
  EXPECT_GT(drawn.size(), 40U);
  EXPECT_THROW((void)draw_state({}, 1), std::invalid_argument);
}
