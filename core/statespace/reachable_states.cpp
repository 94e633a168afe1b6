#include "core/statespace/reachable_states.hpp"

#include <algorithm>
#include <cstdint>
#include <set>
#include <stdexcept>

#include "core/planning/axiom_evaluator.hpp"
#include "core/planning/grounder.hpp"
#include "core/planning/successor_generator.hpp"
#include "core/planning/state_registry.hpp"

namespace octamp::statespace {

std::vector<SymbolicState> reachable_states(const pddl::Domain& domain, const pddl::Problem& from,
                                            const StateFilter& filter, std::size_t max_reachable) {
  const planning::GroundTask task = planning::ground(domain, from);
  const planning::StateLayout layout(task.num_facts());
  const int words = layout.words();

  // atoms of the init the grounder kept no fact for never change: every state has them
  std::vector<std::string> constant;
  for (const auto& a : from.init) {
    const std::string s = a.str();
    if (task.find_fact(s) < 0) constant.push_back(s);
  }
  std::vector<bool> derived(static_cast<std::size_t>(task.num_facts()), false);
  for (int f : task.derived) derived[static_cast<std::size_t>(f)] = true;

  planning::AxiomEvaluator axioms(task);
  planning::SuccessorGenerator successors(task);
  planning::StateRegistry registry(words);
  std::vector<std::uint64_t> state(static_cast<std::size_t>(words), 0);
  for (int f : task.init) planning::StateLayout::set(state.data(), f);
  axioms.evaluate(state.data());
  (void)registry.insert(state.data());

  // breadth first over the registry's dense ids: the registry is the queue
  std::vector<int> applicable;
  std::vector<std::uint64_t> next(state.size());
  for (std::size_t id = 0; id < registry.size(); ++id) {
    std::copy_n(registry.get(static_cast<int>(id)), words, state.begin());
    successors.applicable(state.data(), applicable);
    for (int a : applicable) {
      const auto& action = task.actions[static_cast<std::size_t>(a)];
      if (action.internal) continue;
      next = state;
      planning::apply(action, state.data(), next.data());
      axioms.evaluate(next.data());
      if (registry.insert(next.data()).second && registry.size() > max_reachable)
        throw std::length_error("more than " + std::to_string(max_reachable) + " states are reachable from the init of '" +
                                from.file + "'");
    }
  }

  // a filter atom is a fact index, or an atom that is constantly true (-1) or false (-2)
  const auto index_of = [&](const std::string& atom) {
    const int f = task.find_fact(atom);
    if (f >= 0) return f;
    return std::find(constant.begin(), constant.end(), atom) != constant.end() ? -1 : -2;
  };
  std::vector<int> hold, hold_not;
  for (const auto& a : filter.hold) hold.push_back(index_of(a));
  for (const auto& a : filter.hold_not) hold_not.push_back(index_of(a));
  const auto holds = [](const std::uint64_t* s, int f) { return f == -1 || (f >= 0 && planning::StateLayout::test(s, f)); };
  std::vector<SymbolicState> out;
  for (std::size_t id = 0; id < registry.size(); ++id) {
    const std::uint64_t* s = registry.get(static_cast<int>(id));
    if (!std::all_of(hold.begin(), hold.end(), [&](int f) { return holds(s, f); }) ||
        std::any_of(hold_not.begin(), hold_not.end(), [&](int f) { return holds(s, f); }))
      continue;
    SymbolicState st{constant};
    for (int f = 0; f < task.num_facts(); ++f)
      if (!derived[static_cast<std::size_t>(f)] && planning::StateLayout::test(s, f))
        st.atoms.push_back(task.facts[static_cast<std::size_t>(f)]);
    std::sort(st.atoms.begin(), st.atoms.end());
    out.push_back(std::move(st));
  }
  std::sort(out.begin(), out.end(), [](const SymbolicState& a, const SymbolicState& b) { return a.atoms < b.atoms; });
  return out;
}

}  // namespace octamp::statespace
