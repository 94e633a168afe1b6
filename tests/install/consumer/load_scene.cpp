// Loads the pouring scene (models from the installed data) with the installed octamp::sim.
#include <iostream>

#include "core/installation/data_location.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "sim/scenario/task_scene.hpp"

int main() {
  using namespace octamp;
  installation::set_data_dir(OCTAMP_DATA);
  const sim::TaskScene scene(scenario::load_task_scenario("pouring", installation::data_dir()));
  std::cout << "pouring scene with " << scene.model().raw()->nbody << " bodies\n";
  return scene.model().raw()->nbody > 10 ? 0 : 1;
}
