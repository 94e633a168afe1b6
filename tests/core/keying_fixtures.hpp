#pragma once
// What the keyer tests share: the stacking scenario as loaded from the source tree, and a plan
// written as its actions' texts.

#include <initializer_list>
#include <vector>

#include "core/scenario/scenario_spec.hpp"
#include "core/schema/symbolic_action.hpp"

namespace octamp::test {

inline const scenario::ScenarioSpec& stacking_spec() {
  static const auto spec = scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR);
  return spec;
}

inline std::vector<schema::SymbolicAction> plan_of(std::initializer_list<const char*> steps) {
  std::vector<schema::SymbolicAction> p;
  for (const char* s : steps) p.push_back(schema::SymbolicAction::parse(s));
  return p;
}

}  // namespace octamp::test
