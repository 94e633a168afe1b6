// scene: realise a seeded random initial state in MuJoCo and print the state read back;
// states: the scenario's symbolic initial states as PDDL problems.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include "core/installation/data_location.hpp"
#include "app/commands.hpp"
#include "app/seed_option.hpp"
#include <nlohmann/json.hpp>
#include "experiments/batch/exit_status.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/predicates/predicate_reader.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/scenario/task_scene.hpp"
#include "sim/world/error.hpp"

namespace octamp::app {

void add_scene_commands(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "scene", "Realise the seeded random initial state of a task in MuJoCo, let it settle, and print the state\n"
               "read back from the physics as a PDDL problem (goal included) that `octamp plan` takes");
  auto task = std::make_shared<std::string>();
  auto scenario_file = std::make_shared<std::string>();
  auto seed_text = std::make_shared<std::string>("0");
  auto seed = std::make_shared<std::uint64_t>(0);
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--task", *task, "stacking or pouring (reads scenarios/<task>/scenario.yaml)");
  cmd->add_option("--scenario", *scenario_file, "a scenario file instead of the task's own");
  cmd->add_option("--seed", *seed_text, "seed of the random initial state (default 0)");
  cmd->add_flag("--json", *json, "print JSON: intended and observed facts, whether they match, timings");
  cmd->callback([=, &exit_code] {
      *seed = seed_option(*seed_text, "scene");
    using Clock = std::chrono::steady_clock;
    try {
      if (task->empty() == scenario_file->empty()) throw UsageError("octamp scene: give exactly one of --task or --scenario");
      const auto t0 = Clock::now();
      auto spec = scenario_file->empty() ? scenario::load_task_scenario(*task, installation::data_dir())
                                         : scenario::load_scenario(*scenario_file, installation::data_dir());
      const std::string name = spec.task;
      const sim::TaskScene scene(std::move(spec));
      sim::World world(scene.model());
      const auto t1 = Clock::now();
      const auto& drawn = statespace::draw_state(scene.spec().initial_states, *seed);
      const auto r = sim::ScenarioRealiser(scene).realise(world, drawn, *seed);
      const auto t2 = Clock::now();
      const std::string problem = scenario::problem_text(scene.spec(), r.observed, name + "-seed" + std::to_string(*seed));
      if (*json) {
        nlohmann::ordered_json j;
        j["task"] = name;
        j["seed"] = *seed;
        j["matches"] = r.matches();
        j["intended"] = r.intended;
        j["observed"] = r.observed;
        j["settled_sim_s"] = r.settled_time;
        j["load_s"] = std::chrono::duration<double>(t1 - t0).count();
        j["realise_s"] = std::chrono::duration<double>(t2 - t1).count();
        std::cout << j.dump() << "\n";
      } else {
        std::cout << problem;
      }
      if (!r.matches()) {
        std::cerr << "octamp scene: the settled scene differs from the intended state:\n";
        for (const auto& f : r.intended)
          if (!std::binary_search(r.observed.begin(), r.observed.end(), f)) std::cerr << "  missing " << f << "\n";
        for (const auto& f : r.observed)
          if (!std::binary_search(r.intended.begin(), r.intended.end(), f)) std::cerr << "  extra   " << f << "\n";
        exit_code = kSceneMismatch;
        return;
      }
      exit_code = kSuccess;
    } catch (const std::invalid_argument& e) {  // e.g. a scenario for a task with no state space
      std::cerr << "octamp scene: " << e.what() << "\n";
      exit_code = kBadInput;
    } catch (const predicates::PredicateError& e) {
      std::cerr << "octamp scene: cannot read the settled state: " << e.what() << "\n";
      exit_code = kSceneMismatch;
    } catch (...) {
      exit_code = experiments::report_sim_command_error("scene", std::current_exception());
    }
  });
  // states: needs the scenario file (yaml), not the physics
  {
    auto* st = app.add_subcommand("states", "Write the symbolic initial states of a task as PDDL problems (all, or the one a seed "
                                            "draws): every state its scenario's initial_states section names");
    auto st_task = std::make_shared<std::string>();
    auto st_file = std::make_shared<std::string>();
    auto st_seed = std::make_shared<std::string>("0");
    auto all = std::make_shared<bool>(false);
    auto count = std::make_shared<bool>(false);
    st->add_option("--task", *st_task, "stacking or pouring (reads scenarios/<task>/scenario.yaml)");
    st->add_option("--scenario", *st_file, "a scenario file instead of the task's own");
    st->add_option("--seed", *st_seed, "draw the state for this seed (default 0)");
    st->add_flag("--all", *all, "print every valid initial state, separated by blank lines");
    st->add_flag("--count", *count, "print only the number of valid initial states");
    st->callback([=, &exit_code] {
      const std::uint64_t drawn = seed_option(*st_seed, "states");
      try {
        if (st_task->empty() == st_file->empty()) throw UsageError("octamp states: give exactly one of --task or --scenario");
        const auto spec = st_file->empty() ? scenario::load_task_scenario(*st_task, installation::data_dir())
                                           : scenario::load_scenario(*st_file, installation::data_dir());
        const auto& states = spec.initial_states;
        if (*count) {
          std::cout << states.size() << "\n";
        } else if (*all) {
          for (std::size_t i = 0; i < states.size(); ++i)
            std::cout << scenario::problem_text(spec, states[i].atoms, spec.task + "-" + std::to_string(i)) << "\n";
        } else {
          std::cout << scenario::problem_text(spec, statespace::draw_state(states, drawn).atoms,
                                              spec.task + "-seed" + std::to_string(drawn));
        }
        exit_code = kSuccess;
      } catch (...) {
        exit_code = experiments::report_sim_command_error("states", std::current_exception());
      }
    });
  }
}

}  // namespace octamp::app
