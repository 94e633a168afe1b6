// Checks of the planner against references that share none of its grounding, successor or
// search code. The breadth-first comparisons in test_domains.cpp run the same grounder and
// SuccessorGenerator as A*, so a needed action pruned by grounding, or an applicable action
// the generator misses, would make both agree and pass. Here:
//   - a reference planner written in this file (naive grounding of every operator over every
//     type-consistent binding, no pruning; applicability by scanning all those actions and
//     testing preconditions on a set of atom names; plain BFS) must give the optimal length and
//     the solvable/unsolvable verdict of the planner's default A* on every initial state;
//   - on every state such a BFS reaches, the GroundTask agrees with the naive grounding: the
//     same applicable actions (by name and arguments), the same successors, the same goal test;
//   - on every state reached from several initial states, SuccessorGenerator::applicable
//     reports exactly the actions a scan of all ground actions with a direct check finds.
// Only the parser and the AST are shared (and the lifted plan validator, as a sanity check on
// the reference's own plans).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/planning/grounder.hpp"
#include "core/planning/planner.hpp"
#include "core/planning/successor_generator.hpp"
#include "core/statespace/blocks_world.hpp"
#include "core/statespace/initial_states.hpp"
#include "test_helpers.hpp"

using namespace octamp;
using planning::SearchStatus;

