// Plans the paper's Table II stacking problem with the installed octamp::core.
#include <iostream>

#include "core/installation/data_location.hpp"
#include "core/pddl/parser.hpp"
#include "core/planning/planner.hpp"

int main() {
  using namespace octamp;
  installation::set_data_dir(OCTAMP_DATA);
  const std::string dir = installation::data_dir().string() + "/scenarios/stacking";
  const auto outcome = planning::plan_texts(pddl::read_text_file(dir + "/domain.pddl"), dir + "/domain.pddl",
                                            pddl::read_text_file(dir + "/problems/table2.pddl"),
                                            dir + "/problems/table2.pddl", planning::SearchConfig{});
  if (outcome.status != planning::SearchStatus::Solved) return 1;
  std::cout << "plan of " << outcome.plan.size() << " steps\n";
  return 0;
}
