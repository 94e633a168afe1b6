// The keyings --mode accepts: octamp's built-in ones and a hook's (app/commands.hpp).
#include "app/commands.hpp"
#include "core/execution/keyings.hpp"

namespace octamp::app {

std::vector<std::string> CommandHooks::mode_choices() const {
  std::vector<std::string> modes = execution::builtin_keying_names();
  if (keying) modes.push_back(keying.name);
  return modes;
}

execution::CustomKeying CommandHooks::keying_for(const std::string& mode) const {
  return keying && mode == keying.name ? keying : execution::CustomKeying{};
}

std::string mode_help() {
  std::string s = "the keying: what a schema is stored and looked up under";
  for (const auto& k : execution::builtin_keyings()) s += "\n  " + k.name + ": " + k.looks_at;
  return s;
}

}  // namespace octamp::app