namespace {

// ---------------------------------------------------------------------------------------------
// The reference planner: lifted model -> naive ground actions over atom names -> BFS.

using AtomSet = std::set<std::string>;

std::string atom_name(const std::string& predicate, const std::vector<std::string>& args) {
  std::string s = "(" + predicate;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

struct RefAction {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::string> pre, pre_neg, add, del;
  std::vector<std::pair<std::string, std::string>> eq, neq;
  [[nodiscard]] std::string str() const { return atom_name(name, args); }
};

/// Every operator over every binding of its parameters to objects (and constants) of a
/// compatible type. Nothing is pruned: not by static predicates, equality or reachability.
std::vector<RefAction> naive_ground(const pddl::Domain& d, const pddl::Problem& p) {
  std::vector<pddl::TypedName> objects;
  std::set<std::string> seen;
  for (const auto& o : p.objects)
    if (seen.insert(o.name).second) objects.push_back(o);
  for (const auto& o : d.constants)
    if (seen.insert(o.name).second) objects.push_back(o);

  std::vector<RefAction> out;
  for (const auto& schema : d.actions) {
    std::vector<std::vector<std::string>> candidates;
    for (const auto& prm : schema.params) {
      candidates.emplace_back();
      for (const auto& o : objects)
        if (d.is_subtype(o.type, prm.type)) candidates.back().push_back(o.name);
    }
    const bool empty_domain =
        std::any_of(candidates.begin(), candidates.end(), [](const auto& c) { return c.empty(); });
    if (empty_domain) continue;
    std::vector<std::size_t> pos(schema.params.size(), 0);  // odometer over the bindings
    while (true) {
      std::map<std::string, std::string> bind;
      for (std::size_t k = 0; k < pos.size(); ++k) bind[schema.params[k].name] = candidates[k][pos[k]];
      auto subst = [&](const std::vector<std::string>& args) {
        std::vector<std::string> r;
        for (const auto& a : args) r.push_back(!a.empty() && a[0] == '?' ? bind.at(a) : a);
        return r;
      };
      RefAction a;
      a.name = schema.name;
      for (const auto& prm : schema.params) a.args.push_back(bind.at(prm.name));
      const auto pre = schema.precondition.as_literals();
      EXPECT_TRUE(pre) << "the reference reads STRIPS preconditions only: " << schema.name;
      for (const auto& lit : pre.value_or(std::vector<pddl::Literal>{})) {
        const auto args = subst(lit.atom.args);
        if (lit.atom.is_equality()) {
          (lit.negated ? a.neq : a.eq).emplace_back(args.at(0), args.at(1));
        } else {
          (lit.negated ? a.pre_neg : a.pre).push_back(atom_name(lit.atom.predicate, args));
        }
      }
      for (const auto& e : schema.effects) {
        EXPECT_TRUE(e.is_simple()) << "the reference reads STRIPS effects only: " << schema.name;
        (e.literal.negated ? a.del : a.add).push_back(atom_name(e.literal.atom.predicate, subst(e.literal.atom.args)));
      }
      out.push_back(std::move(a));
      std::size_t k = 0;
      while (k < pos.size() && ++pos[k] == candidates[k].size()) pos[k++] = 0;
      if (k == pos.size()) break;
    }
  }
  return out;
}

bool ref_applicable(const RefAction& a, const AtomSet& s) {
  for (const auto& [x, y] : a.eq)
    if (x != y) return false;
  for (const auto& [x, y] : a.neq)
    if (x == y) return false;
  for (const auto& f : a.pre)
    if (s.count(f) == 0) return false;
  for (const auto& f : a.pre_neg)
    if (s.count(f) != 0) return false;
  return true;
}

/// PDDL semantics: deletes first, then adds (an atom both deleted and added stays true).
AtomSet ref_apply(const RefAction& a, const AtomSet& s) {
  AtomSet r = s;
  for (const auto& f : a.del) r.erase(f);
  for (const auto& f : a.add) r.insert(f);
  return r;
}

bool ref_goal(const pddl::Problem& p, const AtomSet& s) {
  const auto goal = p.goal.as_literals();
  EXPECT_TRUE(goal) << "the reference reads conjunctive goals only";
  for (const auto& l : goal.value_or(std::vector<pddl::Literal>{})) {
    bool holds = false;
    if (l.atom.is_equality()) holds = l.atom.args.at(0) == l.atom.args.at(1);
    else holds = s.count(l.atom.str()) != 0;
    if (holds == l.negated) return false;
  }
  return true;
}

AtomSet ref_init(const pddl::Problem& p) {
  AtomSet s;
  for (const auto& a : p.init) s.insert(a.str());
  return s;
}

std::string key_of(const AtomSet& s) {
  std::string k;
  for (const auto& f : s) k += f;  // atoms are parenthesised, so the concatenation is unambiguous
  return k;
}

struct RefSearch {
  bool solved = false;
  std::vector<planning::PlanStep> plan;
  std::vector<AtomSet> states;  ///< every state generated, in BFS order (the whole reachable space if unsolved)
};

/// Plain breadth-first search; applicable actions by scanning every naive ground action.
/// With `exhaust`, continues past the goal to enumerate the whole reachable space.
RefSearch ref_bfs(const std::vector<RefAction>& actions, const pddl::Problem& p, bool exhaust = false) {
  RefSearch r;
  std::vector<std::pair<int, int>> parent;  // (parent state, action) per state
  std::unordered_map<std::string, int> index;
  r.states.push_back(ref_init(p));
  parent.emplace_back(-1, -1);
  index.emplace(key_of(r.states[0]), 0);
  int goal = ref_goal(p, r.states[0]) ? 0 : -1;
  for (std::size_t head = 0; head < r.states.size() && (goal < 0 || exhaust); ++head) {
    for (std::size_t ai = 0; ai < actions.size(); ++ai) {
      if (!ref_applicable(actions[ai], r.states[head])) continue;
      AtomSet next = ref_apply(actions[ai], r.states[head]);
      auto [it, fresh] = index.emplace(key_of(next), static_cast<int>(r.states.size()));
      if (!fresh) continue;
      r.states.push_back(std::move(next));
      parent.emplace_back(static_cast<int>(head), static_cast<int>(ai));
      if (goal < 0 && ref_goal(p, r.states.back())) {
        goal = it->second;
        if (!exhaust) break;
      }
    }
  }
  if (goal >= 0) {
    r.solved = true;
    for (int s = goal; parent[static_cast<std::size_t>(s)].first >= 0; s = parent[static_cast<std::size_t>(s)].first) {
      const auto& a = actions[static_cast<std::size_t>(parent[static_cast<std::size_t>(s)].second)];
      r.plan.push_back({a.name, a.args});
    }
    std::reverse(r.plan.begin(), r.plan.end());
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Problems to check.

struct Case {
  std::string name;
  const pddl::Domain* domain;
  pddl::Problem problem;
};

struct Domains {
  pddl::Domain stacking = test::domain_file("scenarios/stacking/domain.pddl");
  pddl::Domain pouring = test::domain_file("scenarios/pouring/domain.pddl");
  pddl::Domain pouring_no_stack = without_action(pouring, "stack-cup");
  pddl::Domain blocks = test::domain_file("tests/core/data/blocksworld-domain.pddl");
  pddl::Domain gripper = test::domain_file("tests/core/data/gripper-domain.pddl");

  static pddl::Domain without_action(pddl::Domain d, const std::string& name) {
    const auto it = std::find_if(d.actions.begin(), d.actions.end(), [&](const auto& a) { return a.name == name; });
    EXPECT_NE(it, d.actions.end()) << name;
    if (it != d.actions.end()) d.actions.erase(it);
    return d;
  }
};

const Domains& domains() {
  static const Domains d;
  return d;
}

/// Every enumerated initial state of `task`, as a problem over `domain`.
std::vector<Case> task_cases(const std::string& task, const pddl::Domain& domain, const std::string& tag) {
  const auto problems = test::task_state_problems(task, tag);
  std::vector<Case> cases;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const std::string name = tag + "-" + std::to_string(i);
    cases.push_back({name, &domain, pddl::parse_problem(problems[i], name, domain)});
  }
  return cases;
}

std::vector<Case> data_cases() {
  const auto& D = domains();
  std::vector<Case> cases;
  for (const char* f : {"blocksworld-4", "blocksworld-unsolvable"})
    cases.push_back({f, &D.blocks, test::problem_file(std::string("tests/core/data/") + f + ".pddl", D.blocks)});
  cases.push_back({"gripper-4balls", &D.gripper, test::problem_file("tests/core/data/gripper-4balls.pddl", D.gripper)});
  cases.push_back({"rev5", &D.blocks, pddl::parse_problem(statespace::reverse_tower_problem(5), "rev5", D.blocks)});
  return cases;
}

// ---------------------------------------------------------------------------------------------
// Direct checks on the GroundTask, written here rather than taken from ground_task.hpp.

using Bits = std::vector<std::uint64_t>;

bool bit(const Bits& s, int f) { return ((s[static_cast<std::size_t>(f) / 64] >> (static_cast<unsigned>(f) % 64)) & 1U) != 0; }
void set_bit(Bits& s, int f, bool v) {
  const std::uint64_t m = std::uint64_t{1} << (static_cast<unsigned>(f) % 64);
  auto& w = s[static_cast<std::size_t>(f) / 64];
  w = v ? (w | m) : (w & ~m);
}
std::size_t words_for(const planning::GroundTask& t) { return std::max<std::size_t>(1, (t.facts.size() + 63) / 64); }

bool direct_applicable(const planning::GroundAction& a, const Bits& s) {
  return std::all_of(a.pre.begin(), a.pre.end(), [&](int f) { return bit(s, f); }) &&
         std::none_of(a.pre_neg.begin(), a.pre_neg.end(), [&](int f) { return bit(s, f); });
}

std::vector<int> scan_applicable(const planning::GroundTask& t, const Bits& s) {
  std::vector<int> r;
  for (int i = 0; i < t.num_actions(); ++i)
    if (direct_applicable(t.actions[static_cast<std::size_t>(i)], s)) r.push_back(i);
  return r;
}

Bits direct_apply(const planning::GroundAction& a, Bits s) {
  for (int f : a.del) set_bit(s, f, false);
  for (int f : a.add) set_bit(s, f, true);
  return s;
}

bool direct_goal(const planning::GroundTask& t, const Bits& s) {
  return std::all_of(t.goal_pos.begin(), t.goal_pos.end(), [&](int f) { return bit(s, f); }) &&
         std::none_of(t.goal_neg.begin(), t.goal_neg.end(), [&](int f) { return bit(s, f); });
}

std::set<std::string> effect_predicates(const pddl::Domain& d) {
  std::set<std::string> r;
  for (const auto& a : d.actions) {
    for (const auto& e : a.effects) r.insert(e.literal.atom.predicate);
  }
  return r;
}

std::string predicate_of(const std::string& atom) { return atom.substr(1, atom.find_first_of(" )") - 1); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// 1. The planner's default A* against the reference planner.

TEST(PlannerIndependence, AStarLengthAndVerdictMatchNaiveReferenceOnEveryInitialState) {
  const auto& D = domains();
  struct Group {
    std::string tag;
    std::vector<Case> cases;
    int solved = 0, unsolvable = 0;
  };
  std::vector<Group> groups;
  groups.push_back({"stacking", task_cases("stacking", D.stacking, "stacking")});
  groups.push_back({"pouring", task_cases("pouring", D.pouring, "pouring")});
  // Without stack-cup most pouring states are unsolvable (docs/planner.md: 36 of 60), which
  // exercises the verdict in both directions on the same objects.
  groups.push_back({"pouring-no-stack-cup", task_cases("pouring", D.pouring_no_stack, "pouring-no-stack-cup")});
  groups.push_back({"data", data_cases()});

  for (auto& g : groups) {
    for (const auto& c : g.cases) {
      const auto actions = naive_ground(*c.domain, c.problem);
      const auto ref = ref_bfs(actions, c.problem);
      const auto astar = planning::plan_problem(*c.domain, c.problem, {});  // default: A* with h^max
      ASSERT_NE(astar.status, SearchStatus::LimitReached) << c.name;
      EXPECT_EQ(astar.status == SearchStatus::Solved, ref.solved)
          << c.name << ": planner " << to_string(astar.status) << ", reference "
          << (ref.solved ? "solved in " + std::to_string(ref.plan.size()) : "exhausted " + std::to_string(ref.states.size()) + " states");
      if (ref.solved) {
        ++g.solved;
        const auto vr = planning::validate_plan(*c.domain, c.problem, ref.plan);
        EXPECT_TRUE(vr.valid) << c.name << " (reference plan): " << vr.message;
      } else {
        ++g.unsolvable;
      }
      if (astar.status == SearchStatus::Solved && ref.solved) {
        EXPECT_EQ(astar.plan.size(), ref.plan.size()) << c.name;
        const auto va = planning::validate_plan(*c.domain, c.problem, astar.plan);
        EXPECT_TRUE(va.valid) << c.name << ": " << va.message;
      }
    }
    RecordProperty(g.tag + "_solved", g.solved);
    RecordProperty(g.tag + "_unsolvable", g.unsolvable);
  }
  EXPECT_EQ(groups[0].solved, 60);
  EXPECT_EQ(groups[1].solved, 60);
  EXPECT_EQ(groups[2].unsolvable, 36);  // the 12 nested states are 8 solvable, 4 not
  EXPECT_EQ(groups[2].solved, 24);
  EXPECT_EQ(groups[3].unsolvable, 1);  // blocksworld-unsolvable
}

// ---------------------------------------------------------------------------------------------
// 2a. The grounded task against the naive grounding, on every state the reference reaches:
// the grounder's pruning may drop only actions that are never applicable there.

TEST(PlannerIndependence, GroundTaskAgreesWithNaiveGroundingOnReachableStates) {
  const auto& D = domains();
  std::vector<Case> cases = data_cases();
  for (const auto& [task, domain, tag] : {std::tuple{"stacking", &D.stacking, "stacking"},
                                          std::tuple{"pouring", &D.pouring, "pouring"},
                                          std::tuple{"pouring", &D.pouring_no_stack, "pouring-no-stack-cup"}}) {
    auto all = task_cases(task, *domain, tag);
    for (auto& c : all) cases.push_back(std::move(c));
  }
  std::size_t checked = 0;
  for (const auto& c : cases) {
    const auto actions = naive_ground(*c.domain, c.problem);
    const auto ref = ref_bfs(actions, c.problem, /*exhaust=*/true);
    const auto t = planning::ground(*c.domain, c.problem);
    const planning::SuccessorGenerator gen(t);
    const auto fluent = effect_predicates(*c.domain);
    std::map<std::string, int> action_index;
    for (int i = 0; i < t.num_actions(); ++i) {
      const bool fresh = action_index.emplace(t.actions[static_cast<std::size_t>(i)].str(), i).second;
      EXPECT_TRUE(fresh) << c.name << ": ground action " << t.actions[static_cast<std::size_t>(i)].str() << " twice";
    }
    const bool any_goal = std::any_of(ref.states.begin(), ref.states.end(), [&](const AtomSet& s) { return ref_goal(c.problem, s); });
    if (t.unreachable_goal) {
      EXPECT_FALSE(any_goal) << c.name << ": grounder proved a reachable goal unreachable";
    }

    auto to_bits = [&](const AtomSet& s) {
      Bits b(words_for(t), 0);
      for (const auto& atom : s) {
        const int f = t.find_fact(atom);
        if (f >= 0) set_bit(b, f, true);
        else EXPECT_EQ(fluent.count(predicate_of(atom)), 0U) << c.name << ": reachable fluent atom " << atom << " not a fact";
      }
      return b;
    };
    std::vector<int> ops;
    for (const auto& s : ref.states) {
      ++checked;
      const Bits b = to_bits(s);
      if (!t.unreachable_goal) {
        EXPECT_EQ(direct_goal(t, b), ref_goal(c.problem, s)) << c.name << ": goal test differs";
      }
      std::map<std::string, const RefAction*> want;
      for (const auto& a : actions)
        if (ref_applicable(a, s)) want.emplace(a.str(), &a);
      gen.applicable(b.data(), ops);
      std::set<std::string> got;
      for (int i : ops) got.insert(t.actions[static_cast<std::size_t>(i)].str());
      std::set<std::string> want_names;
      for (const auto& [n, a] : want) want_names.insert(n);
      ASSERT_EQ(got, want_names) << c.name << ": applicable actions differ in state " << key_of(s);
      for (const auto& [n, a] : want) {  // same successor state
        const auto& ga = t.actions[static_cast<std::size_t>(action_index.at(n))];
        ASSERT_EQ(direct_apply(ga, b), to_bits(ref_apply(*a, s))) << c.name << ": successor by " << n << " differs";
      }
    }
  }
  RecordProperty("states_checked", static_cast<int>(checked));
  EXPECT_GT(checked, 1000U);
}

// ---------------------------------------------------------------------------------------------
// 2b. SuccessorGenerator against a full scan of the GroundTask's actions.

TEST(PlannerIndependence, SuccessorGeneratorMatchesFullScanOnReachableStates) {
  const auto& D = domains();
  std::vector<Case> cases = data_cases();
  for (auto& c : task_cases("stacking", D.stacking, "stacking")) cases.push_back(std::move(c));
  for (auto& c : task_cases("pouring", D.pouring, "pouring")) cases.push_back(std::move(c));
  for (auto& c : task_cases("pouring", D.pouring_no_stack, "pouring-no-stack-cup")) cases.push_back(std::move(c));
  std::size_t checked = 0;
  for (const auto& c : cases) {
    const auto t = planning::ground(*c.domain, c.problem);
    const planning::SuccessorGenerator gen(t);
    Bits init(words_for(t), 0);
    for (int f : t.init) set_bit(init, f, true);
    std::set<Bits> seen{init};
    std::deque<Bits> open{init};
    std::vector<int> ops;
    while (!open.empty()) {
      const Bits s = std::move(open.front());
      open.pop_front();
      ++checked;
      const auto want = scan_applicable(t, s);  // ascending by construction
      gen.applicable(s.data(), ops);
      std::vector<int> got = ops;
      std::sort(got.begin(), got.end());
      EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end()) << c.name << ": an action reported twice";
      ASSERT_EQ(got, want) << c.name << ": generator and full scan differ after " << checked << " states";
      for (int a : want) {
        Bits n = direct_apply(t.actions[static_cast<std::size_t>(a)], s);
        if (seen.insert(n).second) open.push_back(std::move(n));
      }
    }
  }
  RecordProperty("states_checked", static_cast<int>(checked));
  EXPECT_GT(checked, 1000U);
}
