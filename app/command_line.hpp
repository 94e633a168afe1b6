#pragma once
// The octamp command line as a function: parse the arguments, run the command, return its exit
// code (core/installation/exit_code.hpp). `main` and the Python module both call it.

#include "app/commands.hpp"

namespace octamp::app {

/// Applies the leading `--data-dir DIR` (or `--data-dir=DIR`) arguments before anything reads a
/// scene; returns the index of the first argument that is neither (the subcommand).
int apply_data_dir(int argc, char** argv);

/// Parses `argv` as `octamp` does and runs its command in this process. `hooks` reach the
/// commands that take them (a keying of one's own for solve and run).
/// @throws installation::Interrupted when an interrupt request stopped the command.
[[nodiscard]] int run_command_line(int argc, char** argv, const CommandHooks& hooks = {});

}  // namespace octamp::app
