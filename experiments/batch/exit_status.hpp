#pragma once
// The errors the MuJoCo commands and a batch's runs share, turned into one message and exit code
// each: a bad scenario or PDDL file is bad input, a diverging simulation has its own code.

#include <exception>
#include <iostream>
#include <string>

#include "core/installation/exit_code.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "sim/world/error.hpp"

namespace octamp::experiments {

/// Prints `error` and returns its exit code; rethrows what is not one of the shared errors.
inline int report_sim_command_error(const std::string& command, const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const pddl::PddlError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const sim::DivergenceError& e) {
    std::cerr << "octamp " << command << ": the simulation diverged: " << e.what() << "\n";
    return kSimulationFailure;
  }
}

}  // namespace octamp::experiments
