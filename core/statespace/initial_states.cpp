#include "core/statespace/initial_states.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "core/statespace/seed_mixing.hpp"

namespace octamp::statespace {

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

}  // namespace

bool SymbolicState::contains(const std::string& a) const { return std::binary_search(atoms.begin(), atoms.end(), a); }

const TaskObjects& stacking_objects() {
  static const TaskObjects o{"stacking",
                             {{"whiteb", "box"}, {"blueb", "box"}, {"greenb", "box"},
                              {"tablel", "tablepart"}, {"tablem", "tablepart"}, {"tabler", "tablepart"}}};
  return o;
}

const TaskObjects& pouring_objects() {
  static const TaskObjects o{"pouring",
                             {{"bottle", "bottle"}, {"whitec", "cup"}, {"redc", "cup"},
                              {"tablel", "tablepart"}, {"tablem", "tablepart"}, {"tabler", "tablepart"}}};
  return o;
}

std::vector<SymbolicState> enumerate_stacking_states() {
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

std::vector<SymbolicState> enumerate_pouring_states() {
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

std::vector<SymbolicState> enumerate_states(const std::string& task) {
  if (task == "stacking") return enumerate_stacking_states();
  if (task == "pouring") return enumerate_pouring_states();
  throw std::invalid_argument("unknown task '" + task + "' (expected stacking or pouring)");
}

const TaskObjects& task_objects(const std::string& task) {
  if (task == "stacking") return stacking_objects();
  if (task == "pouring") return pouring_objects();
  throw std::invalid_argument("unknown task '" + task + "' (expected stacking or pouring)");
}

const SymbolicState& draw_state(const std::vector<SymbolicState>& states, std::uint64_t seed) {
  if (states.empty()) throw std::invalid_argument("draw_state: no states to draw from");
  return states[static_cast<std::size_t>(splitmix64(seed) % states.size())];
}

std::string problem_text(const TaskObjects& objects, const SymbolicState& state, const std::string& goal_section,
                         const std::string& name) {
  std::string s = "(define (problem " + name + ")\n  (:domain " + objects.domain + ")\n  (:objects";
  for (const auto& [n, t] : objects.objects) s += " " + n + " - " + t;
  s += ")\n  (:init";
  for (const auto& a : state.atoms) s += "\n    " + a;
  // the goal file may end in a comment: keep the closing paren on a line of its own
  s += ")\n  " + goal_section + "\n)\n";
  return s;
}

}  // namespace octamp::statespace
